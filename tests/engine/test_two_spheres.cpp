// Two equal spheres colliding head-on in open space, against the closed forms of the linear
// spring-dashpot: m_eff = m / 2, omega0^2 = Kn / m_eff, b = gamma / (2 m_eff),
// t_c = pi / sqrt(omega0^2 - b^2), e = exp(-b t_c).
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::report;

struct Closed {
  double mEff, omega0, b, tc, e, gamma;
};

Closed closedForm(double kn, double gamma, double m) {
  Closed c;
  c.mEff = 0.5 * m;
  c.gamma = gamma;
  c.omega0 = std::sqrt(kn / c.mEff);
  c.b = gamma / (2 * c.mEff);
  c.tc = M_PI / std::sqrt(c.omega0 * c.omega0 - c.b * c.b);
  c.e = std::exp(-c.b * c.tc);
  return c;
}

double gammaForRestitution(double e, double kn, double mEff) {
  const double le = std::log(e);
  return 2 * std::sqrt(mEff * kn) * (-le) / std::sqrt(M_PI * M_PI + le * le);
}

struct Collision {
  double tc = 0, e = 0, imbalance = 0, dashpot = 0, input = 0;
  std::int64_t steps = 0;
};

// Two spheres of diameter 1 approach at relative speed 1 along x; contact starts at the time
// T0 + phase * dt, T0 a whole number of steps for every dt used, so that the onset falls at the same
// phase of a step whatever dt (a steady error constant). The contact start and end are found by
// linear interpolation of the overlap's sign change between steps; e is the ratio of the free-flight
// relative speeds after and before.
Collision collide(double dt, double T0, Material mat, double phase = 0.37) {
  const double vApproach = 1.0;
  const double tStart = T0 + phase * dt;
  // The line of centres is slightly oblique to the axes; the gap along it is vApproach * tStart.
  const Vec3 dir = Vec3{1.0, 0.01, -0.02} * (1.0 / norm(Vec3{1.0, 0.01, -0.02}));
  Sample s;
  s.positions = {{0, 0, 0}, dir * (1.0 + vApproach * tStart)};
  s.radii = {0.5, 0.5};
  s.box = {{-5, -5, -5}, {5, 5, 5}};
  SimulationConfig cfg;
  cfg.material = mat;
  cfg.walls.mode = WallMode::None;
  cfg.relaxation.method = Relaxation::Dashpot;
  cfg.integration.dt = dt;
  Simulation sim(s, cfg);
  // Head-on: the velocities lie along the line of centres.
  const Vec3 n = dir;
  sim.setVelocities({n * (0.5 * vApproach), n * (-0.5 * vApproach)});
  auto overlap = [&] {
    const State& st = sim.state();
    return 1.0 - norm(st.x[0] - st.x[1]);
  };
  Collision out;
  double prevD = overlap(), prevT = sim.state().time, start = NAN, end = NAN;
  for (int k = 0; k < 1000000 && std::isnan(end); ++k) {
    sim.advance(1);
    const double d = overlap(), t = sim.state().time;
    if (prevD <= 0 && d > 0) start = prevT + (t - prevT) * (-prevD) / (d - prevD);
    if (prevD > 0 && d <= 0) end = prevT + (t - prevT) * prevD / (prevD - d);
    prevD = d, prevT = t;
  }
  sim.advance(3);  // free flight: velocities no longer change
  const State& st = sim.state();
  const Vec3 vrel = st.v[st.id[0] == 0 ? 1 : 0] - st.v[st.id[0] == 0 ? 0 : 1];  // v(sphere 1) - v(sphere 0)
  out.tc = end - start;
  out.e = dot(vrel, n) / vApproach;
  const auto o = sim.observables();
  out.imbalance = o.energy.relativeImbalance();
  out.dashpot = o.energy.dashpot;
  out.input = o.energy.input();
  out.steps = o.step;
  return out;
}

// Proves: contact time and restitution of a damped head-on collision match the closed forms within
// 0.5% at dt = t_c / 50, and converge at a steady order as dt halves (t_c / 25, 50, 100, 200).
// Observed: second order for both (error ratio ~4 per halving; at t_c / 50: t_c -0.011%, e -0.10%).
// Plain velocity Verlet has two first-order errors here, and the engine corrects both:
// (1) the dashpot force jumps from 0 to gamma v_n at onset (and back at release) inside a step, an
// O(gamma v dt) impulse error: the engine applies the dashpot over the fraction of the step window the
// contact covers (forces.h, dashpotForce); (2) the kick-drift-kick scheme has only v(n + 1/2) when the
// force is computed, half a step of lag in a velocity-dependent force (an extra stiffness
// gamma (dt/2) omega0^2 that shortens t_c by b dt / 2 = 0.50% at t_c / 50): the engine evaluates the
// dashpot at the predicted full-step velocity v(n+1/2) + h f(n) / m. Without them (the engine before
// d0c9d6f) both errors were first order: t_c -0.51% and e -0.78% at t_c / 50 -- this test failed.
TEST(TwoSpheres, HeadOnContactTimeAndRestitutionMatchClosedForms) {
  Material mat;  // Kn = 1e4, gamma = 16, density 1
  const double m = test::sphereMass(0.5);
  const Closed c = closedForm(mat.kn, mat.gn, m);
  report("closed.tc", c.tc);
  report("closed.e", c.e);
  EXPECT_NEAR(c.tc, 0.0163, 0.0001);  // the closed form at the letter's Kn, Gn and mass
  EXPECT_NEAR(c.e, 0.61, 0.01);
  const int Ns[] = {25, 50, 100, 200};
  const double T0 = 4 * c.tc / 25;
  double errT[4], errE[4];
  for (int k = 0; k < 4; ++k) {
    const Collision r = collide(c.tc / Ns[k], T0, mat);
    errT[k] = r.tc / c.tc - 1;
    errE[k] = r.e / c.e - 1;
    report("dt=tc/" + std::to_string(Ns[k]) + ".relErr.tc", errT[k]);
    report("dt=tc/" + std::to_string(Ns[k]) + ".relErr.e", errE[k]);
  }
  EXPECT_LT(std::abs(errT[1]), 5e-3) << "contact time off by more than 0.5% at dt = t_c/50";
  EXPECT_LT(std::abs(errE[1]), 5e-3) << "restitution off by more than 0.5% at dt = t_c/50";
  for (int k = 0; k < 3; ++k) {
    const double pT = std::log2(errT[k] / errT[k + 1]);
    const double pE = std::log2(errE[k] / errE[k + 1]);
    report("order.tc." + std::to_string(k), pT);
    report("order.e." + std::to_string(k), pE);
    // A steady order: the error keeps its sign and falls by 4 (second order) every time dt halves.
    EXPECT_GT(errE[k] * errE[k + 1], 0) << "sign change in the restitution error";
    EXPECT_NEAR(pE, 2.0, 0.3) << "restitution error not second order between dt = t_c/" << Ns[k] << " and /"
                              << Ns[k + 1];
    EXPECT_GT(errT[k] * errT[k + 1], 0) << "sign change in the contact-time error";
    EXPECT_NEAR(pT, 2.0, 0.3) << "contact-time error not second order";
  }
}

// Proves: the restitution hardly depends on where in a step the contact begins. With the dashpot
// switched on and off at whole steps, e moves by about one step's dashpot impulse, gamma dt / m_eff
// (2% at dt ~ t_c / 50), as the onset phase sweeps one step when t_c / dt is not a whole number (the
// onset and release then fall at different phases; measured before the window correction: a 2.04%
// spread). With the correction the spread must stay below a tenth of that impulse (measured 0.09%,
// ~1/20), and the error averaged over the phases within 0.5% at dt ~ t_c / 50.
TEST(TwoSpheres, RestitutionHardlyDependsOnTheOnsetPhase) {
  Material mat;
  const Closed c = closedForm(mat.kn, mat.gn, test::sphereMass(0.5));
  const double dt = c.tc / 50.5;
  const double T0 = 8 * dt;
  const double impulse = mat.gn * dt / c.mEff;
  double lo = INFINITY, hi = -INFINITY, mean = 0, meanT = 0;
  const int phases = 20;
  for (int k = 0; k < phases; ++k) {
    const Collision r = collide(dt, T0, mat, (k + 0.5) / phases);
    const double err = r.e / c.e - 1;
    lo = std::min(lo, err), hi = std::max(hi, err);
    mean += err / phases;
    meanT += (r.tc / c.tc - 1) / phases;
  }
  report("phaseSweep.dt=tc/50.5.relErr.e.min", lo);
  report("phaseSweep.dt=tc/50.5.relErr.e.max", hi);
  report("phaseSweep.dt=tc/50.5.relErr.e.mean", mean);
  report("phaseSweep.dt=tc/50.5.relErr.tc.mean", meanT);
  report("phaseSweep.gammaDtOverMeff", impulse);
  EXPECT_LE(hi - lo, 0.1 * impulse);
  EXPECT_LT(std::abs(mean), 5e-3);
}

// Proves: without a dashpot the collision is elastic (e = 1) and t_c = pi / omega0, and then velocity
// Verlet is second order: the only first-order sources above were the dashpot's.
TEST(TwoSpheres, UndampedCollisionIsElasticAndSecondOrder) {
  Material mat;
  mat.gn = 0;
  const Closed c = closedForm(mat.kn, 0.0, test::sphereMass(0.5));
  const double T0 = 4 * c.tc / 25;
  double errT[3], errE[3];
  const int Ns[] = {25, 50, 100};
  for (int k = 0; k < 3; ++k) {
    const Collision r = collide(c.tc / Ns[k], T0, mat);
    errT[k] = r.tc / c.tc - 1;
    errE[k] = r.e - 1;
    report("undamped.dt=tc/" + std::to_string(Ns[k]) + ".relErr.tc", errT[k]);
    report("undamped.dt=tc/" + std::to_string(Ns[k]) + ".err.e", errE[k]);
  }
  EXPECT_LT(std::abs(errT[1]), 1e-3);
  EXPECT_LT(std::abs(errE[1]), 1e-3);
  for (int k = 0; k < 2; ++k) {
    report("undamped.order.tc." + std::to_string(k), std::log2(errT[k] / errT[k + 1]));
    EXPECT_NEAR(std::log2(errT[k] / errT[k + 1]), 2.0, 0.4);
  }
}

// Proves: material.restitution = 0.5 derives the dashpot that gives e = 0.5 (within 0.5% at
// dt = t_c / 50, and closer as dt shrinks), with the contact time of that dashpot.
TEST(TwoSpheres, RestitutionParameterReproducesE) {
  Material mat;
  mat.restitution = 0.5;
  mat.gn = 999;  // must be ignored when restitution is given
  const double m = test::sphereMass(0.5);
  const double gamma = gammaForRestitution(0.5, mat.kn, 0.5 * m);
  const Closed c = closedForm(mat.kn, gamma, m);
  EXPECT_NEAR(c.e, 0.5, 1e-12);  // the closed forms are self-consistent
  const double T0 = 4 * c.tc / 25;
  const Collision r50 = collide(c.tc / 50, T0, mat);
  const Collision r200 = collide(c.tc / 200, T0, mat);
  report("restitution0.5.dt=tc/50.e", r50.e);
  report("restitution0.5.dt=tc/200.e", r200.e);
  report("restitution0.5.dt=tc/50.relErr.tc", r50.tc / c.tc - 1);
  EXPECT_NEAR(r50.e, 0.5, 0.5 * 5e-3);
  EXPECT_NEAR(r50.tc, c.tc, c.tc * 5e-3);
  EXPECT_LT(std::abs(r200.e - 0.5), std::abs(r50.e - 0.5));
}

// Proves: across a damped collision the energy ledger (injected kinetic energy = kinetic + dashpot
// losses) closes to O(dt^2): the kick identity books the dashpot exactly and the only error is the
// trapezoid rule of the spring work across the contact onset and release (the force has a kink there).
TEST(TwoSpheres, EnergyBooksOfACollisionCloseToSecondOrder) {
  Material mat;
  const Closed c = closedForm(mat.kn, mat.gn, test::sphereMass(0.5));
  const double T0 = 4 * c.tc / 25;
  double imb[3];
  const int Ns[] = {25, 50, 100};
  for (int k = 0; k < 3; ++k) {
    const Collision r = collide(c.tc / Ns[k], T0, mat);
    imb[k] = r.imbalance;
    report("books.dt=tc/" + std::to_string(Ns[k]) + ".imbalance", imb[k]);
    // The dashpot took what the restitution says: (1 - e^2) of the kinetic energy in the centre-of-mass
    // frame.
    EXPECT_NEAR(r.dashpot / r.input, 1 - r.e * r.e, 1e-2);
  }
  EXPECT_LT(std::abs(imb[1]), 1e-3);
  for (int k = 0; k < 2; ++k) {
    const double p = std::log2(std::abs(imb[k] / imb[k + 1]));
    report("books.order." + std::to_string(k), p);
    EXPECT_GT(p, 1.6) << "energy books do not close to second order";
  }
}

}  // namespace
}  // namespace elaston
