// Parametric bootstraps: honest goodness-of-fit and BE-vs-MB p-values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;

namespace {

TEST(Bootstrap, GoodnessOfFitAcceptsTheTrueModelAndRejectsAWrongOne) {
  es::Rng rng(51);
  const auto be = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 2000, rng);
  const auto t = es::bootstrapGoodnessOfFit(be, es::ModelKind::BoseEinstein, {200, 1});
  ASSERT_TRUE(t.ok) << t.message;
  EXPECT_EQ(t.replicas + t.failedReplicas, 200u);
  EXPECT_GT(t.pValue, 0.01);
  // Gamma data (shape 2.5, E^1.5 near 0) are not BE: the bootstrap p-value is at its floor.
  const auto g = es::sampleGamma(es::GammaEnergy(2.5, 3.0), 2000, rng);
  const auto w = es::bootstrapGoodnessOfFit(g, es::ModelKind::BoseEinstein, {200, 2});
  ASSERT_TRUE(w.ok);
  EXPECT_LT(w.pValue, 0.01);
  // BE data are not MB.
  const auto m = es::bootstrapGoodnessOfFit(be, es::ModelKind::MaxwellBoltzmann, {100, 3});
  EXPECT_LT(m.pValue, 0.02);
}

TEST(Bootstrap, GoodnessOfFitPValuesAreUniformUnderTheNull) {
  // The point of the bootstrap: with fitted parameters the classical Kolmogorov p-values are too large,
  // the bootstrap ones are calibrated. 40 MB data sets, 99 replicas each: mean p ~ 0.5 (+-0.14 at 3 sd).
  es::Rng rng(52);
  double meanP = 0.0;
  int below10 = 0;
  for (int r = 0; r < 40; ++r) {
    const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(1.0), 500, rng);
    const auto t = es::bootstrapGoodnessOfFit(e, es::ModelKind::MaxwellBoltzmann,
                                              {99, static_cast<std::uint64_t>(100 + r)});
    ASSERT_TRUE(t.ok);
    meanP += t.pValue / 40.0;
    below10 += t.pValue < 0.1 ? 1 : 0;
  }
  EXPECT_NEAR(meanP, 0.5, 0.14);
  EXPECT_LE(below10, 10);  // expected 4
}

TEST(Bootstrap, LikelihoodRatioSeesBeAgainstMbAndIsCalibratedUnderMb) {
  es::Rng rng(53);
  const auto be = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 2000, rng);
  const auto t = es::bootstrapBeVsMb(be, {200, 5});
  ASSERT_TRUE(t.ok) << t.message;
  EXPECT_GT(t.statistic, 100.0);
  EXPECT_NEAR(t.pValue, 1.0 / 201.0, 1e-12);  // no MB replica comes close
  // Under MB the statistic is 0 (maximum at the MB limit itself) about half the time (Chernoff).
  const auto mb = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(2.0), 2000, rng);
  const auto u = es::bootstrapBeVsMb(mb, {300, 6});
  ASSERT_TRUE(u.ok);
  int zeros = 0;
  for (double v : u.replicaStatistics) zeros += v < 1e-9 ? 1 : 0;
  EXPECT_NEAR(zeros / static_cast<double>(u.replicas), 0.5, 0.1);
  EXPECT_GT(u.pValue, 0.01);
  EXPECT_GE(u.asymptoticPValue, 0.0);
  EXPECT_LE(u.asymptoticPValue, 1.0);
}

TEST(Bootstrap, ReproducibleFromTheSeedAndValidated) {
  es::Rng rng(54);
  const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(1.0), 300, rng);
  const auto a = es::bootstrapGoodnessOfFit(e, es::ModelKind::Gamma, {50, 9});
  const auto b = es::bootstrapGoodnessOfFit(e, es::ModelKind::Gamma, {50, 9});
  EXPECT_EQ(a.ksReplicas, b.ksReplicas);
  EXPECT_EQ(a.pValue, b.pValue);
  EXPECT_THROW(es::bootstrapGoodnessOfFit(e, es::ModelKind::Gamma, {0, 9}), es::InvalidInput);
  EXPECT_THROW(es::bootstrapBeVsMb(std::vector<double>{1.0, 2.0}, {10, 1}), es::InvalidInput);  // too few
}

}  // namespace
