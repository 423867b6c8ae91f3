// The energy and force laws: normalisation, moments, cdf, quantile, limits and golden values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "test_support.h"

namespace es = elaston::stats;
using es::testing::integrate;
using es::testing::logBreakpoints;

namespace {

// beta*mu from -50 to -1e-9 plus the closure mu = 0, at three very different beta.
const double kX[] = {0.0, 1e-9, 1e-6, 1e-3, 0.0287, 0.3, 0.999, 1.0, 2.0, 10.0, 50.0};
const double kBeta[] = {1e-2, 5.13, 1e3};

TEST(Distributions, BoseEinsteinPdfIntegratesToOne) {
  for (double beta : kBeta)
    for (double x : kX) {
      const auto law = es::BoseEinsteinEnergy::fromFugacityLog(beta, x);
      const auto q = integrate([&](double e) { return law.pdf(e); }, logBreakpoints(1.0 / beta));
      EXPECT_NEAR(q.value, 1.0, 1e-8) << "beta " << beta << " beta*mu " << -x;
      // The mean from the closed form (3 / (2 beta)) Li_{5/2} / Li_{3/2} against the integral.
      const auto m = integrate([&](double e) { return e * law.pdf(e); }, logBreakpoints(1.0 / beta));
      EXPECT_NEAR(m.value / law.mean(), 1.0, 1e-8) << "beta " << beta << " beta*mu " << -x;
      const auto ms =
          integrate([&](double e) { return std::sqrt(e) * law.pdf(e); }, logBreakpoints(1.0 / beta));
      EXPECT_NEAR(ms.value / law.meanSqrt(), 1.0, 1e-8);
    }
}

TEST(Distributions, MaxwellBoltzmannAndGammaIntegrateToOne) {
  for (double beta : kBeta) {
    const es::MaxwellBoltzmannEnergy mb(beta);
    EXPECT_NEAR(integrate([&](double e) { return mb.pdf(e); }, logBreakpoints(1.0 / beta)).value, 1.0, 1e-8);
    EXPECT_NEAR(integrate([&](double e) { return e * mb.pdf(e); }, logBreakpoints(1.0 / beta)).value,
                1.5 / beta, 1e-8 / beta);
    for (double shape : {0.3, 1.0, 1.5, 4.2, 30.0}) {
      const es::GammaEnergy g(shape, beta);
      const auto bp = logBreakpoints(shape / beta);
      EXPECT_NEAR(integrate([&](double e) { return g.pdf(e); }, bp).value, 1.0, 1e-8) << shape;
      EXPECT_NEAR(integrate([&](double e) { return e * g.pdf(e); }, bp).value / g.mean(), 1.0, 1e-8);
      EXPECT_NEAR(integrate([&](double e) { return std::sqrt(e) * g.pdf(e); }, bp).value / g.meanSqrt(), 1.0,
                  1e-8);
    }
  }
}

TEST(Distributions, ForceLawsIntegrateToOneWithTheRightMean) {
  const double kn = 1e4;  // the letter's stiffness
  for (double x : kX) {
    const es::BoseEinsteinForce f(es::BoseEinsteinEnergy::fromFugacityLog(5.13, x), kn);
    const double scale = std::sqrt(2.0 * kn / 5.13);
    const auto bp = logBreakpoints(scale);
    EXPECT_NEAR(integrate([&](double v) { return f.pdf(v); }, bp).value, 1.0, 1e-8) << x;
    EXPECT_NEAR(integrate([&](double v) { return v * f.pdf(v); }, bp).value / f.mean(), 1.0, 1e-8) << x;
    EXPECT_NEAR(f.cdf(0.7 * scale), integrate([&](double v) { return f.pdf(v); }, {0.0, 0.7 * scale}).value,
                1e-10);
  }
  const es::MaxwellBoltzmannForce mf(es::MaxwellBoltzmannEnergy(5.13), kn);
  const es::GammaForce gf(es::GammaEnergy(0.8, 5.13), kn);
  const auto bp = logBreakpoints(std::sqrt(2.0 * kn / 5.13));
  EXPECT_NEAR(integrate([&](double v) { return mf.pdf(v); }, bp).value, 1.0, 1e-8);
  EXPECT_NEAR(integrate([&](double v) { return v * mf.pdf(v); }, bp).value / mf.mean(), 1.0, 1e-8);
  EXPECT_NEAR(integrate([&](double v) { return gf.pdf(v); }, bp).value, 1.0, 1e-8);
  EXPECT_NEAR(integrate([&](double v) { return v * gf.pdf(v); }, bp).value / gf.mean(), 1.0, 1e-8);
}

TEST(Distributions, BoseEinsteinCdfMatchesQuadratureOnBothSidesOfItsSwitches) {
  // The cdf switches method at u = beta E = 1 and at x = -beta mu = 1: probe both sides of each.
  for (double x : {0.0, 1e-7, 0.05, 0.999, 1.001, 3.0})
    for (double u : {1e-10, 1e-4, 0.2, 0.999, 1.001, 2.5, 12.0}) {
      const auto law = es::BoseEinsteinEnergy::fromFugacityLog(2.0, x);
      const double e = u / 2.0;
      const auto q = integrate([&](double v) { return law.pdf(v); }, {0.0, 1e-9 * e, 1e-4 * e, e});
      EXPECT_NEAR(law.cdf(e), q.value, 1e-10 * q.value + 1e-15) << "x " << x << " u " << u;
      EXPECT_NEAR(law.cdf(e) + law.sf(e), 1.0, 1e-14);
      std::vector<double> bp{e};
      for (double b = 10 * e; b < 1.0; b *= 100) bp.push_back(b);
      bp.push_back(1.0 + 2 * e);
      bp.push_back(INFINITY);
      const auto tail = integrate([&](double v) { return law.pdf(v); }, bp);
      EXPECT_NEAR(law.sf(e), tail.value, 1e-10 * tail.value + 1e-15) << "x " << x << " u " << u;
    }
}

// Golden values: mpmath 1.3.0 at 40 digits (pdf from the formula, cdf by mp.quad in t = sqrt(E), sf
// cross-checked by a direct tail quadrature). Columns: beta, mu, E, pdf, cdf, sf.
struct Golden {
  double beta, mu, e, pdf, cdf, sf;
};
constexpr Golden kGolden[] = {
    {5.13, -0.0056, 1e-06, 0.219037977572535533, 1.46035898518287604e-7, 0.999999853964101482},
    {5.13, -0.0056, 0.01, 7.66338965569029828, 0.073883763855281099, 0.926116236144718901},
    {5.13, -0.0056, 0.1, 2.80829688696785153, 0.474312104169974425, 0.525687895830025575},
    {5.13, -0.0056, 0.18, 1.70240628022365667, 0.64913839953081449, 0.35086160046918551},
    {5.13, -0.0056, 0.5, 0.364700610738858194, 0.920277161441086414, 0.0797228385589135859},
    {5.13, -0.0056, 2.0, 0.000307148636813024564, 0.99993733551668257, 0.000062664483317430285},
    {5.13, -0.0056, 6.0, 6.51886036346907055e-13, 0.999999999999870894, 1.29105502878914003e-13},
    {1.0, -1e-10, 1e-12, 4276.65288189619296, 2.86245772273427397e-9, 0.999999997137542277},
    {1.0, -1e-10, 1e-06, 431.898535247272218, 0.00085040026742564183, 0.999149599732574358},
    {1.0, -1e-10, 0.3, 0.676228065308051644, 0.450205847622737845, 0.549794152377262155},
    {1.0, -1e-10, 1.0, 0.251380148396472193, 0.73415657101379687, 0.26584342898620313},
    {1.0, -1e-10, 3.0, 0.0391995986712790049, 0.956242881378563955, 0.0437571186214360447},
    {1.0, -1e-10, 20.0, 3.98153681941788197e-9, 0.999999995921246563, 4.07875343673432282e-9},
    {2.0, -3.0, 0.01, 0.313321133351018592, 0.00210565533635604754, 0.997894344663643952},
    {2.0, -3.0, 0.5, 0.830244158491353022, 0.42786610312853641, 0.57213389687146359},
    {2.0, -3.0, 0.9, 0.500251352846302934, 0.692190277743811439, 0.307809722256188561},
    {2.0, -3.0, 4.0, 0.00213940794336168373, 0.998867009513712032, 0.00113299048628796786},
    {2.0, -3.0, 15.0, 1.15566051408588477e-12, 0.999999999999412692, 5.87307677650508816e-13},
};

TEST(Distributions, BoseEinsteinGoldenValues) {
  for (const Golden& g : kGolden) {
    const es::BoseEinsteinEnergy law(g.beta, g.mu);
    // Tolerance 1e-12 relative: the polylog is good to ~2e-14, the quadratures to ~1e-15.
    EXPECT_NEAR(law.pdf(g.e) / g.pdf, 1.0, 1e-12) << g.beta << " " << g.mu << " " << g.e;
    EXPECT_NEAR(law.cdf(g.e) / g.cdf, 1.0, 1e-12) << g.beta << " " << g.mu << " " << g.e;
    EXPECT_NEAR(law.sf(g.e) / g.sf, 1.0, 1e-12) << g.beta << " " << g.mu << " " << g.e;
  }
}

TEST(Distributions, QuantileInvertsTheCdf) {
  const es::BoseEinsteinEnergy be(5.13, -0.0056);
  const es::BoseEinsteinEnergy be0(5.13, 0.0);
  const es::MaxwellBoltzmannEnergy mb(5.13);
  const es::GammaEnergy g(0.7, 3.0);
  for (double p : {1e-12, 1e-6, 0.01, 0.3, 0.5, 0.77, 0.99, 1 - 1e-9}) {
    EXPECT_NEAR(be.cdf(be.quantile(p)) / p, 1.0, 1e-11) << p;
    EXPECT_NEAR(be0.cdf(be0.quantile(p)) / p, 1.0, 1e-11) << p;
    EXPECT_NEAR(mb.cdf(mb.quantile(p)) / p, 1.0, 1e-11) << p;
    EXPECT_NEAR(g.cdf(g.quantile(p)) / p, 1.0, 1e-11) << p;
    if (p > 0.5) {
      EXPECT_NEAR(be.sf(be.quantile(p)) / (1 - p), 1.0, 1e-9) << p;
    }
  }
  EXPECT_EQ(be.quantile(0.0), 0.0);
  EXPECT_TRUE(std::isinf(be.quantile(1.0)));
  EXPECT_THROW(be.quantile(1.5), es::InvalidInput);
  EXPECT_THROW(be.quantile(NAN), es::InvalidInput);
}

TEST(Distributions, BoseEinsteinTendsToMaxwellBoltzmannAsMuGoesToMinusInfinity) {
  const double beta = 2.0;
  const es::MaxwellBoltzmannEnergy mb(beta);
  // Corrections are O(z) = O(exp(beta mu)): below 1e-15 at beta mu = -40.
  const auto be = es::BoseEinsteinEnergy::fromFugacityLog(beta, 40.0);
  for (double e : {1e-6, 0.1, 0.75, 3.0, 20.0}) {
    EXPECT_NEAR(be.logPdf(e) - mb.logPdf(e), 0.0, 1e-14) << e;
    EXPECT_NEAR(be.cdf(e), mb.cdf(e), 1e-14) << e;
  }
  EXPECT_NEAR(be.mean(), mb.mean(), 1e-14);
  // And the ratio beta <E> runs from 1.5 zeta(5/2)/zeta(3/2) = 0.7703 (mu = 0) to 1.5 (MB).
  EXPECT_NEAR(es::BoseEinsteinEnergy(1.0, 0.0).mean(), 1.5 * 1.3414872572509171798 / 2.6123753486854883433,
              1e-14);
}

TEST(Distributions, NoOverflowInTheFarTailAndNoCancellationNearMuZero) {
  const es::BoseEinsteinEnergy be(5.13, -0.0056);
  // exp(beta E) would overflow at beta E > 709; the log form does not.
  const double e = 1e4;
  EXPECT_TRUE(std::isfinite(be.logPdf(e)));
  EXPECT_NEAR(be.logPdf(e), std::log(be.pdf(1.0)) + 0.5 * std::log(e) - 5.13 * (e - 1.0), 1e-6 * 5.13 * e);
  EXPECT_EQ(be.pdf(e), 0.0);
  EXPECT_EQ(be.sf(e), 0.0);
  const es::BoseEinsteinForce f(be, 1e4);
  EXPECT_TRUE(std::isfinite(f.logPdf(1e6)));
  // mu -> 0-: the law is continuous in mu at mu = 0 (no digits lost to 1 - z).
  const es::BoseEinsteinEnergy at0(5.13, 0.0), near0(5.13, -1e-15);
  for (double v : {1e-8, 0.01, 0.3, 2.0}) {
    EXPECT_NEAR(near0.logPdf(v), at0.logPdf(v), 1e-6) << v;
    EXPECT_NEAR(near0.cdf(v), at0.cdf(v), 1e-6) << v;
  }
  // The force law is finite at F = 0 when mu = 0 (P(F) -> const), zero otherwise.
  const es::BoseEinsteinForce f0(at0, 1e4);
  EXPECT_TRUE(std::isfinite(f0.pdf(0.0)));
  EXPECT_GT(f0.pdf(0.0), 0.0);
  EXPECT_NEAR(f0.pdf(1e-9) / f0.pdf(0.0), 1.0, 1e-9);
  EXPECT_EQ(f.pdf(0.0), 0.0);
}

TEST(Distributions, OutsideTheSupportAndNan) {
  const es::BoseEinsteinEnergy be(1.0, -0.1);
  EXPECT_EQ(be.pdf(-1.0), 0.0);
  EXPECT_EQ(be.cdf(-1.0), 0.0);
  EXPECT_EQ(be.sf(-1.0), 1.0);
  EXPECT_TRUE(std::isnan(be.pdf(NAN)));
  EXPECT_TRUE(std::isnan(be.cdf(NAN)));
  EXPECT_EQ(be.cdf(INFINITY), 1.0);
}

TEST(Distributions, ConstructorsRejectBadParameters) {
  EXPECT_THROW(es::BoseEinsteinEnergy(0.0, -1.0), es::InvalidInput);
  EXPECT_THROW(es::BoseEinsteinEnergy(-1.0, -1.0), es::InvalidInput);
  EXPECT_THROW(es::BoseEinsteinEnergy(1.0, 0.1), es::InvalidInput);  // mu > 0: negative populations
  EXPECT_THROW(es::BoseEinsteinEnergy(NAN, -1.0), es::InvalidInput);
  EXPECT_THROW(es::BoseEinsteinEnergy(1.0, -INFINITY), es::InvalidInput);
  EXPECT_THROW(es::MaxwellBoltzmannEnergy(0.0), es::InvalidInput);
  EXPECT_THROW(es::GammaEnergy(0.0, 1.0), es::InvalidInput);
  EXPECT_THROW(es::GammaEnergy(1.0, INFINITY), es::InvalidInput);
  EXPECT_THROW(es::BoseEinsteinForce(es::BoseEinsteinEnergy(1.0, -1.0), -3.0), es::InvalidInput);
  try {
    es::BoseEinsteinEnergy(1.0, 0.25);
    FAIL();
  } catch (const es::InvalidInput& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mu = 0.25"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[-inf, 0]"), std::string::npos) << msg;
  }
}

}  // namespace
