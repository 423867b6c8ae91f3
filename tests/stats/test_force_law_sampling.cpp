// Samplers of the force laws in f: each sampler against its law's cdf (Kolmogorov-Smirnov with
// known parameters, so the classical p-value applies) and its mean; the rejection sampler of Mueth's law
// against inversion of its cdf.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "elaston/stats/force_law_sampling.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/model.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "test_support.h"

namespace es = elaston::stats;

namespace {

constexpr std::size_t kN = 20000;
// sqrt(n) D > 1.95 has probability 0.001 under the law (Kolmogorov), so a correct sampler fails by chance
// in 1 of 1000 (seeds fixed).
const double kKsLimit = 1.95 / std::sqrt(static_cast<double>(kN));

template <class Law>
void checkSample(const std::vector<double>& f, const Law& law, const std::string& what) {
  ASSERT_EQ(f.size(), kN) << what;
  EXPECT_LT(es::ksDistance(f, [&](double v) { return law.cdf(v); }), kKsLimit) << what;
  // Mean within 4 standard errors (sample standard deviation as the scale).
  EXPECT_NEAR(es::testing::mean(f), law.mean(), 4.0 * es::testing::stddev(f) / std::sqrt(double(kN))) << what;
  for (double v : f) ASSERT_TRUE(std::isfinite(v) && v >= 0.0) << what;
}

TEST(ForceLawSampling, RadjaiByInversion) {
  es::Rng rng(701);
  for (double a : {-0.8, 0.0, 0.3, 0.8}) {
    const es::RadjaiLaw law(a, 1.4);
    checkSample(es::sampleRadjai(law, kN, rng), law, "Radjai a = " + std::to_string(a));
  }
}

TEST(ForceLawSampling, QModelByGammaVariates) {
  es::Rng rng(702);
  for (double n : {0.6, 1.0, 3.0, 7.5}) {
    const es::QModelLaw law(n);
    checkSample(es::sampleQModel(law, kN, rng), law, "q-model N = " + std::to_string(n));
  }
}

TEST(ForceLawSampling, MuethByRejectionAgreesWithItsCdfAndWithInversion) {
  es::Rng rng(703);
  for (double b : {-1.0, 0.0, 0.75, 1.0}) {
    const es::MuethLaw law(b, 1.5);
    const std::string what = "Mueth b = " + std::to_string(b);
    checkSample(es::sampleMueth(law, kN, rng), law, what);
    checkSample(es::sampleByInverseCdf(law, kN, rng), law, what + " (inversion)");
  }
}

TEST(ForceLawSampling, BoseEinsteinAndMaxwellBoltzmannInF) {
  es::Rng rng(704);
  const auto be = es::boseEinsteinInF(0.69, -0.04);
  checkSample(es::sampleBoseEinsteinForce(be, kN, rng), be, "BE in f");
  const auto mb = es::maxwellBoltzmannInF(1.1);
  checkSample(es::sampleMaxwellBoltzmannForce(mb, kN, rng), mb, "MB in f");
}

}  // namespace
