// Long-time energy behaviour of the undamped gas (1e5 steps): labelled "slow" (~10 s in Release).
#include <gtest/gtest.h>

#include "engine_test_support.h"
#include "undamped_gas.h"

namespace elaston {
namespace {

using test::report;

// Proves: over 1e5 steps (~110 time units, ~1e6 collisions) the energy of the undamped gas does not
// drift beyond what the contact law itself explains, and that residue vanishes fast with dt.
//
// For a smooth potential velocity Verlet conserves a shadow energy and shows no drift. The linear
// contact force has a kink at zero overlap, so each collision leaves a small energy error that
// depends on the phase of the onset and release within a step (measured for one head-on collision at
// the default dt: +-0.77% of the collision's energy, mean +2e-5, i.e. a tiny positive bias of third
// order in dt). Over ~1e6 collisions that bias shows as a slow rise: on the ideal lattice +3.5% at
// dtFactor 0.15 and +0.96% at 0.10 over the same physical time (3.6 = 1.5^3.2), on the default
// jittered sample a trend of +3.5% and +0.22%; 0.39% at 0.075 (again 1.33^3.1). A real defect (a contact
// missed by the neighbour list, a wrong force, unbooked wall work) would not vanish like dt^3, so the
// test asserts: (1) the trend over the run, from a least-squares fit, shrinks at least like
// dt^2.5 between dtFactor 0.15 and 0.10, (2) the rise stays below 5% at the default dt and below 1.5%
// at dtFactor 0.10, (3) the run never blows up (checked inside runUndamped).
TEST(EnergyDrift, UndampedDriftOver1e5StepsIsOnlyTheThirdOrderContactBias) {
  const auto a = test::runUndamped(0.15, 100000, 100);
  const auto b = test::runUndamped(0.10, 150000, 150);
  ASSERT_NEAR(a.t.back(), b.t.back(), 1e-6 * a.t.back());
  auto trendOf = [](const test::EnergyTrace& tr) {
    return test::slope(tr.t, tr.e) * (tr.t.back() - tr.t.front()) / tr.e0;
  };
  const double ta = trendOf(a), tb = trendOf(b);
  const double endA = (a.e.back() - a.e0) / a.e0, endB = (b.e.back() - b.e0) / b.e0;
  report("drift.dtFactor0.15.trend", ta);
  report("drift.dtFactor0.15.end", endA);
  report("drift.dtFactor0.15.maxRelErr", a.maxRelErr);
  report("drift.dtFactor0.10.trend", tb);
  report("drift.dtFactor0.10.end", endB);
  report("drift.dtFactor0.10.maxRelErr", b.maxRelErr);
  report("drift.order", std::log(std::abs(ta / tb)) / std::log(1.5));
  EXPECT_GT(std::abs(ta / tb), std::pow(1.5, 2.5));
  EXPECT_LT(std::abs(endA), 0.05);
  EXPECT_LT(a.maxRelErr, 0.05);
  EXPECT_LT(std::abs(endB), 0.015);
  EXPECT_LT(b.maxRelErr, 0.015);
}

}  // namespace
}  // namespace elaston
