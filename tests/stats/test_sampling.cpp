// The samplers draw from the laws they claim (KS against the exact cdf, moments), deterministically.
#include <gsl/gsl_sf_gamma.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/model.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "test_support.h"

namespace es = elaston::stats;

namespace {

// sqrt(n) D exceeds 1.95 with probability 0.1% under the null (Kolmogorov law); these are fixed-seed
// draws, so a failure means a wrong sampler (or, once in a thousand seeds, bad luck: then look closer).
constexpr double kKsCritical = 1.95;

template <class Law>
void expectSampleFollows(const std::vector<double>& v, const Law& law, const char* what) {
  const double n = static_cast<double>(v.size());
  const double d = es::ksDistance(std::span<const double>(v), [&](double e) { return law.cdf(e); });
  EXPECT_LT(std::sqrt(n) * d, kKsCritical) << what << ": KS D = " << d;
  // Sample mean within 4 standard errors of the law's mean.
  const double sd = es::testing::stddev(v);
  EXPECT_NEAR(es::testing::mean(v), law.mean(), 4.0 * sd / std::sqrt(n)) << what;
}

TEST(Rng, IsTheStandardMt19937_64AndMapsIntoTheOpenUnitInterval) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 is 9981545732273789042.
  es::Rng rng(5489u);
  std::uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = rng.raw();
  EXPECT_EQ(v, 9981545732273789042ULL);
  es::Rng r2(1);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r2.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 1e5, 0.5, 4 * 0.2887 / std::sqrt(1e5));
  EXPECT_NE(es::Rng::deriveSeed(7, 0), es::Rng::deriveSeed(7, 1));
}

TEST(Sampling, BoseEinsteinMixtureSamplerFollowsTheCdf) {
  es::Rng rng(20240611);
  for (double x : {0.0, 1e-6, 0.0287, 0.5, 2.0, 30.0}) {
    const auto law = es::BoseEinsteinEnergy::fromFugacityLog(5.13, x);
    const auto v = es::sampleBoseEinstein(law, 200000, rng);
    expectSampleFollows(v, law, "BE");
  }
}

TEST(Sampling, InverseCdfSamplerAgreesWithTheLaw) {
  es::Rng rng(99);
  const es::BoseEinsteinEnergy be(5.13, -0.0056);
  expectSampleFollows(es::sampleByInverseCdf(be, 20000, rng), be, "BE by inversion");
  const es::GammaEnergy g(0.6, 2.0);
  expectSampleFollows(es::sampleByInverseCdf(g, 20000, rng), g, "gamma by inversion");
}

TEST(Sampling, MaxwellBoltzmannAndGammaSamplers) {
  es::Rng rng(7);
  const es::MaxwellBoltzmannEnergy mb(5.13);
  expectSampleFollows(es::sampleMaxwellBoltzmann(mb, 200000, rng), mb, "MB");
  for (double shape : {0.4, 1.0, 2.5, 12.0}) {
    const es::GammaEnergy g(shape, 3.0);
    expectSampleFollows(es::sampleGamma(g, 200000, rng), g, "gamma");
  }
}

TEST(Sampling, SameSeedSameSample) {
  es::Rng a(42), b(42);
  const es::BoseEinsteinEnergy be(1.0, -0.1);
  EXPECT_EQ(es::sampleBoseEinstein(be, 1000, a), es::sampleBoseEinstein(be, 1000, b));
}

TEST(Sampling, StretchedExponentialTail) {
  es::Rng rng(3);
  for (double power : {0.0, 2.0}) {
    const double c = 1.3, alpha = 1.7, f0 = 1.2;
    const auto v = es::sampleStretchedExponentialTail(c, alpha, f0, power, 100000, rng);
    const double a = (power + 1.0) / alpha;
    const double q0 = gsl_sf_gamma_inc_Q(a, c * std::pow(f0, alpha));
    const double d = es::ksDistance(std::span<const double>(v), [&](double f) {
      return 1.0 - gsl_sf_gamma_inc_Q(a, c * std::pow(f, alpha)) / q0;
    });
    EXPECT_LT(std::sqrt(1e5) * d, kKsCritical) << power;
    for (double f : v) ASSERT_GE(f, f0);
  }
}

TEST(Sampling, EnergyForceMaps) {
  const std::vector<double> e{0.0, 0.5, 2.0};
  const auto f = es::forcesFromEnergies(e, 1e4);
  EXPECT_DOUBLE_EQ(f[1], 100.0);
  const auto back = es::energiesFromForces(f, 1e4);
  for (std::size_t i = 0; i < e.size(); ++i) EXPECT_NEAR(back[i], e[i], 1e-15);
  EXPECT_THROW(es::forcesFromEnergies(std::vector<double>{1.0, -0.1}, 1e4), es::InvalidInput);
  EXPECT_THROW(es::forcesFromEnergies(e, 0.0), es::InvalidInput);
  EXPECT_THROW(es::energiesFromForces(std::vector<double>{NAN}, 1e4), es::InvalidInput);
}

}  // namespace
