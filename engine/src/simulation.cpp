// The simulation's set-up: configuration and sample to state, the derived contact parameters and time
// steps, the lanes' partition, restoring a saved state and its hash. The step is in step.cpp, the wall
// control in walls.cpp, FIRE in fire.cpp, runs and live changes in run.cpp.
#include "elaston/simulation.h"

#include <algorithm>
#include <cstring>

#include "contact_laws.h"
#include "forces.h"
#include "neighbors.h"
#include "sim_impl.h"
#include "validate.h"

namespace elaston {

const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::Running:
      return "running";
    case RunStatus::Converged:
      return "converged";
    case RunStatus::StepLimit:
      return "step limit";
    case RunStatus::BlewUp:
      return "blew up";
    case RunStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

double EnergyLedger::relativeImbalance() const {
  const double scale = std::max(std::abs(input()), kinetic() + elastic());
  if (scale <= 0) return 0;
  return (kinetic() + elastic() + dissipated() - input()) / scale;
}

namespace {

std::uint64_t fnv(std::uint64_t h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

double Simulation::stiffestSpring(const Material& m) {
  // The normal springs as stiff as the law makes them for the step (linear: kn and wallKn themselves).
  double k = detail::withContactLaw(
      m.law, [&](auto law) { return std::max(law.stepStiffness(m.kn), law.stepStiffness(m.wallKn)); });
  // With friction the tangential spring acts on the contact points' relative sliding, which for solid
  // spheres (I = 2/5 m R^2) has 1 + m R^2 / I = 3.5 times less inertia than the normal motion: it is as
  // stiff as a normal spring of 3.5 kt (the default kt = 2/7 kn is exactly kn). It sets the step only
  // when stiffer than that (the margin keeps the default's rounding, and so its trajectories).
  if (m.mu > 0) {
    const double kt = 3.5 * m.ktOverKn * m.kn;
    if (kt > k * (1 + 1e-9)) k = kt;
  }
  return k;
}

double Simulation::automaticTimeStep(const SimulationConfig& c, double minMass, double gn) {
  const double g =
      gn + (c.material.mu > 0 ? c.material.gtOverGn * gn : 0.0);  // tangential dashpot: friction only
  // Evaluated as dtFactor * sqrt(m / k) * (sqrt(1 + zeta^2) - zeta), left to right, as it always was:
  // dtFactor * springStepScale() rounds differently for some dtFactor and would change every trajectory.
  const double k = stiffestSpring(c.material);
  const double zeta = gn / (2 * std::sqrt(0.5 * minMass * k));
  const double spring = c.integration.dtFactor * std::sqrt(minMass / k) * (std::sqrt(1 + zeta * zeta) - zeta);
  return std::min(spring, dampingStepLimit(minMass, g));
}

double Simulation::springStepScale(const SimulationConfig& c, double minMass, double gn) {
  // Lightest sphere on the stiffest contact; a dashpot of damping ratio zeta (for two of the lightest
  // spheres) lowers the stability limit of the explicit scheme by sqrt(1 + zeta^2) - zeta.
  const double k = stiffestSpring(c.material);
  const double zeta = gn / (2 * std::sqrt(0.5 * minMass * k));
  return std::sqrt(minMass / k) * (std::sqrt(1 + zeta * zeta) - zeta);
}

double Simulation::dampingStepLimit(double minMass, double g) {
  // The dashpots of a sphere with 12 contacts damp its velocity at a rate of at most 8 g / m (the
  // Gershgorin bound of the damping matrix, as 8 k / m bounds omega_max^2 for the springs). The explicit
  // step applies that damping with velocities predicted over the step; beyond rate * dt = 1 it overshoots
  // (the velocity reverses within a step) and the scheme gains energy. Measured (1072 spheres, FIRE at
  // p R/Kn = 1e-3): gn = 50 ran clean up to 1.3e-3 and gained 11% of the work done at 2.0e-3, gn = 100
  // clean at 7.3e-4 and 2% over at 9.1e-4; the bound gives 1.3e-3 and 6.5e-4. The letter's gn = 16 is
  // far below it (4.1e-3 against FIRE's largest step 2.8e-3).
  return g > 0 ? minMass / (8 * g) : INFINITY;
}

double Simulation::automaticStep_() const {
  return std::min(automaticTimeStep(s_.config, impl_->minMass, impl_->cp.gn),
                  s_.config.integration.dtFactor * wallStepScale_());
}

Simulation::Simulation(const Sample& sample, const SimulationConfig& config, std::uint64_t sampleSeed)
    : impl_(std::make_unique<Impl>()) {
  config.validate();
  const auto N = sample.positions.size();
  if (N == 0) throw InvalidParameter("sample: no sphere; accepted: at least 1 sphere");
  if (sample.radii.size() != N)
    throw InvalidParameter("sample: " + std::to_string(sample.radii.size()) + " radii for " +
                           std::to_string(N) + " positions; accepted: one radius per sphere");
  if (N > 200'000'000) throw InvalidParameter("sample: too many spheres; accepted [1, 2e8]");
  for (std::size_t i = 0; i < N; ++i) {
    detail::requirePositive("sample.radius", sample.radii[i]);
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(sample.positions[i][a]))
        throw InvalidParameter("sample.position of sphere " + std::to_string(i) + " is not finite");
  }
  s_.config = config;
  s_.sampleSeed = sampleSeed;
  s_.initialBox = sample.box;

  // Internal order: sorted by cell for locality; ids keep the sample's numbering.
  double rMax = *std::max_element(sample.radii.begin(), sample.radii.end());
  std::vector<std::int32_t> perm;
  if (config.integration.sortSpheres)
    // Cells of 2.2 rMax whatever the skin: the order, and with it every sum and so the trajectory, is
    // then independent of the skin (the lists' rows are sorted by index, and pairs that do not touch
    // add +0.0), so the skin is a pure speed setting.
    perm = detail::cellOrder(sample.positions, 2 * rMax * 1.1);
  else {
    perm.resize(N);
    for (std::size_t i = 0; i < N; ++i) perm[i] = static_cast<std::int32_t>(i);
  }
  s_.id.resize(N);
  s_.x.resize(N);
  s_.radius.resize(N);
  s_.invMass.resize(N);
  s_.v.assign(N, Vec3{});
  s_.f.assign(N, Vec3{});
  if (config.integration.exactEnergyBooks || config.material.mu > 0) s_.fd.assign(N, Vec3{});
  for (std::size_t k = 0; k < N; ++k) {
    const auto i = static_cast<std::size_t>(perm[k]);
    s_.id[k] = static_cast<std::int64_t>(i);
    s_.x[k] = sample.positions[i];
    s_.radius[k] = sample.radii[i];
    const double m = config.material.density * 4.0 / 3.0 * M_PI * std::pow(sample.radii[i], 3);
    s_.invMass[k] = 1.0 / m;
  }
  if (frictional()) {
    s_.invInertia.resize(N);
    for (std::size_t k = 0; k < N; ++k)
      s_.invInertia[k] = s_.invMass[k] / (0.4 * s_.radius[k] * s_.radius[k]);
    s_.omega.assign(N, Vec3{});
    s_.torque.assign(N, Vec3{});
    s_.ft.assign(N, Vec3{});
  }
  deriveFromState_();
  const double meanR = meanRadius_();

  // Walls at the sample's box; masses from a monolayer of mean spheres on each initial face.
  const Box& b = sample.box;
  if (config.walls.mode != WallMode::None) {
    for (int a = 0; a < 3; ++a)
      if (!(b.hi[a] > b.lo[a]))
        throw InvalidParameter("sample.box has zero or negative extent along axis " + std::to_string(a));
  }
  const double d2 = 4 * meanR * meanR;
  for (int w = 0; w < 6; ++w) {
    const int a = wallAxis(w);
    s_.walls.position[w] = wallIsHigh(w) ? b.hi[a] : b.lo[a];
    const Vec3 L = b.size();
    const double area = L[(a + 1) % 3] * L[(a + 2) % 3];
    s_.walls.mass[w] = config.walls.massFactor * impl_->meanMass * std::max(area / d2, 1.0);
  }
  s_.walls.rampFrom = {0, 0, 0};
  s_.walls.rampStart = 0;

  restoreDerived_();
  s_.dt = s_.dt0;
  s_.fire.alpha = config.relaxation.method == Relaxation::Fire2 ? config.relaxation.fire2Alpha0
                                                                : config.relaxation.fireAlpha0;
  detail::buildNeighborList(s_, impl_->skinAbs, config.walls.mode != WallMode::None);
  partition_();
  computeForces_(false);
  for (int w = 0; w < 6; ++w) s_.wallLoadPrev[w] = wallLoad_(w, s_.time);
  // A sample that starts with overlaps (e.g. a relaxed packing loaded again) brings stored energy.
  s_.ledger.injected = elasticEnergy_();
  checkpoint_ = s_;
  haveCheckpoint_ = true;
}

Simulation::~Simulation() = default;

void Simulation::setExecutor(Executor* executor) {
  exec_ = executor;
}

// Derived quantities: contact parameters, time step, viscous coefficient.
void Simulation::restoreDerived_() {
  const Material& m = s_.config.material;
  auto& cp = impl_->cp;
  cp.law = m.law;
  cp.kn = m.kn;
  cp.kw = m.wallKn > 0 ? m.wallKn : m.kn;
  // The dashpot for a restitution of two mean spheres, and the stiffness the viscous damping's omega0
  // sees, are the law's.
  double stepK = 0;
  detail::withContactLaw(m.law, [&](auto law) {
    cp.gn = m.restitution > 0 ? law.restitutionDashpot(impl_->meanMass, m.kn, m.restitution) : m.gn;
    stepK = law.stepStiffness(cp.kn);
  });
  cp.mu = m.mu;
  cp.kt = m.ktOverKn * m.kn;
  cp.gt = m.gtOverGn * cp.gn;
  s_.dt0 = s_.config.integration.dt > 0 ? s_.config.integration.dt : automaticStep_();
  // FIRE grows dt up to fireDtMaxFactor dt0, but never past half the spring scale (the velocity Verlet
  // limit is ~0.7 of it: 4.7 dt0 at dtFactor 0.15) nor the dashpots' limit, whatever dtFactor is.
  impl_->dtGrowthLimit =
      std::min({0.5 * springStepScale(s_.config, impl_->minMass, cp.gn), 0.5 * wallStepScale_(),
                dampingStepLimit(impl_->minMass, cp.gn + (m.mu > 0 ? cp.gt : 0.0))});
  impl_->viscousC = 2 * s_.config.relaxation.viscousZeta * std::sqrt(stepK / impl_->meanMass);
}

void Simulation::partition_() {
  Impl& I = *impl_;
  const int L = s_.config.integration.lanes;
  I.lanes = L;
  const auto N = static_cast<std::int32_t>(s_.x.size());
  const auto P = static_cast<std::int64_t>(s_.list.pi.size());
  I.pairBegin.assign(L + 1, 0);
  I.laneMin.assign(L, 0);
  I.chunkBegin.assign(L + 1, 0);
  for (int k = 0; k <= L; ++k) {
    I.chunkBegin[k] = static_cast<std::int32_t>(static_cast<std::int64_t>(N) * k / L);
    if (k == 0 || k == L) {
      I.pairBegin[k] = k == 0 ? 0 : static_cast<std::int32_t>(P);
      continue;
    }
    // Lane boundaries fall between spheres, so every pair of sphere i is in one lane.
    const auto target = static_cast<std::int32_t>(P * k / L);
    const auto it = std::upper_bound(s_.list.start.begin(), s_.list.start.end(), target);
    const auto i = static_cast<std::int32_t>(it - s_.list.start.begin()) - 1;
    I.pairBegin[k] = std::max(s_.list.start[std::clamp(i, 0, N)], I.pairBegin[k - 1]);
  }
  for (int k = 0; k < L; ++k)
    I.laneMin[k] = I.pairBegin[k] < I.pairBegin[k + 1] ? s_.list.pi[I.pairBegin[k]] : N;
  I.lane.resize(L);
  for (int k = 1; k < L; ++k) {
    auto& b = I.lane[k];
    if (b.f.size() != static_cast<std::size_t>(N)) {
      b.f.assign(N, Vec3{});
      b.fd.assign(s_.fd.empty() ? 0 : N, Vec3{});
      b.t.assign(frictional() ? N : 0, Vec3{});
      b.ft.assign(frictional() ? N : 0, Vec3{});
    }
  }
}

void Simulation::restoreState(const State& state) {
  if (state.x.size() != state.v.size() || state.x.size() != state.radius.size() || state.x.empty())
    throw InvalidParameter("restoreState: inconsistent state arrays");
  state.config.validate();
  s_ = state;
  deriveFromState_();
  const double dt = s_.dt, dt0 = s_.dt0;
  restoreDerived_();
  s_.dt = dt;
  s_.dt0 = dt0;
  partition_();
  checkpoint_ = s_;
  haveCheckpoint_ = true;
}

std::uint64_t Simulation::stateHash() const {
  std::uint64_t h = 1469598103934665603ull;
  h = fnv(h, s_.x.data(), s_.x.size() * sizeof(Vec3));
  h = fnv(h, s_.v.data(), s_.v.size() * sizeof(Vec3));
  if (frictional()) h = fnv(h, s_.omega.data(), s_.omega.size() * sizeof(Vec3));
  h = fnv(h, s_.walls.position.data(), sizeof(double) * 6);
  h = fnv(h, s_.walls.velocity.data(), sizeof(double) * 6);
  h = fnv(h, &s_.time, sizeof(double));
  h = fnv(h, &s_.step, sizeof(s_.step));
  return h;
}

EnergyForceRelation Simulation::energyForceRelation() const {
  const Material& m = s_.config.material;
  return detail::withContactLaw(m.law, [&](auto law) { return law.relation(m.kn); });
}

}  // namespace elaston
