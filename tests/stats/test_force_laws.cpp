// The rival force laws in f = F/<F>: normalisation, cdf/sf/mean/quantile against quadrature,
// Radjai's continuity, the self-consistent members, the Jacobian of the BE law in f, and parameter ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/force_laws.h"
#include "test_support.h"

namespace es = elaston::stats;
using es::testing::integrate;

namespace {

// Breakpoints on [0, inf) for laws on the scale of f ~ 1 (and 1 itself, Radjai's break).
std::vector<double> points() {
  return {0.0, 1e-8, 1e-4, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0, INFINITY};
}

// Normalisation, mean, cdf, sf and quantile of one law against adaptive quadrature of its pdf.
template <class Law>
void checkLaw(const Law& law, const std::string& what) {
  SCOPED_TRACE(what);
  const auto pdf = [&](double f) { return law.pdf(f); };
  EXPECT_NEAR(integrate(pdf, points()).value, 1.0, 1e-9);
  EXPECT_NEAR(integrate([&](double f) { return f * law.pdf(f); }, points()).value, law.mean(), 1e-9);
  for (double x : {0.01, 0.3, 0.999, 1.0, 1.7, 4.0}) {
    std::vector<double> p{0.0};
    for (double q : points())
      if (q > 0.0 && q < x) p.push_back(q);
    p.push_back(x);
    const double c = integrate(pdf, p).value;
    EXPECT_NEAR(law.cdf(x), c, 1e-10) << "cdf at " << x;
    EXPECT_NEAR(law.sf(x), 1.0 - c, 1e-10) << "sf at " << x;
    EXPECT_NEAR(law.logPdf(x), std::log(law.pdf(x)), 1e-12);
  }
  // sf keeps relative accuracy deep in the tail: compare with the integral from x to inf.
  const double far = 12.0;
  std::vector<double> tail{far, far + 1.0, far + 5.0, far + 30.0, INFINITY};
  EXPECT_NEAR(law.sf(far) / integrate(pdf, tail).value, 1.0, 1e-8);
  for (double p : {1e-6, 0.05, 0.5, 0.9, 0.999999}) {
    const double q = law.quantile(p);
    EXPECT_NEAR(law.cdf(q), p, 1e-11 + 1e-9 * p) << "quantile " << p;
  }
  EXPECT_EQ(law.pdf(-1.0), 0.0);
  EXPECT_EQ(law.cdf(-1.0), 0.0);
  EXPECT_TRUE(std::isnan(law.pdf(NAN)));
}

TEST(ForceLaws, RadjaiIsNormalisedContinuousAndConsistent) {
  // a from a rising power law (a < 0) to nearly the integrability limit; b from slow to steep tails.
  for (double a : {-1.5, -0.3, 0.0, 0.2, 0.6, 0.9})
    for (double b : {0.7, 1.2, 3.0}) {
      const es::RadjaiLaw law(a, b);
      checkLaw(law, "Radjai a = " + std::to_string(a) + ", b = " + std::to_string(b));
      // Continuous at the break f = 1, where P = C.
      EXPECT_NEAR(law.pdf(std::nextafter(1.0, 0.0)), law.constant(), 1e-14);
      EXPECT_DOUBLE_EQ(law.pdf(1.0), law.constant());
      EXPECT_NEAR(law.constant(), 1.0 / (1.0 / (1.0 - a) + 1.0 / b), 1e-15);
    }
  // f -> 0: diverges for a > 0, finite for a = 0, vanishes for a < 0.
  EXPECT_TRUE(std::isinf(es::RadjaiLaw(0.2, 1.0).pdf(0.0)));
  EXPECT_DOUBLE_EQ(es::RadjaiLaw(0.0, 1.0).pdf(0.0), es::RadjaiLaw(0.0, 1.0).constant());
  EXPECT_EQ(es::RadjaiLaw(-0.2, 1.0).pdf(0.0), 0.0);
}

TEST(ForceLaws, QModelIsTheGammaLawWithMeanOne) {
  for (double n : {0.7, 1.0, 2.0, 3.0, 4.5, 12.0}) {
    const es::QModelLaw law(n);
    checkLaw(law, "q-model N = " + std::to_string(n));
    EXPECT_DOUBLE_EQ(law.mean(), 1.0);
    // N^N f^(N-1) e^(-N f) / Gamma(N), written out.
    const double f = 0.8;
    EXPECT_NEAR(law.logPdf(f), n * std::log(n) + (n - 1.0) * std::log(f) - n * f - std::lgamma(n), 1e-12);
  }
}

TEST(ForceLaws, MuethIsNormalisedForEveryAllowedB) {
  for (double b : {-2.0, -0.5, 0.0, 0.5, 0.75, 0.99, 1.0})
    for (double c : {0.5, 1.5, 4.0}) {
      const es::MuethLaw law(b, c);
      checkLaw(law, "Mueth b = " + std::to_string(b) + ", c = " + std::to_string(c));
      EXPECT_NEAR(law.pdf(0.0), law.a() * (1.0 - b), 1e-13);
    }
  // The published fit (b = 0.75, c = 1.5) has a = 3.03 (Mueth et al. quote a = 3.0) and mean 0.977: its own
  // mean is not 1 although its dip has the width of the mean force.
  const es::MuethLaw published(0.75, 1.5);
  EXPECT_NEAR(published.a(), 3.0329, 1e-3);
  EXPECT_NEAR(published.mean(), 0.97705, 1e-4);
}

TEST(ForceLaws, GaussianIntegralOfMuethMatchesHighPrecisionValues) {
  // I(c) = (sqrt(pi)/2) exp(c^2/4) erfc(c/2), reference values from mpmath at 40 digits; c = 9.9 and 10.1
  // straddle the switch from exp(y^2) erfc(y) to the continued fraction at y = c/2 = 5.
  const std::vector<std::pair<double, double>> ref{
      {0.0, 0.88622692545275801365},     {0.1, 0.83836184780863415269},   {1.5, 0.44926179521553915341},
      {9.9, 0.099063751960630046568},    {10.1, 0.097173015868988975685}, {50.0, 0.019984038247254020788},
      {200.0, 0.0049997500374906282798}, {1000.0, 0.00099999800001199988}};
  for (const auto& [c, v] : ref) EXPECT_NEAR(es::muethGaussianIntegral(c) / v, 1.0, 1e-14) << c;
}

TEST(ForceLaws, SelfConsistentMembersHaveMeanOne) {
  for (double a : {-1.0, 0.0, 0.2, 0.5, 0.95}) {
    const auto law = es::RadjaiLaw::withUnitMean(a);
    EXPECT_NEAR(law.mean(), 1.0, 1e-13) << a;
    EXPECT_DOUBLE_EQ(law.a(), a);
  }
  EXPECT_NEAR(es::RadjaiLaw::withUnitMean(0.2).b(), 1.2, 1e-12);  // B^2 = 1.25 - 1/1.8
  for (double b : {-0.5, 0.0, 0.75, 1.0}) {
    const auto law = es::MuethLaw::withUnitMean(b);
    EXPECT_NEAR(law.mean(), 1.0, 1e-9) << b;
  }
  // b = 0: the exponential law, c = 1.
  EXPECT_NEAR(es::MuethLaw::withUnitMean(0.0).c(), 1.0, 1e-9);
}

TEST(ForceLaws, BoseEinsteinInFIsTheForceLawWithTheSampleMeanAsUnit) {
  // The letter's law: beta = 5.13, mu = -0.0056, Kn = 1e4, and a force unit <F> = 60.
  const double beta = 5.13, mu = -0.0056, kn = 1e4, unit = 60.0;
  const es::BoseEinsteinForce physical(es::BoseEinsteinEnergy(beta, mu), kn);
  const auto t = es::boseEinsteinToF(beta, mu, unit, kn);
  EXPECT_NEAR(t.beta, beta * unit * unit / (2 * kn), 1e-14);
  EXPECT_NEAR(t.beta * t.mu, beta * mu, 1e-15);  // beta mu is dimensionless and unchanged
  const auto back = es::boseEinsteinFromF(t.beta, t.mu, unit, kn);
  EXPECT_NEAR(back.beta / beta, 1.0, 1e-14);
  EXPECT_NEAR(back.mu / mu, 1.0, 1e-14);
  const auto inF = es::boseEinsteinInF(t.beta, t.mu);
  // Change of variable F = <F> f: P_f(f) = <F> P_F(<F> f) (the Jacobian of the unit)...
  for (double f : {0.01, 0.3, 1.0, 2.5, 4.0}) {
    EXPECT_NEAR(inF.logPdf(f), std::log(unit) + physical.logPdf(unit * f), 1e-11) << f;
    EXPECT_NEAR(inF.cdf(f), physical.cdf(unit * f), 1e-13) << f;
    // ... and, in eps = f^2, P_f(f) = 2 f P_BE(f^2) (the Jacobian d eps / d f).
    EXPECT_NEAR(inF.logPdf(f), std::log(2 * f) + es::BoseEinsteinEnergy(t.beta, t.mu).logPdf(f * f), 1e-12);
  }
  EXPECT_NEAR(inF.mean(), physical.mean() / unit, 1e-12);
  EXPECT_NEAR(integrate([&](double f) { return inF.pdf(f); }, points()).value, 1.0, 1e-9);
  // mu = 0 is the closure of the family (P(f) ~ f^2 / (e^{beta f^2} - 1) ~ const at f -> 0).
  EXPECT_NEAR(integrate([&](double f) { return es::boseEinsteinInF(0.7, 0.0).pdf(f); }, points()).value, 1.0,
              1e-9);
  const auto mb = es::maxwellBoltzmannInF(1.3);
  EXPECT_NEAR(mb.logPdf(0.9),
              std::log(4.0 / std::sqrt(M_PI)) + 1.5 * std::log(1.3) + 2 * std::log(0.9) - 1.3 * 0.81, 1e-12);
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

TEST(ForceLaws, ParametersOutsideTheirRangeAreNamed) {
  expectInvalid([] { es::RadjaiLaw(1.0, 1.0); }, {"RadjaiLaw", "a = 1", "< 1", "integrable"});
  expectInvalid([] { es::RadjaiLaw(NAN, 1.0); }, {"a = nan"});
  expectInvalid([] { es::RadjaiLaw(0.2, 0.0); }, {"b = 0", "> 0"});
  expectInvalid([] { es::RadjaiLaw::withUnitMean(1.5); }, {"withUnitMean", "a = 1.5"});
  expectInvalid([] { es::QModelLaw(0.0); }, {"QModelLaw", "N = 0", "> 0"});
  expectInvalid([] { es::QModelLaw(-INFINITY); }, {"N = -inf"});
  expectInvalid([] { es::MuethLaw(1.5, 1.0); }, {"MuethLaw", "b = 1.5", "<= 1", "negative"});
  expectInvalid([] { es::MuethLaw(0.5, 0.0); }, {"c = 0", "(0, 1000]"});
  expectInvalid([] { es::MuethLaw(0.5, INFINITY); }, {"c = inf"});
  expectInvalid([] { es::boseEinsteinInF(0.0, -0.1); }, {"beta = 0"});
  expectInvalid([] { es::boseEinsteinInF(1.0, 0.1); }, {"mu = 0.1"});
  expectInvalid([] { es::boseEinsteinToF(1.0, -0.1, 0.0, 1e4); }, {"meanForce = 0"});
  expectInvalid([] { es::boseEinsteinFromF(1.0, -0.1, 1.0, -1.0); }, {"kn = -1"});
  expectInvalid([] { es::RadjaiLaw(0.2, 1.0).quantile(1.5); }, {"p = 1.5"});
  expectInvalid([] { es::MuethLaw(0.2, 1.0).quantile(-0.5); }, {"p = -0.5"});
}

}  // namespace
