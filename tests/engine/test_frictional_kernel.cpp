// The frictional pair kernel against the tangential law written out plainly (docs/engine.md, "Contact
// law"), bit for bit; then two spheres held in place under a steady shear of their contact, against the
// law's closed forms: stick below mu Fn, slip at it, the spring cut back to the cone and unloading from
// there, the torques' lever arms and the spins that roll without slip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "contact_law_reference.h"
#include "engine_test_support.h"
#include "forces.h"

namespace elaston {
namespace {

struct Out {
  std::vector<Vec3> F, T, FD, FT;
  explicit Out(std::size_t n) : F(n), T(n), FD(n), FT(n) {}
};

// The law, one pair at a time, in components. With n the unit normal from j to i and the contact point
// at R_i from i's centre (and R_j from j's):
//   relative surface velocity  g = v_i - v_j - (R_i w_i + R_j w_j) x n, g_t = g - (g.n) n;
//   the dashpots see g_d, the same with the predicted translational velocities (dashV) when given;
//   normal force Fn = kn delta + dashpot(gn, g_d.n, delta, dt);
//   on a step (advance): the spring xi is first turned into the tangent plane with its length kept
//   (xi - (xi.n) n, rescaled to |xi|), then xi += g_t dt; Ft = -kt xi - gt g_d,t; if |Ft| > mu max(Fn, 0)
//   the contact slides: Ft is scaled onto the cone and xi set to the spring that gives it,
//   xi = -(Ft + gt g_d,t) / kt. Without a step the spring is used as it is. A pair out of contact
//   adds nothing and (on a step) releases its spring.
//   Force on i: Fn n + Ft (on j the opposite); torque on i -R_i n x Ft, on j -R_j n x Ft.
// The arithmetic is in the order the kernel uses, so that the two agree to the bit.
void referenceFrictional(std::vector<Vec3>& hist, const State& s, const detail::ContactParams& p,
                         bool advance, Out& o) {
  for (std::size_t k = 0; k < s.list.pi.size(); ++k) {
    const int i = s.list.pi[k], j = s.list.pj[k];
    const double dx = s.x[i].x - s.x[j].x, dy = s.x[i].y - s.x[j].y, dz = s.x[i].z - s.x[j].z;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double delta = s.radius[i] + s.radius[j] - r;
    double& hx = hist[k].x;
    double& hy = hist[k].y;
    double& hz = hist[k].z;
    if (!(delta > 0.0)) {
      if (advance) hx = hy = hz = 0.0;
      continue;
    }
    const double inv = 1.0 / r;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const double Ri = s.radius[i], Rj = s.radius[j];
    // Sum of the spins weighted by the lever arms, and its cross product with n.
    const double sx = s.omega[i].x * Ri + s.omega[j].x * Rj, sy = s.omega[i].y * Ri + s.omega[j].y * Rj,
                 sz = s.omega[i].z * Ri + s.omega[j].z * Rj;
    const double cx = sy * nz - sz * ny, cy = sz * nx - sx * nz, cz = sx * ny - sy * nx;
    const double gx = s.v[i].x - s.v[j].x - cx, gy = s.v[i].y - s.v[j].y - cy, gz = s.v[i].z - s.v[j].z - cz;
    double gdx = gx, gdy = gy, gdz = gz;
    if (p.dashV) {
      const Vec3 &a = p.dashV[i], &b = p.dashV[j];
      gdx = a.x - b.x - cx, gdy = a.y - b.y - cy, gdz = a.z - b.z - cz;
    }
    const double gn = gx * nx + gy * ny + gz * nz;
    const double gtx = gx - nx * gn, gty = gy - ny * gn, gtz = gz - nz * gn;
    const double gdn = gdx * nx + gdy * ny + gdz * nz;
    const double gdtx = gdx - nx * gdn, gdty = gdy - ny * gdn, gdtz = gdz - nz * gdn;
    const double fdn = test::referenceDashpot(p.gn, gdn, delta, p.dt);
    const double fn = p.kn * delta + fdn;
    double ftx, fty, ftz;
    if (advance) {
      const double len0 = std::sqrt(hx * hx + hy * hy + hz * hz);
      const double along = hx * nx + hy * ny + hz * nz;
      hx = hx - nx * along, hy = hy - ny * along, hz = hz - nz * along;
      const double len1 = std::sqrt(hx * hx + hy * hy + hz * hz);
      if (len1 > 0) {
        const double keep = len0 / len1;
        hx = hx * keep, hy = hy * keep, hz = hz * keep;
      }
      hx = hx + gtx * p.dt, hy = hy + gty * p.dt, hz = hz + gtz * p.dt;
      ftx = hx * -p.kt - gdtx * p.gt, fty = hy * -p.kt - gdty * p.gt, ftz = hz * -p.kt - gdtz * p.gt;
      const double limit = p.mu * (fn < 0.0 ? 0.0 : fn);
      const double len = std::sqrt(ftx * ftx + fty * fty + ftz * ftz);
      if (len > limit) {
        const double onto = len > 0 ? limit / len : 0.0;
        ftx = ftx * onto, fty = fty * onto, ftz = ftz * onto;
        const double back = -1.0 / p.kt;
        hx = (ftx + gdtx * p.gt) * back, hy = (fty + gdty * p.gt) * back, hz = (ftz + gdtz * p.gt) * back;
      }
    } else {
      ftx = hx * -p.kt - gdtx * p.gt, fty = hy * -p.kt - gdty * p.gt, ftz = hz * -p.kt - gdtz * p.gt;
    }
    const Vec3 f{nx * fn + ftx, ny * fn + fty, nz * fn + ftz};
    o.F[i] += f, o.F[j] -= f;
    o.FD[i] += Vec3{nx * fdn, ny * fdn, nz * fdn}, o.FD[j] -= Vec3{nx * fdn, ny * fdn, nz * fdn};
    o.FT[i] += Vec3{ftx, fty, ftz}, o.FT[j] -= Vec3{ftx, fty, ftz};
    // -n x Ft, then times each lever arm.
    const double tx = (ny * ftz - nz * fty) * -1.0, ty = (nz * ftx - nx * ftz) * -1.0,
                 tz = (nx * fty - ny * ftx) * -1.0;
    o.T[i] += Vec3{tx * Ri, ty * Ri, tz * Ri};
    o.T[j] += Vec3{tx * Rj, ty * Rj, tz * Rj};
  }
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

Out runKernel(State& s, const detail::ContactParams& p, bool advance) {
  Out o(s.x.size());
  detail::pairForcesFrictional(s, 0, static_cast<std::int32_t>(s.list.pi.size()), o.F.data(), o.T.data(),
                               o.FD.data(), o.FT.data(), p, advance);
  return o;
}

// Proves: the frictional kernel is the tangential law bit for bit, on a step and off it, with and
// without predicted dashpot velocities, over pairs that stick, slide, pull apart (Fn < 0: the cone is a
// point), start within a step (partial dashpot), do not touch (springs released on a step), carry
// springs out of the tangent plane (turned in) or none at all.
TEST(FrictionalKernel, MatchesTheTangentialLawBitForBit) {
  std::mt19937_64 rng(19);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto unit = [&] {
    Vec3 n{u() - 0.5, u() - 0.5, u() - 0.5};
    return n * (1.0 / norm(n));
  };
  const int N = 400;
  const double dt = 1e-3;
  State s;
  s.x.resize(N), s.v.resize(N), s.radius.resize(N), s.omega.resize(N);
  std::vector<Vec3> dashV(N);
  for (int i = 0; i < N; ++i) {
    s.radius[i] = 0.5 * (0.9 + 0.2 * u());
    s.x[i] = {8 * u(), 8 * u(), 8 * u()};
    s.v[i] = {u() - 0.5, u() - 0.5, u() - 0.5};
    dashV[i] = s.v[i] + Vec3{u() - 0.5, u() - 0.5, u() - 0.5} * 0.05;
    s.omega[i] = Vec3{u() - 0.5, u() - 0.5, u() - 0.5} * 2.0;
  }
  for (int i = 0; i + 1 < N; i += 2) {
    for (int j : {i + 1, (i + 7) % N}) {
      if (j <= i) continue;
      const Vec3 n = unit();
      if (j == i + 1) s.x[j] = s.x[i] - n * (s.radius[i] + s.radius[j] + (u() - 0.5) * 4e-3);
      s.list.pi.push_back(i), s.list.pj.push_back(j);
      // Springs from none to beyond the cone (|kt xi| up to 11 against mu kn delta up to 10), along
      // random directions: out of the tangent plane, to be turned into it.
      const double c = u();
      s.history.push_back(c < 0.15 ? Vec3{} : unit() * (u() * 4e-3));
    }
  }
  detail::ContactParams p;
  p.kn = 1e4, p.gn = 16, p.kt = 1e4 * 2.0 / 7.0, p.gt = 4, p.mu = 0.5, p.dt = dt, p.dashV = dashV.data();

  // What the case covers, counted with the law's own quantities.
  int touching = 0, sliding = 0, sticking = 0, pulling = 0, onsets = 0, released = 0;
  {
    std::vector<Vec3> h = s.history;
    for (std::size_t k = 0; k < s.list.pi.size(); ++k) {
      const int i = s.list.pi[k], j = s.list.pj[k];
      const Vec3 d = s.x[i] - s.x[j];
      const double delta = s.radius[i] + s.radius[j] - norm(d);
      if (delta <= 0) {
        released += norm(h[k]) > 0;
        continue;
      }
      ++touching;
      const Vec3 n = d * (1.0 / norm(d));
      const double vn = dot(dashV[i] - dashV[j], n);  // the spins add nothing along n
      onsets += delta < std::abs(vn) * dt;
      const double fn = p.kn * delta + test::referenceDashpot(p.gn, vn, delta, dt);
      pulling += fn < 0;
      const double ft = p.kt * norm(h[k]);  // about the spring's force (the step adds little)
      if (fn > 0 && ft > 1.2 * p.mu * fn) ++sliding;
      if (fn > 0 && ft < 0.8 * p.mu * fn) ++sticking;
    }
  }
  test::report("case.touching", touching);
  test::report("case.sliding", sliding);
  test::report("case.sticking", sticking);
  test::report("case.pulling", pulling);
  test::report("case.onsets", onsets);
  test::report("case.released", released);
  ASSERT_GT(touching, 60);
  ASSERT_GT(sliding, 20);
  ASSERT_GT(sticking, 20);
  ASSERT_GT(pulling, 3) << "the case must have contacts pulled apart by their dashpot";
  ASSERT_GT(onsets, 10) << "and contacts within a step of their onset";
  ASSERT_GT(released, 20) << "and springs of pairs that no longer touch";

  for (bool advance : {true, false})
    for (bool predicted : {true, false}) {
      SCOPED_TRACE(std::string(advance ? "a step" : "no step") + (predicted ? ", dashV" : ", no dashV"));
      detail::ContactParams q = p;
      if (!predicted) q.dashV = nullptr;
      State k = s;
      std::vector<Vec3> hist = s.history;
      Out ref(N);
      referenceFrictional(hist, s, q, advance, ref);
      const Out got = runKernel(k, q, advance);
      EXPECT_TRUE(sameBits(got.F, ref.F)) << "forces";
      EXPECT_TRUE(sameBits(got.T, ref.T)) << "torques";
      EXPECT_TRUE(sameBits(got.FD, ref.FD)) << "dashpot shares";
      EXPECT_TRUE(sameBits(got.FT, ref.FT)) << "tangential shares";
      EXPECT_TRUE(sameBits(k.history, hist)) << "springs after the call";
      if (!advance) {
        EXPECT_TRUE(sameBits(k.history, s.history)) << "no step leaves the springs as they were";
      }
    }
}

// Two spheres of radii Ri = 0.5 (i) and Rj = 0.3 (j) overlapping by delta along n = +z from j to i, held
// in place: the kernel is called once per "step" and only the springs evolve.
struct HeldPair {
  State s;
  detail::ContactParams p;
  double delta = 1e-3;
  HeldPair() {
    s.radius = {0.5, 0.3};
    s.x = {{0, 0, 0.8 - delta}, {0, 0, 0}};
    s.v = {{}, {}};
    s.omega = {{}, {}};
    s.list.pi = {0};
    s.list.pj = {1};
    s.history = {Vec3{}};
    p.kn = 1e4, p.gn = 0, p.kt = 1e4 * 2.0 / 7.0, p.gt = 0, p.mu = 0.4, p.dt = 1e-4;
  }
  /// kn times the overlap as the kernel computes it from the positions.
  double fn() const { return p.kn * (s.radius[0] + s.radius[1] - norm(s.x[0] - s.x[1])); }
  Out step(bool advance = true) { return runKernel(s, p, advance); }
};

// Proves: under a steady tangential velocity u of the contact (here i sliding along +x over j), the
// spring grows as u t and the force is -kt u t while that is below mu Fn (stick); from the step where
// it would pass mu Fn the force sits at mu Fn (slip, |Ft| = mu Fn to rounding) and the spring at
// mu Fn / kt, however long the sliding lasts. Reversing the motion unloads the spring elastically from
// there: |Ft| falls by kt u dt a step, through zero, and the contact slips again, backwards, after the
// force has changed by 2 mu Fn (the spring keeps its history, as a Coulomb spring must).
TEST(FrictionalKernel, SticksBelowMuFnAndSlipsAtIt) {
  HeldPair h;
  const double u = 0.23;
  h.s.v[0] = {u, 0, 0};
  const double perStep = h.p.kt * u * h.p.dt;  // growth of |Ft| per step while stuck
  const double limit = h.p.mu * h.fn();
  const int stuckSteps = static_cast<int>(std::floor(limit / perStep));  // the cone is 60.9 steps away
  ASSERT_GE(stuckSteps, 40);
  for (int k = 1; k <= stuckSteps + 20; ++k) {
    const Out o = h.step();
    const double ft = norm(o.FT[0]);
    if (k <= stuckSteps) {
      EXPECT_NEAR(ft, k * perStep, 1e-12 * limit) << "stuck, step " << k;
      EXPECT_NEAR(h.s.history[0].x, k * u * h.p.dt, 1e-15) << "the spring is the displacement";
      EXPECT_LT(ft, limit);
    } else {
      EXPECT_NEAR(ft, limit, 1e-14 * limit) << "sliding, step " << k;
      EXPECT_NEAR(h.s.history[0].x, limit / h.p.kt, 1e-15) << "the spring cut back to the cone";
    }
    EXPECT_LT(o.FT[0].x, 0) << "friction opposes the sliding";
    EXPECT_EQ(o.FT[0].y, 0);
    EXPECT_EQ(o.FT[0].z, 0);
    EXPECT_NEAR(o.F[0].z, h.fn(), 1e-12 * h.fn()) << "the normal force is untouched by friction";
  }
  // Reverse: elastic unloading from mu Fn, reverse slip once Ft = -(-mu Fn) = +mu Fn.
  h.s.v[0] = {-u, 0, 0};
  const int back = static_cast<int>(std::floor(2 * limit / perStep));
  for (int k = 1; k <= back + 5; ++k) {
    const Out o = h.step();
    if (k <= back)
      EXPECT_NEAR(o.FT[0].x, -limit + k * perStep, 1e-12 * limit) << "unloading, step " << k;
    else
      EXPECT_NEAR(o.FT[0].x, limit, 1e-14 * limit) << "slipping backwards, step " << k;
  }
  // Off a step (the observables' evaluation) the force is the spring's, and the spring stays.
  const Vec3 xi = h.s.history[0];
  const Out o = h.step(false);
  EXPECT_EQ(o.FT[0].x, -h.p.kt * xi.x);
  EXPECT_EQ(h.s.history[0], xi);
}

// Proves: the cone is mu max(Fn, 0): a contact whose dashpot pulls (Fn < 0) carries no tangential
// force at all, and a contact that opens releases its spring on the next step.
TEST(FrictionalKernel, NoFrictionWithoutCompressionAndTheSpringGoesWhenTheContactOpens) {
  HeldPair h;
  h.s.v[0] = {0.25, 0, 0};
  for (int k = 0; k < 3; ++k) h.step();
  ASSERT_GT(norm(h.s.history[0]), 0);
  h.p.gn = 100;
  h.s.v[0].z = 1.0;  // separating at 1: the dashpot pulls with -100, the spring pushes with kn delta = 10
  const Out pulled = h.step();
  EXPECT_LT(pulled.FD[0].z, -h.fn());
  EXPECT_EQ(norm(pulled.FT[0]), 0) << "no compression, no friction";
  EXPECT_EQ(norm(pulled.T[0]), 0);
  h.s.x[0].z += 2 * h.delta;  // apart
  const Out apart = h.step();
  EXPECT_EQ(h.s.history[0], Vec3{}) << "an open contact releases its spring";
  EXPECT_EQ(norm(apart.F[0]) + norm(apart.F[1]), 0);
}

// Proves: the torque of the tangential force on each sphere is its lever arm (its own radius, from its
// centre to the contact point) crossed with the force on it: T_i = (-R_i n) x Ft, T_j = (R_j n) x (-Ft);
// both spheres are turned the same way (their surfaces are dragged in opposite directions, and they
// face each other). The forces are equal and opposite.
TEST(FrictionalKernel, TorquesAreTheLeverArmsTimesTheTangentialForce) {
  HeldPair h;
  h.s.v[0] = {0.1, -0.05, 0};
  const Out o = h.step();
  const Vec3 n{0, 0, 1};
  const Vec3 ft = o.FT[0];
  ASSERT_GT(norm(ft), 0);
  const Vec3 ti = cross(n * -h.s.radius[0], ft), tj = cross(n * h.s.radius[1], ft * -1.0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(o.T[0][a], ti[a], 1e-15) << a;
    EXPECT_NEAR(o.T[1][a], tj[a], 1e-15) << a;
    EXPECT_EQ(o.F[0][a], -o.F[1][a]) << a;
    EXPECT_EQ(o.FT[0][a], -o.FT[1][a]) << a;
  }
  EXPECT_GT(dot(o.T[0], o.T[1]), 0) << "both spheres turn the same way";
  EXPECT_NEAR(norm(o.T[1]) / norm(o.T[0]), 0.3 / 0.5, 1e-12);
}

// Proves: the slip is that of the surfaces at the contact point, spins included: two spheres spinning
// like meshed gears (R_i w_i = -R_j w_j, about an axis in the contact plane) do not slip and load no
// spring; the same spins in the same sense slip at 2 R w, like a translation at that speed; and a sphere
// rolling over a resting one (v_i = w_i x (R_i n)) does not slip either.
TEST(FrictionalKernel, SpinsEnterTheSlipAtTheContactPoint) {
  {
    HeldPair h;
    h.s.omega = {{0, 3.0 / 0.5, 0}, {0, -3.0 / 0.3, 0}};
    for (int k = 0; k < 10; ++k) h.step();
    EXPECT_NEAR(norm(h.s.history[0]), 0, 1e-18) << "meshed gears do not slip";
  }
  HeldPair spin, slide;
  spin.s.omega = {{0, 3.0 / 0.5, 0}, {0, 3.0 / 0.3, 0}};
  // The surface of i at its contact point -R_i n moves at w_i x (-R_i n) = -3 x (for w_i along +y, n +z),
  // j's at w_j x (R_j n) = +3 x: the slip of i against j is -6 x.
  slide.s.v[0] = {-6.0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    spin.step();
    slide.step();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(spin.s.history[0][a], slide.s.history[0][a], 1e-16) << a;
  }
  EXPECT_GT(norm(spin.s.history[0]), 0);
  HeldPair roll;
  roll.s.omega[0] = {0, 2.0, 0};
  roll.s.v[0] = cross(roll.s.omega[0], Vec3{0, 0, -0.5}) * -1.0;  // the contact point of i at rest
  for (int k = 0; k < 10; ++k) roll.step();
  EXPECT_NEAR(norm(roll.s.history[0]), 0, 1e-18) << "rolling without slip loads no spring";
}

}  // namespace
}  // namespace elaston
