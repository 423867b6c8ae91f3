// stats::FittedEnergyLaw: the law a Bose-Einstein or Maxwell-Boltzmann fit stands for, the one place of
// the rule that a Bose-Einstein fit with mu = -inf is its Maxwell-Boltzmann limit, and its force law.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/fitted_law.h"

namespace es = elaston::stats;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(FittedLaw, ABoseEinsteinFitWithAFiniteMuIsThatBoseEinsteinLaw) {
  const auto law = es::FittedEnergyLaw::boseEinstein(2.5, -0.3);
  ASSERT_TRUE(law);
  EXPECT_FALSE(law->isMaxwellBoltzmann());
  EXPECT_EQ(law->beta(), 2.5);
  EXPECT_EQ(law->mu(), -0.3);
  const es::BoseEinsteinEnergy be(2.5, -0.3);
  for (double e : {0.0, 1e-6, 0.1, 0.7, 3.0, 40.0}) EXPECT_EQ(law->pdf(e), be.pdf(e)) << e;
}

TEST(FittedLaw, AMuThatRoundedAboveZeroIsTheFamilysClosureMuZero) {
  const auto law = es::FittedEnergyLaw::boseEinstein(2.5, 1e-15);
  ASSERT_TRUE(law);
  EXPECT_EQ(law->mu(), 0.0);
  const es::BoseEinsteinEnergy closure(2.5, 0.0);
  for (double e : {1e-6, 0.1, 2.0}) EXPECT_EQ(law->pdf(e), closure.pdf(e)) << e;
}

TEST(FittedLaw, ABoseEinsteinFitWithMuMinusInfinityIsTheMaxwellBoltzmannLimit) {
  const auto law = es::FittedEnergyLaw::boseEinstein(1.7, -kInf);
  ASSERT_TRUE(law);
  EXPECT_TRUE(law->isMaxwellBoltzmann());
  EXPECT_EQ(law->mu(), -kInf);
  const es::MaxwellBoltzmannEnergy mb(1.7);
  for (double e : {0.0, 0.2, 1.0, 9.0}) EXPECT_EQ(law->pdf(e), mb.pdf(e)) << e;
  // The limit indeed: a very negative finite mu gives nearly the same density.
  const auto near = es::FittedEnergyLaw::boseEinstein(1.7, -40.0);
  ASSERT_TRUE(near);
  EXPECT_NEAR(near->pdf(1.0), law->pdf(1.0), 1e-9 * law->pdf(1.0));
}

TEST(FittedLaw, AMaxwellBoltzmannFitIsThatLaw) {
  const auto law = es::FittedEnergyLaw::maxwellBoltzmann(3.0);
  ASSERT_TRUE(law);
  EXPECT_TRUE(law->isMaxwellBoltzmann());
  EXPECT_EQ(law->pdf(0.4), es::MaxwellBoltzmannEnergy(3.0).pdf(0.4));
}

TEST(FittedLaw, ParametersThatGiveNoLawGiveNone) {
  for (double beta : {0.0, -1.0, kInf, kNaN}) {
    EXPECT_FALSE(es::FittedEnergyLaw::boseEinstein(beta, -0.1)) << beta;
    EXPECT_FALSE(es::FittedEnergyLaw::maxwellBoltzmann(beta)) << beta;
  }
  EXPECT_FALSE(es::FittedEnergyLaw::boseEinstein(1.0, kNaN));
}

TEST(FittedLaw, TheForceLawIsTheEnergyLawsForTheLinearSpring) {
  const double kn = 1e4;
  const auto be = es::FittedEnergyLaw::boseEinstein(5.13, -0.02);
  const auto mb = es::FittedEnergyLaw::boseEinstein(5.13, -kInf);
  ASSERT_TRUE(be && mb);
  const auto pbe = be->forcePdf(kn);
  const auto pmb = mb->forcePdf(kn);
  const es::BoseEinsteinForce fbe(es::BoseEinsteinEnergy(5.13, -0.02), kn);
  const es::MaxwellBoltzmannForce fmb(es::MaxwellBoltzmannEnergy(5.13), kn);
  for (double f : {0.0, 1.0, 20.0, 80.0, 300.0}) {
    EXPECT_EQ(pbe(f), fbe.pdf(f)) << f;
    EXPECT_EQ(pmb(f), fmb.pdf(f)) << f;
  }
  // P_F(F) = P_E(F^2 / (2 kn)) F / kn.
  const double F = 45.0;
  EXPECT_NEAR(pbe(F), be->pdf(F * F / (2 * kn)) * F / kn, 1e-12 * pbe(F));
}

TEST(FittedLaw, AForceLawNeedsAPositiveFiniteStiffness) {
  const auto law = es::FittedEnergyLaw::boseEinstein(1.0, -1.0);
  ASSERT_TRUE(law);
  for (double kn : {0.0, -3.0, kInf, kNaN}) EXPECT_THROW((void)law->forcePdf(kn), es::InvalidInput) << kn;
}
