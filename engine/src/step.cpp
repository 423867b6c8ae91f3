// The staged step: velocity Verlet with the relaxation method's damping, as named stages (stepOnce
// lists them in order), and the contact-force evaluation they share with the set-up and live changes.
#include <algorithm>
#include <cmath>
#include <vector>

#include "elaston/simulation.h"
#include "forces.h"
#include "neighbors.h"
#include "sim_impl.h"

namespace elaston {

using detail::ChunkSums;
using detail::Clock;
using detail::dampingForce;
using detail::KickBooks;
using detail::seconds;
using detail::StepContext;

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

// The contact-force stage: pair forces split into fixed lanes. Lane 0 adds into the state's arrays, lane k
// into its own buffers; the buffers are summed per sphere in lane order (deterministic for a lane count).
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

void Simulation::book_(const KickBooks& kb) {
  s_.ledger.dashpot += kb.dashpot;
  s_.ledger.friction += kb.friction;
  s_.ledger.viscous += kb.viscous;
  s_.ledger.local += kb.local;
  s_.ledger.gravityWork += kb.gravity;
}

// One velocity Verlet step, stage by stage. The stages run in this order with these exact operations
// (each reads what the one before left), so a step is the same arithmetic whatever the code layout.
void Simulation::stepOnce() {
  StepContext sc = beginStep_();
  auto t0 = Clock::now();
  kickDrift_(sc);
  kickDriftWalls_(sc);
  s_.time += sc.dt;
  bookLoadWork_(sc);
  auto t1 = Clock::now();
  profile_.integrate += seconds(t0, t1);

  rebuildNeighboursIfNeeded_(sc);
  auto t2 = Clock::now();
  profile_.neighbors += seconds(t1, t2);

  contactForces_(sc);
  auto t3 = Clock::now();
  profile_.forces += seconds(t2, t3);

  secondKick_(sc);
  kickWalls_(sc);
  book_(sc.kb);
  auto t4 = Clock::now();
  profile_.walls += seconds(t3, t4);

  if (sc.fire) fireUpdate_(sc);
  profile_.fire += seconds(t4, Clock::now());
  ++s_.step;
}

// The step's constants: its length, the scene's switches and the relaxation method's parameters.
StepContext Simulation::beginStep_() {
  StepContext sc;
  const RelaxationParams& rp = s_.config.relaxation;
  sc.method = rp.method;
  sc.dt = s_.dt;
  sc.h = 0.5 * sc.dt;
  sc.fric = frictional();
  sc.books = !s_.fd.empty();
  sc.walls = s_.config.walls.mode != WallMode::None;
  sc.movingWalls = s_.config.walls.mode == WallMode::StressControlled;
  sc.g = s_.config.integration.gravity;
  sc.gravity = sc.g.x != 0 || sc.g.y != 0 || sc.g.z != 0;
  sc.c = impl_->viscousC;
  sc.lambda = rp.localLambda;
  sc.plain = !sc.fric && !sc.gravity && sc.method != Relaxation::Viscous && sc.method != Relaxation::Local;
  sc.fire = sc.method == Relaxation::Fire || sc.method == Relaxation::Fire2;
  sc.sums.resize(impl_->lanes);
  return sc;
}

// Spheres: half kick with f(t), the predicted full-step velocities for the dashpots, drift, forces
// zeroed for the next evaluation; tracks the largest displacement since the last neighbour build.
void Simulation::kickDrift_(StepContext& sc) {
  Impl& I = *impl_;
  const double dt = sc.dt, h = sc.h;
  const bool fric = sc.fric, books = sc.books, gravity = sc.gravity;
  const Relaxation method = sc.method;
  const double c = sc.c, lambda = sc.lambda;
  const Vec3 g = sc.g;
  if (I.vp.size() != s_.v.size()) I.vp.resize(s_.v.size());
  Vec3* vp = I.vp.data();
  lanes_([&](int k) {
    ChunkSums& cs = sc.sums[k];
    cs = ChunkSums{};
    if (sc.plain) {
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
  for (auto& cs : sc.sums) {
    sc.maxDisp2 = std::max(sc.maxDisp2, cs.maxDisp2);
    sc.kb.add(cs.books);
  }
}

// A new contact could have appeared since the last build: rebuild the lists and the lanes' partition.
void Simulation::rebuildNeighboursIfNeeded_(const StepContext& sc) {
  const double skin = impl_->skinAbs;
  const double maxDisp = std::sqrt(sc.maxDisp2);
  if (2 * maxDisp > skin || (sc.walls && maxDisp + sc.maxWallDisp > skin)) {
    detail::buildNeighborList(s_, skin, sc.walls);
    partition_();
  }
}

// Pair forces (f was zeroed by kickDrift); the dashpots see the predicted velocities.
void Simulation::contactForces_(const StepContext& sc) {
  Impl& I = *impl_;
  I.cp.dashV = I.vp.data();
  I.cp.dashWallV = sc.movingWalls ? I.wallVp.data() : nullptr;
  pairStage_(true);
}

// Per chunk of spheres: add the lanes' buffers and the wall contacts (reduceChunk_), then the second
// half kick with the relaxation method's damping, and FIRE's sums; then the walls' contact forces.
void Simulation::secondKick_(StepContext& sc) {
  Impl& I = *impl_;
  const double h = sc.h;
  const bool fric = sc.fric, books = sc.books, gravity = sc.gravity, fire = sc.fire;
  const Relaxation method = sc.method;
  const double c = sc.c, lambda = sc.lambda;
  const Vec3 g = sc.g;
  lanes_([&](int k) {
    ChunkSums& cs = sc.sums[k];
    cs = ChunkSums{};
    const std::int32_t i0 = I.chunkBegin[k], i1 = I.chunkBegin[k + 1];
    reduceChunk_(i0, i1, cs);
    if (sc.plain) {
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
  for (auto& cs : sc.sums) {
    for (int w = 0; w < 6; ++w) wf[w] += cs.wall.force[w], wfd[w] += cs.wall.dashForce[w];
    sc.kb.add(cs.books);
    P += cs.power, f2 += cs.f2, v2 += cs.v2, t2s += cs.t2, w2 += cs.w2, ke += cs.kinetic;
  }
  sc.power = P, sc.f2 = f2, sc.v2 = v2, sc.t2 = t2s, sc.w2 = w2, sc.kinetic = ke;
  s_.walls.force = wf;
  s_.walls.dashForce = wfd;
  I.cp.dashV = nullptr;
  I.cp.dashWallV = nullptr;
}
}  // namespace elaston
