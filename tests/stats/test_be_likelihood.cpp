// White-box: the BE likelihood kernel used by the ML fit (stats/src/be_likelihood.h) is the log of the
// law of distributions.h, and its analytic derivatives in the fit coordinates (a = ln beta,
// s = sqrt(1 - e^{beta mu})) match finite differences everywhere on [0, 1], including both ends.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "be_likelihood.h"
#include "elaston/stats/distributions.h"
#include "elaston/stats/polylog.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;
namespace ed = elaston::stats::detail;

namespace {

const double kS[] = {0.0, 1e-9, 1e-4, 9.9e-4, 1.01e-3, 0.05, 0.3, 0.7071, 0.70711, 0.9, 0.999, 1.0};

TEST(BeLikelihood, NormTermIsLnLiOverZ) {
  for (double s : kS) {
    if (s >= 1.0) continue;
    const double x = ed::xOfS(s);
    const double want = (x == 0.0 ? std::log(es::polylog(1.5, 1.0)) : es::logPolylogNegExp(1.5, x)) + x;
    EXPECT_NEAR(ed::beNormTerm(s).m, want, 2e-14) << "s = " << s;
  }
  EXPECT_NEAR(ed::beNormTerm(1.0).m, 0.0, 1e-15);  // Li(z)/z -> 1 as z -> 0
}

TEST(BeLikelihood, NormTermDerivativesMatchFiniteDifferences) {
  for (double s : kS) {
    const double h = 1e-5;
    // One-sided differences at the ends of [0, 1] (second order), central inside.
    double d1, d2;
    if (s - 2 * h < 0.0) {
      const double f0 = ed::beNormTerm(s).m, f1 = ed::beNormTerm(s + h).m, f2 = ed::beNormTerm(s + 2 * h).m;
      d1 = (-3 * f0 + 4 * f1 - f2) / (2 * h);
      const double g0 = ed::beNormTerm(s).ms, g1 = ed::beNormTerm(s + h).ms,
                   g2 = ed::beNormTerm(s + 2 * h).ms;
      d2 = (-3 * g0 + 4 * g1 - g2) / (2 * h);
    } else if (s + 2 * h > 1.0) {
      const double f0 = ed::beNormTerm(s).m, f1 = ed::beNormTerm(s - h).m, f2 = ed::beNormTerm(s - 2 * h).m;
      d1 = (3 * f0 - 4 * f1 + f2) / (2 * h);
      const double g0 = ed::beNormTerm(s).ms, g1 = ed::beNormTerm(s - h).ms,
                   g2 = ed::beNormTerm(s - 2 * h).ms;
      d2 = (3 * g0 - 4 * g1 + g2) / (2 * h);
    } else {
      d1 = (ed::beNormTerm(s + h).m - ed::beNormTerm(s - h).m) / (2 * h);
      d2 = (ed::beNormTerm(s + h).ms - ed::beNormTerm(s - h).ms) / (2 * h);
    }
    const auto nt = ed::beNormTerm(s);
    EXPECT_NEAR(nt.ms, d1, 1e-7 * (1 + std::fabs(d1))) << "s = " << s;
    EXPECT_NEAR(nt.mss, d2, 1e-6 * (1 + std::fabs(d2))) << "s = " << s;
  }
}

TEST(BeLikelihood, ValueIsTheSumOfLogPdfs) {
  es::Rng rng(11);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 2000, rng);
  const auto data = ed::makeBeData(e);
  for (double s : {1e-6, 0.2, 0.8, 0.999}) {
    const double beta = 4.0;
    const auto law = es::BoseEinsteinEnergy::fromFugacityLog(beta, ed::xOfS(s));
    double direct = 0.0;
    for (double v : e) direct += law.logPdf(v);
    EXPECT_NEAR(ed::evaluateBe(data, std::log(beta), s, true).logL, direct, 1e-10 * std::fabs(direct)) << s;
    EXPECT_NEAR(ed::evaluateBe(data, std::log(beta), s, false).logL, direct, 1e-10 * std::fabs(direct)) << s;
  }
  // s = 1 is exactly the Maxwell-Boltzmann likelihood.
  const es::MaxwellBoltzmannEnergy mb(4.0);
  double direct = 0.0;
  for (double v : e) direct += mb.logPdf(v);
  EXPECT_NEAR(ed::evaluateBe(data, std::log(4.0), 1.0, true).logL, direct, 1e-10 * std::fabs(direct));
}

TEST(BeLikelihood, GradientAndHessianMatchFiniteDifferences) {
  es::Rng rng(12);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 2000, rng);
  const auto data = ed::makeBeData(e);
  const double a = std::log(4.5);
  for (double s : {0.0, 1e-5, 0.1, 0.5, 0.9, 1.0}) {
    const double h = 1e-6;
    const auto ev = ed::evaluateBe(data, a, s, true);
    auto at = [&](double da, double ds) { return ed::evaluateBe(data, a + da, s + ds, true); };
    const double sp = std::min(1.0, s + h), sm = std::max(0.0, s - h);
    const auto pa = at(h, 0), ma = at(-h, 0), ps = at(0, sp - s), ms = at(0, sm - s);
    EXPECT_NEAR(ev.ga, (pa.logL - ma.logL) / (2 * h), 1e-5 * (1 + std::fabs(ev.ga))) << s;
    EXPECT_NEAR(ev.gs, (ps.logL - ms.logL) / (sp - sm), 1e-4 * (1 + std::fabs(ev.gs))) << s;
    EXPECT_NEAR(ev.haa, (pa.ga - ma.ga) / (2 * h), 1e-5 * (1 + std::fabs(ev.haa))) << s;
    EXPECT_NEAR(ev.has, (pa.gs - ma.gs) / (2 * h), 1e-5 * (1 + std::fabs(ev.has))) << s;
    EXPECT_NEAR(ev.hss, (ps.gs - ms.gs) / (sp - sm), 1e-4 * (1 + std::fabs(ev.hss))) << s;
  }
}

}  // namespace
