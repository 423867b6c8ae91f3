// Calibration of the reported errors over repeats: 200 data sets of 1e4 values drawn from each
// law with fixed seeds, each fitted. The spread of the estimates must match the mean reported error (the
// observed information) within 15% (200 repeats estimate a standard deviation to 5%: a 3-sigma band), and
// the mean estimate must lie within 3 standard errors of the truth. The measured ratios are printed.
// The tail exponent is checked the same way on forces normalised by their own sample mean (the pipeline's
// path), so that the noise of <F> is part of the test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "elaston/stats/force_law_fit.h"
#include "elaston/stats/force_law_sampling.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "elaston/stats/tail_fit.h"
#include "test_support.h"

namespace es = elaston::stats;
using es::testing::mean;
using es::testing::stddev;

namespace {

constexpr int kRepeats = 200;
constexpr std::size_t kN = 10000;

struct Series {
  std::vector<double> value, error;
};

void expectCalibrated(const Series& s, double truth, const std::string& what, double band = 0.15) {
  ASSERT_EQ(s.value.size(), static_cast<std::size_t>(kRepeats)) << what << ": some fits failed";
  const double sigma = mean(s.error);
  const double ratio = stddev(s.value) / sigma;
  const double bias = (mean(s.value) - truth) / (sigma / std::sqrt(double(kRepeats)));
  std::printf("[ calib ] %-22s spread / reported sigma = %.3f, bias = %+.2f standard errors\n", what.c_str(),
              ratio, bias);
  EXPECT_NEAR(ratio, 1.0, band) << what;
  EXPECT_LT(std::fabs(bias), 3.0) << what;
}

es::MlOptions noKs() {
  es::MlOptions o;
  o.computeKs = false;
  return o;
}

TEST(ForceLawRecovery, RadjaiErrorsAreCalibrated) {
  es::Rng rng(721);
  const es::RadjaiLaw law = es::RadjaiLaw::withUnitMean(0.2);
  Series a, b;
  for (int r = 0; r < kRepeats; ++r) {
    const auto fit = es::fitRadjaiMl(es::sampleRadjai(law, kN, rng), noKs());
    if (!fit.ok) continue;
    a.value.push_back(fit.a);
    a.error.push_back(fit.aError);
    b.value.push_back(fit.b);
    b.error.push_back(fit.bError);
  }
  expectCalibrated(a, law.a(), "Radjai a");
  expectCalibrated(b, law.b(), "Radjai b");
}

TEST(ForceLawRecovery, QModelErrorsAreCalibrated) {
  es::Rng rng(722);
  Series n;
  for (int r = 0; r < kRepeats; ++r) {
    const auto fit = es::fitQModelMl(es::sampleQModel(es::QModelLaw(3.0), kN, rng), noKs());
    if (!fit.ok) continue;
    n.value.push_back(fit.n);
    n.error.push_back(fit.nError);
  }
  expectCalibrated(n, 3.0, "q-model N");
}

TEST(ForceLawRecovery, MuethErrorsAreCalibrated) {
  es::Rng rng(723);
  const es::MuethLaw law(0.75, 1.5);
  Series b, c, a;
  for (int r = 0; r < kRepeats; ++r) {
    const auto fit = es::fitMuethMl(es::sampleMueth(law, kN, rng), noKs());
    if (!fit.ok || fit.bAtBound) continue;
    b.value.push_back(fit.b);
    b.error.push_back(fit.bError);
    c.value.push_back(fit.c);
    c.error.push_back(fit.cError);
    a.value.push_back(fit.a);
    a.error.push_back(fit.aError);
  }
  expectCalibrated(b, 0.75, "Mueth b");
  expectCalibrated(c, 1.5, "Mueth c");
  expectCalibrated(a, law.a(), "Mueth a (derived)");
}

TEST(ForceLawRecovery, TailExponentOnSampleNormalisedForces) {
  // P(f) ~ exp(-k f^alpha) over the whole range with mean 1; forces in an arbitrary unit, normalised by
  // their own sample mean inside fitForceTail. Drawn as f = (t / k)^(1/alpha), t ~ Gamma(1/alpha).
  const double alpha = 1.7;
  const double k = std::pow(std::tgamma(2.0 / alpha) / std::tgamma(1.0 / alpha), alpha);
  es::Rng rng(724);
  Series al;
  for (int r = 0; r < kRepeats; ++r) {
    std::vector<double> forces(kN);
    for (double& v : forces) v = 60.0 * std::pow(rng.gamma(1.0 / alpha) / k, 1.0 / alpha);
    const auto t = es::fitForceTail(forces, {});
    if (!t.ok) continue;
    al.value.push_back(t.alpha);
    al.error.push_back(t.alphaError);
  }
  expectCalibrated(al, alpha, "tail alpha (f0 = 1)");
}

}  // namespace
