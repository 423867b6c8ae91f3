// Two equal spheres in an oblique, undamped collision (open space, frictional contact), against the
// closed forms of the tangential law (docs/engine.md: spring Kt xi with Coulomb limit mu Fn, solid
// spheres with I = 2/5 m R^2, lever arm R).
//
// With n the normal, the contact's tangential slip g_t = (v1 - v0)_t - R (w1 + w0) x n obeys
// dg_t/dt = 2 Ft/m + 2 R^2 Ft / I = 7 Ft / m (for Ft on sphere 1): the tangential spring of a sticking
// contact oscillates at omega_t = sqrt(7 kt / m), the normal one at omega_0 = sqrt(2 kn / m); with the
// default kt = 2/7 kn the two are equal. Then, starting from delta = xi = 0:
//   - stick (u_t < 3.5 mu u_n): xi = (u_t / omega_0) sin, delta = (u_n / omega_0) sin, so
//     |Ft| / Fn = (kt / kn) (u_t / u_n) throughout; the slip comes out reversed (g_t -> -u_t), the spring
//     stores at most 1/2 kt (u_t / omega_0)^2 = m u_t^2 / 14 and gives it all back (no loss); the
//     tangential impulse -2/7 m u_t spins both spheres by (5/7) (u_t / R) n x t;
//   - gross slip (u_t > 10.5 mu u_n, so that g_t never falls to the stick threshold): |Ft| = mu Fn at
//     every step, the impulse is mu times the normal one m u_n, g_t falls by 7 mu u_n, both spheres spin
//     by 2.5 mu u_n / R n x t, and friction takes mu m u_n (u_t - 3.5 mu u_n).
// The closed forms hold n fixed; it turns by about u_t t_c / d = 1e-3 rad during the contact here, which
// mixes ~1e-3 u_n into the tangential quantities: the tolerances are 0.5% (and 1e-12 for the cone), at
// dt = t_c / 400.
// The spring starts with a whole step's slip g_t dt on the step its contact begins, however late in that
// step the contact began (the normal dashpot is corrected for that, the spring is not): an offset of up
// to one step's slip, a first-order error that the spring carries as xi_0 cos(omega_0 t). Against
// xi = (u_t / omega_0) sin(omega_0 t) it is largest where the contact is young or nearly over (measured:
// 2.7% at delta = delta_max / 10, halving with dt), below 0.3% in the middle third of the contact,
// and it cancels out of the closed forms of the whole collision checked here.
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::report;

struct Impact {
  double uN = 0, uT = 0, mu = 0;
  double m = test::sphereMass(0.5), R = 0.5, kn = 1e5;
  int stepsPerTc = 400;
  Vec3 n, t;  ///< initial normal (from sphere 0 to sphere 1) and the tangential direction of the slip
  // Measured.
  int contactSteps = 0;
  double minConeRatio = INFINITY, maxConeRatio = 0;  ///< |Ft| / (mu Fn) over the contact
  double minFtOverFn = INFINITY, maxFtOverFn = 0;    ///< |Ft| / Fn in the middle third of the contact
  double edgeFtOverFn =
      0;  ///< largest relative deviation of |Ft| / Fn from the closed form, delta > delta_max / 10
  double maxSpringEnergy = 0;    ///< of the ledger's elasticTangential
  double maxStoredError = 0;     ///< |KE + elastic - KE0| / KE0: what the contact holds comes back
  double maxBooksError = 0;      ///< |KE + elastic + dissipated - KE0| / KE0: the books close
  double maxFrictionDuring = 0;  ///< |work of Ft - spring energy|: 0 for a contact that only sticks
  double ke0 = 0, ke1 = 0, friction = 0;
  Vec3 slipAfter, spin0, spin1, vRelAfter;
};

void collide(Impact& c) {
  const double tc = M_PI * std::sqrt(0.5 * c.m / c.kn);
  const double dt = tc / c.stepsPerTc;
  c.n = Vec3{1.0, 0.01, -0.02} * (1.0 / norm(Vec3{1.0, 0.01, -0.02}));
  const Vec3 side = cross(c.n, Vec3{0, 0, 1});
  c.t = side * (1.0 / norm(side));
  Sample s;
  s.positions = {{0, 0, 0}, c.n * (1.0 + c.uN * 0.37 * dt)};  // contact 0.37 steps away
  s.radii = {c.R, c.R};
  s.box = {{-5, -5, -5}, {5, 5, 5}};
  SimulationConfig cfg;
  cfg.material.kn = c.kn;
  cfg.material.gn = 0;
  cfg.material.mu = c.mu;
  cfg.walls.mode = WallMode::None;
  cfg.relaxation.method = Relaxation::Dashpot;
  cfg.integration.dt = dt;
  Simulation sim(s, cfg);
  const Vec3 vRel = c.n * -c.uN + c.t * c.uT;  // velocity of sphere 1 relative to sphere 0
  sim.setVelocities({vRel * -0.5, vRel * 0.5});
  c.ke0 = sim.observables().energy.kineticSpheres;
  const double deltaMax = c.uN / std::sqrt(2 * c.kn / c.m);
  bool touched = false;
  for (int k = 0; k < 5000; ++k) {
    sim.advance(1);
    const auto el = sim.elastons();
    if (el.empty()) {
      if (touched) break;
      continue;
    }
    touched = true;
    ++c.contactSteps;
    const Elaston& e = el[0];
    c.minConeRatio = std::min(c.minConeRatio, e.tangentialForce / (c.mu * e.normalForce));
    c.maxConeRatio = std::max(c.maxConeRatio, e.tangentialForce / (c.mu * e.normalForce));
    const double closed = cfg.material.ktOverKn * c.uT / c.uN;
    if (e.overlap > std::sin(M_PI / 3) * deltaMax) {
      c.minFtOverFn = std::min(c.minFtOverFn, e.tangentialForce / e.normalForce);
      c.maxFtOverFn = std::max(c.maxFtOverFn, e.tangentialForce / e.normalForce);
    }
    if (e.overlap > 0.1 * deltaMax)
      c.edgeFtOverFn = std::max(c.edgeFtOverFn, std::abs(e.tangentialForce / e.normalForce / closed - 1));
    const EnergyLedger l = sim.observables().energy;
    c.maxSpringEnergy = std::max(c.maxSpringEnergy, l.elasticTangential);
    c.maxStoredError = std::max(c.maxStoredError, std::abs(l.kineticSpheres + l.elastic() - c.ke0) / c.ke0);
    c.maxBooksError =
        std::max(c.maxBooksError, std::abs(l.kineticSpheres + l.elastic() + l.dissipated() - c.ke0) / c.ke0);
    c.maxFrictionDuring = std::max(c.maxFrictionDuring, std::abs(l.friction));
  }
  sim.advance(2);  // free flight
  const State& st = sim.state();
  const int i0 = st.id[0] == 0 ? 0 : 1, i1 = 1 - i0;
  const Vec3 n = (st.x[i1] - st.x[i0]) * (1.0 / norm(st.x[i1] - st.x[i0]));
  c.vRelAfter = st.v[i1] - st.v[i0];
  const Vec3 g = c.vRelAfter - cross(st.omega[i1] + st.omega[i0], n) * c.R;
  c.slipAfter = g - n * dot(g, n);
  c.spin0 = st.omega[i0];
  c.spin1 = st.omega[i1];
  const EnergyLedger l = sim.observables().energy;
  c.ke1 = l.kineticSpheres;
  c.friction = l.friction;
}

// Proves the stick closed forms above, for mu = 0.5, u_n = 0.1, u_t = 0.05 (|Ft| / Fn = 1/7, well inside
// the cone at 0.5): the ratio holds in the middle third of the contact within 0.5% (and near its ends
// within the first-order onset offset, which halves with dt), the contact never slides, the slip is
// reversed, the spring's stored energy peaks at m u_t^2 / 14, energy is conserved during the contact and
// after it (nothing dissipated), and both spheres spin by (5/7) (u_t / R) n x t.
TEST(TangentialLaw, AStickingContactReversesItsSlipAndStoresMuT2Over14) {
  Impact c;
  c.uN = 0.1, c.uT = 0.05, c.mu = 0.5;
  collide(c);
  const double ratio = 2.0 / 7.0 * c.uT / c.uN;
  report("stick.contactSteps", c.contactSteps);
  report("stick.minFtOverFn/closed", c.minFtOverFn / ratio);
  report("stick.maxFtOverFn/closed", c.maxFtOverFn / ratio);
  report("stick.maxConeRatio", c.maxConeRatio);
  report("stick.maxSpringEnergy/closed", c.maxSpringEnergy / (c.m * c.uT * c.uT / 14));
  report("stick.maxStoredError", c.maxStoredError);
  report("stick.maxBooksError", c.maxBooksError);
  report("stick.maxFrictionDuring/maxSpringEnergy", c.maxFrictionDuring / c.maxSpringEnergy);
  ASSERT_GT(c.contactSteps, 390);
  EXPECT_NEAR(c.minFtOverFn / ratio, 1.0, 5e-3);
  EXPECT_NEAR(c.maxFtOverFn / ratio, 1.0, 5e-3);
  EXPECT_LT(c.maxConeRatio, 0.5) << "a sticking contact slid";
  Impact fine;
  fine.uN = c.uN, fine.uT = c.uT, fine.mu = c.mu, fine.stepsPerTc = 2 * c.stepsPerTc;
  collide(fine);
  report("stick.edgeDeviation", c.edgeFtOverFn);
  report("stick.edgeDeviation(dt/2)", fine.edgeFtOverFn);
  EXPECT_LT(c.edgeFtOverFn, 0.05);
  EXPECT_NEAR(c.edgeFtOverFn / fine.edgeFtOverFn, 2.0, 0.3) << "the onset offset is one step's slip";
  EXPECT_NEAR(c.maxSpringEnergy / (c.m * c.uT * c.uT / 14), 1.0, 5e-3);
  // The work done against Ft is in the spring, not lost: at every step of the contact.
  EXPECT_LT(c.maxFrictionDuring, 1e-3 * c.maxSpringEnergy);
  EXPECT_LT(c.maxStoredError, 1e-4) << "energy is stored in the springs and given back";
  EXPECT_LT(c.maxBooksError, 1e-4);
  EXPECT_NEAR(c.ke1 / c.ke0, 1.0, 1e-4);
  EXPECT_LT(std::abs(c.friction), 1e-4 * c.ke0);
  const Vec3 reversed = c.t * -c.uT;
  EXPECT_LT(norm(c.slipAfter - reversed), 5e-3 * c.uT)
      << "slip after " << c.slipAfter.x << " " << c.slipAfter.y << " " << c.slipAfter.z;
  const Vec3 spin = cross(c.n, c.t) * (5.0 / 7.0 * c.uT / c.R);
  EXPECT_LT(norm(c.spin0 - spin), 5e-3 * norm(spin));
  EXPECT_LT(norm(c.spin1 - spin), 5e-3 * norm(spin));
  // The centres' tangential velocity keeps 3/7 of u_t (the rest went into the spins).
  EXPECT_NEAR(dot(c.vRelAfter, c.t), 3.0 / 7.0 * c.uT, 5e-3 * c.uT);
  EXPECT_NEAR(dot(c.vRelAfter, c.n), c.uN, 5e-3 * c.uN) << "the normal rebound is elastic";
}

// Proves the gross-slip closed forms above, for mu = 0.1, u_n = 0.1, u_t = 0.2 (> 10.5 mu u_n): the
// contact sits on the cone (|Ft| = mu Fn to 1e-12) at every step of the contact, the slip falls by
// 7 mu u_n, both spheres spin by 2.5 mu u_n / R n x t, friction takes mu m u_n (u_t - 3.5 mu u_n) and
// that is what the kinetic energy lost, all within 0.5%.
TEST(TangentialLaw, ASlidingContactSitsOnTheConeAndLosesTheCoulombWork) {
  Impact c;
  c.uN = 0.1, c.uT = 0.2, c.mu = 0.1;
  collide(c);
  const double work = c.mu * c.m * c.uN * (c.uT - 3.5 * c.mu * c.uN);
  report("slip.contactSteps", c.contactSteps);
  report("slip.minConeRatio-1", c.minConeRatio - 1);
  report("slip.maxConeRatio-1", c.maxConeRatio - 1);
  report("slip.friction/closed", c.friction / work);
  report("slip.keLoss/closed", (c.ke0 - c.ke1) / work);
  report("slip.maxBooksError", c.maxBooksError);
  ASSERT_GT(c.contactSteps, 390);
  EXPECT_NEAR(c.minConeRatio, 1.0, 1e-12);
  EXPECT_NEAR(c.maxConeRatio, 1.0, 1e-12);
  const Vec3 slip = c.t * (c.uT - 7 * c.mu * c.uN);
  EXPECT_LT(norm(c.slipAfter - slip), 5e-3 * norm(slip));
  const Vec3 spin = cross(c.n, c.t) * (2.5 * c.mu * c.uN / c.R);
  EXPECT_LT(norm(c.spin0 - spin), 5e-3 * norm(spin));
  EXPECT_LT(norm(c.spin1 - spin), 5e-3 * norm(spin));
  EXPECT_NEAR(c.friction / work, 1.0, 5e-3);
  EXPECT_NEAR((c.ke0 - c.ke1) / work, 1.0, 5e-3);
  EXPECT_LT(c.maxBooksError, 1e-4) << "what the sliding takes is booked as friction, step by step";
  EXPECT_NEAR(dot(c.vRelAfter, c.n), c.uN, 5e-3 * c.uN) << "the normal rebound is elastic";
}

}  // namespace
}  // namespace elaston
