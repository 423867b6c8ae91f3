// Model choice by AICc/BIC between BE, MB and the free-shape gamma law: on BE data AICc prefers BE; on MB
// data it prefers MB, or the BE fit runs to mu -> -infinity and says so; on gamma data it prefers gamma.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;

namespace {

const es::ModelScore& score(const es::ModelComparison& c, es::ModelKind m) {
  for (const auto& s : c.scores)
    if (s.model == m) return s;
  throw std::logic_error("missing score");
}

TEST(ModelComparison, BoseEinsteinDataPreferBoseEinstein) {
  es::Rng rng(41);
  // The letter's point and one near the bound, both as in real packings.
  for (double betaMu : {-0.0287, -0.5, -0.003}) {
    const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy::fromFugacityLog(5.13, -betaMu), 50000, rng);
    const auto c = es::compareModels(e);
    EXPECT_EQ(c.bestByAicc, es::ModelKind::BoseEinstein) << betaMu << ": " << c.summary;
    EXPECT_EQ(c.bestByBic, es::ModelKind::BoseEinstein) << betaMu;
    EXPECT_GT(score(c, es::ModelKind::Gamma).deltaAicc, 10.0) << betaMu;
    EXPECT_FALSE(c.beDegenerateToMB);
  }
}

TEST(ModelComparison, ParameterCountsAndWeightsAreHonest) {
  es::Rng rng(42);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, 0.0), 20000, rng);  // mu at the bound
  const auto c = es::compareModels(e);
  ASSERT_EQ(c.scores.size(), 3u);
  EXPECT_TRUE(c.beAtBoundary);
  // k stays 2 for BE although mu sits at its bound, and the note says why.
  EXPECT_EQ(score(c, es::ModelKind::BoseEinstein).parameters, 2);
  EXPECT_EQ(score(c, es::ModelKind::MaxwellBoltzmann).parameters, 1);
  EXPECT_EQ(score(c, es::ModelKind::Gamma).parameters, 2);
  EXPECT_NE(score(c, es::ModelKind::BoseEinstein).note.find("still counted"), std::string::npos);
  double wsum = 0.0;
  for (const auto& s : c.scores) {
    wsum += s.akaikeWeight;
    // AICc = -2 lnL + 2k + 2k(k+1)/(n-k-1)
    const double k = s.parameters, n = 20000;
    EXPECT_NEAR(s.aicc, -2 * s.logLikelihood + 2 * k + 2 * k * (k + 1) / (n - k - 1), 1e-6);
    EXPECT_NEAR(s.bic, -2 * s.logLikelihood + k * std::log(n), 1e-6);
  }
  EXPECT_NEAR(wsum, 1.0, 1e-12);
  EXPECT_EQ(c.bestByAicc, es::ModelKind::BoseEinstein);
}

// "MB preferred, or the BE fit runs to mu -> -inf and says so." Under MB, 2 dlnL(BE, MB) follows a 50:50
// mixture of chi2_0 and chi2_1, so the BE fit escapes both conditions (2 dlnL > 2.706) in 5% of samples.
bool mbOrDegenerate(const es::ModelComparison& c) {
  const double aiccBe = score(c, es::ModelKind::BoseEinstein).aicc;
  const double aiccMb = score(c, es::ModelKind::MaxwellBoltzmann).aicc;
  return aiccMb < aiccBe || c.beDegenerateToMB;
}

TEST(ModelComparison, MaxwellBoltzmannDataPreferMbOrDegenerateBe) {
  es::Rng rng(43);
  const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(2.0), 100000, rng);
  const auto c = es::compareModels(e);
  EXPECT_TRUE(mbOrDegenerate(c)) << c.summary;
  if (c.beDegenerateToMB) {
    EXPECT_NE(c.summary.find("mu -> -inf"), std::string::npos) << c.summary;
    EXPECT_TRUE(std::isnan(c.boseEinstein.muError));
  }
  // If gamma wins instead of MB it can only be by fitting shape ~ 3/2, the MB special case.
  if (c.bestByAicc == es::ModelKind::Gamma) {
    EXPECT_NEAR(c.gamma.shape, 1.5, 3.5 * c.gamma.shapeError);
  }
  EXPECT_NE(c.bestByAicc, es::ModelKind::BoseEinstein);
}

TEST(ModelComparison, MaxwellBoltzmannDataRateOfFalseBePreference) {
  // Over 60 MB samples the condition fails at the expected ~5% rate, not more (binomial: mean 3, sd 1.7);
  // gamma beats MB when 2 dlnL > 2 + small-n terms, i.e. ~16% (mean 9.5, sd 2.8).
  es::Rng rng(44);
  int fails = 0, gammaWins = 0;
  for (int r = 0; r < 60; ++r) {
    const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(2.0), 5000, rng);
    es::MlOptions o;
    o.computeKs = false;
    o.computeLimits = false;
    const auto c = es::compareModels(e, o);
    fails += mbOrDegenerate(c) ? 0 : 1;
    gammaWins += c.bestByAicc == es::ModelKind::Gamma ? 1 : 0;
  }
  EXPECT_LE(fails, 9);
  EXPECT_LE(gammaWins, 19);
}

TEST(ModelComparison, GammaDataPreferGamma) {
  es::Rng rng(45);
  for (double shape : {0.6, 1.0, 2.5}) {
    const auto e = es::sampleGamma(es::GammaEnergy(shape, 4.0), 50000, rng);
    const auto c = es::compareModels(e);
    EXPECT_EQ(c.bestByAicc, es::ModelKind::Gamma) << shape << ": " << c.summary;
    EXPECT_EQ(c.bestByBic, es::ModelKind::Gamma) << shape;
    EXPECT_GT(score(c, es::ModelKind::BoseEinstein).deltaAicc, 10.0) << shape;
  }
}

}  // namespace
