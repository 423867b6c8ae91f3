#include "forces.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "contact_laws.h"

namespace elaston::detail {

namespace {

// x where mask is all ones, +0.0 where it is zero.
inline double keepIf(double x, std::uint64_t mask) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & mask);
}

template <class Law, bool Book>
void frictionlessKernel(const State& s, std::int32_t b, std::int32_t e, Vec3* __restrict F,
                        Vec3* __restrict FD, const ContactParams& p) {
  const std::int32_t* __restrict pi = s.list.pi.data();
  const std::int32_t* __restrict pj = s.list.pj.data();
  const Vec3* __restrict x = s.x.data();
  const Vec3* __restrict v = p.dashV ? p.dashV : s.v.data();
  const double* __restrict R = s.radius.data();
  const double kn = p.kn, gn = p.gn, dt = p.dt;
  for (std::int32_t k = b; k < e; ++k) {
    const std::int32_t i = pi[k], j = pj[k];
    const double dx = x[i].x - x[j].x, dy = x[i].y - x[j].y, dz = x[i].z - x[j].z;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double delta = R[i] + R[j] - r;
    const double inv = 1.0 / r;
    const double vn = ((v[i].x - v[j].x) * dx + (v[i].y - v[j].y) * dy + (v[i].z - v[j].z) * dz) * inv;
    // Branch-free on contact (a bit mask selects): whether a listed pair touches is data-dependent, and
    // compiled as a branch it made the loop's speed depend on where the linker put the code (1.4x slower
    // in about 4% of layouts, bench/engine/code_layout.sh). Only the rare contact onset branches.
    const std::uint64_t touching = -static_cast<std::uint64_t>(delta > 0.0);
    double fd = -gn * vn;
    if (__builtin_expect((touching & -static_cast<std::uint64_t>(delta < std::abs(vn) * dt)) != 0, 0))
      fd = dashpotForce(gn, vn, delta, dt);  // contact onset: the partial-step dashpot
    const double fs = keepIf(Law::elasticForce(kn, delta) + fd, touching) * inv;
    F[i].x += fs * dx;
    F[i].y += fs * dy;
    F[i].z += fs * dz;
    F[j].x -= fs * dx;
    F[j].y -= fs * dy;
    F[j].z -= fs * dz;
    if constexpr (Book) {
      const double ds = keepIf(fd * inv, touching);
      FD[i].x += ds * dx;
      FD[i].y += ds * dy;
      FD[i].z += ds * dz;
      FD[j].x -= ds * dx;
      FD[j].y -= ds * dy;
      FD[j].z -= ds * dz;
    }
  }
}

template <class Law>
void frictionalKernel(State& s, std::int32_t b, std::int32_t e, Vec3* F, Vec3* T, Vec3* FD, Vec3* FT,
                      const ContactParams& p, bool advance) {
  const auto& pi = s.list.pi;
  const auto& pj = s.list.pj;
  for (std::int32_t k = b; k < e; ++k) {
    const std::int32_t i = pi[k], j = pj[k];
    const Vec3 d = s.x[i] - s.x[j];
    const double r = norm(d);
    const double delta = s.radius[i] + s.radius[j] - r;
    Vec3& xi = s.history[k];
    if (delta <= 0.0) {
      if (advance) xi = Vec3{};  // contact broken: the spring is released
      continue;
    }
    const Vec3 n = d * (1.0 / r);
    // Velocity of i's surface relative to j's at the contact point (contact point at -R_i n from i).
    // The spring advances with the half-step velocity (the displacement over the step); the dashpots
    // see the predicted full-step translational velocity.
    const Vec3 vrel = s.v[i] - s.v[j] - cross(s.omega[i] * s.radius[i] + s.omega[j] * s.radius[j], n);
    const Vec3 vd =
        p.dashV ? p.dashV[i] - p.dashV[j] - cross(s.omega[i] * s.radius[i] + s.omega[j] * s.radius[j], n)
                : vrel;
    const double vn = dot(vrel, n);
    const Vec3 vt = vrel - n * vn;
    const double vnd = dot(vd, n);
    const Vec3 vtd = vd - n * vnd;
    const double fdn = dashpotForce(p.gn, vnd, delta, p.dt);
    const double fn = Law::elasticForce(p.kn, delta) + fdn;
    Vec3 ft;
    if (advance) {
      // Keep the spring in the tangent plane as the contact rotates, with its length preserved.
      const double len0 = norm(xi);
      xi -= n * dot(xi, n);
      const double len1 = norm(xi);
      if (len1 > 0) xi *= len0 / len1;
      xi += vt * p.dt;
      ft = xi * (-p.kt) - vtd * p.gt;
      const double ftMax = p.mu * std::max(fn, 0.0);
      const double ftLen = norm(ft);
      if (ftLen > ftMax) {
        // Sliding: the force sits on the Coulomb cone and the spring is cut back to match it.
        ft *= (ftLen > 0 ? ftMax / ftLen : 0.0);
        xi = (ft + vtd * p.gt) * (-1.0 / p.kt);
      }
    } else {
      ft = xi * (-p.kt) - vtd * p.gt;
    }
    const Vec3 fij = n * fn + ft;
    F[i] += fij;
    F[j] -= fij;
    FD[i] += n * fdn;
    FD[j] -= n * fdn;
    FT[i] += ft;
    FT[j] -= ft;
    const Vec3 tq = cross(n, ft) * (-1.0);
    T[i] += tq * s.radius[i];
    T[j] += tq * s.radius[j];
  }
}

template <class Law>
void wallKernel(const State& s, std::int32_t i0, std::int32_t i1, Vec3* F, Vec3* FD, WallAccum& acc,
                const ContactParams& p) {
  for (int w = 0; w < 6; ++w) {
    const auto& cand = s.list.wall[w];
    const int a = wallAxis(w);
    const bool high = wallIsHigh(w);
    const double X = s.walls.position[w], V = p.dashWallV ? p.dashWallV[w] : s.walls.velocity[w];
    const Vec3* vel = p.dashV ? p.dashV : s.v.data();
    auto it = std::lower_bound(cand.begin(), cand.end(), i0);
    double fw = 0, fdw = 0;
    for (; it != cand.end() && *it < i1; ++it) {
      const std::int32_t i = *it;
      const double dist = high ? X - s.x[i][a] : s.x[i][a] - X;
      const double delta = s.radius[i] - dist;
      if (delta <= 0.0) continue;
      // Normal points from the wall into the sample; vn > 0 when the sphere leaves the wall.
      const double vn = high ? V - vel[i][a] : vel[i][a] - V;
      const double fd = dashpotForce(p.gn, vn, delta, p.dt);
      const double fn = Law::elasticForce(p.kw, delta) + fd;
      const double sgn = high ? -1.0 : 1.0;  // direction of the force on the sphere along +axis
      F[i][a] += sgn * fn;
      fw -= sgn * fn;
      if (FD) FD[i][a] += sgn * fd;
      fdw -= sgn * fd;
    }
    acc.force[w] += fw;
    acc.dashForce[w] += fdw;
  }
}

}  // namespace

void pairForcesFrictionless(const State& s, std::int32_t b, std::int32_t e, Vec3* __restrict F,
                            Vec3* __restrict FD, const ContactParams& p) {
  withContactLaw(p.law, [&](auto law) {
    using Law = decltype(law);
    if (FD)
      frictionlessKernel<Law, true>(s, b, e, F, FD, p);
    else
      frictionlessKernel<Law, false>(s, b, e, F, nullptr, p);
  });
}

void pairForcesFrictional(State& s, std::int32_t b, std::int32_t e, Vec3* F, Vec3* T, Vec3* FD, Vec3* FT,
                          const ContactParams& p, bool advance) {
  withContactLaw(p.law,
                 [&](auto law) { frictionalKernel<decltype(law)>(s, b, e, F, T, FD, FT, p, advance); });
}

void wallForces(const State& s, std::int32_t i0, std::int32_t i1, Vec3* F, Vec3* FD, WallAccum& acc,
                const ContactParams& p) {
  withContactLaw(p.law, [&](auto law) { wallKernel<decltype(law)>(s, i0, i1, F, FD, acc, p); });
}

}  // namespace elaston::detail
