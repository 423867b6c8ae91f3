// The letter's method: weighted NLLS on histograms, its two-step procedure, and what it can and cannot tell.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/polylog.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;

namespace {

// A noise-free "sample": the n quantiles at (i + 1/2)/n. Every bin holds its expected count to +-1 (a bin
// edge falls between two quantiles), far below the Poisson noise sqrt(count) of a real sample, so a
// correct fit must return the law's parameters well inside its own error bars (an analytic case for the
// fitting machinery).
template <class Law>
std::vector<double> quantileSample(const Law& law, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = law.quantile((static_cast<double>(i) + 0.5) / static_cast<double>(n));
  return v;
}

TEST(HistogramFit, NoiseFreeHistogramGivesBackTheParameters) {
  const es::BoseEinsteinEnergy truth(5.13, -0.0056);
  const auto e = quantileSample(truth, 200000);
  es::HistogramOptions ho;
  ho.bins = 60;
  ho.lo = 0.0;
  ho.hi = 2.0;
  const auto f = es::fitHistogram(es::Histogram::fromData(e, ho), es::ModelKind::BoseEinstein);
  ASSERT_TRUE(f.ok) << f.message;
  // Measured (n = 2e5, 60 bins; deterministic): beta 4.6e-5 and mu 1.4e-4 relative, A - 1 = -2.4e-6,
  // chi2/dof = 0.0037 (the +-1 against the Poisson noise; a Poisson sample would give 1), R^2 = 1 - 2.5e-9.
  // The fit's own standard errors for this n are 1.9e-4 (beta) and 1.3e-3 (mu) relative. Asserted with
  // a margin of 4-8 over the measured values: data drawn with beta 5e-4 or mu 3e-3 off fail (the former
  // tolerances, 2e-3 and 2e-2, passed both).
  EXPECT_NEAR(f.beta, 5.13, 3e-4 * 5.13);
  EXPECT_NEAR(f.mu, -0.0056, 1e-3 * 0.0056);
  EXPECT_NEAR(f.amplitude, 1.0, 1.5e-5);
  EXPECT_LT(f.chi2PerDof, 0.015);  // no Poisson noise at all
  EXPECT_GT(f.rSquared, 1 - 1e-8);
  // The letter's proportionality constant C = A beta^(3/2) / (Gamma(3/2) Li_{3/2}(e^{beta mu})).
  const double c =
      f.amplitude * std::pow(f.beta, 1.5) / (0.88622692545275801365 * es::polylogNegExp(1.5, -f.beta * f.mu));
  EXPECT_NEAR(f.letterAmplitude / c, 1.0, 1e-12);
}

TEST(HistogramFit, BinCenterEvaluationIsBiasedWhereThePdfIsCurved) {
  // The letter-style shortcut P(center) is biased near the E^-1/2-like peak at small E; the bin average
  // (cdf difference) is not. Same noise-free histogram, coarse bins.
  const es::BoseEinsteinEnergy truth(5.13, -0.0056);
  const auto e = quantileSample(truth, 200000);
  es::HistogramOptions ho;
  ho.bins = 30;
  ho.lo = 0.0;
  ho.hi = 2.0;
  const auto h = es::Histogram::fromData(e, ho);
  es::HistogramFitOptions center;
  center.binModel = es::BinModel::Center;
  const auto fc = es::fitHistogram(h, es::ModelKind::BoseEinstein, center);
  const auto fi = es::fitHistogram(h, es::ModelKind::BoseEinstein);
  ASSERT_TRUE(fc.ok && fi.ok);
  EXPECT_GT(std::fabs(fc.mu / -0.0056 - 1.0), 0.2);  // > 20% off
  EXPECT_LT(std::fabs(fi.mu / -0.0056 - 1.0), 0.02);
}

TEST(HistogramFit, LettersTwoStepProcedureOnBoseEinsteinData) {
  const double kn = 1e4;
  es::Rng rng(31);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 100000, rng);
  const auto hf = es::Histogram::fromData(es::forcesFromEnergies(e, kn));
  const auto he = es::Histogram::fromData(e);
  const auto be = es::fitLetterProcedure(hf, he, es::ModelKind::BoseEinstein, kn);
  ASSERT_TRUE(be.forceFit.ok && be.energyFit.ok) << be.forceFit.message << " / " << be.energyFit.message;
  EXPECT_EQ(be.forceFit.variable, es::FitVariable::Force);
  EXPECT_NEAR(be.forceFit.beta, 5.13, 3 * be.forceFit.betaError);
  EXPECT_NEAR(be.forceFit.mu, -0.0056, 3 * be.forceFit.muError);
  EXPECT_TRUE(be.energyFit.amplitudeOnly);
  EXPECT_EQ(be.energyFit.beta, be.forceFit.beta);  // fixed, not refitted
  EXPECT_NEAR(be.energyFit.amplitude, 1.0, 3 * be.energyFit.amplitudeError + 2e-3);
  EXPECT_GT(be.energyFit.rSquared, 0.999);  // the letter's "R^2 = 0.999"
  EXPECT_NEAR(be.energyFit.chi2PerDof, 1.0, 0.3);
  // With model weights chi2 is the Poisson deviance 2 sum (m - n + n ln(n/m)) of the merged bins, in both
  // steps; computed here from the counts.
  auto deviance = [](const es::Histogram& h, const auto& law, double a) {
    double d = 0.0;
    for (const auto& b : h.mergedToMinCount(5).bins(true)) {
      const double m = a * static_cast<double>(h.total()) * (law.sf(b.lo) - law.sf(b.hi));
      const double n = static_cast<double>(b.count);
      d += 2.0 * (m - n + n * std::log(n / m));
    }
    return d;
  };
  const es::BoseEinsteinEnergy fitted(be.forceFit.beta, be.forceFit.mu);
  EXPECT_NEAR(be.energyFit.chi2, deviance(he, fitted, be.energyFit.amplitude), 1e-6 * be.energyFit.chi2);
  EXPECT_NEAR(be.forceFit.chi2, deviance(hf, es::BoseEinsteinForce(fitted, kn), be.forceFit.amplitude),
              1e-6 * be.forceFit.chi2);
  // MB fitted the same way: chi2/dof shows the misfit that R^2 hides.
  const auto mb = es::fitLetterProcedure(hf, he, es::ModelKind::MaxwellBoltzmann, kn);
  ASSERT_TRUE(mb.forceFit.ok && mb.energyFit.ok);
  EXPECT_GT(mb.forceFit.chi2PerDof, 20.0);
  EXPECT_GT(mb.energyFit.chi2PerDof, 20.0);
  EXPECT_TRUE(std::isnan(mb.forceFit.mu));
}

TEST(HistogramFit, LettersProcedureGoesOnWhenTheForceFitRunsToTheMbLimit) {
  // Energies more peaked than MB (a gamma law of shape 2, evenly spaced quantiles): the BE fit of the
  // force histogram runs to mu = -inf, where the normalised BE law is the normalised MB law. The energy
  // step then fits that shape (it threw "mu = -inf is invalid" and the pressure lost its letter fits).
  const double kn = 1e4;
  const es::GammaEnergy law(2.0, 44.0);
  std::vector<double> e;
  for (int i = 0; i < 1000; ++i) e.push_back(law.quantile((i + 0.5) / 1000.0));
  const auto hf = es::Histogram::fromData(es::forcesFromEnergies(e, kn));
  const auto he = es::Histogram::fromData(e);
  const auto be = es::fitLetterProcedure(hf, he, es::ModelKind::BoseEinstein, kn);
  ASSERT_TRUE(be.forceFit.ok) << be.forceFit.message;
  ASSERT_TRUE(std::isinf(be.forceFit.mu) && be.forceFit.mu < 0) << be.forceFit.mu;  // the case itself
  EXPECT_TRUE(be.forceFit.degenerateToMB);
  ASSERT_TRUE(be.energyFit.ok) << be.energyFit.message;
  EXPECT_NE(be.energyFit.message.find("MB limit"), std::string::npos) << be.energyFit.message;
  // The same numbers as MB's energy step with BE's beta: the limiting shape, exactly.
  const auto mbShape = es::fitHistogramAmplitude(he, es::ModelKind::MaxwellBoltzmann, be.forceFit.beta, 0.0);
  EXPECT_EQ(be.energyFit.amplitude, mbShape.amplitude);
  EXPECT_EQ(be.energyFit.rSquared, mbShape.rSquared);
  EXPECT_EQ(be.energyFit.model, es::ModelKind::BoseEinstein);
}

// The binned Poisson log-likelihood of the MB force law on merged bins, the amplitude at its maximum
// (sum of counts over sum of predicted counts), computed here apart from the fitter.
double mbBinnedLogLikelihood(const std::vector<es::HistogramBin>& bins, double beta, double kn) {
  const es::MaxwellBoltzmannForce law(es::MaxwellBoltzmannEnergy(beta), kn);
  double counts = 0.0, predicted = 0.0;
  std::vector<double> mass;
  for (const auto& b : bins) {
    mass.push_back(law.sf(b.lo) - law.sf(b.hi));
    counts += static_cast<double>(b.count);
    predicted += mass.back();
  }
  const double a = counts / predicted;
  double ll = 0.0;
  for (std::size_t i = 0; i < bins.size(); ++i)
    ll += static_cast<double>(bins[i].count) * std::log(a * mass[i]) - a * mass[i];
  return ll;
}

TEST(HistogramFit, ModelWeightsReachTheBinnedLikelihoodMaximumOfALawThatFitsBadly) {
  // Model weights are meant to give the binned Poisson likelihood estimate. Two force samples MB's
  // F^2 exp(-b F^2) cannot follow:
  // - 1000 forces of gamma-law energies of shape 0.39 (the packings' peak at zero). Reweighting from the
  //   fitted law alone diverged here (the tail bins, where MB predicts almost nothing, took ever larger
  //   weights) and ended at beta ~ 1e5 with an error of 1e15.
  // - 20000 exponentially distributed forces (a pooled pressure of the paper preset, with its long tail):
  //   in the last bins MB predicts less than 1e-16 of the counts, where a deviance written with
  //   log1p(t - 1) was infinite.
  // The maximum found by a golden-section search over beta must be the fit's answer.
  const double kn = 1e4;
  const es::GammaEnergy law(0.39, 44.0);
  for (int n : {1000, 20000}) {
    std::vector<double> f;
    for (int i = 0; i < n; ++i) {
      const double q = (i + 0.5) / n;
      f.push_back(n == 1000 ? std::sqrt(2.0 * kn * law.quantile(q)) : -std::log1p(-q));
    }
    const auto hf = es::Histogram::fromData(f);
    es::HistogramFitOptions o;
    o.variable = es::FitVariable::Force;
    o.kn = kn;
    const auto fit = es::fitHistogram(hf, es::ModelKind::MaxwellBoltzmann, o);
    const auto bins = hf.mergedToMinCount(o.minCount).bins(true);
    // ln beta; the maximum (~170 for the first, ~1e4 for the second) lies well inside
    double a = std::log(10.0), b = std::log(1e5);
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int k = 0; k < 200 && b - a > 1e-10; ++k) {
      const double c = b - g * (b - a), d = a + g * (b - a);
      if (mbBinnedLogLikelihood(bins, std::exp(c), kn) > mbBinnedLogLikelihood(bins, std::exp(d), kn))
        b = d;
      else
        a = c;
    }
    const double betaMax = std::exp(0.5 * (a + b));
    ASSERT_TRUE(fit.ok) << n << ": " << fit.message;
    EXPECT_NEAR(fit.beta, betaMax, 1e-6 * betaMax) << n << ": " << fit.message;
    EXPECT_NEAR(fit.amplitude, 1.0, 1e-6) << n;  // the Poisson estimate keeps the total
    // Errors from the expected Fisher information, scaled by sqrt(deviance/dof): finite, and large,
    // since the scale carries the misfit.
    EXPECT_TRUE(std::isfinite(fit.betaError) && fit.betaError > 0.0) << n << ": " << fit.betaError;
    EXPECT_TRUE(std::isfinite(fit.chi2)) << n;
    EXPECT_LT(fit.rSquared, 0.5) << n;  // the letter's R^2 says plainly that MB does not describe these
    EXPECT_GT(fit.chi2PerDof, 20.0) << n;
  }
}

TEST(HistogramFit, UnweightedFitsGiveBackTheParametersAndTheHighestRSquared) {
  // Noise-free BE data: every weighting gives the law back.
  es::HistogramFitOptions flat;
  flat.weights = es::HistogramWeights::Unweighted;
  es::HistogramOptions ho;
  ho.bins = 60;
  ho.lo = 0.0;
  ho.hi = 2.0;
  const auto exact = es::fitHistogram(
      es::Histogram::fromData(quantileSample(es::BoseEinsteinEnergy(5.13, -0.0056), 200000), ho),
      es::ModelKind::BoseEinstein, flat);
  ASSERT_TRUE(exact.ok) << exact.message;
  EXPECT_NEAR(exact.beta, 5.13, 1e-3 * 5.13);
  EXPECT_NEAR(exact.mu, -0.0056, 1e-2 * 0.0056);
  EXPECT_NEAR(exact.amplitude, 1.0, 1e-4);
  // Forces with the packings' peak at zero (gamma-law energies of shape 0.39): unweighted least squares
  // minimises SS_res itself, so no weighting of the same law reaches a higher R^2, and a small change of
  // beta (the amplitude refitted) lowers it.
  const double kn = 1e4;
  const es::GammaEnergy law(0.39, 44.0);
  std::vector<double> e;
  for (int i = 0; i < 2000; ++i) e.push_back(law.quantile((i + 0.5) / 2000.0));
  const auto hf = es::Histogram::fromData(es::forcesFromEnergies(e, kn));
  for (auto model : {es::ModelKind::BoseEinstein, es::ModelKind::MaxwellBoltzmann}) {
    es::HistogramFitOptions o;
    o.variable = es::FitVariable::Force;
    o.kn = kn;
    const auto poisson = es::fitHistogram(hf, model, o);
    o.weights = es::HistogramWeights::Observed;
    const auto neyman = es::fitHistogram(hf, model, o);
    o.weights = es::HistogramWeights::Unweighted;
    const auto best = es::fitHistogram(hf, model, o);
    ASSERT_TRUE(best.ok && poisson.ok) << best.message << " / " << poisson.message;
    EXPECT_GE(best.rSquared, poisson.rSquared);
    if (std::isfinite(neyman.rSquared)) {
      EXPECT_GE(best.rSquared, neyman.rSquared);
    }
    if (model == es::ModelKind::MaxwellBoltzmann)
      for (double k : {0.99, 1.01}) {
        const auto near = es::fitHistogramAmplitude(hf, model, k * best.beta, 0.0, o);
        EXPECT_LT(near.rSquared, best.rSquared) << k;
      }
    EXPECT_GT(std::fabs(best.beta / poisson.beta - 1.0), 0.05);  // the weights move beta
  }
}

TEST(HistogramFit, RSquaredDoesNotDiscriminateButChi2Does) {
  // R^2 near 1 does not tell BE from MB. On BE data with beta mu = -2 (close to MB) both
  // laws reach R^2 > 0.998, while chi2/dof of MB is clearly worse.
  es::Rng rng(32);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy::fromFugacityLog(1.0, 2.0), 400000, rng);
  const auto h = es::Histogram::fromData(e);
  const auto be = es::fitHistogram(h, es::ModelKind::BoseEinstein);
  const auto mb = es::fitHistogram(h, es::ModelKind::MaxwellBoltzmann);
  ASSERT_TRUE(be.ok && mb.ok);
  EXPECT_GT(be.rSquared, 0.998);
  EXPECT_GT(mb.rSquared, 0.998);
  EXPECT_GT(mb.chi2 - be.chi2, 25.0);  // > 5 sigma for one extra parameter
}

TEST(HistogramFit, ObservedWeightsReproduceTheNeymanBias) {
  // With the letter's observed-count weights beta comes out high (bins that fluctuate down weigh more);
  // model weights remove it. Averaged over 20 samples to make the ~1 sigma effect visible.
  es::Rng rng(33);
  const es::BoseEinsteinEnergy truth(5.13, -0.0287 / 5.13);
  double biasObserved = 0.0, biasModel = 0.0, sigma = 0.0;
  es::HistogramFitOptions obs;
  obs.weights = es::HistogramWeights::Observed;
  for (int r = 0; r < 20; ++r) {
    const auto h = es::Histogram::fromData(es::sampleBoseEinstein(truth, 100000, rng));
    const auto a = es::fitHistogram(h, es::ModelKind::BoseEinstein, obs);
    const auto b = es::fitHistogram(h, es::ModelKind::BoseEinstein);
    ASSERT_TRUE(a.ok && b.ok);
    biasObserved += (a.beta - 5.13) / 20.0;
    biasModel += (b.beta - 5.13) / 20.0;
    sigma += b.betaError / 20.0;
  }
  EXPECT_GT(biasObserved / sigma, 0.7);
  EXPECT_LT(std::fabs(biasModel / sigma), 0.7);  // 3 standard errors of a 20-sample mean
}

TEST(HistogramFit, BoundariesAreFlaggedNotFailed) {
  // mu = 0 data: the fit runs to mu -> 0- and says so.
  const auto e0 = quantileSample(es::BoseEinsteinEnergy(5.13, 0.0), 100000);
  const auto f0 = es::fitHistogram(es::Histogram::fromData(e0), es::ModelKind::BoseEinstein);
  EXPECT_TRUE(f0.ok) << f0.message;
  EXPECT_TRUE(f0.muAtBound) << f0.message << " mu = " << f0.mu;
  EXPECT_TRUE(std::isnan(f0.muError));
  EXPECT_NEAR(f0.beta, 5.13, 0.01 * 5.13);
  // MB data: BE runs to mu -> -inf and says so.
  const auto emb = quantileSample(es::MaxwellBoltzmannEnergy(2.0), 100000);
  const auto fmb = es::fitHistogram(es::Histogram::fromData(emb), es::ModelKind::BoseEinstein);
  EXPECT_TRUE(fmb.ok) << fmb.message;
  EXPECT_TRUE(fmb.degenerateToMB) << fmb.message << " mu = " << fmb.mu;
  EXPECT_NEAR(fmb.beta, 2.0, 0.01 * 2.0);
}

TEST(HistogramFit, BadInput) {
  es::Rng rng(34);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 1000, rng);
  const auto h = es::Histogram::fromData(e);
  es::HistogramFitOptions force;
  force.variable = es::FitVariable::Force;  // kn missing
  EXPECT_THROW(es::fitHistogram(h, es::ModelKind::BoseEinstein, force), es::InvalidInput);
  EXPECT_THROW(es::fitHistogram(h, es::ModelKind::Gamma), es::InvalidInput);
  es::HistogramOptions three;
  three.bins = 3;
  EXPECT_THROW(es::fitHistogram(es::Histogram::fromData(e, three), es::ModelKind::BoseEinstein),
               es::InvalidInput);
  EXPECT_THROW(es::fitHistogramAmplitude(h, es::ModelKind::BoseEinstein, 5.0, 0.3),
               es::InvalidInput);  // mu > 0
  EXPECT_THROW(es::fitHistogramAmplitude(h, es::ModelKind::BoseEinstein, -5.0, -0.3), es::InvalidInput);
  es::HistogramOptions neg;
  neg.lo = -1.0;
  EXPECT_THROW(es::fitHistogram(es::Histogram::fromData(e, neg), es::ModelKind::BoseEinstein),
               es::InvalidInput);
  // A fit that cannot converge in the allowed iterations is flagged, not thrown.
  es::HistogramFitOptions one;
  one.maxIterations = 1;
  const auto f = es::fitHistogram(h, es::ModelKind::BoseEinstein, one);
  EXPECT_FALSE(f.ok);
  EXPECT_FALSE(f.message.empty());
}

}  // namespace
