// Bad input: empty data, all-equal values, negative or NaN values, too few points, a fit that does
// not converge: a clear error naming the value and the accepted range, or a result flagged as failed;
// never an abort.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_gamma.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "elaston/stats/stats.h"

namespace es = elaston::stats;

namespace {

// Runs f, expects InvalidInput, and checks that every fragment appears in the message.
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

using V = std::vector<double>;

TEST(BadInput, EmptyData) {
  expectInvalid([] { es::fitBoseEinsteinMl(V{}); }, {"fitBoseEinsteinMl", "0 energies", "at least 10"});
  expectInvalid([] { es::fitMaxwellBoltzmannMl(V{}); }, {"at least 10"});
  expectInvalid([] { es::fitGammaMl(V{}); }, {"at least 10"});
  expectInvalid([] { es::compareModels(V{}); }, {"at least 10"});
  expectInvalid([] { es::Histogram::fromData(V{}); }, {"no data"});
  expectInvalid([] { es::fitForceTail(V{}); }, {"no forces"});
  expectInvalid(
      [] {
        es::bootstrapGoodnessOfFit(V{}, es::ModelKind::BoseEinstein, {10, 1});
      },
      {"at least 10"});
}

TEST(BadInput, AllValuesEqual) {
  const V same(50, 0.25);
  expectInvalid([&] { es::fitBoseEinsteinMl(same); }, {"all 50 energies equal 0.25", "two distinct"});
  expectInvalid([&] { es::fitGammaMl(same); }, {"all 50 energies equal 0.25"});
  expectInvalid([&] { es::fitMaxwellBoltzmannMl(same); }, {"all 50 energies equal"});
  expectInvalid([&] { es::Histogram::fromData(same); }, {"all 50 values equal", "explicit range"});
}

TEST(BadInput, NegativeZeroNanAndInfiniteValuesAreNamed) {
  V e(20, 0.1);
  for (std::size_t i = 0; i < e.size(); ++i) e[i] += 0.01 * static_cast<double>(i);
  V neg = e, zero = e, nan = e, inf = e;
  neg[3] = -0.5;
  zero[4] = 0.0;
  nan[5] = NAN;
  inf[6] = INFINITY;
  expectInvalid([&] { es::fitBoseEinsteinMl(neg); }, {"energies[3] = -0.5", "finite and > 0"});
  expectInvalid([&] { es::fitBoseEinsteinMl(zero); }, {"energies[4] = 0", "> 0"});
  expectInvalid([&] { es::fitGammaMl(nan); }, {"energies[5] = nan"});
  expectInvalid([&] { es::fitMaxwellBoltzmannMl(inf); }, {"energies[6] = inf"});
  expectInvalid([&] { es::forcesFromEnergies(neg, 1e4); }, {"energies[3] = -0.5", ">= 0"});
  expectInvalid([&] { es::Histogram::fromData(nan); }, {"data[5] = nan"});
  expectInvalid([&] { es::fitForceTail(neg); }, {"forces[3] = -0.5"});
}

TEST(BadInput, TooFewPoints) {
  expectInvalid([] { es::fitBoseEinsteinMl(V{0.1, 0.2, 0.3}); }, {"3 energies given", "at least 10"});
  expectInvalid([] { es::fitLine(V{1.0}, V{2.0}); }, {"at least 2"});
  es::HistogramOptions o;
  o.bins = 2;
  const auto h = es::Histogram::fromData(V{0.1, 0.2, 0.3, 0.4}, o);
  expectInvalid([&] { es::fitHistogram(h, es::ModelKind::BoseEinstein); }, {"usable bins", "at least 4"});
}

TEST(BadInput, ParametersOutOfRange) {
  expectInvalid([] { es::BoseEinsteinEnergy(5.13, 0.01); }, {"mu = 0.01", "[-inf, 0]"});
  expectInvalid([] { es::BoseEinsteinEnergy(-1.0, -0.1); }, {"beta = -1", "> 0"});
  expectInvalid([] { es::GammaEnergy(1.0, 0.0); }, {"rate = 0"});
  expectInvalid([] { es::polylog(1.5, 2.0); }, {"z = 2", "0 <= z <= 1"});
  expectInvalid([] { es::BoseEinsteinForce(es::BoseEinsteinEnergy(1.0, -1.0), 0.0); }, {"kn = 0"});
  expectInvalid([] { es::MaxwellBoltzmannEnergy(1.0).quantile(2.0); }, {"p = 2", "0 <= p <= 1"});
}

TEST(BadInput, NonConvergenceIsAFlaggedResult) {
  es::Rng rng(81);
  const auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 500, rng);
  es::MlOptions o;
  o.maxIterations = 1;
  const auto f = es::fitBoseEinsteinMl(e, o);
  EXPECT_FALSE(f.ok);
  EXPECT_FALSE(f.message.empty());
  es::HistogramFitOptions h;
  h.maxIterations = 1;
  const auto g = es::fitHistogram(es::Histogram::fromData(e), es::ModelKind::BoseEinstein, h);
  EXPECT_FALSE(g.ok);
  EXPECT_NE(g.message.find("GSL"), std::string::npos) << g.message;
}

TEST(BadInput, GslErrorsReturnStatusInsteadOfAborting) {
  // Any stats entry point switches GSL's abort-on-error handler off; a GSL domain error then returns a
  // status. (With the default handler this call would abort the test process.)
  es::polylog(1.5, 0.5);
  gsl_sf_result r;
  EXPECT_NE(gsl_sf_gamma_e(-1.0, &r), GSL_SUCCESS);
  es::initGsl();  // idempotent
  es::initGsl();
  EXPECT_NE(gsl_sf_gamma_e(-2.0, &r), GSL_SUCCESS);
}

}  // namespace
