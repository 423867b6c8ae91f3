// Where the steps go at low pressure (the target: 1000 spheres at static equilibrium within 1 s at
// p R / Kn = 1e-5; docs/performance.md), printed, never judged.
//
//   bench_low_pressure [--pressure 1e-5] [--seeds 2] [--smoke]
//
// For each seed of the benchmark's sample (N ~ 1000, keep 0.8, FIRE):
//  1. the preloading protocol by hand: assemble at p R/Kn = 1e-3, unload in three geometric stages, each
//     relaxed to 1e-2 (what relaxation.preloadLevel = 1e-3 does), and the state at the start of the last
//     stage (the target pressure) saved;
//  2. that last stage from the same saved state with FIRE, FIRE 2.0's rules and Cundall local damping
//     (lambda 0.9): steps, seconds and the final state, i.e. whether any of the engine's methods finishes
//     the last stage fast;
//  3. a curvature probe at the last stage's start and at every stop: conjugate gradients on K x = F (K the
//     Hessian of the enthalpy U + p V over sphere and wall positions, F the forces), and the most negative
//     Rayleigh quotient q.Kq / q.q met along its directions, in units of <f> / d, over the non-rattlers
//     and the walls (rattlers held fixed). A negative value proves
//     that the state is a saddle, not a minimum (the lowest eigenvalue is at most that): a Newton-type
//     solver has no minimum to converge to there, the packing must rearrange. The Hessian is checked
//     against finite differences of the forces on every state probed (printed).
//  4. the straight FIRE run (the reference protocol) and a straight run with strong viscous damping
//     (zeta 0.5), which stops near the thinned lattice instead of collapsing; that stop is probed and then
//     continued to 100x tighter tolerances: does it stay (a minimum) or collapse (a saddle)?
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "elaston/simulation.h"
#include "elaston/state.h"
#include "letter_scene.h"

using namespace elaston;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Frictionless forces and the Hessian of H = U + sum_a sigma_a V (hydrostatic walls: the exact Hessian of
// p V) over y = (3N sphere coordinates, 6 wall positions), on the state's neighbour list.
class Enthalpy {
 public:
  explicit Enthalpy(const State& s)
      : s_(s),
        n_(static_cast<int>(s.x.size())),
        kn_(s.config.material.kn),
        kw_(s.config.material.wallKn > 0 ? s.config.material.wallKn : s.config.material.kn),
        p_(s.config.walls.stress[0]) {}

  int size() const { return 3 * n_ + 6; }
  std::vector<double> position() const {
    std::vector<double> y(size());
    for (int i = 0; i < n_; ++i)
      for (int a = 0; a < 3; ++a) y[3 * i + a] = s_.x[i][a];
    for (int w = 0; w < 6; ++w) y[3 * n_ + w] = s_.walls.position[w];
    return y;
  }

  // Forces F = -grad H at y; records the contacts (for hessian()) when `record`.
  std::vector<double> forces(const std::vector<double>& y, bool record) {
    std::vector<double> F(size(), 0.0);
    if (record) pairs_.clear(), walls_.clear(), sumF_ = 0;
    const auto& L = s_.list;
    for (std::size_t k = 0; k < L.pi.size(); ++k) {
      const int i = L.pi[k], j = L.pj[k];
      double d[3], r = 0;
      for (int a = 0; a < 3; ++a) d[a] = y[3 * i + a] - y[3 * j + a], r += d[a] * d[a];
      r = std::sqrt(r);
      const double overlap = s_.radius[i] + s_.radius[j] - r;
      if (overlap <= 0) continue;
      const double f = kn_ * overlap;
      Pair c{i, j, {d[0] / r, d[1] / r, d[2] / r}, f / r};
      for (int a = 0; a < 3; ++a) F[3 * i + a] += f * c.n[a], F[3 * j + a] -= f * c.n[a];
      if (record) pairs_.push_back(c), sumF_ += f;
    }
    for (int w = 0; w < 6; ++w) {
      const int a = w / 2;
      const bool high = w % 2;
      for (int i : L.wall[w]) {
        const double gap = high ? y[3 * n_ + w] - y[3 * i + a] : y[3 * i + a] - y[3 * n_ + w];
        const double overlap = s_.radius[i] - gap;
        if (overlap <= 0) continue;
        const double f = kw_ * overlap, sgn = high ? -1.0 : 1.0;
        F[3 * i + a] += sgn * f, F[3 * n_ + w] -= sgn * f;
        if (record) walls_.push_back({i, w}), sumF_ += f;
      }
      F[3 * n_ + w] += (high ? -1.0 : 1.0) * p_ * area(y, a);
    }
    if (record) contacts_ = static_cast<double>(pairs_.size() + walls_.size());
    return F;
  }

  // K v at the recorded contacts (y: the positions they were recorded at).
  std::vector<double> hessian(const std::vector<double>& y, const std::vector<double>& v) const {
    std::vector<double> out(size(), 0.0);
    for (const Pair& c : pairs_) {
      double u[3], un = 0;
      for (int a = 0; a < 3; ++a) u[a] = v[3 * c.i + a] - v[3 * c.j + a], un += u[a] * c.n[a];
      for (int a = 0; a < 3; ++a) {
        const double t = kn_ * un * c.n[a] - c.fOverR * (u[a] - un * c.n[a]);
        out[3 * c.i + a] += t, out[3 * c.j + a] -= t;
      }
    }
    for (const WallContact& c : walls_) {
      const int a = c.w / 2;
      const double du = v[3 * c.i + a] - v[3 * n_ + c.w];
      out[3 * c.i + a] += kw_ * du, out[3 * n_ + c.w] -= kw_ * du;
    }
    for (int w = 0; w < 6; ++w) {
      const int a = w / 2, b = (a + 1) % 3, c = (a + 2) % 3;
      const double* Y = &y[3 * n_];
      const double* V = &v[3 * n_];
      const double dA = (V[2 * b + 1] - V[2 * b]) * (Y[2 * c + 1] - Y[2 * c]) +
                        (Y[2 * b + 1] - Y[2 * b]) * (V[2 * c + 1] - V[2 * c]);
      out[3 * n_ + w] -= (w % 2 ? -1.0 : 1.0) * p_ * dA;
    }
    return out;
  }

  // 1 for the coordinates of the non-rattlers (the largest set whose spheres all have at least 4
  // contacts with walls or spheres of the set, as in the engine's observables) and for the walls.
  std::vector<double> coreMask() const {
    std::vector<int> count(n_, 0);
    std::vector<std::vector<int>> nbr(n_);
    for (const Pair& c : pairs_) ++count[c.i], ++count[c.j], nbr[c.i].push_back(c.j), nbr[c.j].push_back(c.i);
    for (const WallContact& c : walls_) ++count[c.i];
    std::vector<char> rattler(n_, 0);
    std::vector<int> work;
    for (int i = 0; i < n_; ++i)
      if (count[i] < 4) rattler[i] = 1, work.push_back(i);
    while (!work.empty()) {
      const int i = work.back();
      work.pop_back();
      for (int j : nbr[i])
        if (!rattler[j] && --count[j] < 4) rattler[j] = 1, work.push_back(j);
    }
    std::vector<double> mask(size(), 1.0);
    for (int i = 0; i < n_; ++i)
      if (rattler[i]) mask[3 * i] = mask[3 * i + 1] = mask[3 * i + 2] = 0;
    return mask;
  }

  double meanForce() const { return contacts_ > 0 ? sumF_ / contacts_ : 0; }
  double diameter() const { return 2 * s_.radius[0]; }

 private:
  struct Pair {
    int i, j;
    double n[3], fOverR;
  };
  struct WallContact {
    int i, w;
  };
  double area(const std::vector<double>& y, int a) const {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const double* Y = &y[3 * n_];
    return (Y[2 * b + 1] - Y[2 * b]) * (Y[2 * c + 1] - Y[2 * c]);
  }
  const State& s_;
  int n_;
  double kn_, kw_, p_;
  std::vector<Pair> pairs_;
  std::vector<WallContact> walls_;
  double sumF_ = 0, contacts_ = 0;
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

struct Probe {
  double minRayleigh = 0;   ///< most negative q.Kq / q.q met, in units of <f> / d (0 if none negative)
  int firstNegative = -1;   ///< CG iteration where it was first met (-1: none in the budget)
  double hessianError = 0;  ///< |K v - (F(y) - F(y + h v)) / h| / |K v| for a fixed v
};

Probe probe(const Simulation& sim, int iterations) {
  const State& s = sim.state();
  Enthalpy H(s);
  const std::vector<double> y = H.position();
  const std::vector<double> F = H.forces(y, true);
  const double unit = H.meanForce() / H.diameter();
  Probe out;
  {
    std::vector<double> v(y.size()), yp = y;
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = std::sin(0.7 * static_cast<double>(k) + 0.3);
    // Small enough that few contacts open or close over the step (the energy is only piecewise smooth).
    const double h = 1e-10 * H.diameter();
    for (std::size_t k = 0; k < y.size(); ++k) yp[k] += h * v[k];
    const std::vector<double> Fp = H.forces(yp, false), Kv = H.hessian(y, v);
    double e = 0;
    for (std::size_t k = 0; k < y.size(); ++k) e += std::pow((F[k] - Fp[k]) / h - Kv[k], 2);
    out.hessianError = std::sqrt(e / dot(Kv, Kv));
  }
  // Plain CG on K x = F (the Newton step) over the non-rattlers' coordinates and the walls (rattlers held
  // fixed: their own trivial instabilities, e.g. a sphere on one contact sliding off it, are left out);
  // the Rayleigh quotient of every search direction is recorded.
  const std::vector<double> mask = H.coreMask();
  auto project = [&](std::vector<double> v) {
    for (std::size_t k = 0; k < v.size(); ++k) v[k] *= mask[k];
    return v;
  };
  std::vector<double> x(y.size(), 0.0), r = project(F), q = r;
  double rr = dot(r, r);
  for (int it = 0; it < iterations && rr > 0; ++it) {
    const std::vector<double> Kq = project(H.hessian(y, q));
    const double qKq = dot(q, Kq), qq = dot(q, q);
    const double rayleigh = qKq / qq / unit;
    if (rayleigh < out.minRayleigh) {
      out.minRayleigh = rayleigh;
      if (out.firstNegative < 0) out.firstNegative = it;
    }
    if (qKq <= 0) break;  // CG cannot go on past negative curvature
    const double alpha = rr / qKq;
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += alpha * q[k], r[k] -= alpha * Kq[k];
    const double rr2 = dot(r, r);
    for (std::size_t k = 0; k < q.size(); ++k) q[k] = r[k] + rr2 / rr * q[k];
    rr = rr2;
  }
  return out;
}

void setTolerances(State& st, double tol, std::int64_t maxSteps) {
  st.config.tolerances = Tolerances{};
  st.config.tolerances.maxSteps = maxSteps;
  if (tol > 0)
    st.config.tolerances.unbalancedForce = st.config.tolerances.kineticRatio =
        st.config.tolerances.wallStress = tol;
}

double worstHessianError = 0;

void printRow(const char* what, const RunResult& r, const bench::FinalState& f, const Probe& pr) {
  worstHessianError = std::max(worstHessianError, pr.hessianError);
  std::printf("  %-22s %8lld%c %7.2f %9.2e %7.4f %6.3f %6.3f %6.3f %10.3g %5d %8.1e\n", what,
              static_cast<long long>(r.steps), r.status == RunStatus::StepLimit ? '*' : ' ', r.wallSeconds,
              r.final.unbalancedForce, f.phi, f.z, f.energy, f.cvForce, pr.minRayleigh, pr.firstNegative,
              pr.hessianError);
}

}  // namespace

int main(int argc, char** argv) {
  double target = 1e-5;
  int seeds = 2, cgIterations = 2000;
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--pressure") {
      target = std::atof(value());
      if (!(target > 0 && target < 1e-3)) {
        std::fprintf(stderr,
                     "--pressure %g is out of range: accepted (0, 1e-3) (p R / Kn below the preload)\n",
                     target);
        return 2;
      }
    } else if (a == "--seeds") {
      seeds = std::atoi(value());
      if (seeds < 1 || seeds > 100) {
        std::fprintf(stderr, "--seeds %d is out of range: accepted [1, 100]\n", seeds);
        return 2;
      }
    } else if (a == "--smoke") {
      smoke = true;
      seeds = 1, cgIterations = 50;
    } else {
      std::fprintf(stderr, "usage: bench_low_pressure [--pressure pR/Kn] [--seeds K] [--smoke]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  const double preload = 1e-3;
  const int stages = 3;
  const std::int64_t maxSteps = smoke ? 3000 : 1500000;
  std::printf(
      "== The last stage of the preloading protocol at p R/Kn = %.0e (N ~ 1000, keep 0.8; assemble at 1e-3,\n"
      "   unload in %d geometric stages relaxed to 1e-2, then the target to the default tolerances)\n"
      "   minK: most negative Rayleigh quotient q.Kq/q.q along %d CG directions on K x = F, in <f>/d\n"
      "   (negative: the state is a saddle of U + pV), at CG iteration 'it'; hessErr: finite-difference "
      "check\n",
      target, stages, cgIterations);
  std::printf("   steps*: stopped at the step limit, not converged\n");
  std::printf("  %-22s %8s  %7s %9s %7s %6s %6s %6s %10s %5s %8s\n", "state / method", "steps", "seconds",
              "unbal", "phi", "z", "E*", "cv(f)", "minK", "it", "hessErr");
  for (int seed = 1; seed <= seeds; ++seed) {
    // N ~ 1000 (edge 10); the smoke run's edge 5.
    const Sample sample = bench::letterSample(smoke ? 132 : 1000, static_cast<std::uint64_t>(seed));
    SimulationConfig c;
    const double kn = c.material.kn, R = 0.5 * SampleSpec{}.diameter;
    const double p = target * kn / R;
    c.walls.setHydrostatic(preload * kn / R);
    Simulation sim(sample, c, static_cast<std::uint64_t>(seed));
    std::printf("seed %d\n", seed);
    std::int64_t before = 0;
    double beforeSec = 0;
    for (int k = 0; k <= stages; ++k) {
      const double level = preload * std::pow(target / preload, static_cast<double>(k) / stages);
      State st = sim.saveState();
      setTolerances(st, k < stages ? 1e-2 : 0, maxSteps);
      sim.restoreState(st);
      if (k > 0) sim.setTargetStress({level * kn / R, level * kn / R, level * kn / R});
      if (k == stages) break;
      const RunResult r = sim.relax();
      before += r.steps, beforeSec += r.wallSeconds;
    }
    const State start = sim.saveState();
    {
      RunResult r;
      r.steps = before, r.wallSeconds = beforeSec, r.final = sim.observables();
      printRow("stages before the last", r, bench::finalState(sim, p), probe(sim, cgIterations));
    }
    struct Method {
      const char* name;
      Relaxation m;
      double lambda;
    };
    for (const Method& m :
         {Method{"last stage: fire", Relaxation::Fire, 0}, Method{"last stage: fire2", Relaxation::Fire2, 0},
          Method{"last stage: local 0.9", Relaxation::Local, 0.9}}) {
      State st = start;
      st.config.relaxation.method = m.m;
      if (m.lambda > 0) st.config.relaxation.localLambda = m.lambda;
      sim.restoreState(st);
      const double t0 = now();
      RunResult r = sim.relax();
      r.wallSeconds = now() - t0;
      printRow(m.name, r, bench::finalState(sim, p), probe(sim, cgIterations));
    }
    {
      SimulationConfig d;
      d.walls.setHydrostatic(p);
      d.tolerances.maxSteps = maxSteps;
      Simulation straight(sample, d, static_cast<std::uint64_t>(seed));
      const RunResult r = straight.relax();
      printRow("straight fire (ref)", r, bench::finalState(straight, p), probe(straight, cgIterations));
    }
    {
      // Strong viscous damping straight to the target stops near the thinned lattice (phi ~0.538, z ~7.2)
      // instead of collapsing to phi ~0.58. Is that stop a minimum of U + pV (then "static equilibrium"
      // admits two very different packings, and the protocol chooses) or a saddle the collapse leaves?
      // The probe, and the same run continued to 100x tighter tolerances, tell.
      SimulationConfig d;
      d.walls.setHydrostatic(p);
      d.tolerances.maxSteps = maxSteps;
      d.relaxation.method = Relaxation::Viscous;
      d.relaxation.viscousZeta = 0.5;
      d.tolerances.maxSteps = std::min<std::int64_t>(maxSteps, 300000);  // each part; it creeps, see docs
      Simulation lattice(sample, d, static_cast<std::uint64_t>(seed));
      RunResult r = lattice.relax();
      printRow("straight viscous 0.5", r, bench::finalState(lattice, p), probe(lattice, cgIterations));
      State st = lattice.saveState();
      st.config.tolerances.unbalancedForce *= 0.01;
      st.config.tolerances.kineticRatio *= 0.01;
      st.config.tolerances.wallStress *= 0.01;
      st.config.tolerances.maxSteps = lattice.state().step + d.tolerances.maxSteps;
      lattice.restoreState(st);
      r = lattice.relax();
      printRow("  continued, tol / 100", r, bench::finalState(lattice, p), probe(lattice, cgIterations));
    }
  }
  // The probe is only as good as its Hessian: fail (the smoke test runs this) if it disagrees with the
  // forces' finite differences beyond rounding.
  if (!(worstHessianError < 2e-5)) {
    std::fprintf(stderr,
                 "error: Hessian and finite differences of the forces differ by %.1e (accepted < 2e-5)\n",
                 worstHessianError);
    return 1;
  }
  return 0;
}
