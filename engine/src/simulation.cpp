#include "elaston/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "forces.h"
#include "neighbors.h"
#include "sim_impl.h"
#include "validate.h"

namespace elaston {

using detail::ChunkSums;
using detail::Clock;
using detail::KickBooks;
using detail::seconds;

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

// Scratch that is not part of the state: per-lane force buffers and partitions.
namespace {

// Damping of one degree of freedom (force f, velocity v, mass m) by the relaxation method.
inline double dampingForce(Relaxation r, double f, double v, double m, double c, double lambda) {
  switch (r) {
    case Relaxation::Viscous:
      return -c * m * v;
    // Cundall: a_i *= 1 - lambda sign(F_i v_i), i.e. a force -lambda |F_i| sign(v_i) that always dissipates.
    case Relaxation::Local:
      return -lambda * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
    default:
      return 0.0;
  }
}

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
  double k = std::max(m.kn, m.wallKn);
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

// The stress-controlled walls' counterpart of springStepScale: a wall of mass M on at most n contacts
// (the densest packing of the smallest spheres on its face, n = A / (2 sqrt(3) R_min^2)) oscillates at
// omega^2 = n k_w / M, damped by its n dashpots and its own damping. Scaled like the spheres' (whose
// fastest mode has omega^2 <~ 8 k / m), the default wall (a monolayer of mean spheres) gives 2.3
// sqrt(m / k_w) against the spheres' 0.86 sqrt(m / k): it binds only for walls below ~0.14 of that
// mass, which were stopped as blow-ups before (walls.massFactor 0.01: "energy rose" at step 50).
double Simulation::wallStepScale_() const {
  if (s_.config.walls.mode != WallMode::StressControlled) return INFINITY;
  double rMin = INFINITY;
  for (double r : s_.radius) rMin = std::min(rMin, r);
  const double kw = impl_->cp.kw, gn = impl_->cp.gn;
  double scale = INFINITY;
  for (int w = 0; w < 6; ++w) {
    const int a = wallAxis(w);
    const double M = s_.walls.mass[w];
    const double n = std::max(faceArea_(a) / (2 * std::sqrt(3.0) * rMin * rMin), 1.0);
    const double cw = s_.config.walls.damping + s_.config.walls.dampingRatio * 2 * std::sqrt(M * kw);
    const double zeta = (n * gn + cw) / (2 * std::sqrt(n * kw * M));
    // sqrt(8) / omega: the same margin as the spheres' scale, whose omega_max^2 is <~ 8 k / m.
    scale = std::min(scale, std::sqrt(8 * M / (n * kw)) * (std::sqrt(1 + zeta * zeta) - zeta));
  }
  return scale;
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
  cp.kn = m.kn;
  cp.kw = m.wallKn > 0 ? m.wallKn : m.kn;
  if (m.restitution > 0) {
    // gamma = 2 sqrt(m_eff kn) (-ln e) / sqrt(pi^2 + ln^2 e), m_eff of two mean spheres.
    const double le = std::log(m.restitution);
    cp.gn = 2 * std::sqrt(0.5 * impl_->meanMass * m.kn) * (-le) / std::sqrt(M_PI * M_PI + le * le);
  } else {
    cp.gn = m.gn;
  }
  cp.mu = m.mu;
  cp.kt = m.ktOverKn * m.kn;
  cp.gt = m.gtOverGn * cp.gn;
  s_.dt0 = s_.config.integration.dt > 0 ? s_.config.integration.dt : automaticStep_();
  // FIRE grows dt up to fireDtMaxFactor dt0, but never past half the spring scale (the velocity Verlet
  // limit is ~0.7 of it: 4.7 dt0 at dtFactor 0.15) nor the dashpots' limit, whatever dtFactor is.
  impl_->dtGrowthLimit =
      std::min({0.5 * springStepScale(s_.config, impl_->minMass, cp.gn), 0.5 * wallStepScale_(),
                dampingStepLimit(impl_->minMass, cp.gn + (m.mu > 0 ? cp.gt : 0.0))});
  impl_->viscousC = 2 * s_.config.relaxation.viscousZeta * std::sqrt(cp.kn / impl_->meanMass);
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

double Simulation::currentAppliedStress(int axis, double t) const {
  const WallControl& wc = s_.config.walls;
  const double from = s_.walls.rampFrom[axis], to = wc.stress[axis];
  if (wc.rampTime <= 0) return to;
  const double u = std::clamp((t - s_.walls.rampStart) / wc.rampTime, 0.0, 1.0);
  return from + (to - from) * u;
}

double Simulation::faceArea_(int axis) const {
  const auto& p = s_.walls.position;
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  return std::max(p[2 * b + 1] - p[2 * b], 0.0) * std::max(p[2 * c + 1] - p[2 * c], 0.0);
}

// Applied load on wall w along +axis (inward for the low wall).
double Simulation::wallLoad_(int w, double t) const {
  if (s_.config.walls.mode != WallMode::StressControlled) return 0;
  const int a = wallAxis(w);
  const double F = currentAppliedStress(a, t) * faceArea_(a);
  return wallIsHigh(w) ? -F : F;
}

template <class F>
void Simulation::lanes_(F&& task) {
  Executor* ex = exec_ ? exec_ : &serial_;
  if (impl_->lanes == 1)
    task(0);
  else
    ex->run(impl_->lanes, task);
}

// Contact forces at the current positions, from scratch (used at start and after a change of Kn).
void Simulation::computeForces_(bool book) {
  const auto N = static_cast<std::int32_t>(s_.x.size());
  auto zero = [](std::vector<Vec3>& a) { std::fill(a.begin(), a.end(), Vec3{}); };
  zero(s_.f), zero(s_.fd), zero(s_.torque), zero(s_.ft);
  pairStage_(book);
  std::vector<ChunkSums> sums(1);
  reduceChunk_(0, N, sums[0]);
  s_.walls.force = sums[0].wall.force;
  s_.walls.dashForce = sums[0].wall.dashForce;
}

// Stage 3: pair forces split into fixed lanes. Lane 0 adds into the state's arrays, lane k into its
// own buffers; the buffers are summed per sphere in lane order (deterministic for a lane count).
void Simulation::pairStage_(bool advance) {
  Impl& I = *impl_;
  I.cp.dt = s_.dt;
  lanes_([&](int k) {
    auto& b = I.lane[k];
    Vec3* F = k == 0 ? s_.f.data() : b.f.data();
    Vec3* FD = s_.fd.empty() ? nullptr : (k == 0 ? s_.fd.data() : b.fd.data());
    if (frictional()) {
      Vec3* T = k == 0 ? s_.torque.data() : b.t.data();
      Vec3* FT = k == 0 ? s_.ft.data() : b.ft.data();
      detail::pairForcesFrictional(s_, I.pairBegin[k], I.pairBegin[k + 1], F, T, FD, FT, I.cp, advance);
    } else {
      detail::pairForcesFrictionless(s_, I.pairBegin[k], I.pairBegin[k + 1], F, FD, I.cp);
    }
  });
}

// Spheres [i0, i1): add the lanes' buffers (zeroing them), the wall contacts and gravity.
void Simulation::reduceChunk_(std::int32_t i0, std::int32_t i1, ChunkSums& cs) {
  Impl& I = *impl_;
  auto addInto = [&](std::vector<Vec3>& dst, std::vector<Vec3>& src, std::int32_t from) {
    if (src.empty()) return;
    for (std::int32_t i = from; i < i1; ++i) {
      dst[i] += src[i];
      src[i] = Vec3{};
    }
  };
  for (int l = 1; l < I.lanes; ++l) {
    const std::int32_t from = std::max(i0, I.laneMin[l]);
    auto& b = I.lane[l];
    addInto(s_.f, b.f, from);
    addInto(s_.fd, b.fd, from);
    addInto(s_.torque, b.t, from);
    addInto(s_.ft, b.ft, from);
  }
  if (s_.config.walls.mode != WallMode::None)
    detail::wallForces(s_, i0, i1, s_.f.data(), s_.fd.empty() ? nullptr : s_.fd.data(), cs.wall, I.cp);
  const Vec3 g = s_.config.integration.gravity;
  if (g.x != 0 || g.y != 0 || g.z != 0)
    for (std::int32_t i = i0; i < i1; ++i) s_.f[i] += g * (1.0 / s_.invMass[i]);
}

namespace {

// One half kick of a sphere's translation (or rotation): v += h (f + damping) / m, booked exactly.
// fd, ft: the dashpot and tangential shares of f (nullptr when absent); gravity: the weight (or null).
inline void halfKick(Vec3& v, const Vec3& f, const Vec3* fd, const Vec3* ft, const Vec3* weight, double inv,
                     double h, Relaxation method, double c, double lambda, KickBooks& kb) {
  const Vec3 v0 = v;
  Vec3 damp{};
  if (method == Relaxation::Viscous || method == Relaxation::Local) {
    const double m = 1.0 / inv;
    for (int a = 0; a < 3; ++a) damp[a] = dampingForce(method, f[a], v0[a], m, c, lambda);
  }
  v += (f + damp) * (h * inv);
  const Vec3 avg = (v0 + v) * 0.5;
  const double hv = h;
  if (fd) kb.dashpot -= hv * dot(*fd, avg);
  if (ft) kb.friction -= hv * dot(*ft, avg);
  if (weight) kb.gravity += hv * dot(*weight, avg);
  if (method == Relaxation::Viscous) kb.viscous -= hv * dot(damp, avg);
  if (method == Relaxation::Local) kb.local -= hv * dot(damp, avg);
}

// The hot path of the common scene (frictionless, no gravity, no viscous or local damping: FIRE and the
// letter's dashpots): the passes of stepOnce() with nothing a scene does not need. The same operations
// in the same order as the general path (halfKick with damp = 0), so the trajectory is bit-identical;
// only the run-time branches, the unused weight division and the unused books are gone.
// v += h f / m; returns the dashpots' share of the work, h fd . (v_old + v_new) / 2 (0 without books).
template <bool Books>
inline double plainHalfKick(Vec3& v, const Vec3& f, const Vec3* fd, double im, double h) {
  const Vec3 v0 = v;
  v += (f + Vec3{}) * (h * im);
  if constexpr (Books) {
    const Vec3 avg = (v0 + v) * 0.5;
    return h * dot(*fd, avg);
  }
  return 0.0;
}

template <bool Books>
double plainKickDrift(State& s, std::int32_t i0, std::int32_t i1, double h, double dt, Vec3* vp,
                      KickBooks& kb) {
  double md2 = 0;
  Vec3* __restrict v = s.v.data();
  Vec3* __restrict x = s.x.data();
  Vec3* __restrict f = s.f.data();
  Vec3* __restrict fd = Books ? s.fd.data() : nullptr;
  const double* __restrict invMass = s.invMass.data();
  const Vec3* __restrict xRef = s.list.xRef.data();
  double dash = kb.dashpot;  // in a register: the same sum in the same order
  for (std::int32_t i = i0; i < i1; ++i) {
    const double im = invMass[i];
    const double w = plainHalfKick<Books>(v[i], f[i], fd + i, im, h);
    if constexpr (Books) {
      dash -= w;
      fd[i] = Vec3{};
    }
    vp[i] = v[i] + f[i] * (h * im);
    x[i].x += dt * v[i].x;
    x[i].y += dt * v[i].y;
    x[i].z += dt * v[i].z;
    const Vec3 d = x[i] - xRef[i];
    md2 = std::max(md2, d.x * d.x + d.y * d.y + d.z * d.z);
    f[i] = Vec3{};
  }
  kb.dashpot = dash;
  return md2;
}

template <bool Books, bool Fire>
void plainSecondKick(State& s, std::int32_t i0, std::int32_t i1, double h, ChunkSums& cs) {
  Vec3* __restrict v = s.v.data();
  const Vec3* __restrict f = s.f.data();
  const Vec3* __restrict fd = Books ? s.fd.data() : nullptr;
  const double* __restrict invMass = s.invMass.data();
  double P = 0, f2 = 0, v2 = 0, ke = 0, dash = cs.books.dashpot;
  for (std::int32_t i = i0; i < i1; ++i) {
    const double im = invMass[i];
    const double w = plainHalfKick<Books>(v[i], f[i], fd + i, im, h);
    if constexpr (Books) dash -= w;
    if constexpr (Fire) {
      P += dot(f[i], v[i]);
      f2 += norm2(f[i]);
      v2 += norm2(v[i]);
      ke += 0.5 * norm2(v[i]) / im;
    }
  }
  cs.books.dashpot = dash;
  cs.power = P, cs.f2 = f2, cs.v2 = v2, cs.t2 = 0, cs.w2 = 0, cs.kinetic = ke;
}

}  // namespace

void Simulation::wallHalfKick_(double h, KickBooks& kb) {
  const Relaxation method = s_.config.relaxation.method;
  const bool damped = method == Relaxation::Viscous || method == Relaxation::Local;
  for (int w = 0; w < 6; ++w) {
    double& V = s_.walls.velocity[w];
    const double M = s_.walls.mass[w], V0 = V;
    const double Fw = s_.walls.force[w] + s_.wallLoadPrev[w];
    const double cw =
        s_.config.walls.damping + s_.config.walls.dampingRatio * 2 * std::sqrt(M * impl_->cp.kw);
    const double own = -cw * V0;
    const double fd =
        damped ? dampingForce(method, Fw, V0, M, impl_->viscousC, s_.config.relaxation.localLambda) : 0;
    V += h * (Fw + own + fd) / M;
    const double avg = 0.5 * (V0 + V);
    s_.ledger.wallDamping -= h * own * avg;
    kb.dashpot -= h * s_.walls.dashForce[w] * avg;
    if (method == Relaxation::Viscous) kb.viscous -= h * fd * avg;
    if (method == Relaxation::Local) kb.local -= h * fd * avg;
  }
}

void Simulation::book_(const KickBooks& kb) {
  s_.ledger.dashpot += kb.dashpot;
  s_.ledger.friction += kb.friction;
  s_.ledger.viscous += kb.viscous;
  s_.ledger.local += kb.local;
  s_.ledger.gravityWork += kb.gravity;
}

void Simulation::stepOnce() {
  Impl& I = *impl_;
  const RelaxationParams& rp = s_.config.relaxation;
  const Relaxation method = rp.method;
  const double dt = s_.dt, h = 0.5 * dt;
  const bool fric = frictional();
  const bool books = !s_.fd.empty();
  const bool walls = s_.config.walls.mode != WallMode::None;
  const bool movingWalls = s_.config.walls.mode == WallMode::StressControlled;
  const Vec3 g = s_.config.integration.gravity;
  const bool gravity = g.x != 0 || g.y != 0 || g.z != 0;
  const double c = I.viscousC, lambda = rp.localLambda;
  std::vector<ChunkSums> sums(I.lanes);

  // Stage 1: half kick with f(t), then drift; track the largest displacement since the last build.
  auto t0 = Clock::now();
  if (I.vp.size() != s_.v.size()) I.vp.resize(s_.v.size());
  Vec3* vp = I.vp.data();
  const bool plain = !fric && !gravity && method != Relaxation::Viscous && method != Relaxation::Local;
  lanes_([&](int k) {
    ChunkSums& cs = sums[k];
    cs = ChunkSums{};
    if (plain) {
      cs.maxDisp2 =
          books ? plainKickDrift<true>(s_, I.chunkBegin[k], I.chunkBegin[k + 1], h, dt, vp, cs.books)
                : plainKickDrift<false>(s_, I.chunkBegin[k], I.chunkBegin[k + 1], h, dt, vp, cs.books);
      return;
    }
    double md2 = 0;
    for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
      Vec3& vi = s_.v[i];
      Vec3& xi = s_.x[i];
      const double im = s_.invMass[i];
      const Vec3 weight = g * (1.0 / im);
      halfKick(vi, s_.f[i], books ? &s_.fd[i] : nullptr, fric ? &s_.ft[i] : nullptr,
               gravity ? &weight : nullptr, im, h, method, c, lambda, cs.books);
      vp[i] = vi + s_.f[i] * (h * im);
      xi.x += dt * vi.x;
      xi.y += dt * vi.y;
      xi.z += dt * vi.z;
      const Vec3 d = xi - s_.list.xRef[i];
      md2 = std::max(md2, d.x * d.x + d.y * d.y + d.z * d.z);
      s_.f[i] = Vec3{};
      if (books) s_.fd[i] = Vec3{};
      if (fric) {
        // Torques come from tangential forces only: their work is friction's (the torque is the "ft").
        halfKick(s_.omega[i], s_.torque[i], nullptr, &s_.torque[i], nullptr, s_.invInertia[i], h, method, c,
                 lambda, cs.books);
        s_.torque[i] = Vec3{};
        s_.ft[i] = Vec3{};
      }
    }
    cs.maxDisp2 = md2;
  });
  double maxDisp2 = 0;
  KickBooks kb;
  for (auto& cs : sums) {
    maxDisp2 = std::max(maxDisp2, cs.maxDisp2);
    kb.add(cs.books);
  }
  // Walls: the same half kick and drift, under contact force + applied load - damping.
  double maxWallDisp = 0;
  const std::array<double, 6> oldPos = s_.walls.position;
  if (movingWalls) {
    wallHalfKick_(h, kb);
    for (int w = 0; w < 6; ++w) {
      I.wallVp[w] = s_.walls.velocity[w] + h * (s_.walls.force[w] + s_.wallLoadPrev[w]) / s_.walls.mass[w];
      s_.walls.position[w] += dt * s_.walls.velocity[w];
      maxWallDisp = std::max(maxWallDisp, std::abs(s_.walls.position[w] - s_.list.wallRef[w]));
    }
  }
  s_.time += dt;
  // Work of the applied loads over the drift (trapezoid in the load, exact in the displacement).
  std::array<double, 6> loadNow{};
  for (int w = 0; w < 6; ++w) {
    loadNow[w] = wallLoad_(w, s_.time);
    s_.ledger.wallWork += 0.5 * (s_.wallLoadPrev[w] + loadNow[w]) * (s_.walls.position[w] - oldPos[w]);
  }
  s_.wallLoadPrev = loadNow;
  auto t1 = Clock::now();
  profile_.integrate += seconds(t0, t1);

  // Stage 2: neighbour lists when a new contact could have appeared since the last build.
  const double maxDisp = std::sqrt(maxDisp2);
  if (2 * maxDisp > I.skinAbs || (walls && maxDisp + maxWallDisp > I.skinAbs)) {
    detail::buildNeighborList(s_, I.skinAbs, walls);
    partition_();
  }
  auto t2 = Clock::now();
  profile_.neighbors += seconds(t1, t2);

  // Stage 3: pair forces (f was zeroed in stage 1); the dashpots see the predicted velocities.
  I.cp.dashV = vp;
  I.cp.dashWallV = movingWalls ? I.wallVp.data() : nullptr;
  pairStage_(true);
  auto t3 = Clock::now();
  profile_.forces += seconds(t2, t3);

  // Stage 4+5: per chunk, add the lanes' buffers and the wall contacts, then the second half kick.
  const bool fire = method == Relaxation::Fire || method == Relaxation::Fire2;
  lanes_([&](int k) {
    ChunkSums& cs = sums[k];
    cs = ChunkSums{};
    const std::int32_t i0 = I.chunkBegin[k], i1 = I.chunkBegin[k + 1];
    reduceChunk_(i0, i1, cs);
    if (plain) {
      if (books)
        fire ? plainSecondKick<true, true>(s_, i0, i1, h, cs)
             : plainSecondKick<true, false>(s_, i0, i1, h, cs);
      else
        fire ? plainSecondKick<false, true>(s_, i0, i1, h, cs)
             : plainSecondKick<false, false>(s_, i0, i1, h, cs);
      return;
    }
    double P = 0, f2 = 0, v2 = 0, t2s = 0, w2 = 0, ke = 0;
    for (std::int32_t i = i0; i < i1; ++i) {
      Vec3& vi = s_.v[i];
      const double im = s_.invMass[i];
      const Vec3 weight = g * (1.0 / im);
      halfKick(vi, s_.f[i], books ? &s_.fd[i] : nullptr, fric ? &s_.ft[i] : nullptr,
               gravity ? &weight : nullptr, im, h, method, c, lambda, cs.books);
      if (fire) {
        P += dot(s_.f[i], vi);
        f2 += norm2(s_.f[i]);
        v2 += norm2(vi);
        ke += 0.5 * norm2(vi) / im;
      }
      if (fric) {
        Vec3& w = s_.omega[i];
        halfKick(w, s_.torque[i], nullptr, &s_.torque[i], nullptr, s_.invInertia[i], h, method, c, lambda,
                 cs.books);
        if (fire) {
          P += dot(s_.torque[i], w);
          t2s += norm2(s_.torque[i]);
          w2 += norm2(w);
          ke += 0.5 * norm2(w) / s_.invInertia[i];
        }
      }
    }
    cs.power = P, cs.f2 = f2, cs.v2 = v2, cs.t2 = t2s, cs.w2 = w2, cs.kinetic = ke;
  });
  std::array<double, 6> wf{}, wfd{};
  double P = 0, f2 = 0, v2 = 0, t2s = 0, w2 = 0, ke = 0;
  for (auto& cs : sums) {
    for (int w = 0; w < 6; ++w) wf[w] += cs.wall.force[w], wfd[w] += cs.wall.dashForce[w];
    kb.add(cs.books);
    P += cs.power, f2 += cs.f2, v2 += cs.v2, t2s += cs.t2, w2 += cs.w2, ke += cs.kinetic;
  }
  s_.walls.force = wf;
  s_.walls.dashForce = wfd;
  I.cp.dashV = nullptr;
  I.cp.dashWallV = nullptr;
  double wallP = 0, wallF2 = 0, wallV2 = 0, wallKe = 0;
  if (movingWalls) {
    wallHalfKick_(h, kb);
    for (int w = 0; w < 6; ++w) {
      const double V = s_.walls.velocity[w], Fw = s_.walls.force[w] + s_.wallLoadPrev[w];
      wallP += Fw * V;
      wallF2 += Fw * Fw;
      wallV2 += V * V;
      wallKe += 0.5 * s_.walls.mass[w] * V * V;
    }
  }
  book_(kb);
  auto t4 = Clock::now();
  profile_.walls += seconds(t3, t4);

  // Stage 6: FIRE. Mixing per group (sphere translation, rotation, walls) under one global power.
  if (fire) fireUpdate_(P + wallP, f2, v2, t2s, w2, wallF2, wallV2, ke + wallKe);
  profile_.fire += seconds(t4, Clock::now());
  ++s_.step;
}

void Simulation::fireUpdate_(double power, double f2, double v2, double t2s, double w2, double wallF2,
                             double wallV2, double keBefore) {
  Impl& I = *impl_;
  const RelaxationParams& rp = s_.config.relaxation;
  const bool fric = frictional();
  const bool movingWalls = s_.config.walls.mode == WallMode::StressControlled;
  FireState& fs = s_.fire;
  const bool fire2 = rp.method == Relaxation::Fire2;
  double after = 0;
  if (power > 0) {
    const double a = fs.alpha;
    const double sv = f2 > 0 ? std::sqrt(v2 / f2) : 0, sw = t2s > 0 ? std::sqrt(w2 / t2s) : 0;
    const double sWall = wallF2 > 0 ? std::sqrt(wallV2 / wallF2) : 0;
    std::vector<double> keAfter(I.lanes, 0.0);
    lanes_([&](int k) {
      double e = 0;
      for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
        Vec3& vi = s_.v[i];
        vi = vi * (1 - a) + s_.f[i] * (a * sv);
        e += 0.5 * norm2(vi) / s_.invMass[i];
        if (fric) {
          Vec3& w = s_.omega[i];
          w = w * (1 - a) + s_.torque[i] * (a * sw);
          e += 0.5 * norm2(w) / s_.invInertia[i];
        }
      }
      keAfter[k] = e;
    });
    for (double e : keAfter) after += e;
    if (movingWalls)
      for (int w = 0; w < 6; ++w) {
        double& V = s_.walls.velocity[w];
        V = V * (1 - a) + (s_.walls.force[w] + s_.wallLoadPrev[w]) * (a * sWall);
        after += 0.5 * s_.walls.mass[w] * V * V;
      }
    if (++fs.positiveSteps > (fire2 ? rp.fire2Delay : rp.fireNMin)) {
      s_.dt = std::min({s_.dt * rp.fireFInc, (fire2 ? rp.fire2DtMaxFactor : rp.fireDtMaxFactor) * s_.dt0,
                        std::max(I.dtGrowthLimit, s_.dt0)});
      fs.alpha *= rp.fireFAlpha;
    }
  } else {
    if (fire2) {
      // FIRE 2.0: no dt decrease (and no alpha reset) during the first fire2Delay steps, dt not below
      // dt_min; then a step back by dt/2 (the new dt) along the current velocities.
      if (s_.step >= rp.fire2Delay) {
        if (s_.dt * rp.fireFDec >= rp.fire2DtMinFactor * s_.dt0) s_.dt *= rp.fireFDec;
        fs.alpha = rp.fire2Alpha0;
      }
      fire2StepBack_(-0.5 * s_.dt);
    }
    lanes_([&](int k) {
      for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
        s_.v[i] = Vec3{};
        if (fric) s_.omega[i] = Vec3{};
      }
    });
    s_.walls.velocity = {0, 0, 0, 0, 0, 0};
    if (!fire2) {
      // FIRE 2.0's floor on dt keeps a run from stalling after many resets.
      s_.dt = std::max(s_.dt * rp.fireFDec, 0.02 * s_.dt0);
      fs.alpha = rp.fireAlpha0;
    }
    fs.positiveSteps = 0;
    ++fs.resets;
  }
  s_.ledger.fire += keBefore - after;
}

// FIRE 2.0's step back on P <= 0: spheres and walls move by `by` (= -dt/2) times their velocity, the
// forces stay those of the position before (as in Guenole et al.). It is booked: the wall loads' work
// over it and the change of stored energy go to the ledger (FIRE's column), which so stays closed.
void Simulation::fire2StepBack_(double by) {
  Impl& I = *impl_;
  const bool movingWalls = s_.config.walls.mode == WallMode::StressControlled;
  const double storedBefore = elasticEnergy_();
  lanes_([&](int k) {
    for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) s_.x[i] += s_.v[i] * by;
  });
  double work = 0;
  if (movingWalls) {
    const std::array<double, 6> oldPos = s_.walls.position;
    for (int w = 0; w < 6; ++w) s_.walls.position[w] += by * s_.walls.velocity[w];
    std::array<double, 6> loadNow{};
    for (int w = 0; w < 6; ++w) {
      loadNow[w] = wallLoad_(w, s_.time);
      work += 0.5 * (s_.wallLoadPrev[w] + loadNow[w]) * (s_.walls.position[w] - oldPos[w]);
    }
    s_.wallLoadPrev = loadNow;
    s_.ledger.wallWork += work;
  }
  s_.ledger.fire += work - (elasticEnergy_() - storedBefore);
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

}  // namespace elaston
