// Ensemble analysis: grouping by pressure, spreads, the work W = p (V(p_first) - V(p)), <E> vs 1/beta.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/ensemble.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/polylog.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;

namespace {

// A synthetic ensemble: 4 pressures x 5 samples; beta falls as 1/p at fixed beta mu (so <E> = k / beta
// with k = 1.5 Li_{5/2} / Li_{3/2} exactly); volumes shrink with pressure.
std::vector<es::EnsembleSample> syntheticEnsemble(double betaMu, std::size_t contacts, es::Rng& rng) {
  std::vector<es::EnsembleSample> out;
  const double pressures[] = {5.0, 10.0, 20.0, 40.0};
  for (int rep = 0; rep < 5; ++rep)
    for (double p : pressures) {
      es::EnsembleSample s;
      s.pressure = p;
      s.volume = 1000.0 - 2.0 * p + 0.1 * rep;
      s.sampleId = rep;
      const double beta = 50.0 / p;
      s.energies =
          es::sampleBoseEinstein(es::BoseEinsteinEnergy::fromFugacityLog(beta, -betaMu), contacts, rng);
      out.push_back(std::move(s));
    }
  return out;
}

TEST(Ensemble, GroupsSpreadsWorkAndTheMeanEnergyLine) {
  es::Rng rng(71);
  const auto samples = syntheticEnsemble(-0.0287, 5000, rng);
  es::EnsembleOptions o;
  o.kn = 1e4;
  o.ml.computeKs = false;
  const auto a = es::analyseEnsemble(samples, o);
  ASSERT_EQ(a.pressures.size(), 4u);
  EXPECT_DOUBLE_EQ(a.firstPressure, 5.0);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& pa = a.pressures[k];
    EXPECT_EQ(pa.samples, 5u);
    EXPECT_EQ(pa.perSample.size(), 5u);
    // V(p) = 1000 - 2p + 0.2 (mean of 0.1 rep), so W = p (V(5) - V(p)) = 2 p (p - 5).
    EXPECT_NEAR(pa.work, 2.0 * pa.pressure * (pa.pressure - 5.0), 1e-9);
    EXPECT_DOUBLE_EQ(a.work[k], pa.work);
    const double beta = 50.0 / pa.pressure;
    EXPECT_NEAR(pa.pooled.ml.boseEinstein.beta, beta, 3.0 * pa.pooled.ml.boseEinstein.betaError);
    EXPECT_EQ(pa.beta.n, 5u);
    EXPECT_NEAR(pa.beta.mean, beta, 4.0 * pa.beta.sem);
    // The spread across samples matches the per-sample fit errors (same law in every sample).
    EXPECT_NEAR(pa.beta.std / pa.perSample[0].ml.boseEinstein.betaError, 1.0, 0.8);
    EXPECT_EQ(pa.pooled.contacts, 25000u);
    EXPECT_TRUE(pa.pooled.letterBe.forceFit.ok) << pa.pooled.letterBe.forceFit.message;
    EXPECT_TRUE(pa.pooled.letterBe.energyFit.ok);
  }
  EXPECT_EQ(a.work[0], 0.0);
  // <E> = k / beta with k = 1.5 Li_{5/2}(z) / Li_{3/2}(z): the line through the four pressures.
  const double x = 0.0287;
  const double k = 1.5 * es::polylogNegExp(2.5, x) / es::polylogNegExp(1.5, x);
  const auto& line = a.meanEnergyVsInverseBeta;
  ASSERT_TRUE(line.ok) << line.message;
  EXPECT_EQ(line.n, 4u);
  EXPECT_NEAR(line.slope, k, 4.0 * line.slopeError + 0.01);
  EXPECT_GT(line.rSquared, 0.999);
  ASSERT_TRUE(a.meanEnergyVsInverseBetaSamples.ok);
  EXPECT_EQ(a.meanEnergyVsInverseBetaSamples.n, 20u);
  EXPECT_NEAR(a.meanEnergyVsInverseBetaSamples.slope, k,
              4.0 * a.meanEnergyVsInverseBetaSamples.slopeError + 0.01);
  // The same law at every pressure: <E> beta is k at each one (pooled, and over the samples), and on
  // logarithmic axes <E> is proportional to 1/beta (slope 1) across the decade the pressures span.
  for (const auto& pa : a.pressures) {
    EXPECT_NEAR(pa.pooledEnergyTimesBeta, k, 0.02 * k) << pa.pressure;
    EXPECT_EQ(pa.energyTimesBeta.n, 5u);
    EXPECT_NEAR(pa.energyTimesBeta.mean, k, 4.0 * pa.energyTimesBeta.sem + 0.005) << pa.pressure;
  }
  const auto& logLine = a.logMeanEnergyVsLogInverseBeta;
  ASSERT_TRUE(logLine.ok) << logLine.message;
  EXPECT_EQ(logLine.n, 4u);
  EXPECT_NEAR(logLine.slope, 1.0, 4.0 * logLine.slopeError + 0.01);
  EXPECT_NEAR(std::exp(logLine.intercept), k, 0.03 * k);
}

TEST(Ensemble, SmallSamplesAreFlaggedNotFatalAndZeroEnergiesAreDropped) {
  es::Rng rng(72);
  auto samples = syntheticEnsemble(-0.0287, 2000, rng);
  samples[0].energies.resize(5);       // too few contacts for a fit
  samples[1].energies.push_back(0.0);  // a touching contact with no overlap
  samples[1].energies.push_back(0.0);
  es::EnsembleOptions o;
  o.letterFits = false;
  o.ml.computeKs = false;
  const auto a = es::analyseEnsemble(samples, o);
  const es::SampleAnalysis* s0 = nullptr;
  const es::SampleAnalysis* s1 = nullptr;
  for (const auto& pa : a.pressures)
    for (const auto& s : pa.perSample) {
      if (s.index == 0) s0 = &s;
      if (s.index == 1) s1 = &s;
    }
  ASSERT_TRUE(s0 && s1);
  EXPECT_FALSE(s0->ok);
  EXPECT_NE(s0->message.find("at least 10"), std::string::npos) << s0->message;
  EXPECT_TRUE(s1->ok);
  EXPECT_EQ(s1->droppedZeroEnergies, 2u);
  EXPECT_EQ(a.pressures[0].beta.n, 4u);  // the failed sample is left out of the spread
  EXPECT_TRUE(a.pressures[0].pooled.ok);
}

TEST(Ensemble, StructuralBadInputThrowsNamingTheSample) {
  es::Rng rng(73);
  auto samples = syntheticEnsemble(-0.0287, 100, rng);
  es::EnsembleOptions o;
  o.letterFits = false;
  EXPECT_THROW(es::analyseEnsemble(std::vector<es::EnsembleSample>{}, o), es::InvalidInput);
  auto bad = samples;
  bad[3].energies[7] = -1.0;
  try {
    es::analyseEnsemble(bad, o);
    FAIL();
  } catch (const es::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("samples[3].energies[7] = -1"), std::string::npos) << e.what();
  }
  bad = samples;
  bad[2].volume = NAN;
  EXPECT_THROW(es::analyseEnsemble(bad, o), es::InvalidInput);
  bad = samples;
  bad[2].pressure = 0.0;
  EXPECT_THROW(es::analyseEnsemble(bad, o), es::InvalidInput);
  es::EnsembleOptions needsKn;  // letterFits on but no Kn
  EXPECT_THROW(es::analyseEnsemble(samples, needsKn), es::InvalidInput);
}

TEST(Regression, StraightLineWithErrors) {
  const std::vector<double> x{1, 2, 3, 4, 5}, y{2.1, 3.9, 6.2, 7.8, 10.1};
  const auto r = es::fitLine(x, y);
  ASSERT_TRUE(r.ok);
  // Closed form: slope = Sxy / Sxx = 19.9 / 10, intercept = ybar - slope xbar.
  EXPECT_NEAR(r.slope, 1.99, 1e-12);
  EXPECT_NEAR(r.intercept, 6.02 - 1.99 * 3.0, 1e-12);
  EXPECT_GT(r.rSquared, 0.99);
  EXPECT_GT(r.slopeError, 0.0);
  const auto two = es::fitLine(std::vector<double>{0, 1}, std::vector<double>{1, 3});
  EXPECT_TRUE(two.ok);
  EXPECT_NEAR(two.slope, 2.0, 1e-15);
  EXPECT_TRUE(std::isnan(two.slopeError));
  EXPECT_THROW(es::fitLine(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3}), es::InvalidInput);
  EXPECT_THROW(es::fitLine(std::vector<double>{1}, std::vector<double>{1}), es::InvalidInput);
  EXPECT_THROW(es::fitLine(std::vector<double>{1, 2}, std::vector<double>{1}), es::InvalidInput);
  EXPECT_THROW(es::fitLine(std::vector<double>{1, NAN}, std::vector<double>{1, 2}), es::InvalidInput);
}

}  // namespace
