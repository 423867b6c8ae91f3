// Runs: advancing, relaxing to static equilibrium (with the optional preloading protocol), health
// checks and blow-ups, and the live parameter changes.
#include "elaston/simulation.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "neighbors.h"
#include "sim_impl.h"
#include "validate.h"
#include "elaston/text/numbers.h"

namespace elaston {

using detail::ChunkSums;
using detail::Clock;
using detail::KickBooks;
using detail::seconds;

std::optional<std::string> Simulation::checkHealth(const Observables& o) const {
  const auto N = s_.x.size();
  const bool walls = s_.config.walls.mode != WallMode::None;
  // The likely fix of a blow-up: at p R / kn above 0.05 the contacts overlap by a tenth of a radius or more
  // and no time step makes the linear springs a sane model (the stiffness is the fault); below, the
  // integration is unstable and the time step is.
  const double pr = walls ? std::max({currentAppliedStress(0, s_.time), currentAppliedStress(1, s_.time),
                                      currentAppliedStress(2, s_.time)}) *
                                meanRadius_() / impl_->cp.kn
                          : 0.0;
  auto smallerStep = [&] {
    // A fixed step: dtFactor plays no part.
    if (s_.config.integration.dt > 0) return std::string("set a smaller integration.dt");
    return text::format("lower integration.dtFactor (now %g) or set a smaller integration.dt",
                        s_.config.integration.dtFactor);
  };
  auto cure = [&] {
    if (pr > 0.05)
      return text::format("the pressure is too high for the stiffness (p R / kn = %g, where the letter's study "
                          "has 1e-5 to 1e-3); lower the pressure or raise kn",
                          pr);
    return text::format("the time step %g is too large for kn = %g; ", s_.dt0, impl_->cp.kn) + smallerStep();
  };
  for (std::size_t i = 0; i < N; ++i) {
    const Vec3& x = s_.x[i];
    const Vec3& v = s_.v[i];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z)) {
      return "sphere " + std::to_string(s_.id[i]) + " has a non-finite position or velocity at step " +
             std::to_string(s_.step) + ": the integration is unstable; " + cure();
    }
    if (walls) {
      for (int w = 0; w < 6; ++w) {
        const int a = wallAxis(w);
        const double out = wallIsHigh(w) ? x[a] - s_.walls.position[w] : s_.walls.position[w] - x[a];
        if (out > s_.radius[i]) {
          std::string why = "sphere " + std::to_string(s_.id[i]) + " left the box through wall " +
                            std::string(wallName(w)) + " at step " + std::to_string(s_.step) + ": ";
          if (pr > 0.05)
            why += cure();
          else
            why += "the walls are too soft for the time step; raise material.wallKn, or " + smallerStep();
          return why;
        }
      }
    }
  }
  if (walls) {
    for (int a = 0; a < 3; ++a) {
      const double L = s_.walls.position[2 * a + 1] - s_.walls.position[2 * a];
      if (!std::isfinite(L) || L <= 0) {
        return std::string("the box collapsed along axis ") + "xyz"[a] + " at step " + std::to_string(s_.step) +
               ": " + cure();
      }
    }
  }
  // Energy cannot rise above what was put in (to the integration error). A blow-up shows as an
  // excess that grows without bound; 10% is far outside the O(dt^2) books of a healthy run.
  const EnergyLedger& e = o.energy;
  const double excess = e.kinetic() + e.elastic() + e.dissipated() - e.input();
  const double scale = std::max(std::abs(e.input()), 1e-300);
  if (excess > 0.1 * scale && excess > 1e-12) {
    return text::format("the energy rose by %g above the work done (%g) at step ", excess, e.input()) +
           std::to_string(s_.step) + ": " + cure();
  }
  return std::nullopt;
}

bool Simulation::atEquilibrium(const Observables& o) const {
  return atEquilibrium(o, s_.config.tolerances);
}

bool Simulation::atEquilibrium(const Observables& o, const Tolerances& t) const {
  if (!o.rampDone) return false;
  if (o.unbalancedForce > t.unbalancedForce) return false;
  if (o.kineticRatio > t.kineticRatio) return false;
  if (s_.config.walls.mode == WallMode::StressControlled && o.wallStressError > t.wallStress) return false;
  return true;
}

// Mass and length scales derived from the sphere arrays, the same whether built or restored.
void Simulation::deriveFromState_() {
  double massSum = 0, minMass = INFINITY;
  for (double im : s_.invMass) {
    massSum += 1.0 / im;
    minMass = std::min(minMass, 1.0 / im);
  }
  impl_->meanMass = massSum / static_cast<double>(s_.invMass.size());
  impl_->minMass = minMass;
  impl_->skinAbs = s_.config.integration.skin * 2 * meanRadius_();
}

double Simulation::meanRadius_() const {
  double r = 0;
  for (double x : s_.radius) r += x;
  return r / static_cast<double>(s_.radius.size());
}

RunResult Simulation::advance(std::int64_t n) {
  RunResult r;
  const auto start = Clock::now();
  const int every = s_.config.tolerances.checkInterval;
  std::optional<Observables> last;  // of the state after the last step (the last step is always checked)
  for (std::int64_t k = 0; k < n; ++k) {
    stepOnce();
    ++r.steps;
    if (s_.step % every == 0 || k + 1 == n) {
      const auto tc = Clock::now();
      Observables o = observables();
      auto bad = checkHealth(o);
      profile_.checks += seconds(tc, Clock::now());
      if (bad) {
        s_ = checkpoint_;  // keep the last good state
        restoreDerived_();
        partition_();
        r.status = RunStatus::BlewUp;
        r.message = *bad;
        r.final = observables();
        r.wallSeconds = seconds(start, Clock::now());
        return r;
      }
      if (s_.step % s_.config.integration.checkpointInterval < every) checkpoint_ = s_;
      if (k + 1 == n) last = std::move(o);
    }
  }
  r.status = RunStatus::Running;
  r.final = last ? std::move(*last) : observables();
  r.wallSeconds = seconds(start, Clock::now());
  return r;
}

RunResult Simulation::relaxTo_(const Tolerances& tol,
                               const std::function<bool(const Observables&)>& progress) {
  RunResult r;
  const auto start = Clock::now();
  const int every = s_.config.tolerances.checkInterval;
  const std::int64_t maxSteps = s_.config.tolerances.maxSteps;
  while (true) {
    const std::int64_t chunk = std::min<std::int64_t>(every, maxSteps - s_.step);
    if (chunk <= 0) {
      r.status = RunStatus::StepLimit;
      r.final = observables();
      r.message = "not converged: the step limit tolerances.maxSteps = " + std::to_string(maxSteps) +
                  " was reached before static equilibrium";
      break;
    }
    RunResult a = advance(chunk);
    r.steps += a.steps;
    if (a.status == RunStatus::BlewUp) {
      r.status = RunStatus::BlewUp;
      r.message = a.message;
      r.final = a.final;
      break;
    }
    if (atEquilibrium(a.final, tol)) {
      r.status = RunStatus::Converged;
      r.final = a.final;
      break;
    }
    if (progress && !progress(a.final)) {
      r.status = RunStatus::Cancelled;
      r.final = a.final;
      break;
    }
  }
  r.wallSeconds = seconds(start, Clock::now());
  return r;
}

RunResult Simulation::relax(const std::function<bool(const Observables&)>& progress) {
  const RelaxationParams& rp = s_.config.relaxation;
  const auto target = s_.config.walls.stress;
  const double level = std::max({target[0], target[1], target[2]}) * meanRadius_() / impl_->cp.kn;
  if (rp.preloadLevel <= 0 || s_.preloadDone || s_.config.walls.mode != WallMode::StressControlled ||
      level <= 0 || level >= rp.preloadLevel)
    return relaxTo_(s_.config.tolerances, progress);

  // Preloading: assemble at preloadLevel, then unload geometrically to the target.
  RunResult total;
  const int S = rp.preloadStages;
  const double ratio = rp.preloadLevel / level;
  Tolerances loose = s_.config.tolerances;
  loose.unbalancedForce = std::max(loose.unbalancedForce, rp.preloadTolerance);
  loose.kineticRatio = std::max(loose.kineticRatio, rp.preloadTolerance);
  loose.wallStress = std::max(loose.wallStress, rp.preloadTolerance);
  for (int k = 0; k <= S; ++k) {
    const double f = std::pow(ratio, static_cast<double>(S - k) / S);
    setTargetStress(k == S ? target : std::array<double, 3>{target[0] * f, target[1] * f, target[2] * f});
    if (k == S) s_.preloadDone = true;
    RunResult r = relaxTo_(k == S ? s_.config.tolerances : loose, progress);
    total.steps += r.steps;
    total.wallSeconds += r.wallSeconds;
    total.status = r.status;
    total.message = r.message;
    total.final = r.final;
    if (r.status != RunStatus::Converged) {
      if (k < S && r.status == RunStatus::StepLimit) continue;  // hand over anyway; the final stage decides
      break;
    }
  }
  return total;
}

void Simulation::setTargetStress(const std::array<double, 3>& sigma) {
  static const char* names[3] = {"walls.stress[x]", "walls.stress[y]", "walls.stress[z]"};
  for (int a = 0; a < 3; ++a) detail::requireNonNegative(names[a], sigma[a]);
  for (int a = 0; a < 3; ++a) s_.walls.rampFrom[a] = currentAppliedStress(a, s_.time);
  s_.walls.rampStart = s_.time;
  s_.config.walls.stress = sigma;
  // The load changes only through the ramp, so the trapezoid rule for the wall work stays exact.
  for (int w = 0; w < 6; ++w) s_.wallLoadPrev[w] = wallLoad_(w, s_.time);
}

void Simulation::setKn(double kn) {
  detail::requirePositive("material.kn", kn);
  const double before = elasticEnergy_();
  const double ratio = kn / s_.config.material.kn;
  s_.config.material.kn = kn;
  if (s_.config.material.wallKn > 0) s_.config.material.wallKn *= ratio;
  const double dtRatio = s_.dt / s_.dt0;
  restoreDerived_();
  // The automatic step follows Kn at once; FIRE keeps its current multiple of the base step.
  const RelaxationParams& rp = s_.config.relaxation;
  const double dtMax = rp.method == Relaxation::Fire2 ? rp.fire2DtMaxFactor : rp.fireDtMaxFactor;
  s_.dt = std::min({s_.dt0 * dtRatio, dtMax * s_.dt0, std::max(impl_->dtGrowthLimit, s_.dt0)});
  if (rp.method != Relaxation::Fire && rp.method != Relaxation::Fire2) s_.dt = s_.dt0;
  computeForces_(false);
  s_.ledger.injected += elasticEnergy_() - before;
}

void Simulation::setVelocities(const std::vector<Vec3>& bySampleId) {
  if (bySampleId.size() != s_.v.size())
    throw InvalidParameter("setVelocities: " + std::to_string(bySampleId.size()) + " velocities for " +
                           std::to_string(s_.v.size()) + " spheres; accepted: one per sphere");
  double before = 0, after = 0;
  for (std::size_t i = 0; i < s_.v.size(); ++i) {
    const Vec3& nv = bySampleId[s_.id[i]];
    if (!std::isfinite(nv.x + nv.y + nv.z))
      throw InvalidParameter("setVelocities: the velocity of sphere " + std::to_string(s_.id[i]) +
                             " is not finite");
    before += 0.5 * norm2(s_.v[i]) / s_.invMass[i];
    s_.v[i] = nv;
    after += 0.5 * norm2(nv) / s_.invMass[i];
  }
  s_.ledger.injected += after - before;
  computeForces_(false);  // dashpot forces follow the new velocities
}

}  // namespace elaston
