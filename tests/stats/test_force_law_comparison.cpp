// The comparison table of the force laws: on forces drawn from one law (in an arbitrary force
// unit, normalised by their own sample mean as the pipeline does) the table prefers that law; the table's
// numbers obey their definitions; every ln L is on f; units scale out; zero forces are dropped and counted;
// the tail is reported apart; bad input is named. Outcomes are printed ("[ table ]").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/force_law_sampling.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/format.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;
using Kind = es::ForceLawKind;

namespace {

constexpr std::size_t kN = 30000;

const es::ForceLawScore& row(const es::ForceLawComparison& c, Kind k) {
  for (const auto& s : c.scores)
    if (s.law == k) return s;
  throw std::logic_error("missing row");
}

std::vector<double> inUnit(std::vector<double> f, double unit) {
  for (double& v : f) v *= unit;
  return f;
}

void print(const char* what, const es::ForceLawComparison& c) {
  std::printf("[ table ] %s: best %s, runner-up %s, dAICc = %.1f (%s)\n", what, es::toString(c.bestByAicc),
              es::toString(c.runnerUp), c.margin, c.strength.c_str());
}

// Data drawn from `truth` must be preferred by AICc and BIC, decisively, robustly to the unit count.
void expectPreferred(const std::vector<double>& forces, Kind truth, const char* what) {
  const auto c = es::compareForceLaws(forces);
  print(what, c);
  ASSERT_TRUE(c.ok);
  for (const auto& s : c.scores) EXPECT_TRUE(s.ok) << what << ": " << s.name << " " << s.message;
  EXPECT_EQ(c.bestByAicc, truth) << what << ": " << c.verdict;
  EXPECT_EQ(c.bestByBic, truth) << what;
  EXPECT_GT(c.margin, 10.0) << what;
  EXPECT_EQ(c.strength, "decisive");
  EXPECT_TRUE(c.robustToUnitCount) << what;
  EXPECT_NE(c.verdict.find(std::string("AICc prefers ") + es::displayName(truth)), std::string::npos)
      << c.verdict;
}

TEST(ForceLawComparison, EachLawsDataPreferThatLaw) {
  es::Rng rng(731);
  // Self-consistent members (mean 1) so that dividing by the sample mean leaves the law unchanged; the
  // force unit is arbitrary. BE at the letter's beta mu = -0.0287; Radjai a = 0.2 (b = 1.2); q-model N = 3;
  // Mueth at the published b = 0.75 (c = 1.463 for mean 1).
  expectPreferred(
      inUnit(es::sampleBoseEinsteinForce(es::boseEinsteinInF(0.69, -0.0287 / 0.69), kN, rng), 60.0),
      Kind::BoseEinstein, "BE data");
  expectPreferred(inUnit(es::sampleRadjai(es::RadjaiLaw::withUnitMean(0.2), kN, rng), 60.0), Kind::Radjai,
                  "Radjai data");
  expectPreferred(inUnit(es::sampleQModel(es::QModelLaw(3.0), kN, rng), 60.0), Kind::QModel, "q-model data");
  expectPreferred(inUnit(es::sampleMueth(es::MuethLaw::withUnitMean(0.75), kN, rng), 60.0), Kind::Mueth,
                  "Mueth data");
}

TEST(ForceLawComparison, MaxwellBoltzmannDataPreferMbOrADegenerateBe) {
  // MB is BE's boundary (mu -> -inf): on MB data either MB wins or the BE fit runs to the MB limit and says
  // so (as for energies, test_model_comparison); none of the rival laws may win.
  es::Rng rng(732);
  const auto c = es::compareForceLaws(
      inUnit(es::sampleMaxwellBoltzmannForce(es::maxwellBoltzmannInF(1.27), kN, rng), 60.0));
  print("MB data", c);
  ASSERT_TRUE(c.ok);
  EXPECT_TRUE(c.bestByAicc == Kind::MaxwellBoltzmann || c.boseEinstein.ml.degenerateToMB) << c.verdict;
  EXPECT_TRUE(c.bestByAicc == Kind::MaxwellBoltzmann || c.bestByAicc == Kind::BoseEinstein);
  for (Kind k : {Kind::Radjai, Kind::QModel, Kind::Mueth}) EXPECT_GT(row(c, k).deltaAicc, 100.0);
  if (c.boseEinstein.ml.degenerateToMB) {
    EXPECT_NE(c.verdict.find("BE: indistinguishable from MB"), std::string::npos);
  }
}

TEST(ForceLawComparison, TableNumbersFollowTheirDefinitionsOnTheSameVariable) {
  es::Rng rng(733);
  const auto forces = inUnit(es::sampleQModel(es::QModelLaw(2.2), 5000, rng), 37.0);
  const auto c = es::compareForceLaws(forces);
  ASSERT_EQ(c.scores.size(), 5u);
  const double n = 5000;
  double wsum = 0.0, minAicc = HUGE_VAL;
  for (const auto& s : c.scores) minAicc = std::min(minAicc, s.aicc);
  const int expectedK[] = {2, 1, 2, 1, 2};
  const int expectedKUnit[] = {2, 1, 3, 2, 3};
  for (std::size_t i = 0; i < c.scores.size(); ++i) {
    const auto& s = c.scores[i];
    ASSERT_TRUE(s.ok) << s.name;
    EXPECT_EQ(static_cast<std::size_t>(s.law), i);
    EXPECT_EQ(s.name, es::toString(s.law));
    EXPECT_EQ(s.parameters, expectedK[i]) << s.name;
    EXPECT_EQ(s.parametersWithUnit, expectedKUnit[i]) << s.name;
    const double k = s.parameters;
    EXPECT_NEAR(s.aicc, -2 * s.logLikelihood + 2 * k + 2 * k * (k + 1) / (n - k - 1), 1e-6);
    EXPECT_NEAR(s.bic, -2 * s.logLikelihood + k * std::log(n), 1e-6);
    EXPECT_NEAR(s.deltaAicc, s.aicc - minAicc, 1e-9);
    EXPECT_GE(s.deltaBic, 0.0);
    EXPECT_GT(s.ks, 0.0);
    EXPECT_FALSE(s.estimates.empty());
    for (const auto& e : s.estimates) EXPECT_TRUE(std::isfinite(e.value)) << s.name << " " << e.name;
    wsum += s.akaikeWeight;
  }
  EXPECT_NEAR(wsum, 1.0, 1e-12);
  EXPECT_EQ(c.n, 5000u);
  EXPECT_EQ(c.droppedZeroForces, 0u);

  // Every ln L is sum_i ln P(f_i) with f = F / <F> and the law's own pdf in f (Jacobians included).
  std::vector<double> f(forces);
  for (double& v : f) v /= c.meanForce;
  auto sumLog = [&](const std::function<double(double)>& logPdf) {
    double l = 0.0;
    for (double v : f) l += logPdf(v);
    return l;
  };
  const auto be = es::boseEinsteinInF(c.boseEinstein.ml.beta, c.boseEinstein.ml.mu);
  const auto mb = es::maxwellBoltzmannInF(c.maxwellBoltzmann.ml.beta);
  const es::RadjaiLaw radjai(c.radjai.a, c.radjai.b);
  const es::QModelLaw q(c.qModel.n);
  const es::MuethLaw mueth(c.mueth.b, c.mueth.c);
  const double tol = 1e-8 * n;
  EXPECT_NEAR(row(c, Kind::BoseEinstein).logLikelihood, sumLog([&](double v) { return be.logPdf(v); }), tol);
  EXPECT_NEAR(row(c, Kind::MaxwellBoltzmann).logLikelihood, sumLog([&](double v) { return mb.logPdf(v); }),
              tol);
  EXPECT_NEAR(row(c, Kind::Radjai).logLikelihood, sumLog([&](double v) { return radjai.logPdf(v); }), tol);
  EXPECT_NEAR(row(c, Kind::QModel).logLikelihood, sumLog([&](double v) { return q.logPdf(v); }), tol);
  EXPECT_NEAR(row(c, Kind::Mueth).logLikelihood, sumLog([&](double v) { return mueth.logPdf(v); }), tol);
}

TEST(ForceLawComparison, TheForceUnitScalesOutAndBeIsReportedInEnergyUnits) {
  // Forces of the letter's BE law (beta = 5.13, mu = -0.0056, Kn = 1e4). The table on F and on 1e3 F is the
  // same; with Kn given, beta and mu in energy units equal the energy fit on E = F^2 / (2 Kn) exactly (ML
  // is equivariant, so the sampling noise of <F> cancels).
  es::Rng rng(734);
  const double kn = 1e4;
  const auto energies = es::sampleBoseEinstein(es::BoseEinsteinEnergy(5.13, -0.0056), 20000, rng);
  const auto forces = es::forcesFromEnergies(energies, kn);
  es::ForceLawOptions o;
  o.kn = kn;
  const auto a = es::compareForceLaws(forces, o);
  const auto b = es::compareForceLaws(inUnit(forces, 1e3));
  for (std::size_t i = 0; i < a.scores.size(); ++i) {
    EXPECT_NEAR(a.scores[i].logLikelihood, b.scores[i].logLikelihood, 1e-6) << a.scores[i].name;
    EXPECT_NEAR(a.scores[i].akaikeWeight, b.scores[i].akaikeWeight, 1e-9);
  }
  EXPECT_NEAR(b.meanForce / a.meanForce, 1e3, 1e-9);
  EXPECT_EQ(a.bestByAicc, Kind::BoseEinstein) << a.verdict;
  const auto direct = es::fitBoseEinsteinMl(energies);
  const auto& est = row(a, Kind::BoseEinstein).estimates;
  ASSERT_EQ(est.size(), 4u);
  EXPECT_EQ(est[2].name, "beta");
  EXPECT_EQ(est[3].name, "mu");
  EXPECT_NEAR(est[2].value / direct.beta, 1.0, 1e-6);
  EXPECT_NEAR(est[3].value / direct.mu, 1.0, 1e-5);
  EXPECT_NEAR(est[2].error / direct.betaError, 1.0, 1e-4);
  EXPECT_NEAR(est[3].error / direct.muError, 1.0, 1e-4);
  EXPECT_NEAR(est[2].value, 5.13, 3 * est[2].error);
  EXPECT_NEAR(est[3].value, -0.0056, 3 * est[3].error);
}

TEST(ForceLawComparison, ZeroForcesAreDroppedAndCounted) {
  es::Rng rng(735);
  auto forces = inUnit(es::sampleQModel(es::QModelLaw(3.0), 3000, rng), 5.0);
  const auto clean = es::compareForceLaws(forces);
  forces.insert(forces.begin() + 17, 4, 0.0);
  const auto c = es::compareForceLaws(forces);
  EXPECT_EQ(c.droppedZeroForces, 4u);
  EXPECT_EQ(c.n, 3000u);
  EXPECT_DOUBLE_EQ(c.meanForce, clean.meanForce);  // <F> over the forces used
  EXPECT_DOUBLE_EQ(row(c, Kind::QModel).logLikelihood, row(clean, Kind::QModel).logLikelihood);
  EXPECT_NE(c.verdict.find("4 zero forces dropped"), std::string::npos) << c.verdict;
}

TEST(ForceLawComparison, TheTailIsReportedApartFromTheTable) {
  es::Rng rng(736);
  const auto forces = inUnit(es::sampleQModel(es::QModelLaw(3.0), kN, rng), 60.0);
  es::ForceLawOptions o;
  o.tail.threshold = 1.5;
  const auto c = es::compareForceLaws(forces, o);
  ASSERT_TRUE(c.tailFitted) << c.tailMessage;
  EXPECT_EQ(c.scores.size(), 5u);  // no tail row
  // The same estimator on the same f as fitForceTail.
  const auto t = es::fitForceTail(forces, o.tail);
  EXPECT_DOUBLE_EQ(c.tail.alpha, t.alpha);
  EXPECT_DOUBLE_EQ(c.tail.threshold, 1.5);
  EXPECT_EQ(c.tail.nTail, t.nTail);
  EXPECT_NE(c.verdict.find("conditional law on f > 1.5"), std::string::npos) << c.verdict;
  EXPECT_NE(c.verdict.find("alpha = "), std::string::npos);
  // A threshold above every force: the tail is not fitted, the table still is (no exception).
  o.tail.threshold = 1e6;
  const auto none = es::compareForceLaws(forces, o);
  EXPECT_TRUE(none.ok);
  EXPECT_FALSE(none.tailFitted);
  EXPECT_NE(none.tailMessage.find("lie above threshold"), std::string::npos) << none.tailMessage;
  EXPECT_NE(none.verdict.find("Tail not fitted"), std::string::npos);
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

TEST(ForceLawComparison, BadInputIsNamed) {
  std::vector<double> f(40);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 1.0 + 0.1 * static_cast<double>(i);
  auto neg = f, nan = f;
  neg[3] = -1.0;
  nan[7] = NAN;
  expectInvalid([&] { es::compareForceLaws(neg); }, {"compareForceLaws", "forces[3] = -1", ">= 0"});
  expectInvalid([&] { es::compareForceLaws(nan); }, {"forces[7] = nan"});
  expectInvalid([&] { es::compareForceLaws(std::vector<double>{}); }, {"0 forces > 0", "at least 10"});
  std::vector<double> zeros(f);
  for (std::size_t i = 5; i < zeros.size(); ++i) zeros[i] = 0.0;
  expectInvalid([&] { es::compareForceLaws(zeros); }, {"5 forces > 0", "at least 10"});
  expectInvalid([&] { es::compareForceLaws(std::vector<double>(20, 3.0)); }, {"all 20 forces > 0 equal 3"});
  es::ForceLawOptions o;
  o.kn = -1.0;
  expectInvalid([&] { es::compareForceLaws(f, o); }, {"options.kn = -1"});
  o = {};
  o.tail.threshold = 0.0;
  expectInvalid([&] { es::compareForceLaws(f, o); }, {"options.tail.threshold = 0"});
  o = {};
  o.tail.prefactorPower = -2.0;
  expectInvalid([&] { es::compareForceLaws(f, o); }, {"options.tail.prefactorPower = -2", "> -1"});
}

}  // namespace
