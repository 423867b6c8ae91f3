// Statistical recovery over repeats: 1e5 energies drawn from BE with known (beta, mu), fixed
// seed, fitted 100 times. Over the repeats the spread of the estimates must agree with the reported sigma
// within 20% and the mean must sit within 3 standard errors of the truth; the same for the histogram
// least-squares fit with its own (chi2/dof-scaled) errors.
//
// Parameters: beta mu from -2 to -0.05 (beta <E> from 1.47 to 0.98) plus the letter's point
// (-0.0287, beta <E> = 0.93) and one near the bound (-0.003, beta <E> = 0.82), as in real packings.
// The exact bound mu = 0 is covered by test_ml_fit (MuAtZeroIsTheNormalBoundaryCase). Note: 100 repeats
// estimate a standard deviation to ~7%, so 20% is a ~3-sigma band.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "test_support.h"

namespace es = elaston::stats;
using es::testing::mean;
using es::testing::stddev;

namespace {

constexpr int kRepeats = 100;
constexpr std::size_t kN = 100000;

struct Case {
  double beta, betaMu;
};

struct Collected {
  std::vector<double> beta, mu, betaErr, muErr;
  int failed = 0, flagged = 0;
};

void expectCalibrated(const Collected& c, double beta, double mu, const char* what) {
  ASSERT_EQ(c.failed, 0) << what;
  ASSERT_EQ(c.flagged, 0) << what << ": a boundary flag on a clearly interior truth";
  const double sb = mean(c.betaErr), sm = mean(c.muErr);
  EXPECT_NEAR(stddev(c.beta) / sb, 1.0, 0.2) << what << " beta";
  EXPECT_NEAR(stddev(c.mu) / sm, 1.0, 0.2) << what << " mu";
  EXPECT_NEAR(mean(c.beta), beta, 3.0 * sb / std::sqrt(kRepeats)) << what << " beta bias";
  EXPECT_NEAR(mean(c.mu), mu, 3.0 * sm / std::sqrt(kRepeats)) << what << " mu bias";
  // Each single fit within 3 sigma of the truth (~1% of fits may not be, by chance, for each parameter).
  int outside = 0;
  for (std::size_t i = 0; i < c.beta.size(); ++i)
    outside +=
        (std::fabs(c.beta[i] - beta) > 3 * c.betaErr[i] || std::fabs(c.mu[i] - mu) > 3 * c.muErr[i]) ? 1 : 0;
  EXPECT_LE(outside, 5) << what;
}

class MaximumLikelihoodRecovery : public ::testing::TestWithParam<Case> {};

TEST_P(MaximumLikelihoodRecovery, SpreadMatchesReportedSigma) {
  const Case k = GetParam();
  const auto law = es::BoseEinsteinEnergy::fromFugacityLog(k.beta, -k.betaMu);
  es::Rng rng(20240611);
  es::MlOptions o;
  o.computeKs = false;
  Collected c;
  for (int r = 0; r < kRepeats; ++r) {
    const auto e = es::sampleBoseEinstein(law, kN, rng);
    const auto f = es::fitBoseEinsteinMl(e, o);
    if (!f.ok) {
      ++c.failed;
      continue;
    }
    if (f.atBoundary || f.degenerateToMB) {
      ++c.flagged;
      continue;
    }
    c.beta.push_back(f.beta);
    c.mu.push_back(f.mu);
    c.betaErr.push_back(f.betaError);
    c.muErr.push_back(f.muError);
  }
  expectCalibrated(c, k.beta, law.mu(), "ML");
}

INSTANTIATE_TEST_SUITE_P(RepresentativePackings, MaximumLikelihoodRecovery,
                         ::testing::Values(Case{5.13, -0.05}, Case{1.0, -0.5}, Case{2.0, -2.0},
                                           Case{5.13, -0.0287}, Case{5.13, -0.003}));

class HistogramLeastSquaresRecovery : public ::testing::TestWithParam<Case> {};

TEST_P(HistogramLeastSquaresRecovery, SpreadMatchesReportedSigma) {
  const Case k = GetParam();
  const auto law = es::BoseEinsteinEnergy::fromFugacityLog(k.beta, -k.betaMu);
  es::Rng rng(20240612);
  Collected c;
  for (int r = 0; r < kRepeats; ++r) {
    const auto e = es::sampleBoseEinstein(law, kN, rng);
    const auto f = es::fitHistogram(es::Histogram::fromData(e), es::ModelKind::BoseEinstein);
    if (!f.ok) {
      ++c.failed;
      continue;
    }
    if (f.muAtBound || f.degenerateToMB) {
      ++c.flagged;
      continue;
    }
    c.beta.push_back(f.beta);
    c.mu.push_back(f.mu);
    c.betaErr.push_back(f.betaError);
    c.muErr.push_back(f.muError);
  }
  expectCalibrated(c, k.beta, law.mu(), "NLLS");
}

INSTANTIATE_TEST_SUITE_P(RepresentativePackings, HistogramLeastSquaresRecovery,
                         ::testing::Values(Case{5.13, -0.05}, Case{1.0, -0.5}, Case{5.13, -0.003}));

// The letter fitted the FORCE histogram: the same calibration through the force law (Kn = 1e4).
TEST(HistogramLeastSquaresRecoveryForces, LettersPointThroughTheForceLaw) {
  const double kn = 1e4;
  const es::BoseEinsteinEnergy law(5.13, -0.0056);
  es::Rng rng(20240613);
  es::HistogramFitOptions o;
  o.variable = es::FitVariable::Force;
  o.kn = kn;
  Collected c;
  for (int r = 0; r < kRepeats; ++r) {
    const auto f = es::fitHistogram(
        es::Histogram::fromData(es::forcesFromEnergies(es::sampleBoseEinstein(law, kN, rng), kn)),
        es::ModelKind::BoseEinstein, o);
    if (!f.ok) {
      ++c.failed;
      continue;
    }
    c.beta.push_back(f.beta);
    c.mu.push_back(f.mu);
    c.betaErr.push_back(f.betaError);
    c.muErr.push_back(f.muError);
  }
  expectCalibrated(c, 5.13, -0.0056, "NLLS forces");
}

}  // namespace
