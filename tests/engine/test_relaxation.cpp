// Static equilibrium under a hydrostatic pressure, for each relaxation method: what must hold at rest.
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

#include <array>

namespace elaston {
namespace {

using test::report;

class RelaxationMethod : public ::testing::TestWithParam<Relaxation> {};

// Proves: a thinned HCP sample (L = 7, keep 0.8, ~360 spheres) squeezed at p R / Kn = 1e-4 and relaxed
// with the default criterion reaches static equilibrium, where
//   - the Love-Weber stress from the contacts (walls included) equals the applied pressure: the mean
//     and each diagonal component within 1%; all nine components equal the boundary stress of the
//     wall contacts within 1% of p;
//   - the wall stresses (contact force / face area) equal the target within 1%;
//   - the energy books close: wall work = E_el + E_kin + dissipated within 1% (relativeImbalance);
//   - nothing is NaN.
// For every method: contact dashpots only, viscous, Cundall local damping, FIRE, FIRE 2.0 (whose step
// back on P <= 0 is booked, so its books close too).
TEST_P(RelaxationMethod, RelaxedAtPressureStressEqualsWallPressureAndBooksClose) {
  const Relaxation method = GetParam();
  const Sample s = test::hcpCube(7, 0.8, 21);
  SimulationConfig cfg;
  const double p = 1e-4 * cfg.material.kn / 0.5;  // p R / Kn = 1e-4 with R = 0.5
  cfg.walls.setHydrostatic(p);
  cfg.relaxation.method = method;
  Simulation sim(s, cfg, 21);
  const RunResult r = sim.relax();
  const Observables& o = r.final;
  const std::string m = relaxationName(method);
  report(m + ".steps", static_cast<double>(r.steps));
  report(m + ".seconds", r.wallSeconds);
  report(m + ".meanStressRelErr", o.meanStress / p - 1);
  report(m + ".relativeImbalance", o.energy.relativeImbalance());
  report(m + ".imbalanceOverElastic",
         (o.energy.kinetic() + o.energy.elastic() + o.energy.dissipated() - o.energy.input()) /
             o.energy.elastic());
  report(m + ".wallStressError", o.wallStressError);
  report(m + ".unbalancedForce", o.unbalancedForce);
  report(m + ".coordination", o.coordination);
  report(m + ".packingFraction", o.packingFraction);
  ASSERT_TRUE(test::observablesSane(o));
  ASSERT_EQ(r.status, RunStatus::Converged) << runStatusName(r.status) << ": " << r.message;
  EXPECT_TRUE(sim.atEquilibrium(o));
  EXPECT_NEAR(o.meanStress, p, 0.01 * p);
  // The boundary stress -(1/V) sum over wall contacts f (x) x_contact: at equilibrium it equals the
  // Love-Weber tensor in all nine components. The off-diagonal ones are not zero in a finite sample
  // (the contact forces on opposite walls have different centroids: couples that balance each other),
  // so they are compared with the walls' couples, not with 0.
  const auto snap = sim.snapshot();
  std::array<std::array<double, 3>, 3> boundary{};
  double maxOff = 0;
  for (const Elaston& c : snap->elastons) {
    if (c.b >= 0) continue;
    const Vec3 f = c.normal * c.normalForce;  // on the sphere
    const Vec3 xc = snap->positions[static_cast<std::size_t>(c.a)] - c.branch;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) boundary[i][j] -= f[i] * xc[j] / o.volume;
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(o.stress[a][a], p, 0.01 * p) << "sigma_"
                                             << "xyz"[a] << "xyz"[a];
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(o.stress[a][b], boundary[a][b], 0.01 * p) << "sigma_"
                                                            << "xyz"[a] << "xyz"[b];
      if (a != b) maxOff = std::max(maxOff, std::abs(o.stress[a][b]) / p);
    }
  }
  report(m + ".maxOffDiagonalOverP", maxOff);
  for (int w = 0; w < 6; ++w) EXPECT_NEAR(o.wallStress[w], p, 0.01 * p) << "wall " << wallName(w);
  EXPECT_LT(std::abs(o.energy.relativeImbalance()), 0.01);
  // Each method books its own dissipation and no other.
  const auto& e = o.energy;
  EXPECT_GT(e.dashpot, 0);
  EXPECT_EQ(e.viscous != 0, method == Relaxation::Viscous);
  EXPECT_EQ(e.local != 0, method == Relaxation::Local);
  EXPECT_EQ(e.fire != 0, method == Relaxation::Fire || method == Relaxation::Fire2);
  EXPECT_EQ(e.friction, 0);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, RelaxationMethod,
                         ::testing::Values(Relaxation::Dashpot, Relaxation::Viscous, Relaxation::Local,
                                           Relaxation::Fire, Relaxation::Fire2),
                         [](const ::testing::TestParamInfo<Relaxation>& i) {
                           std::string n = relaxationName(i.param);
                           n[0] = static_cast<char>(std::toupper(n[0]));
                           return n;
                         });

// Proves: the energy books of a relaxation close to O(dt^2): halving dt cuts the imbalance by ~4
// (asserted 2.5..6; measured 4.0 and 3.8), for the dashpot and the FIRE relaxation. At the default dt
// the imbalance is small against the wall work (relativeImbalance ~0.5%) but as large as the stored
// elastic energy (~1.0-1.2 E_el): it is the trapezoid error of the spring work across contact onsets and
// releases (the contact force has a kink at zero overlap), which the many impacts of a relaxation accumulate.
TEST(RelaxationBooks, ImbalanceIsSecondOrderInDt) {
  for (Relaxation method : {Relaxation::Dashpot, Relaxation::Fire}) {
    double imb[2];
    for (int k = 0; k < 2; ++k) {
      SimulationConfig cfg;
      cfg.walls.setHydrostatic(2.0);
      cfg.relaxation.method = method;
      cfg.integration.dtFactor = k == 0 ? 0.15 : 0.075;
      Simulation sim(test::hcpCube(7, 0.8, 21), cfg);
      const RunResult r = sim.relax();
      ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
      imb[k] = r.final.energy.relativeImbalance();
      report(std::string(relaxationName(method)) + ".dtFactor" + (k == 0 ? "0.15" : "0.075") + ".imbalance",
             imb[k]);
    }
    const double ratio = imb[0] / imb[1];
    report(std::string(relaxationName(method)) + ".imbalanceRatio", ratio);
    EXPECT_GT(ratio, 2.5) << relaxationName(method);
    EXPECT_LT(ratio, 6.0) << relaxationName(method);
  }
}

// Proves: FIRE 2.0 has the same static states as FIRE. A packing relaxed by FIRE (L = 7, keep 0.8,
// p R / Kn = 1e-4) and continued to 100x tighter tolerances is handed to FIRE 2.0 (same positions,
// walls and velocities, in a new simulation with method fire2): it is at equilibrium there and stays
// where it is -- packing fraction within 1e-4 (relative), sphere-sphere contacts within 1%, mean
// elaston energy within 1%, every sphere within 1e-3 d of its place. A FIRE 2.0 that moved the state
// (a wrong force sign in its kick, a step back that is not undone, a mixing that pushes along the
// wrong direction) would fail. The other way (from FIRE 2.0's packing to FIRE) likewise.
TEST(Fire2, SharesTheStaticStatesOfFire) {
  const Sample s = test::hcpCube(7, 0.8, 21);
  SimulationConfig cfg;
  const double p = 1e-4 * cfg.material.kn / 0.5;
  cfg.walls.setHydrostatic(p);
  for (Relaxation from : {Relaxation::Fire, Relaxation::Fire2}) {
    const Relaxation to = from == Relaxation::Fire ? Relaxation::Fire2 : Relaxation::Fire;
    SimulationConfig a = cfg;
    a.relaxation.method = from;
    a.tolerances.unbalancedForce *= 0.01;
    a.tolerances.kineticRatio *= 0.01;
    a.tolerances.wallStress *= 0.01;
    Simulation first(s, a, 21);
    const RunResult r1 = first.relax();
    ASSERT_EQ(r1.status, RunStatus::Converged) << r1.message;
    // A new simulation started from the relaxed packing, relaxed with the other method.
    const auto snap = first.snapshot();
    Sample relaxed = s;
    relaxed.positions = snap->positions;
    relaxed.box = snap->observables.box;
    SimulationConfig b = cfg;
    b.relaxation.method = to;
    Simulation second(relaxed, b, 21);
    const RunResult r2 = second.relax();
    ASSERT_EQ(r2.status, RunStatus::Converged) << r2.message;
    const Observables &o1 = r1.final, &o2 = r2.final;
    const std::string tag = std::string(relaxationName(from)) + "->" + relaxationName(to);
    report(tag + ".steps", static_cast<double>(r2.steps));
    report(tag + ".dPhiRel", o2.packingFraction / o1.packingFraction - 1);
    const double e1 = o1.energy.elastic() / static_cast<double>(o1.contacts + o1.wallContacts);
    const double e2 = o2.energy.elastic() / static_cast<double>(o2.contacts + o2.wallContacts);
    report(tag + ".dMeanERel", e2 / e1 - 1);
    EXPECT_NEAR(o2.packingFraction / o1.packingFraction, 1.0, 1e-4) << tag;
    EXPECT_NEAR(static_cast<double>(o2.contacts) / static_cast<double>(o1.contacts), 1.0, 0.01) << tag;
    EXPECT_NEAR(e2 / e1, 1.0, 0.01) << tag;
    const auto snap2 = second.snapshot();
    double maxMove = 0;
    for (std::size_t i = 0; i < snap->positions.size(); ++i)
      maxMove = std::max(maxMove, norm(snap2->positions[i] - snap->positions[i]));
    report(tag + ".maxMove", maxMove);
    EXPECT_LT(maxMove, 1e-3) << tag;
  }
}

}  // namespace
}  // namespace elaston
