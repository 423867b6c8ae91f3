// Histogram: binning, normalisation, Poisson errors, the automatic rule, merging of empty bins.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "elaston/stats/errors.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;

namespace {

TEST(Histogram, LinearBinsCountsDensityAndPoissonErrors) {
  const std::vector<double> v{0.0, 0.1, 0.25, 0.5, 0.5, 0.99, 1.0, 1.5, -0.2};
  es::HistogramOptions o;
  o.bins = 4;
  o.lo = 0.0;
  o.hi = 1.0;
  const auto h = es::Histogram::fromData(v, o);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h.counts(), (std::vector<std::size_t>{2, 1, 2, 2}));  // 0.25 opens bin 1; 1.0 is in the last bin
  EXPECT_EQ(h.underflow(), 1u);
  EXPECT_EQ(h.overflow(), 1u);
  EXPECT_EQ(h.total(), v.size());
  // density = count / (N width): normalised by all values given, so out-of-range values lower it.
  EXPECT_DOUBLE_EQ(h.density(0), 2.0 / (9.0 * 0.25));
  EXPECT_DOUBLE_EQ(h.densityError(0), std::sqrt(2.0) / (9.0 * 0.25));
  EXPECT_DOUBLE_EQ(h.center(1), 0.375);
  double integral = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) integral += h.density(i) * h.width(i);
  EXPECT_NEAR(integral, 7.0 / 9.0, 1e-15);
}

TEST(Histogram, LogarithmicBinsHaveGeometricEdgesAndCenters) {
  const std::vector<double> v{1e-3, 2e-3, 0.05, 0.9, 3.0, 10.0};
  es::HistogramOptions o;
  o.scale = es::BinScale::Logarithmic;
  o.bins = 4;
  o.lo = 1e-3;
  o.hi = 10.0;
  const auto h = es::Histogram::fromData(v, o);
  for (std::size_t i = 0; i <= 4; ++i)
    EXPECT_NEAR(h.edges()[i], std::pow(10.0, -3.0 + static_cast<double>(i)), 1e-15 * h.edges()[i] * 10);
  EXPECT_NEAR(h.center(0), std::sqrt(1e-3 * 1e-2), 1e-16);
  EXPECT_EQ(std::accumulate(h.counts().begin(), h.counts().end(), std::size_t{0}), v.size());
}

TEST(Histogram, SampledDensityApproximatesThePdf) {
  es::Rng rng(1);
  const es::MaxwellBoltzmannEnergy law(2.0);
  const auto e = es::sampleMaxwellBoltzmann(law, 200000, rng);
  const auto h = es::Histogram::fromData(e);
  int checked = 0;
  for (const auto& b : h.bins(false)) {
    const double expected = (law.cdf(b.hi) - law.cdf(b.lo)) / (b.hi - b.lo);
    const double expectedCount = expected * 200000.0 * (b.hi - b.lo);
    if (expectedCount < 25.0) continue;  // Poisson, not Gaussian, below that: the band below would not apply
    ++checked;
    EXPECT_NEAR(b.density, expected, 5.0 * std::sqrt(expectedCount) / (200000.0 * (b.hi - b.lo)));
  }
  EXPECT_GT(checked, 50);
}

TEST(Histogram, FreedmanDiaconisRuleWithLimitsAndSturgesFallback) {
  // Uniform grid on [0, 1], n = 1000: IQR = 0.5 (to 1/999), h = 2 IQR n^(-1/3) = 0.1 -> 10 bins.
  std::vector<double> u(1000);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<double>(i) / 999.0;
  EXPECT_EQ(es::autoBinCount(u, 0.0, 1.0, 1, 1000), 10u);
  EXPECT_EQ(es::Histogram::fromData(u).size(), 10u);
  // Limits clamp the rule.
  EXPECT_EQ(es::autoBinCount(u, 0.0, 1.0, 20, 1000), 20u);
  EXPECT_EQ(es::autoBinCount(u, 0.0, 1.0, 1, 5), 5u);
  // IQR = 0 (most values equal): Sturges, ceil(log2 n) + 1 = 11 for n = 1000.
  std::vector<double> spike(1000, 1.0);
  spike[0] = 0.0;
  spike[999] = 2.0;
  EXPECT_EQ(es::autoBinCount(spike, 0.0, 2.0, 1, 1000), 11u);
  // Log scale applies the rule to ln(values): a log-uniform sample over 4 decades.
  std::vector<double> lu(1000);
  for (std::size_t i = 0; i < lu.size(); ++i) lu[i] = std::pow(10.0, 4.0 * static_cast<double>(i) / 999.0);
  es::HistogramOptions lo;
  lo.scale = es::BinScale::Logarithmic;
  EXPECT_EQ(es::Histogram::fromData(lu, lo).size(), 10u);
}

TEST(Histogram, MergingRemovesEmptyBinsAndKeepsTheTotal) {
  std::vector<double> v{0.05, 0.05, 0.15, 0.75, 0.95, 0.96, 0.97};
  es::HistogramOptions o;
  o.bins = 10;
  o.lo = 0.0;
  o.hi = 1.0;
  const auto h = es::Histogram::fromData(v, o);
  EXPECT_EQ(h.bins(true).size(), 4u);  // empty bins dropped for log axes / fits
  const auto m = h.mergedToMinCount(2);
  std::size_t sum = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_GE(m.counts()[i], 2u);
    sum += m.counts()[i];
  }
  EXPECT_EQ(sum, v.size());
  EXPECT_DOUBLE_EQ(m.edges().front(), 0.0);
  EXPECT_DOUBLE_EQ(m.edges().back(), 1.0);
  // Densities of merged bins still integrate to the in-range fraction.
  double integral = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) integral += m.density(i) * m.width(i);
  EXPECT_NEAR(integral, 1.0, 1e-15);
  // minCount 1 merges only the empty bins away.
  const auto m1 = h.mergedToMinCount(1);
  for (std::size_t c : m1.counts()) EXPECT_GE(c, 1u);
}

TEST(Histogram, BadInputIsRejectedWithTheValueNamed) {
  EXPECT_THROW(es::Histogram::fromData(std::vector<double>{}), es::InvalidInput);
  EXPECT_THROW(es::Histogram::fromData(std::vector<double>{1.0, NAN}), es::InvalidInput);
  EXPECT_THROW(es::Histogram::fromData(std::vector<double>{2.0, 2.0, 2.0}), es::InvalidInput);  // all equal
  es::HistogramOptions lg;
  lg.scale = es::BinScale::Logarithmic;
  EXPECT_THROW(es::Histogram::fromData(std::vector<double>{0.0, 1.0}, lg), es::InvalidInput);
  es::HistogramOptions bad;
  bad.lo = 1.0;
  bad.hi = 1.0;
  EXPECT_THROW(es::Histogram::fromData(std::vector<double>{1.0, 2.0}, bad), es::InvalidInput);
  EXPECT_THROW(es::Histogram::fromEdges(std::vector<double>{1.0}, {0.0, 2.0, 1.0}), es::InvalidInput);
  try {
    es::Histogram::fromData(std::vector<double>{1.0, -3.0, 2.0}, lg);
    FAIL();
  } catch (const es::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("data[1] = -3"), std::string::npos) << e.what();
  }
  // Explicit range: all-equal values are fine.
  es::HistogramOptions ok;
  ok.lo = 0.0;
  ok.hi = 4.0;
  ok.bins = 2;
  EXPECT_EQ(es::Histogram::fromData(std::vector<double>{2.0, 2.0}, ok).counts()[1], 2u);
}

}  // namespace
