// Unbinned maximum-likelihood fits: recovery of known parameters, closed forms, units, boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;

namespace {

TEST(MlFit, BoseEinsteinRecoversTheLettersParametersWithin3Sigma) {
  // The letter's beta = 5.13, mu = -0.0056 (beta mu = -0.0287, beta <E> = 0.93): 1e5 energies.
  es::Rng rng(20240611);
  const es::BoseEinsteinEnergy truth(5.13, -0.0056);
  const auto e = es::sampleBoseEinstein(truth, 100000, rng);
  const auto f = es::fitBoseEinsteinMl(e);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_FALSE(f.atBoundary);
  EXPECT_FALSE(f.degenerateToMB);
  EXPECT_NEAR(f.beta, 5.13, 3.0 * f.betaError);
  EXPECT_NEAR(f.mu, -0.0056, 3.0 * f.muError);
  // The errors are those expected for 1e5 energies (~0.4% on beta, ~2.5% on mu), not blown up.
  EXPECT_LT(f.betaError / f.beta, 0.01);
  EXPECT_LT(f.muError / -f.mu, 0.05);
  EXPECT_NEAR(f.covariance(0, 0), f.betaError * f.betaError, 1e-15);
  EXPECT_EQ(f.quality.parameters, 2);
  EXPECT_LT(f.quality.ks, 1.95 / std::sqrt(1e5));
  // The reported ln L is the log-likelihood at the estimate.
  EXPECT_NEAR(f.quality.logLikelihood, es::boseEinsteinLogLikelihood(e, f.beta, f.mu), 1e-8);
  EXPECT_GT(f.quality.logLikelihood, es::boseEinsteinLogLikelihood(e, f.beta * 1.001, f.mu));
  EXPECT_GT(f.quality.logLikelihood, es::boseEinsteinLogLikelihood(e, f.beta, f.mu * 1.01));
}

TEST(MlFit, EnergyUnitsScaleOut) {
  // E -> lambda E must give beta -> beta / lambda, mu -> lambda mu and the same beta mu.
  es::Rng rng(3);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(1.0, -0.3), 20000, rng);
  std::vector<double> scaled(e);
  for (double& v : scaled) v *= 1e-4;
  const auto a = es::fitBoseEinsteinMl(e), b = es::fitBoseEinsteinMl(scaled);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NEAR(b.beta * 1e-4 / a.beta, 1.0, 1e-7);
  EXPECT_NEAR(b.mu / (a.mu * 1e-4), 1.0, 1e-6);
  EXPECT_NEAR(b.betaError * 1e-4 / a.betaError, 1.0, 1e-5);
}

TEST(MlFit, MaxwellBoltzmannClosedForm) {
  es::Rng rng(4);
  const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(2.0), 50000, rng);
  const auto f = es::fitMaxwellBoltzmannMl(e);
  double mean = 0.0;
  for (double v : e) mean += v;
  mean /= static_cast<double>(e.size());
  EXPECT_DOUBLE_EQ(f.beta, 1.5 / mean);
  EXPECT_NEAR(f.betaError, f.beta / std::sqrt(1.5 * 50000.0), 1e-15);
  EXPECT_NEAR(f.beta, 2.0, 3.0 * f.betaError);
  EXPECT_EQ(f.quality.parameters, 1);
  EXPECT_NEAR(f.quality.logLikelihood, es::maxwellBoltzmannLogLikelihood(e, f.beta), 1e-8);
}

TEST(MlFit, GammaRecoversShapeAndRate) {
  es::Rng rng(5);
  for (double shape : {0.5, 0.8, 2.5}) {
    const auto e = es::sampleGamma(es::GammaEnergy(shape, 3.0), 50000, rng);
    const auto f = es::fitGammaMl(e);
    ASSERT_TRUE(f.ok) << f.message;
    EXPECT_NEAR(f.shape, shape, 3.0 * f.shapeError) << shape;
    EXPECT_NEAR(f.rate, 3.0, 3.0 * f.rateError) << shape;
    EXPECT_GT(f.covariance(0, 1), 0.0);  // shape and rate are positively correlated at fixed mean
    EXPECT_NEAR(f.quality.logLikelihood, es::gammaLogLikelihood(e, f.shape, f.rate), 1e-8);
    // The ML equation ln k - psi(k) = ln<E> - <ln E> holds at the estimate: no better shape nearby.
    EXPECT_GT(f.quality.logLikelihood, es::gammaLogLikelihood(e, f.shape * 1.01, f.rate * 1.01));
    EXPECT_GT(f.quality.logLikelihood, es::gammaLogLikelihood(e, f.shape * 0.99, f.rate * 0.99));
  }
}

TEST(MlFit, MuAtZeroIsTheNormalBoundaryCase) {
  // Energies drawn exactly at mu = 0 (z = 1): the fit converges at the bound, flags it, gives a one-sided
  // limit instead of a symmetric error, and still reports beta with an error.
  es::Rng rng(6);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, 0.0), 100000, rng);
  const auto f = es::fitBoseEinsteinMl(e);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_TRUE(f.atBoundary) << f.message;
  EXPECT_FALSE(f.degenerateToMB);
  EXPECT_LE(f.mu, 0.0);
  EXPECT_GT(f.mu, -1e-6);
  EXPECT_TRUE(std::isnan(f.muError));
  EXPECT_LT(f.lrAgainstMuZero, 2.706);
  EXPECT_LT(f.muLowerLimit95, 0.0);
  EXPECT_LE(f.muLowerLimit95, f.mu);
  EXPECT_NEAR(f.beta, 5.13, 3.0 * f.betaError);
  EXPECT_NE(f.message.find("bound 0-"), std::string::npos) << f.message;
  // The limit is where 2 dlnL = 2.706 along the profile: at mu = limit, no beta reaches ln L_max - 1.353.
  double best = -HUGE_VAL;
  for (double db = -0.02; db <= 0.02; db += 0.0005)
    best = std::max(best, es::boseEinsteinLogLikelihood(e, f.beta * (1 + db), f.muLowerLimit95));
  EXPECT_NEAR(f.quality.logLikelihood - best, 1.3528, 0.02);
}

TEST(MlFit, MaxwellBoltzmannDataDegenerateIntoTheMbLimit) {
  // Under MB, 2 dlnL(BE, MB) < 2.706 with probability 0.95 per data set, so the flag is required in at least
  // 3 of 4 sets (fails by chance with probability 1.4%); whenever it is set, mu has no symmetric error.
  es::Rng rng(7);
  int atInfinity = 0, degenerate = 0;
  for (int r = 0; r < 4; ++r) {
    const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(2.0), 50000, rng);
    const auto f = es::fitBoseEinsteinMl(e);
    ASSERT_TRUE(f.ok) << f.message;
    EXPECT_NEAR(f.beta, 2.0, 4.0 * f.betaError);
    if (!f.degenerateToMB) continue;
    ++degenerate;
    EXPECT_TRUE(std::isnan(f.muError));
    EXPECT_LE(f.muUpperLimit95, 0.0);
    EXPECT_NE(f.message.find("MB limit"), std::string::npos) << f.message;
    if (std::isinf(f.mu)) {
      ++atInfinity;
      EXPECT_EQ(f.lrAgainstMB, 0.0);
    }
  }
  EXPECT_GE(degenerate, 3);
  // (That about half of MB samples peak exactly at the limit is tested over 300 replicas in test_bootstrap.)
  RecordProperty("maxima_at_the_limit", atInfinity);
}

TEST(MlFit, SmallSamplesStillConvergeAndLargeOnesAreFast) {
  es::Rng rng(8);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 12, rng);
  const auto f = es::fitBoseEinsteinMl(e);
  EXPECT_TRUE(f.ok) << f.message;
  EXPECT_GT(f.beta, 0.0);
  const auto big = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 300000, rng);
  es::MlOptions o;
  o.computeKs = false;
  const auto g = es::fitBoseEinsteinMl(big, o);
  EXPECT_TRUE(g.ok);
  EXPECT_LE(g.iterations, 10);  // the subsample pre-fit leaves only a few full passes
}

TEST(MlFit, NonConvergenceIsFlaggedNotThrown) {
  es::Rng rng(9);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 1000, rng);
  es::MlOptions o;
  o.maxIterations = 1;
  const auto f = es::fitBoseEinsteinMl(e, o);
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.message.find("did not converge"), std::string::npos) << f.message;
  const auto g = es::fitGammaMl(e, o);
  EXPECT_FALSE(g.ok);
}

}  // namespace
