// Maximum-likelihood fits of the force laws in f: recovery of known parameters from 1e5 values
// drawn from each law (within 3 sigma), the reported ln L and errors against the public log-likelihoods
// (maximum, and the observed information by finite differences), the Mueth bound b = 1, and bad input.
// The z-scores are printed ("[ z ]") for the record.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "elaston/stats/errors.h"
#include "elaston/stats/force_law_fit.h"
#include "elaston/stats/force_law_sampling.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "elaston/stats/tail_fit.h"

namespace es = elaston::stats;

namespace {

constexpr std::size_t kN = 100000;

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void expectWithin3Sigma(const std::string& what, double estimate, double error, double truth) {
  ASSERT_TRUE(std::isfinite(error) && error > 0.0) << what << ": error " << error;
  const double z = (estimate - truth) / error;
  std::printf("[ z ] %-28s estimate %.6g +- %.2g, truth %.6g, z = %+.2f\n", what.c_str(), estimate, error,
              truth, z);
  EXPECT_LT(std::fabs(z), 3.0) << what;
}

// Covariance from a central-difference Hessian of a 2-parameter log-likelihood (independent of the fits'
// analytic derivatives).
Eigen::Matrix2d numericCovariance(const std::function<double(double, double)>& lnL, double x, double y,
                                  double hx, double hy) {
  Eigen::Matrix2d h;
  const double f0 = lnL(x, y);
  h(0, 0) = (lnL(x + hx, y) - 2 * f0 + lnL(x - hx, y)) / (hx * hx);
  h(1, 1) = (lnL(x, y + hy) - 2 * f0 + lnL(x, y - hy)) / (hy * hy);
  h(0, 1) = h(1, 0) =
      (lnL(x + hx, y + hy) - lnL(x + hx, y - hy) - lnL(x - hx, y + hy) + lnL(x - hx, y - hy)) / (4 * hx * hy);
  return (-h).inverse();
}

TEST(ForceLawFit, RadjaiRecoversKnownParameters) {
  es::Rng rng(711);
  for (const auto& [a, b] : {std::pair{0.2, 1.2}, std::pair{-0.5, 2.0}}) {
    const auto f = es::sampleRadjai(es::RadjaiLaw(a, b), kN, rng);
    const auto fit = es::fitRadjaiMl(f);
    ASSERT_TRUE(fit.ok) << fit.message;
    const std::string tag = "Radjai(" + g(a) + ", " + g(b) + ")";
    expectWithin3Sigma(tag + " a", fit.a, fit.aError, a);
    expectWithin3Sigma(tag + " b", fit.b, fit.bError, b);
    EXPECT_EQ(fit.quality.parameters, 2);
    EXPECT_LT(fit.quality.ks, 1.95 / std::sqrt(double(kN)));
    // The closed form is the maximum of the public log-likelihood, and its ln L is reported.
    const double l = es::radjaiLogLikelihood(f, fit.a, fit.b);
    EXPECT_NEAR(fit.quality.logLikelihood, l, 1e-8 * std::fabs(l));
    for (const auto& [da, db] : {std::pair{1e-3, 0.0}, {-1e-3, 0.0}, {0.0, 1e-3}, {0.0, -1e-3}})
      EXPECT_LT(es::radjaiLogLikelihood(f, fit.a + da, fit.b + db), l);
    // Analytic observed information against finite differences.
    const auto cov = numericCovariance([&](double x, double y) { return es::radjaiLogLikelihood(f, x, y); },
                                       fit.a, fit.b, 1e-3, 1e-3);
    EXPECT_NEAR(std::sqrt(cov(0, 0)) / fit.aError, 1.0, 1e-3);
    EXPECT_NEAR(std::sqrt(cov(1, 1)) / fit.bError, 1.0, 1e-3);
    EXPECT_NEAR(cov(0, 1) / fit.covariance(0, 1), 1.0, 1e-2);
  }
}

TEST(ForceLawFit, QModelRecoversNAndEqualsTheGammaShapeOnNormalisedData) {
  es::Rng rng(712);
  for (double n : {1.3, 3.0}) {
    const auto f = es::sampleQModel(es::QModelLaw(n), kN, rng);
    const auto fit = es::fitQModelMl(f);
    ASSERT_TRUE(fit.ok) << fit.message;
    expectWithin3Sigma("q-model N = " + g(n), fit.n, fit.nError, n);
    const double l = es::qModelLogLikelihood(f, fit.n);
    EXPECT_NEAR(fit.quality.logLikelihood, l, 1e-9 * std::fabs(l));
    EXPECT_LT(es::qModelLogLikelihood(f, fit.n * 1.002), l);
    EXPECT_LT(es::qModelLogLikelihood(f, fit.n / 1.002), l);
    // On data with sample mean 1 the q-model's N is the shape of a free gamma fit (same score equation).
    std::vector<double> g(f);
    double m = 0.0;
    for (double v : g) m += v;
    m /= static_cast<double>(g.size());
    for (double& v : g) v /= m;
    const auto gamma = es::fitGammaMl(g);
    const auto q = es::fitQModelMl(g);
    ASSERT_TRUE(gamma.ok && q.ok);
    EXPECT_NEAR(q.n / gamma.shape, 1.0, 1e-10);
  }
}

TEST(ForceLawFit, MuethRecoversKnownParameters) {
  es::Rng rng(713);
  // The published fit, and a law with extra weight at small f (b < 0).
  for (const auto& [b, c] : {std::pair{0.75, 1.5}, std::pair{-0.5, 1.0}}) {
    const es::MuethLaw truth(b, c);
    const auto f = es::sampleMueth(truth, kN, rng);
    const auto fit = es::fitMuethMl(f);
    ASSERT_TRUE(fit.ok) << fit.message;
    ASSERT_FALSE(fit.bAtBound);
    const std::string tag = "Mueth(" + g(b) + ", " + g(c) + ")";
    expectWithin3Sigma(tag + " b", fit.b, fit.bError, b);
    expectWithin3Sigma(tag + " c", fit.c, fit.cError, c);
    expectWithin3Sigma(tag + " a (derived)", fit.a, fit.aError, truth.a());
    EXPECT_NEAR(fit.a, es::MuethLaw(fit.b, fit.c).a(), 1e-12 * fit.a);
    const double l = es::muethLogLikelihood(f, fit.b, fit.c);
    EXPECT_NEAR(fit.quality.logLikelihood, l, 1e-9 * std::fabs(l));
    const auto cov = numericCovariance([&](double x, double y) { return es::muethLogLikelihood(f, x, y); },
                                       fit.b, fit.c, 1e-3, 1e-3);
    EXPECT_NEAR(std::sqrt(cov(0, 0)) / fit.bError, 1.0, 1e-3);
    EXPECT_NEAR(std::sqrt(cov(1, 1)) / fit.cError, 1.0, 1e-3);
    // The c-score equation is the mean equation (exponential family in c): the fitted law's mean is <f>.
    double m = 0.0;
    for (double v : f) m += v;
    EXPECT_NEAR(fit.lawMean, m / static_cast<double>(f.size()), 1e-8);
  }
}

TEST(ForceLawFit, MuethStopsAtTheBoundBEqualsOneOnDataThatVanishAtZero) {
  // MB forces P(f) ~ f^2 near 0: the likelihood still rises at b = 1 (P(0) = 0), the closure of the family.
  es::Rng rng(714);
  const auto f = es::sampleMaxwellBoltzmannForce(es::maxwellBoltzmannInF(1.27), 20000, rng);
  const auto fit = es::fitMuethMl(f);
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_TRUE(fit.bAtBound) << fit.message;
  EXPECT_EQ(fit.b, 1.0);
  EXPECT_TRUE(std::isnan(fit.bError));
  EXPECT_TRUE(std::isfinite(fit.cError) && fit.cError > 0.0);
  EXPECT_NE(fit.message.find("bound 1"), std::string::npos);
  const double l = fit.quality.logLikelihood;
  EXPECT_LT(es::muethLogLikelihood(f, 0.999, fit.c), l);
  EXPECT_LT(es::muethLogLikelihood(f, 1.0, fit.c * 1.001), l);
  EXPECT_LT(es::muethLogLikelihood(f, 1.0, fit.c / 1.001), l);
}

TEST(ForceLawFit, BoseEinsteinAndMaxwellBoltzmannInFRecoverTheirParameters) {
  es::Rng rng(715);
  // The letter's beta mu = -0.0287 with the unit chosen so that the law's mean is ~1.
  const double beta = 0.69, mu = -0.0287 / 0.69;
  const auto law = es::boseEinsteinInF(beta, mu);
  const auto f = es::sampleBoseEinsteinForce(law, kN, rng);
  const auto fit = es::fitBoseEinsteinInF(f);
  ASSERT_TRUE(fit.ok) << fit.message;
  ASSERT_FALSE(fit.ml.atBoundary || fit.ml.degenerateToMB);
  expectWithin3Sigma("BE in f beta~", fit.ml.beta, fit.ml.betaError, beta);
  expectWithin3Sigma("BE in f mu~", fit.ml.mu, fit.ml.muError, mu);
  // ln L is on f: the sum of ln P_f(f_i), the Jacobian 2 f_i included.
  const auto fitted = es::boseEinsteinInF(fit.ml.beta, fit.ml.mu);
  double l = 0.0, jac = 0.0;
  for (double v : f) {
    l += fitted.logPdf(v);
    jac += std::log(2 * v);
  }
  EXPECT_NEAR(fit.quality.logLikelihood, l, 1e-7 * std::fabs(l));
  EXPECT_NEAR(fit.quality.logLikelihood - fit.ml.quality.logLikelihood, jac, 1e-6);
  EXPECT_NEAR(fit.lawMean, fitted.mean(), 1e-12);
  EXPECT_DOUBLE_EQ(fit.quality.ks, fit.ml.quality.ks);  // KS is invariant under f -> f^2

  const auto mbf = es::sampleMaxwellBoltzmannForce(es::maxwellBoltzmannInF(1.27), kN, rng);
  const auto mb = es::fitMaxwellBoltzmannInF(mbf);
  ASSERT_TRUE(mb.ok);
  expectWithin3Sigma("MB in f beta~", mb.ml.beta, mb.ml.betaError, 1.27);
  double lmb = 0.0;
  for (double v : mbf) lmb += es::maxwellBoltzmannInF(mb.ml.beta).logPdf(v);
  EXPECT_NEAR(mb.quality.logLikelihood, lmb, 1e-7 * std::fabs(lmb));
}

TEST(ForceLawFit, StretchedExponentialTailRecoversAlphaAndK) {
  // A whole-range law P(f) ~ exp(-k f^alpha) with mean 1, so that normalising by the sample mean changes
  // the data only by the sampling noise of <F> (~0.2%); the tail above f0 = 1 is then exp(-k f^alpha).
  const double alpha = 1.7;
  const double k = std::pow(std::tgamma(2.0 / alpha) / std::tgamma(1.0 / alpha), alpha);
  es::Rng rng(716);
  auto forces = es::sampleStretchedExponentialTail(k, alpha, 0.0, 0.0, kN, rng);
  for (double& v : forces) v *= 60.0;  // any force unit
  const auto t = es::fitForceTail(forces, {});
  ASSERT_TRUE(t.ok) << t.message;
  expectWithin3Sigma("tail alpha (f0 = 1)", t.alpha, t.alphaError, alpha);
  expectWithin3Sigma("tail k (f0 = 1)", t.c, t.cError, k);
}

void expectInvalid(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no InvalidInput thrown";
  } catch (const es::InvalidInput& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << "'" << frag << "' not in: " << msg;
  }
}

TEST(ForceLawFit, BadInputIsNamedAndDegenerateDataAreFlagged) {
  std::vector<double> f(30);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 0.1 + 0.07 * static_cast<double>(i);
  auto zero = f, nan = f;
  zero[2] = 0.0;
  nan[5] = NAN;
  expectInvalid([&] { es::fitRadjaiMl(zero); }, {"fitRadjaiMl", "f[2] = 0", "> 0"});
  expectInvalid([&] { es::fitQModelMl(nan); }, {"fitQModelMl", "f[5] = nan"});
  expectInvalid([&] { es::fitMuethMl(std::vector<double>(5, 1.0)); }, {"fitMuethMl", "at least 10"});
  expectInvalid([&] { es::fitBoseEinsteinInF(std::vector<double>(20, 0.7)); }, {"all 20 f equal 0.7"});
  expectInvalid([&] { es::fitMaxwellBoltzmannInF(zero); }, {"f[2] = 0"});
  expectInvalid([&] { es::radjaiLogLikelihood(f, 1.0, 1.0); }, {"a = 1"});
  expectInvalid([&] { es::muethLogLikelihood(f, 2.0, 1.0); }, {"b = 2"});
  expectInvalid([&] { es::qModelLogLikelihood(f, -1.0); }, {"N = -1"});
  // All values below the break: Radjai's law has no maximum-likelihood estimate (flagged, not thrown).
  std::vector<double> below(f);
  for (double& v : below) v *= 0.3;
  const auto r = es::fitRadjaiMl(below);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("both sides"), std::string::npos) << r.message;
}

}  // namespace
