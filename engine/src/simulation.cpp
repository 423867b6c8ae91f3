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
using detail::KickBooks;
using Clock = std::chrono::steady_clock;
static double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Converged: return "converged";
    case RunStatus::StepLimit: return "step limit";
    case RunStatus::BlewUp: return "blew up";
    case RunStatus::Cancelled: return "cancelled";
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
    case Relaxation::Viscous: return -c * m * v;
    // Cundall: a_i *= 1 - lambda sign(F_i v_i), i.e. a force -lambda |F_i| sign(v_i) that always dissipates.
    case Relaxation::Local: return -lambda * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
    default: return 0.0;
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

double Simulation::automaticTimeStep(const SimulationConfig& c, double minMass, double gn) {
  // Lightest sphere on the stiffest contact; a dashpot of damping ratio zeta (for two of the lightest
  // spheres) lowers the stability limit of the explicit scheme by sqrt(1 + zeta^2) - zeta.
  const double k = std::max(c.material.kn, c.material.wallKn);
  const double zeta = gn / (2 * std::sqrt(0.5 * minMass * k));
  return c.integration.dtFactor * std::sqrt(minMass / k) * (std::sqrt(1 + zeta * zeta) - zeta);
}

double Simulation::automaticStep_() const { return automaticTimeStep(s_.config, impl_->minMass, impl_->cp.gn); }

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
    perm = detail::cellOrder(sample.positions, 2 * rMax * (1 + config.integration.skin));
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

void Simulation::setExecutor(Executor* executor) { exec_ = executor; }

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

}  // namespace

void Simulation::wallHalfKick_(double h, KickBooks& kb) {
  const Relaxation method = s_.config.relaxation.method;
  const bool damped = method == Relaxation::Viscous || method == Relaxation::Local;
  for (int w = 0; w < 6; ++w) {
    double& V = s_.walls.velocity[w];
    const double M = s_.walls.mass[w], V0 = V;
    const double Fw = s_.walls.force[w] + s_.wallLoadPrev[w];
    const double cw = s_.config.walls.damping + s_.config.walls.dampingRatio * 2 * std::sqrt(M * impl_->cp.kw);
    const double own = -cw * V0;
    const double fd = damped ? dampingForce(method, Fw, V0, M, impl_->viscousC, s_.config.relaxation.localLambda) : 0;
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
  const double dt = s_.dt, h = 0.5 * dt;
  const RelaxationParams& rp = s_.config.relaxation;
  const Relaxation method = rp.method;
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
  lanes_([&](int k) {
    ChunkSums& cs = sums[k];
    cs = ChunkSums{};
    double md2 = 0;
    for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
      Vec3& vi = s_.v[i];
      Vec3& xi = s_.x[i];
      const double im = s_.invMass[i];
      const Vec3 weight = g * (1.0 / im);
      halfKick(vi, s_.f[i], books ? &s_.fd[i] : nullptr, fric ? &s_.ft[i] : nullptr, gravity ? &weight : nullptr,
               im, h, method, c, lambda, cs.books);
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
  const bool fire = method == Relaxation::Fire;
  lanes_([&](int k) {
    ChunkSums& cs = sums[k];
    cs = ChunkSums{};
    const std::int32_t i0 = I.chunkBegin[k], i1 = I.chunkBegin[k + 1];
    reduceChunk_(i0, i1, cs);
    double P = 0, f2 = 0, v2 = 0, t2s = 0, w2 = 0, ke = 0;
    for (std::int32_t i = i0; i < i1; ++i) {
      Vec3& vi = s_.v[i];
      const double im = s_.invMass[i];
      const Vec3 weight = g * (1.0 / im);
      halfKick(vi, s_.f[i], books ? &s_.fd[i] : nullptr, fric ? &s_.ft[i] : nullptr, gravity ? &weight : nullptr,
               im, h, method, c, lambda, cs.books);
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
    if (++fs.positiveSteps > rp.fireNMin) {
      s_.dt = std::min(s_.dt * rp.fireFInc, rp.fireDtMaxFactor * s_.dt0);
      fs.alpha *= rp.fireFAlpha;
    }
  } else {
    lanes_([&](int k) {
      for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
        s_.v[i] = Vec3{};
        if (fric) s_.omega[i] = Vec3{};
      }
    });
    s_.walls.velocity = {0, 0, 0, 0, 0, 0};
    // FIRE 2.0's floor on dt keeps a run from stalling after many resets.
    s_.dt = std::max(s_.dt * rp.fireFDec, 0.02 * s_.dt0);
    fs.alpha = rp.fireAlpha0;
    fs.positiveSteps = 0;
    ++fs.resets;
  }
  s_.ledger.fire += keBefore - after;
}

// ---------------------------------------------------------------------------------------------
// Runs, checks and health.

std::optional<std::string> Simulation::checkHealth(const Observables& o) const {
  const auto N = s_.x.size();
  const bool walls = s_.config.walls.mode != WallMode::None;
  for (std::size_t i = 0; i < N; ++i) {
    const Vec3& x = s_.x[i];
    const Vec3& v = s_.v[i];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z)) {
      std::ostringstream os;
      os << "sphere " << s_.id[i] << " has a non-finite position or velocity at step " << s_.step
         << " (time step " << s_.dt0 << "): the integration is unstable; lower integration.dtFactor"
         << " (now " << s_.config.integration.dtFactor << ") or set a smaller integration.dt";
      return os.str();
    }
    if (walls) {
      for (int w = 0; w < 6; ++w) {
        const int a = wallAxis(w);
        const double out = wallIsHigh(w) ? x[a] - s_.walls.position[w] : s_.walls.position[w] - x[a];
        if (out > s_.radius[i]) {
          std::ostringstream os;
          os << "sphere " << s_.id[i] << " left the box through wall " << wallName(w) << " at step " << s_.step
             << ": the walls are too soft or the pressure too high for the time step; lower"
             << " integration.dtFactor, raise material.wallKn or lower the pressure";
          return os.str();
        }
      }
    }
  }
  if (walls) {
    for (int a = 0; a < 3; ++a) {
      const double L = s_.walls.position[2 * a + 1] - s_.walls.position[2 * a];
      if (!std::isfinite(L) || L <= 0) {
        std::ostringstream os;
        const double pr = std::max({currentAppliedStress(0, s_.time), currentAppliedStress(1, s_.time),
                                    currentAppliedStress(2, s_.time)}) * meanRadius_() / impl_->cp.kn;
        os << "the box collapsed along axis " << "xyz"[a] << " at step " << s_.step;
        if (pr > 0.05)
          os << ": the pressure is too high for the stiffness (p R / kn = " << pr
             << "); lower the pressure or raise kn";
        else
          os << " (p R / kn = " << pr << " is moderate, so the integration is unstable): the time step " << s_.dt0
             << " is too large; lower integration.dtFactor or set a smaller integration.dt";
        return os.str();
      }
    }
  }
  // Energy cannot rise above what was put in (to the integration error). A blow-up shows as an
  // excess that grows without bound; 10% is far outside the O(dt^2) books of a healthy run.
  const EnergyLedger& e = o.energy;
  const double excess = e.kinetic() + e.elastic() + e.dissipated() - e.input();
  const double scale = std::max(std::abs(e.input()), 1e-300);
  if (excess > 0.1 * scale && excess > 1e-12) {
    std::ostringstream os;
    os << "the energy rose by " << excess << " above the work done (" << e.input() << ") at step " << s_.step
       << ": the time step " << s_.dt0 << " is too large for kn = " << impl_->cp.kn
       << "; lower integration.dtFactor or set a smaller integration.dt";
    return os.str();
  }
  return std::nullopt;
}

bool Simulation::atEquilibrium(const Observables& o) const { return atEquilibrium(o, s_.config.tolerances); }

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
  for (std::int64_t k = 0; k < n; ++k) {
    stepOnce();
    ++r.steps;
    if (s_.step % every == 0 || k + 1 == n) {
      const auto tc = Clock::now();
      const Observables o = observables();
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
    }
  }
  r.status = RunStatus::Running;
  r.final = observables();
  r.wallSeconds = seconds(start, Clock::now());
  return r;
}

RunResult Simulation::relaxTo_(const Tolerances& tol, const std::function<bool(const Observables&)>& progress) {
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
  s_.dt = std::min(s_.dt0 * dtRatio, s_.config.relaxation.fireDtMaxFactor * s_.dt0);
  if (s_.config.relaxation.method != Relaxation::Fire) s_.dt = s_.dt0;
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
      throw InvalidParameter("setVelocities: the velocity of sphere " + std::to_string(s_.id[i]) + " is not finite");
    before += 0.5 * norm2(s_.v[i]) / s_.invMass[i];
    s_.v[i] = nv;
    after += 0.5 * norm2(nv) / s_.invMass[i];
  }
  s_.ledger.injected += after - before;
  computeForces_(false);  // dashpot forces follow the new velocities
}

// ---------------------------------------------------------------------------------------------
// Observables.

double Simulation::elasticEnergy_() const {
  const auto& cp = impl_->cp;
  double e = 0;
  const auto& L = s_.list;
  for (std::size_t k = 0; k < L.pi.size(); ++k) {
    const auto i = L.pi[k], j = L.pj[k];
    const double d = s_.radius[i] + s_.radius[j] - norm(s_.x[i] - s_.x[j]);
    if (d > 0) {
      e += 0.5 * cp.kn * d * d;
      if (frictional()) e += 0.5 * cp.kt * norm2(s_.history[k]);
    }
  }
  if (s_.config.walls.mode != WallMode::None)
    for (int w = 0; w < 6; ++w) {
      const int a = wallAxis(w);
      for (auto i : L.wall[w]) {
        const double dist = wallIsHigh(w) ? s_.walls.position[w] - s_.x[i][a] : s_.x[i][a] - s_.walls.position[w];
        const double d = s_.radius[i] - dist;
        if (d > 0) e += 0.5 * cp.kw * d * d;
      }
    }
  return e;
}

std::vector<Elaston> Simulation::elastons() const {
  const auto& cp = impl_->cp;
  std::vector<Elaston> out;
  const auto& L = s_.list;
  out.reserve(L.pi.size() / 2 + 64);
  for (std::size_t k = 0; k < L.pi.size(); ++k) {
    const auto i = L.pi[k], j = L.pj[k];
    const Vec3 d = s_.x[i] - s_.x[j];
    const double r = norm(d);
    const double delta = s_.radius[i] + s_.radius[j] - r;
    if (delta <= 0) continue;
    Elaston e;
    e.a = s_.id[i];
    e.b = s_.id[j];
    e.overlap = delta;
    e.normal = d * (1.0 / r);
    e.branch = d;
    Vec3 vrel = s_.v[i] - s_.v[j];
    if (frictional()) vrel -= cross(s_.omega[i] * s_.radius[i] + s_.omega[j] * s_.radius[j], e.normal);
    const double vn = dot(vrel, e.normal);
    e.normalForce = cp.kn * delta - cp.gn * vn;
    e.energy = 0.5 * cp.kn * delta * delta;
    if (frictional()) {
      const Vec3 vt = vrel - e.normal * vn;
      e.tangentialForce = norm(s_.history[k] * (-cp.kt) - vt * cp.gt);
      e.energy += 0.5 * cp.kt * norm2(s_.history[k]);
    }
    out.push_back(e);
  }
  if (s_.config.walls.mode != WallMode::None)
    for (int w = 0; w < 6; ++w) {
      const int a = wallAxis(w);
      const bool high = wallIsHigh(w);
      for (auto i : L.wall[w]) {
        const double dist = high ? s_.walls.position[w] - s_.x[i][a] : s_.x[i][a] - s_.walls.position[w];
        const double delta = s_.radius[i] - dist;
        if (delta <= 0) continue;
        Elaston e;
        e.a = s_.id[i];
        e.b = wallElastonId(w);
        e.overlap = delta;
        e.normal[a] = high ? -1.0 : 1.0;
        e.branch[a] = high ? -dist : dist;
        const double vn = high ? s_.walls.velocity[w] - s_.v[i][a] : s_.v[i][a] - s_.walls.velocity[w];
        e.normalForce = cp.kw * delta - cp.gn * vn;
        e.energy = 0.5 * cp.kw * delta * delta;
        out.push_back(e);
      }
    }
  return out;
}

Observables Simulation::observables() const {
  Observables o;
  const auto N = static_cast<std::int64_t>(s_.x.size());
  o.step = s_.step;
  o.time = s_.time;
  o.dt = s_.dt;
  o.spheres = N;
  EnergyLedger e = s_.ledger;
  e.kineticSpheres = 0;
  for (std::int64_t i = 0; i < N; ++i) {
    e.kineticSpheres += 0.5 * norm2(s_.v[i]) / s_.invMass[i];
    if (frictional()) e.kineticSpheres += 0.5 * norm2(s_.omega[i]) / s_.invInertia[i];
  }
  e.kineticWalls = 0;
  for (int w = 0; w < 6; ++w)
    e.kineticWalls += 0.5 * s_.walls.mass[w] * s_.walls.velocity[w] * s_.walls.velocity[w];

  const bool walls = s_.config.walls.mode != WallMode::None;
  if (walls) {
    for (int a = 0; a < 3; ++a) {
      o.box.lo[a] = s_.walls.position[2 * a];
      o.box.hi[a] = s_.walls.position[2 * a + 1];
    }
  } else {
    o.box.lo = o.box.hi = s_.x[0];
    for (std::int64_t i = 0; i < N; ++i)
      for (int a = 0; a < 3; ++a) {
        o.box.lo[a] = std::min(o.box.lo[a], s_.x[i][a] - s_.radius[i]);
        o.box.hi[a] = std::max(o.box.hi[a], s_.x[i][a] + s_.radius[i]);
      }
  }
  o.volume = o.box.volume();

  // One pass over the contacts: elastic energy, Love-Weber stress, contact counts and forces.
  std::vector<int> nc(N, 0);
  double sumF = 0, eN = 0, eT = 0;
  std::int64_t nContacts = 0;
  const auto elast = elastons();
  for (const auto& c : elast) {
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) o.stress[p][q] += c.normalForce * c.normal[p] * c.branch[q];
    sumF += std::abs(c.normalForce);
    ++nContacts;
    ++nc[c.a];
    if (c.b >= 0) {
      ++nc[c.b];
      ++o.contacts;
    } else {
      ++o.wallContacts;
    }
    const double en = 0.5 * (c.b >= 0 ? impl_->cp.kn : impl_->cp.kw) * c.overlap * c.overlap;
    eN += en;
    eT += c.energy - en;
  }
  if (frictional()) {
    // Tangential forces act in the stress too: f = fn n + ft, with ft rebuilt from the springs.
    const auto& L = s_.list;
    const auto& cp = impl_->cp;
    for (std::size_t k = 0; k < L.pi.size(); ++k) {
      const auto i = L.pi[k], j = L.pj[k];
      const Vec3 d = s_.x[i] - s_.x[j];
      if (s_.radius[i] + s_.radius[j] - norm(d) <= 0) continue;
      const Vec3 n = d * (1.0 / norm(d));
      const Vec3 vrel = s_.v[i] - s_.v[j] - cross(s_.omega[i] * s_.radius[i] + s_.omega[j] * s_.radius[j], n);
      const Vec3 vt = vrel - n * dot(vrel, n);
      const Vec3 ft = s_.history[k] * (-cp.kt) - vt * cp.gt;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) o.stress[p][q] += ft[p] * d[q];
    }
  }
  e.elasticNormal = eN;
  e.elasticTangential = eT;
  // Energy taken by friction = tangential work minus what the tangential springs still hold.
  e.friction = s_.ledger.friction - eT;
  o.energy = e;
  for (auto& row : o.stress)
    for (auto& x : row) x /= o.volume;
  o.meanStress = (o.stress[0][0] + o.stress[1][1] + o.stress[2][2]) / 3.0;
  o.meanContactForce = nContacts ? sumF / static_cast<double>(nContacts) : 0;

  // Rattlers: spheres with fewer than 4 contacts (frictionless; 2 with friction), removed iteratively.
  const int threshold = frictional() ? 2 : 4;
  {
    std::vector<int> cnt = nc;
    std::vector<char> rattler(N, 0);
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::int64_t i = 0; i < N; ++i)
        if (!rattler[i] && cnt[i] < threshold) {
          rattler[i] = 1;
          changed = true;
        }
      if (!changed) break;
      std::fill(cnt.begin(), cnt.end(), 0);
      for (const auto& c : elast) {
        if (rattler[c.a]) continue;
        if (c.b >= 0) {
          if (rattler[c.b]) continue;
          ++cnt[c.b];
        }
        ++cnt[c.a];
      }
    }
    std::int64_t nr = 0, sumc = 0;
    for (std::int64_t i = 0; i < N; ++i) {
      if (rattler[i])
        ++nr;
      else
        sumc += cnt[i];
    }
    o.rattlers = nr;
    o.coordinationNonRattler = N > nr ? static_cast<double>(sumc) / static_cast<double>(N - nr) : 0;
    for (std::int64_t i = 0; i < N; ++i)
      if (rattler[s_.id[i]]) {
        o.kineticRattlers += 0.5 * norm2(s_.v[i]) / s_.invMass[i];
        if (frictional()) o.kineticRattlers += 0.5 * norm2(s_.omega[i]) / s_.invInertia[i];
      }
  }
  o.coordination = 2.0 * static_cast<double>(o.contacts) / static_cast<double>(N);

  double sumNet = 0, vs = 0;
  for (std::int64_t i = 0; i < N; ++i) {
    sumNet += norm(s_.f[i]);
    vs += 4.0 / 3.0 * M_PI * std::pow(s_.radius[i], 3);
  }
  o.packingFraction = vs / o.volume;
  o.unbalancedForce = o.meanContactForce > 0 ? (sumNet / static_cast<double>(N)) / o.meanContactForce
                                             : (sumNet > 0 ? INFINITY : 0.0);
  // Rattlers carry no load: their motion does not disturb the contact network, so it is left out.
  const double keNet = std::max(e.kinetic() - o.kineticRattlers, 0.0);
  o.kineticRatio = e.elastic() > 0 ? keNet / e.elastic() : (keNet > 0 ? INFINITY : 0.0);

  const WallControl& wc = s_.config.walls;
  o.rampDone = wc.rampTime <= 0 || s_.time >= s_.walls.rampStart + wc.rampTime;
  double err = 0;
  for (int a = 0; a < 3; ++a) {
    o.appliedStress[a] = currentAppliedStress(a, s_.time);
    o.targetStress[a] = wc.stress[a];
  }
  if (walls) {
    const double ref = std::max({wc.stress[0], wc.stress[1], wc.stress[2]});
    for (int w = 0; w < 6; ++w) {
      const int a = wallAxis(w);
      const double A = faceArea_(a);
      // Force of the spheres on the wall, outward positive.
      o.wallStress[w] = A > 0 ? (wallIsHigh(w) ? s_.walls.force[w] : -s_.walls.force[w]) / A : 0;
      const double t = wc.stress[a];
      const double denom = t > 0 ? t : (ref > 0 ? ref : 1.0);
      err = std::max(err, std::abs(o.wallStress[w] - t) / denom);
    }
  }
  o.wallStressError = err;
  return o;
}

std::shared_ptr<const Snapshot> Simulation::snapshot() const {
  auto snap = std::make_shared<Snapshot>();
  const auto N = s_.x.size();
  snap->positions.resize(N);
  snap->radii.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    snap->positions[s_.id[i]] = s_.x[i];
    snap->radii[s_.id[i]] = s_.radius[i];
  }
  snap->elastons = elastons();
  snap->observables = observables();
  return snap;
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
