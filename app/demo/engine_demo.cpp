// Engine demo: builds the letter's sample (L = 10, keep = 0.8), squeezes it hydrostatically and
// prints a summary of the relaxed state. Replaced by the full pipeline once it exists.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "elaston/simulation.h"
#include "elaston/text/numbers.h"
#include "pipeline/parallel/thread_pool.h"

// A number, or exit 2 with a message naming the option and the value.
static double number(const char* option, const char* text) {
  const auto v = elaston::text::parseDouble(text);
  if (!v) {
    std::fprintf(stderr, "error: %s = '%s' is not a number\n", option, text);
    std::exit(2);
  }
  return *v;
}

int main(int argc, char** argv) {
  using namespace elaston;
  double p = 2.0;
  int threads = 1;
  elaston::Relaxation method = elaston::Relaxation::Fire;
  double dtFactor = 0.15, ramp = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--pressure" && i + 1 < argc)
      p = number("--pressure", argv[++i]);
    else if (a == "--threads" && i + 1 < argc)
      threads = static_cast<int>(number("--threads", argv[++i]));
    else if (a == "--method" && i + 1 < argc) {
      std::string m = argv[++i];
      if (m == "dashpot")
        method = Relaxation::Dashpot;
      else if (m == "viscous")
        method = Relaxation::Viscous;
      else if (m == "local")
        method = Relaxation::Local;
      else if (m == "fire")
        method = Relaxation::Fire;
      else {
        std::fprintf(stderr, "error: --method = '%s': accepted dashpot, viscous, local, fire\n", m.c_str());
        return 2;
      }
    } else if (a == "--dtfactor" && i + 1 < argc)
      dtFactor = number("--dtfactor", argv[++i]);
    else if (a == "--ramp" && i + 1 < argc)
      ramp = number("--pressure", argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: elaston_demo [--pressure P] [--threads N] [--method dashpot|viscous|local|fire] "
                   "[--dtfactor F] [--ramp T]\n");
      return 2;
    }
  }
  try {
    SampleSpec spec;
    spec.lx = spec.ly = spec.lz = 10;
    spec.keep = 0.8;
    spec.seed = 1;
    Sample sample = buildHcpSample(spec);
    SimulationConfig cfg;
    cfg.walls.setHydrostatic(p);
    cfg.integration.lanes = threads;
    cfg.relaxation.method = method;
    cfg.integration.dtFactor = dtFactor;
    cfg.walls.rampTime = ramp;
    Simulation sim(sample, cfg, spec.seed);
    ThreadPool pool(threads);
    sim.setExecutor(&pool);
    RunResult r = sim.relax();
    const Observables& o = r.final;
    std::printf("sample: %zu of %lld sites, L = 10, keep = 0.8, seed = 1\n", sample.positions.size(),
                static_cast<long long>(sample.sites));
    std::printf("pressure p = %g (p R / Kn = %.2e), relaxation: %s\n", p, p * 0.5 / cfg.material.kn,
                relaxationName(cfg.relaxation.method));
    std::printf("status: %s after %lld steps, %.3f s%s%s\n", runStatusName(r.status),
                static_cast<long long>(r.steps), r.wallSeconds, r.message.empty() ? "" : ": ",
                r.message.c_str());
    std::printf("unbalanced force %.2e, E_kin/E_el %.2e, wall stress error %.2e\n", o.unbalancedForce,
                o.kineticRatio, o.wallStressError);
    std::printf("Love-Weber mean stress %.5g (applied %.5g)\n", o.meanStress, o.appliedStress[0]);
    std::printf(
        "volume %.4f, packing fraction %.4f, contacts %lld (+%lld with walls), z = %.3f, rattlers %lld,"
        " z(non-rattlers) = %.3f\n",
        o.volume, o.packingFraction, static_cast<long long>(o.contacts),
        static_cast<long long>(o.wallContacts), o.coordination, static_cast<long long>(o.rattlers),
        o.coordinationNonRattler);
    std::printf("energy: elastic %.6g, kinetic %.3g, wall work %.6g, dissipated %.6g (imbalance %.2e)\n",
                o.energy.elastic(), o.energy.kinetic(), o.energy.wallWork, o.energy.dissipated(),
                o.energy.relativeImbalance());
    const double mean =
        o.contacts + o.wallContacts ? o.energy.elastic() / double(o.contacts + o.wallContacts) : 0;
    std::printf("mean elaston energy %.6g\n", mean);
    return r.status == RunStatus::Converged ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
