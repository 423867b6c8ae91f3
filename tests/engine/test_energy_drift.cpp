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
// The measured figures behind each bound, and what a defect would look like: docs/testing.md, "Energy
// drift of the undamped gas".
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
