// Long-time energy behaviour of the undamped gas (1e5 steps): labelled "slow" (~13 s in Release).
#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_support.h"
#include "undamped_gas.h"

namespace elaston {
namespace {

using test::report;

// Proves: over 1e5 steps (~110 time units) the energy of the undamped gas does not drift beyond what
// the integration error of the contact law explains: a small rise at the default dt that shrinks steeply
// with dt, and a fluctuation that is second order in dt, as velocity Verlet's error is.
//
// For a smooth potential velocity Verlet conserves a shadow energy and shows no drift. The linear
// contact force has a kink at zero overlap, so each collision leaves an energy error that depends on the
// phase of the onset and release within a step (one head-on collision at the default dt: up to +-0.77%
// of the collision's energy). Measured on this sample (its velocities drawn with seed 77, and for the
// spread with the 12 seeds 77..88), the energy E(t) is then a random walk plus a rise:
//  - the walk: the rms change of E over one sampling interval (0.108 time units, trend removed) scales
//    as dt^2, order 2.14 between dtFactor 0.15 and 0.10 (2.05..2.24 over 4 seeds; 1.66..2.24 between
//    neighbouring pairs of 0.05, 0.075, 0.10, 0.15, 0.20);
//  - the rise (least-squares trend over the run): +3.52% at 0.15 (12 seeds: +1.7..+4.3%, mean 3.15%),
//    +0.22% at 0.10 (end value +0.05%; 12 seeds: -0.11..+0.91%, mean 0.32%), 12-seed mean 0.23% at 0.075,
//    4-seed means 0.06% at 0.05 and 8.9% at 0.20. It is not third order: a power law through the
//    seed means from 0.05 to 0.20 has order 4.0 +- 0.5, and between 0.15 and 0.10 it is 5.7 (seed 77
//    alone: 6.8). Below 0.10 a single run's rise is within the walk's noise of zero, so the order cannot
//    be pinned down from one pair of runs. (Nor is it the isolated collision's mean error, which
//    vanishes where the contact time is a whole number of steps, 1e-6 at dtFactor 0.17 against 6e-5 at
//    0.165, while the gas's rise does not: 5.1% and 5.5%, 3 seeds. At this density a sphere meets several
//    others at once.)
// A real defect (a contact missed by the neighbour list, a wrong force, unbooked work) shows as a rise
// or as jumps that do not shrink like this. The test asserts: (1) the walk's order between dtFactor
// 0.15 and 0.10 lies in [1.7, 2.6] (an error of first order, or jumps at the large step, leave it);
// (2) the rise at the default dt lies in [+1%, +5%] (the 12 seeds: +1.7..+4.3%, largest error 4.5%; a
// defect adding ~1.5% of energy over the run at the large step, or removing ~2.5%, fails); (3) the rise
// shrinks at least like dt^2.5 from 0.15 to 0.10 (12 of 12 seeds, the closest at 1.5^2.7) and stays
// below 1.5% at 0.10; (4) the run never blows up (checked inside runUndamped) and its largest error stays
// below 5% at the default dt.
TEST(EnergyDrift, UndampedDriftOver1e5StepsShrinksSteeplyWithDtAndItsNoiseIsSecondOrder) {
  const auto a = test::runUndamped(0.15, 100000, 100);
  const auto b = test::runUndamped(0.10, 150000, 150);
  ASSERT_NEAR(a.t.back(), b.t.back(), 1e-6 * a.t.back());
  ASSERT_NEAR(a.t[1] - a.t[0], b.t[1] - b.t[0], 1e-9);  // the same sampling interval in time
  auto trendOf = [](const test::EnergyTrace& tr) {
    return test::slope(tr.t, tr.e) * (tr.t.back() - tr.t.front()) / tr.e0;
  };
  // rms change of E over one sampling interval, the mean change (the trend) removed, relative to E0.
  auto noiseOf = [](const test::EnergyTrace& tr) {
    const std::size_t n = tr.e.size() - 1;
    const double mean = (tr.e.back() - tr.e.front()) / static_cast<double>(n);
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += (tr.e[i + 1] - tr.e[i] - mean) * (tr.e[i + 1] - tr.e[i] - mean);
    return std::sqrt(s / static_cast<double>(n)) / tr.e0;
  };
  const double ta = trendOf(a), tb = trendOf(b);
  const double endA = (a.e.back() - a.e0) / a.e0, endB = (b.e.back() - b.e0) / b.e0;
  const double noiseOrder = std::log(noiseOf(a) / noiseOf(b)) / std::log(1.5);
  report("drift.dtFactor0.15.trend", ta);
  report("drift.dtFactor0.15.end", endA);
  report("drift.dtFactor0.15.maxRelErr", a.maxRelErr);
  report("drift.dtFactor0.15.noise", noiseOf(a));
  report("drift.dtFactor0.10.trend", tb);
  report("drift.dtFactor0.10.end", endB);
  report("drift.dtFactor0.10.maxRelErr", b.maxRelErr);
  report("drift.dtFactor0.10.noise", noiseOf(b));
  report("drift.trendOrder", std::log(std::abs(ta / tb)) / std::log(1.5));
  report("drift.noiseOrder", noiseOrder);
  EXPECT_GT(noiseOrder, 1.7);
  EXPECT_LT(noiseOrder, 2.6);
  EXPECT_GT(ta, 0.01);
  EXPECT_LT(ta, 0.05);
  EXPECT_GT(std::abs(ta / tb), std::pow(1.5, 2.5));
  EXPECT_LT(std::abs(endA), 0.05);
  EXPECT_LT(a.maxRelErr, 0.05);
  EXPECT_LT(std::abs(endB), 0.015);
  EXPECT_LT(b.maxRelErr, 0.015);
}

}  // namespace
}  // namespace elaston
