// Tail exponent of the normalised force distribution, P(f) ~ f^gamma exp(-c f^alpha) for f > f0.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "elaston/stats/tail_fit.h"
#include "test_support.h"

namespace es = elaston::stats;

namespace {

// Forces whose tail above f0 <F> is the model itself, and whose mean is exactly 1: a bulk of values
// below f0 is added so that <F> = 1 and f = F. The bulk does not enter the tail fit.
std::vector<double> forcesWithTail(double c, double alpha, double f0, double gamma, std::size_t nTail,
                                   es::Rng& rng) {
  std::vector<double> f = es::sampleStretchedExponentialTail(c, alpha, f0, gamma, nTail, rng);
  double tailSum = 0.0;
  for (double v : f) tailSum += v;
  // Bulk at one value b < f0 chosen so that the overall mean is 1: (tailSum + m b) / (nTail + m) = 1.
  const std::size_t m = 4 * nTail;
  const double b = (static_cast<double>(nTail + m) - tailSum) / static_cast<double>(m);
  EXPECT_GT(b, 0.0);
  EXPECT_LT(b, f0);
  f.insert(f.end(), m, b);
  return f;
}

TEST(TailFit, RecoversAKnownStretchedExponent) {
  es::Rng rng(61);
  const auto f = forcesWithTail(1.3, 1.7, 1.2, 0.0, 5000, rng);
  es::TailFitOptions o;
  o.threshold = 1.2;
  const auto t = es::fitForceTail(f, o);
  ASSERT_TRUE(t.ok) << t.message;
  EXPECT_NEAR(t.meanForce, 1.0, 1e-12);
  EXPECT_EQ(t.nTail, 5000u);
  EXPECT_NEAR(t.alpha, 1.7, 3.0 * t.alphaError);
  EXPECT_NEAR(t.c, 1.3, 3.0 * t.cError);
  EXPECT_LT(t.alphaError, 0.2);
  EXPECT_LT(t.correlation, -0.5);  // c and alpha trade off strongly: quote both
}

TEST(TailFit, ErrorsAreCalibratedOverRepeats) {
  // 60 repeats: the spread of alpha agrees with the reported error within 25% (60 repeats estimate a
  // standard deviation to ~9%).
  es::Rng rng(62);
  std::vector<double> a, s;
  for (int r = 0; r < 60; ++r) {
    const auto f = forcesWithTail(1.0, 1.7, 1.0, 2.0, 3000, rng);
    es::TailFitOptions o;
    o.threshold = 1.0;
    o.prefactorPower = 2.0;
    const auto t = es::fitForceTail(f, o);
    ASSERT_TRUE(t.ok) << t.message;
    a.push_back(t.alpha);
    s.push_back(t.alphaError);
  }
  EXPECT_NEAR(es::testing::stddev(a) / es::testing::mean(s), 1.0, 0.25);
  EXPECT_NEAR(es::testing::mean(a), 1.7, 3.0 * es::testing::mean(s) / std::sqrt(60.0));
}

TEST(TailFit, MaxwellBoltzmannForcesHaveAGaussianTail) {
  // P(F) ~ F^2 exp(-beta F^2 / (2 Kn)) exactly: with the F^2 prefactor, alpha = 2.
  es::Rng rng(63);
  const auto forces =
      es::forcesFromEnergies(es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(5.13), 100000, rng), 1e4);
  es::TailFitOptions o;
  o.prefactorPower = 2.0;
  const auto t = es::fitForceTail(forces, o);
  ASSERT_TRUE(t.ok);
  EXPECT_NEAR(t.alpha, 2.0, 3.0 * t.alphaError);
}

TEST(TailFit, WhatTheBoseEinsteinForceLawGivesAtFiniteThresholds) {
  // Documented in tail_fit.h: with the published form (gamma = 0) a BE force tail gives alpha > 2 (the F^2
  // prefactor is absorbed); with gamma = 2 it gives alpha < 2 at accessible thresholds (the Bose factor
  // steepens the start of the tail). Either way 2 is only the asymptote, so data must be compared with the
  // same estimator applied to the fitted BE law, not with 2.
  es::Rng rng(64);
  const auto forces =
      es::forcesFromEnergies(es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 200000, rng), 1e4);
  es::TailFitOptions pure;
  pure.threshold = 1.0;
  const auto a0 = es::fitForceTail(forces, pure);
  es::TailFitOptions pref = pure;
  pref.prefactorPower = 2.0;
  const auto a2 = es::fitForceTail(forces, pref);
  ASSERT_TRUE(a0.ok && a2.ok);
  EXPECT_GT(a0.alpha, 2.0 + 5.0 * a0.alphaError);
  EXPECT_LT(a2.alpha, 2.0 - 5.0 * a2.alphaError);
}

TEST(TailFit, BadInput) {
  EXPECT_THROW(es::fitForceTail(std::vector<double>{}), es::InvalidInput);
  EXPECT_THROW(es::fitForceTail(std::vector<double>{1.0, -2.0, 3.0}), es::InvalidInput);
  EXPECT_THROW(es::fitForceTail(std::vector<double>{1.0, NAN}), es::InvalidInput);
  EXPECT_THROW(es::fitForceTail(std::vector<double>(100, 0.0)), es::InvalidInput);  // <F> = 0
  EXPECT_THROW(es::fitForceTail(std::vector<double>(100, 1.0)), es::InvalidInput);  // no tail above <F>
  es::TailFitOptions o;
  o.threshold = -1.0;
  EXPECT_THROW(es::fitForceTail(std::vector<double>{1.0, 2.0}, o), es::InvalidInput);
  o.threshold = 1.0;
  o.prefactorPower = -1.5;
  EXPECT_THROW(es::fitForceTail(std::vector<double>{1.0, 2.0}, o), es::InvalidInput);
  try {
    es::Rng rng(65);
    es::fitForceTail(
        es::forcesFromEnergies(es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(1.0), 50, rng), 1.0),
        es::TailFitOptions{4.0, 0.0, 20});
    FAIL();
  } catch (const es::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("a lower threshold or more contacts"), std::string::npos) << e.what();
  }
}

}  // namespace
