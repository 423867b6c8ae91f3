// Parametric bootstraps: honest goodness-of-fit and BE-vs-MB p-values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// Kolmogorov distance of p-values from the uniform law, taken at the p-values themselves: a bootstrap
// p-value lives on the grid k / (valid replicas + 1) with P(p <= k / (B + 1)) = k / (B + 1) under the
// null, so between grid points the empirical CDF is flat by construction; compared at the points, the
// continuous Kolmogorov critical values are conservative for it.
double ksDistanceFromUniform(std::vector<double> p) {
  std::sort(p.begin(), p.end());
  const double M = static_cast<double>(p.size());
  double d = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t j = i;
    while (j + 1 < p.size() && p[j + 1] == p[i]) ++j;  // F_M(p_i) counts the ties
    d = std::max(d, std::abs(static_cast<double>(j + 1) / M - p[i]));
    i = j;
  }
  return d;
}

// The classical Kolmogorov p-value of a distance d from n values (Stephens' finite-n form of
// Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2)): right for a law fixed in advance, too large for
// one fitted to the same data.
double classicalKolmogorovPValue(double d, std::size_t n) {
  const double sn = std::sqrt(static_cast<double>(n));
  const double lambda = (sn + 0.12 + 0.11 / sn) * d;
  double q = 0;
  for (int k = 1; k <= 100; ++k) q += 2 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::clamp(q, 0.0, 1.0);
}

TEST(Bootstrap, GoodnessOfFitPValuesOfBoseEinsteinAreUniformUnderTheNull) {
  // BE data sets (the letter's beta = 5.13 and mu = -0.0056, so both parameters are fitted away from
  // their bounds) tested against BE: the p-values must be uniform. Kolmogorov-Smirnov test of uniformity
  // at significance 1%: with M = 100 data sets (500 energies, 49 replicas each) the critical distance is
  // 1.628 / sqrt(100) = 0.163 (the 1% point of the Kolmogorov distribution, sqrt(M) D > 1.628).
  // Uncalibrated p-values (the classical Kolmogorov ones with fitted parameters) pile up near 1, far
  // beyond that (checked below on the same data sets: the test has the power to see the difference).
  es::Rng rng(57);
  const int M = 100;
  std::vector<double> p, classical;
  int failed = 0;
  for (int r = 0; r < M; ++r) {
    const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 500, rng);
    const auto t =
        es::bootstrapGoodnessOfFit(e, es::ModelKind::BoseEinstein, {49, static_cast<std::uint64_t>(700 + r)});
    ASSERT_TRUE(t.ok) << t.message;
    failed += static_cast<int>(t.failedReplicas);
    p.push_back(t.pValue);
    // The classical (asymptotic) Kolmogorov p-value of the same observed distance, for contrast.
    classical.push_back(classicalKolmogorovPValue(t.ksObserved, e.size()));
  }
  const double d = ksDistanceFromUniform(p), dClassical = ksDistanceFromUniform(classical);
  const double critical = 1.628 / std::sqrt(static_cast<double>(M));
  std::printf(
      "[ measure  ] BE bootstrap p-values: KS distance %.3f (1%% critical %.3f), classical %.3f, "
      "failed replica fits %d\n",
      d, critical, dClassical, failed);
  EXPECT_LT(d, critical) << "bootstrap p-values under the null are not uniform";
  EXPECT_GT(dClassical, critical) << "the classical p-values should be visibly uncalibrated";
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
