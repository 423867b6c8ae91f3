// Friction (mu > 0): rotations and tangential springs under Coulomb's limit; and a frictionless run
// pays for none of it.
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::report;

// Proves: with mu = 0.5 a sample relaxes under pressure to static equilibrium, with
//   - the Love-Weber stress (normal and tangential contact forces) at the pressure within 1%;
//   - a coordination that is sane for a frictional packing (3 .. 6.5), a stable packing (20000 more
//     steps leave it in place) that is looser than the frictionless run's;
//   - the rotation and history arrays allocated and used: spheres turned during the run, contacts carry
//     tangential springs, every tangential force within Coulomb's cone |Ft| <= mu Fn;
//   - friction booked as dissipation (> 0) and the energy books closed within 2%.
TEST(Friction, FrictionalSampleRelaxesWithSaneContactsAndCoulombLimit) {
  const Sample s = test::hcpCube(6, 0.8, 12);
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  cfg.material.mu = 0.5;
  Simulation sim(s, cfg);
  const auto N = static_cast<std::size_t>(sim.sphereCount());
  ASSERT_TRUE(sim.frictional());
  EXPECT_EQ(sim.state().omega.size(), N);
  EXPECT_EQ(sim.state().torque.size(), N);
  EXPECT_EQ(sim.state().invInertia.size(), N);
  EXPECT_EQ(sim.state().history.size(), sim.state().list.pi.size());
  // Moment of inertia of a solid sphere: 2/5 m r^2.
  EXPECT_NEAR(1.0 / sim.state().invInertia[0], 0.4 * test::sphereMass(0.5) * 0.25, 1e-15);

  double maxOmega = 0;
  const RunResult r = sim.relax([&](const Observables&) {
    for (const Vec3& w : sim.state().omega) maxOmega = std::max(maxOmega, norm(w));
    return true;
  });
  const Observables& o = r.final;
  report("friction.steps", static_cast<double>(r.steps));
  report("friction.coordination", o.coordination);
  report("friction.rattlers", static_cast<double>(o.rattlers));
  report("friction.packingFraction", o.packingFraction);
  report("friction.maxOmegaDuringRun", maxOmega);
  report("friction.relativeImbalance", o.energy.relativeImbalance());
  report("friction.dissipatedByFriction", o.energy.friction);
  report("friction.elasticTangentialOverNormal", o.energy.elasticTangential / o.energy.elasticNormal);
  ASSERT_TRUE(test::observablesSane(o));
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_NEAR(o.meanStress, 2.0, 0.02);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(o.stress[a][a], 2.0, 0.02);
  for (int w = 0; w < 6; ++w) EXPECT_NEAR(o.wallStress[w], 2.0, 0.02);
  EXPECT_GT(o.coordination, 3.0);
  EXPECT_LT(o.coordination, 6.5);
  EXPECT_GT(maxOmega, 0);
  EXPECT_EQ(sim.state().history.size(), sim.state().list.pi.size());
  EXPECT_GT(o.energy.friction, 0);
  EXPECT_GE(o.energy.elasticTangential, 0);
  // FIRE runs at up to 3 dt0, so its books close to about 1% (docs/engine.md); friction adds its own
  // O(dt) sliding steps: 2% here.
  EXPECT_LT(std::abs(o.energy.relativeImbalance()), 0.02);

  std::int64_t withTangential = 0, sphereContacts = 0;
  double maxConeRatio = 0, maxConeExcess = -INFINITY;
  for (const Elaston& e : sim.elastons()) {
    if (e.b < 0) {
      EXPECT_EQ(e.tangentialForce, 0) << "walls are frictionless";
      continue;
    }
    ++sphereContacts;
    if (e.tangentialForce > 0) ++withTangential;
    if (e.normalForce > 0)
      maxConeRatio = std::max(maxConeRatio, e.tangentialForce / (cfg.material.mu * e.normalForce));
    maxConeExcess =
        std::max(maxConeExcess,
                 (e.tangentialForce - cfg.material.mu * std::max(e.normalForce, 0.0)) / o.meanContactForce);
    // The kernel caps |Ft| at mu Fn with Fn's dashpot share taken at the half-step velocity; the
    // elaston re-evaluates Fn with the full-step velocity. At rest the two differ by ~gn h |dv|, far
    // below 1e-4 of the mean contact force: beyond that, a contact is outside the cone.
    EXPECT_LE(e.tangentialForce, cfg.material.mu * std::max(e.normalForce, 0.0) + 1e-4 * o.meanContactForce)
        << "contact " << e.a << "-" << e.b << " outside the Coulomb cone";
  }
  report("friction.meanContactForce", o.meanContactForce);
  report("friction.maxConeExcessOverMeanForce", maxConeExcess);
  report("friction.fractionWithTangentialForce",
         static_cast<double>(withTangential) / static_cast<double>(sphereContacts));
  report("friction.maxFtOverMuFn", maxConeRatio);
  EXPECT_GT(withTangential, sphereContacts / 2);

  // The frictional packing is a stable equilibrium: 20000 more steps leave it where it is.
  const RunResult more = sim.advance(20000);
  report("friction.phiChangeAfterConvergence", more.final.packingFraction - o.packingFraction);
  EXPECT_LT(std::abs(more.final.packingFraction - o.packingFraction), 1e-3);

  // Friction stabilises looser packings: the frictionless run of the same sample ends denser.
  SimulationConfig smooth = cfg;
  smooth.material.mu = 0;
  Simulation sim0(s, smooth);
  const RunResult r0 = sim0.relax();
  ASSERT_EQ(r0.status, RunStatus::Converged) << r0.message;
  report("frictionless.coordination", r0.final.coordination);
  report("frictionless.packingFraction", r0.final.packingFraction);
  EXPECT_LT(o.packingFraction, r0.final.packingFraction);
}

// Proves: a frictionless scene allocates no rotation and no contact history (a scene pays only for what it
// uses), before and after running, rebuilds included.
TEST(Friction, FrictionlessRunAllocatesNoRotationOrHistory) {
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  Simulation sim(test::hcpCube(6, 0.8, 12), cfg);
  auto empty = [&] {
    const State& st = sim.state();
    return st.omega.empty() && st.torque.empty() && st.history.empty() && st.invInertia.empty() &&
           st.ft.empty();
  };
  EXPECT_FALSE(sim.frictional());
  EXPECT_TRUE(empty());
  ASSERT_EQ(sim.advance(3000).status, RunStatus::Running);
  EXPECT_GT(sim.state().list.builds, 1);
  EXPECT_TRUE(empty());
  for (const Elaston& e : sim.elastons()) EXPECT_EQ(e.tangentialForce, 0);
  EXPECT_EQ(sim.observables().energy.elasticTangential, 0);
  EXPECT_EQ(sim.observables().energy.friction, 0);
}

}  // namespace
}  // namespace elaston
