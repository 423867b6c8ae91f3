// The frictionless pair kernel (the hot loop, written branch-free) against the contact law written out
// plainly, bit for bit: touching and non-touching pairs, contact onsets (the partial-step dashpot),
// with and without the dashpot books. Any reordering of the kernel's arithmetic fails here. The
// reference calls no engine code: its dashpot is contact_law_reference.h's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "contact_law_reference.h"
#include "forces.h"

namespace elaston {
namespace {

// The law as docs/engine.md states it, one pair at a time, with the obvious branches.
void referenceForces(const State& s, const detail::ContactParams& p, std::vector<Vec3>& F,
                     std::vector<Vec3>& FD) {
  for (std::size_t k = 0; k < s.list.pi.size(); ++k) {
    const int i = s.list.pi[k], j = s.list.pj[k];
    const double dx = s.x[i].x - s.x[j].x, dy = s.x[i].y - s.x[j].y, dz = s.x[i].z - s.x[j].z;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double delta = s.radius[i] + s.radius[j] - r;
    if (!(delta > 0.0)) continue;
    const double inv = 1.0 / r;
    const Vec3* v = p.dashV;
    const double vn = ((v[i].x - v[j].x) * dx + (v[i].y - v[j].y) * dy + (v[i].z - v[j].z) * dz) * inv;
    const double fd = test::referenceDashpot(p.gn, vn, delta, p.dt);
    const double fs = (p.kn * delta + fd) * inv, ds = fd * inv;
    F[i].x += fs * dx, F[i].y += fs * dy, F[i].z += fs * dz;
    F[j].x -= fs * dx, F[j].y -= fs * dy, F[j].z -= fs * dz;
    FD[i].x += ds * dx, FD[i].y += ds * dy, FD[i].z += ds * dz;
    FD[j].x -= ds * dx, FD[j].y -= ds * dy, FD[j].z -= ds * dz;
  }
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(PairKernel, MatchesTheContactLawBitForBit) {
  std::mt19937_64 rng(7);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const int N = 400;
  State s;
  s.x.resize(N), s.v.resize(N), s.radius.resize(N);
  for (int i = 0; i < N; ++i) {
    s.radius[i] = 0.5 * (0.9 + 0.2 * u());
    s.x[i] = {8 * u(), 8 * u(), 8 * u()};
    s.v[i] = {u() - 0.5, u() - 0.5, u() - 0.5};
  }
  // Pairs at gaps from -2e-3 to +2e-3 diameters along random directions: about half touch, and with
  // |v| ~ 1 and dt = 1e-3 many touching ones are within one step of their onset (delta < |vn| dt).
  int onsets = 0, touching = 0;
  const double dt = 1e-3;
  for (int i = 0; i + 1 < N; i += 2) {
    for (int j : {i + 1, (i + 7) % N}) {
      if (j <= i) continue;
      const double gap = (u() - 0.5) * 4e-3;
      Vec3 n{u() - 0.5, u() - 0.5, u() - 0.5};
      n = n * (1.0 / std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z));
      if (j == i + 1) s.x[j] = s.x[i] - n * (s.radius[i] + s.radius[j] + gap);
      s.list.pi.push_back(i), s.list.pj.push_back(j);
      const Vec3 d = s.x[i] - s.x[j];
      const double r = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      const double delta = s.radius[i] + s.radius[j] - r;
      const Vec3 dv = s.v[i] - s.v[j];
      const double vn = (dv.x * d.x + dv.y * d.y + dv.z * d.z) / r;
      touching += delta > 0;
      onsets += delta > 0 && delta < std::abs(vn) * dt;
    }
  }
  ASSERT_GT(touching, 50);
  ASSERT_GT(onsets, 10) << "the case must exercise the partial-step dashpot";
  ASSERT_LT(touching, static_cast<int>(s.list.pi.size()) - 50) << "and pairs that do not touch";

  detail::ContactParams p;
  p.kn = 1e4, p.gn = 16, p.dt = dt, p.dashV = s.v.data();
  std::vector<Vec3> F(N), FD(N), Fr(N), FDr(N), Fnb(N);
  detail::pairForcesFrictionless(s, 0, static_cast<std::int32_t>(s.list.pi.size()), F.data(), FD.data(), p);
  detail::pairForcesFrictionless(s, 0, static_cast<std::int32_t>(s.list.pi.size()), Fnb.data(), nullptr, p);
  referenceForces(s, p, Fr, FDr);
  EXPECT_TRUE(sameBits(F, Fr)) << "total forces differ from the contact law";
  EXPECT_TRUE(sameBits(FD, FDr)) << "dashpot shares differ from the contact law";
  EXPECT_TRUE(sameBits(Fnb, Fr)) << "without books the forces must be the same";
  // Spheres without a touching pair must get exactly +0.0 (the reference never adds to them; the state
  // hash sees the sign bit): sameBits above checks that, provided such spheres exist.
  int untouched = 0;
  for (int i = 0; i < N; ++i) untouched += Fr[i].x == 0 && Fr[i].y == 0 && Fr[i].z == 0;
  EXPECT_GT(untouched, 10);
}

// Proves: the reference dashpot is the law as docs/engine.md states it, -gn vn for a contact held over
// the whole step window and -gn vn (1/2 + tau/dt), tau = delta/|vn|, for one within a step of its onset
// (or release): the two forms agree to a few roundings.
TEST(PlainDashpot, EqualsTheWindowFraction) {
  std::mt19937_64 rng(11);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double gn = 16, dt = 1e-3;
  int partial = 0;
  for (int k = 0; k < 10000; ++k) {
    const double vn = (u() - 0.5) * 4, delta = u() * 2e-3;
    const double tau = delta / std::abs(vn);
    const double law = tau < dt ? -gn * vn * (0.5 + tau / dt) : -gn * vn;
    const double ref = test::referenceDashpot(gn, vn, delta, dt);
    partial += tau < dt;
    ASSERT_NEAR(ref, law, 1e-14 * gn * std::abs(vn) * 1.5) << "vn " << vn << " delta " << delta;
  }
  EXPECT_GT(partial, 1000);
}

}  // namespace
}  // namespace elaston
