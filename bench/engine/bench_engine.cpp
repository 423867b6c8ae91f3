// Engine benchmark: throughput (particle-steps per second) and time to static equilibrium.
//
//   bench_engine            full run: N = 1e3, 1e4, 1e5; all relaxation methods at three pressures
//   bench_engine --smoke    tiny sizes, for CI (checks the benchmark runs; its numbers mean nothing)
//   bench_engine --sizes 1000,10000 --methods fire,local --pressures 1e-4 --only relaxation
//   bench_engine --only relaxation --methods fire --lanes 2   (relaxations on two threads)
//
// Throughput is measured on relaxed packings (the state a long run spends most steps in), frictionless
// and frictional (mu = 0.5), with one lane on one thread and two lanes on two threads. The LAMMPS
// figure quoted for comparison (gran/hooke, 1000-sphere thinned HCP box with walls, one thread, this
// kind of machine) is 0.18 us per particle-step; bench/peers measures LAMMPS itself on the same packings.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "elaston/simulation.h"
#include "letter_scene.h"
#include "pipeline/parallel/thread_pool.h"

using namespace elaston;
using elaston::bench::FinalState, elaston::bench::finalState, elaston::bench::letterSample;

namespace {

constexpr double kLammpsUsPerParticleStep = 0.18;

struct Options {
  std::vector<double> sizes{1e3, 1e4, 1e5};
  std::vector<Relaxation> methods{Relaxation::Fire, Relaxation::Local, Relaxation::Viscous,
                                  Relaxation::Dashpot};
  std::vector<double> pressures{1e-5, 1e-4, 1e-3};  // p R / Kn
  int seeds = 3;
  std::int64_t timedSteps = 2000;
  bool smoke = false;
  bool doThroughput = true, doRelaxation = true;
  int lanes =
      1;  ///< relaxation runs: force-loop lanes, each on its own thread (the trajectory depends on it)
  double skin = IntegrationParams{}.skin;             ///< relaxation runs: Verlet skin in mean diameters
  bool books = IntegrationParams{}.exactEnergyBooks;  ///< relaxation runs: exact energy books
  double rampTau = 0;   ///< relaxation runs: pressure ramp time in units of sqrt(m / (p d))
  double wallZeta = 0;  ///< relaxation runs: walls.dampingRatio
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

Relaxation parseMethod(const std::string& m) {
  if (m == "fire") return Relaxation::Fire;
  if (m == "local") return Relaxation::Local;
  if (m == "viscous") return Relaxation::Viscous;
  if (m == "dashpot") return Relaxation::Dashpot;
  if (m == "fire2") return Relaxation::Fire2;
  std::fprintf(stderr, "unknown method '%s' (accepted: fire, fire2, local, viscous, dashpot)\n", m.c_str());
  std::exit(2);
}

SimulationConfig letterConfig(double pRoverKn) {
  SimulationConfig c;
  c.walls.setHydrostatic(pRoverKn * c.material.kn / 0.5);
  return c;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Times `steps` steps and returns nanoseconds per particle-step.
double timeSteps(Simulation& sim, std::int64_t steps) {
  const double t0 = now();
  sim.advance(steps);
  return (now() - t0) / static_cast<double>(steps) / static_cast<double>(sim.sphereCount()) * 1e9;
}

void throughput(const Options& opt) {
  std::printf(
      "\n== Throughput on relaxed packings (p R / Kn = 1e-4), ns per particle-step (lower is better)\n");
  std::printf("%8s %-12s %9s %9s %9s %9s %8s %8s\n", "N", "contacts", "1 thread", "2 threads", "speedup",
              "no books", "vsLAMMPS", "pairs/N");
  ThreadPool pool(2);
  for (double n : opt.sizes) {
    for (int friction = 0; friction < 2; ++friction) {
      Sample sample = letterSample(n, 1);
      SimulationConfig c = letterConfig(1e-4);
      // A packing at rest is what long runs spend most steps near. For throughput the way it was made
      // does not matter, so it is preloaded (fast) and then relaxed to the default tolerances.
      c.relaxation.preloadLevel = 1e-3;
      c.tolerances.maxSteps = opt.smoke ? 2000 : 100000;
      // Relax frictionless first; the frictional case starts from that packing with mu = 0.5.
      Simulation relaxer(sample, c, 1);
      relaxer.relax();
      auto snap = relaxer.snapshot();
      Sample relaxed = sample;
      relaxed.positions = snap->positions;
      relaxed.box = snap->observables.box;
      if (friction) c.material.mu = 0.5;
      c.relaxation.preloadLevel = 0;
      double ns1, ns2, nsNoBooks;
      double pairsPerSphere;
      {
        Simulation sim(relaxed, c, 1);
        sim.advance(200);
        ns1 = timeSteps(sim, opt.timedSteps);
        pairsPerSphere =
            static_cast<double>(sim.state().list.pi.size()) / static_cast<double>(sim.sphereCount());
      }
      {
        SimulationConfig c2 = c;
        c2.integration.lanes = 2;
        Simulation sim(relaxed, c2, 1);
        sim.setExecutor(&pool);
        sim.advance(200);
        ns2 = timeSteps(sim, opt.timedSteps);
      }
      {
        SimulationConfig c3 = c;
        c3.integration.exactEnergyBooks = false;
        Simulation sim(relaxed, c3, 1);
        sim.advance(200);
        nsNoBooks = timeSteps(sim, opt.timedSteps);
      }
      std::printf("%8zu %-12s %9.1f %9.1f %8.2fx %9.1f %7.2fx %8.2f\n", relaxed.positions.size(),
                  friction ? "frictional" : "frictionless", ns1, ns2, ns1 / ns2, nsNoBooks,
                  kLammpsUsPerParticleStep * 1e3 / (friction ? ns1 : nsNoBooks), pairsPerSphere);
    }
  }
  std::printf(
      "(vsLAMMPS: LAMMPS gran/hooke's %.2f us per particle-step at N = 1e3 over ours; frictionless rows use"
      " the build without energy books, which LAMMPS does not keep either)\n",
      kLammpsUsPerParticleStep);
}

// Continues a run to 100x tighter tolerances (the stopping rule's own error is the difference).
FinalState tighten(Simulation& sim, double p) {
  State st = sim.saveState();
  st.config.tolerances.unbalancedForce *= 0.01;
  st.config.tolerances.kineticRatio *= 0.01;
  st.config.tolerances.wallStress *= 0.01;
  sim.restoreState(st);
  sim.relax();
  return finalState(sim, p);
}

struct Stat {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double x) { sum += x, sum2 += x * x, ++n; }
  double mean() const { return n ? sum / n : 0; }
  double sd() const { return n > 1 ? std::sqrt(std::max(sum2 - sum * sum / n, 0.0) / (n - 1)) : 0; }
};

void relaxation(const Options& opt) {
  std::printf(
      "\n== Time to static equilibrium, N ~ 1000 (unbalanced < 1e-3, E_kin/E_el < 1e-4, walls within 1%%)\n");
  std::printf(
      "   final state: packing fraction phi, contacts per sphere z, <E> Kn / p^2 and std(f)/<f> (walls "
      "included)\n"
      "   dPhi, dMeanE: how far the final state is from the same run continued to 100x tighter tolerances\n"
      "   reference (ref): the default (fire) run of the same seed continued to 100x tighter tolerances;\n"
      "   summary rows: mean over seeds of (method - ref), and in [] the seed-to-seed sd of ref\n");
  if (opt.lanes > 1)
    std::printf("   %d lanes on %d threads (a different trajectory from one lane: compare steps too)\n",
                opt.lanes, opt.lanes);
  std::printf("%-8s %8s %4s %9s %8s %9s %9s %8s %7s %7s %7s %9s %9s %9s\n", "method", "pR/Kn", "seed",
              "steps", "seconds", "unbal", "wallErr", "phi", "z", "E*", "cv(f)", "dPhi", "dMeanE", "status");
  const int nSeeds = opt.seeds;
  ThreadPool pool(opt.lanes);
  for (double pr : opt.pressures) {
    const double p = pr * SimulationConfig{}.material.kn / 0.5;
    auto run = [&](Relaxation m, int seed, RunResult& r, FinalState& fin, FinalState& tight) {
      Sample sample = letterSample(opt.smoke ? 200 : 1000, static_cast<std::uint64_t>(seed));
      SimulationConfig c = letterConfig(pr);
      c.relaxation.method = m;
      c.tolerances.maxSteps = opt.smoke ? 20000 : 1500000;
      c.integration.lanes = opt.lanes;
      c.integration.skin = opt.skin;
      c.integration.exactEnergyBooks = opt.books;
      c.walls.dampingRatio = opt.wallZeta;
      c.walls.rampTime = opt.rampTau * std::sqrt(c.material.density * M_PI / 6 / p);
      Simulation sim(sample, c, static_cast<std::uint64_t>(seed));
      if (opt.lanes > 1) sim.setExecutor(&pool);
      r = sim.relax();
      fin = finalState(sim, p);
      tight = tighten(sim, p);
    };
    // The default method's runs are the reference's first part: kept, not run twice.
    const Relaxation defaultMethod = RelaxationParams{}.method;
    std::vector<FinalState> ref(nSeeds + 1), refStop(nSeeds + 1);
    std::vector<RunResult> refRun(nSeeds + 1);
    Stat refPhi, refZ, refE, refCv;
    for (int seed = 1; seed <= nSeeds; ++seed) {
      run(defaultMethod, seed, refRun[seed], refStop[seed], ref[seed]);
      refPhi.add(ref[seed].phi), refZ.add(ref[seed].z), refE.add(ref[seed].energy),
          refCv.add(ref[seed].cvForce);
    }
    for (Relaxation m : opt.methods) {
      double sumSec = 0, maxSec = 0;
      std::int64_t sumSteps = 0;
      int converged = 0;
      Stat dPhi, dZ, dE, dCv;
      for (int seed = 1; seed <= nSeeds; ++seed) {
        RunResult r;
        FinalState fin, tight;
        if (m == defaultMethod)
          r = refRun[seed], fin = refStop[seed], tight = ref[seed];
        else
          run(m, seed, r, fin, tight);
        std::printf("%-8s %8.0e %4d %9lld %8.3f %9.2e %9.2e %8.4f %7.3f %7.3f %7.3f %9.2e %9.2e %9s\n",
                    relaxationName(m), pr, seed, static_cast<long long>(r.steps), r.wallSeconds,
                    r.final.unbalancedForce, r.final.wallStressError, fin.phi, fin.z, fin.energy, fin.cvForce,
                    std::abs(fin.phi - tight.phi) / tight.phi,
                    std::abs(fin.meanE - tight.meanE) / tight.meanE, runStatusName(r.status));
        sumSec += r.wallSeconds;
        maxSec = std::max(maxSec, r.wallSeconds);
        sumSteps += r.steps;
        converged += r.status == RunStatus::Converged;
        dPhi.add(fin.phi - ref[seed].phi), dZ.add(fin.z - ref[seed].z), dE.add(fin.energy - ref[seed].energy),
            dCv.add(fin.cvForce - ref[seed].cvForce);
      }
      std::printf(
          "%-8s %8.0e mean %9lld %8.3f (max %.3f s, %d/%d converged) vs ref: phi %+.4f [%.4f] z %+.3f [%.3f]"
          " E* %+.3f [%.3f] cv(f) %+.3f [%.3f]\n",
          relaxationName(m), pr, static_cast<long long>(sumSteps / nSeeds), sumSec / nSeeds, maxSec,
          converged, nSeeds, dPhi.mean(), refPhi.sd(), dZ.mean(), refZ.sd(), dE.mean(), refE.sd(), dCv.mean(),
          refCv.sd());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress shows line by line through a pipe
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--smoke") {
      opt.smoke = true;
      opt.sizes = {300};
      opt.pressures = {1e-3};
      opt.seeds = 1;
      opt.timedSteps = 200;
    } else if (a == "--sizes") {
      opt.sizes.clear();
      for (auto& s : split(next())) opt.sizes.push_back(std::atof(s.c_str()));
    } else if (a == "--methods") {
      opt.methods.clear();
      for (auto& s : split(next())) opt.methods.push_back(parseMethod(s));
    } else if (a == "--pressures") {
      opt.pressures.clear();
      for (auto& s : split(next())) opt.pressures.push_back(std::atof(s.c_str()));
    } else if (a == "--only") {
      const std::string what = next();
      opt.doThroughput = what == "throughput";
      opt.doRelaxation = what == "relaxation";
      if (!opt.doThroughput && !opt.doRelaxation) {
        std::fprintf(stderr, "--only takes throughput or relaxation, not '%s'\n", what.c_str());
        return 2;
      }
    } else if (a == "--seeds") {
      opt.seeds = std::atoi(next().c_str());
    } else if (a == "--lanes") {
      opt.lanes = std::atoi(next().c_str());
      if (opt.lanes < 1 || opt.lanes > 64) {
        std::fprintf(stderr, "--lanes %d is out of range: accepted [1, 64]\n", opt.lanes);
        return 2;
      }
    } else if (a == "--skin") {
      opt.skin = std::atof(next().c_str());
      if (!(opt.skin > 0 && opt.skin <= 2)) {
        std::fprintf(stderr, "--skin %g is out of range: accepted (0, 2]\n", opt.skin);
        return 2;
      }
    } else if (a == "--ramp") {
      opt.rampTau = std::atof(next().c_str());
    } else if (a == "--wall-zeta") {
      opt.wallZeta = std::atof(next().c_str());
    } else if (a == "--no-books") {
      opt.books = false;
    } else if (a == "--help") {
      std::printf(
          "usage: bench_engine [--smoke] [--sizes N,..] [--methods fire,fire2,local,viscous,dashpot]"
          " [--pressures pR/Kn,..] [--seeds K] [--lanes L] [--only throughput|relaxation]\n"
          "  relaxation runs only: [--skin S] (Verlet skin, diameters) [--no-books] (no exact energy\n"
          "  books) [--ramp T] (pressure ramp over T sqrt(m / (p d))) [--wall-zeta Z] "
          "(walls.dampingRatio)\n");
      return 0;
    } else {
      std::fprintf(stderr, "unknown option %s (see --help)\n", a.c_str());
      return 2;
    }
  }
  try {
    if (opt.doThroughput) throughput(opt);
    if (opt.doRelaxation) relaxation(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
