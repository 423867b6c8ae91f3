// Conservation laws of the undamped dynamics: velocity Verlet's energy error is bounded, O(dt^2) and
// does not drift; pair forces conserve momentum and angular momentum to round-off.
#include <gtest/gtest.h>

#include "elaston/rng.h"
#include "elaston/simulation.h"
#include "engine_test_support.h"
#include "undamped_gas.h"

namespace elaston {
namespace {

using test::EnergyTrace;
using test::randomVelocities;
using test::report;
using test::runUndamped;

// Proves: without damping the total energy error of velocity Verlet is bounded and second order: the
// largest relative error over the same physical time falls by ~4 when dt halves (asserted 3..5.5),
// and stays below (omega0 dt)^2 / 2 = 0.022 at the default dt (omega0 = sqrt(2 kn / m); measured 0.0047 on
// the jittered sample, ratio 4.41).
TEST(Conservation, UndampedEnergyErrorIsSecondOrder) {
  const double f = 0.15;
  const EnergyTrace a = runUndamped(f, 2000, 1);
  const EnergyTrace b = runUndamped(f / 2, 4000, 1);
  report("energy.maxRelErr.dtFactor0.15", a.maxRelErr);
  report("energy.maxRelErr.dtFactor0.075", b.maxRelErr);
  report("energy.ratio", a.maxRelErr / b.maxRelErr);
  EXPECT_GT(a.contactsSeen, 100 * 2000) << "too few contacts for a test of the contact forces";
  const double w0dt =
      std::sqrt(2 * 1e4 / test::sphereMass(0.5)) * 0.15 * std::sqrt(test::sphereMass(0.5) / 1e4);
  EXPECT_LT(a.maxRelErr, 0.5 * w0dt * w0dt);
  EXPECT_GT(a.maxRelErr / b.maxRelErr, 3.0);
  EXPECT_LT(a.maxRelErr / b.maxRelErr, 5.5);
}

// Proves: in open space the pair forces (springs and dashpots, whatever the lanes) are equal and
// opposite and central: total momentum and angular momentum are conserved to round-off (1e-12 of
// sum m|v| and sum m|x||v|) over 1e4 steps of a cluster of colliding spheres expanding into space.
TEST(Conservation, MomentumAndAngularMomentumConservedToRoundOff) {
  for (double gn : {0.0, 16.0})
    for (int lanes : {1, 3}) {
      const Sample s = test::hcpCube(6, 0.8, 3);  // lattice neighbours touch: collisions at once
      SimulationConfig cfg;
      cfg.material.gn = gn;
      cfg.walls.mode = WallMode::None;
      cfg.relaxation.method = Relaxation::Dashpot;
      cfg.integration.lanes = lanes;
      Simulation sim(s, cfg);
      auto v = randomVelocities(s.positions.size(), 0.5, 8);
      for (auto& x : v) x += Vec3{0.3, -0.2, 0.1};  // a net drift, so that P is not ~0
      sim.setVelocities(v);
      const auto m0 = test::momenta(sim.state());
      double maxP = 0, maxL = 0;
      std::int64_t contacts = 0;
      for (int k = 0; k < 100; ++k) {
        const auto r = sim.advance(100);
        ASSERT_EQ(r.status, RunStatus::Running) << r.message;
        contacts += r.final.contacts;
        const auto m = test::momenta(sim.state());
        maxP = std::max(maxP, norm(m.p - m0.p) / m0.pScale);
        maxL = std::max(maxL, norm(m.l - m0.l) / m0.lScale);
      }
      const std::string tag =
          "gn=" + std::to_string(static_cast<int>(gn)) + ".lanes=" + std::to_string(lanes);
      report("momentum.relErr." + tag, maxP);
      report("angularMomentum.relErr." + tag, maxL);
      EXPECT_GT(contacts, 0);
      EXPECT_LT(maxP, 1e-12) << tag;
      EXPECT_LT(maxL, 1e-12) << tag;
    }
}

}  // namespace
}  // namespace elaston
