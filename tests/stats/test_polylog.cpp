// Li_s against high-precision references: Li_{3/2} and Li_{5/2} across the whole range of z, including both
// sides of the switch between the series and the expansion.
//
// Provenance of every literal below: mpmath 1.3.0, mp.dps = 50, evaluated at the exact binary value of the
// double argument, as mpmath.polylog(s, z) and cross-checked against z * mpmath.lerchphi(z, s, 1) (agreement
// better than 1e-35 relative); z = 1 is mpmath.zeta(s). Printed to 20 significant digits.
// The series / expansion switch is at z = 1/2 (x = -ln z = ln 2): 0.4999999, 0.5, 0.5000001, 0.49 and 0.51
// (and x = 0.69, ln 2, 0.7) sit on both sides of it.
#include <gtest/gtest.h>

#include <cmath>

#include "elaston/stats/errors.h"
#include "elaston/stats/polylog.h"

namespace es = elaston::stats;

namespace {

struct Ref {
  double s, arg, value;
};

// Li_s(z), argument z.
constexpr Ref kByZ[] = {
    {1.5, 1e-12, 1.0000000000003535333e-12},
    {1.5, 1e-06, 1.0000003535535829982e-6},
    {1.5, 0.001, 0.0010003537459657725353},
    {1.5, 0.01, 0.010035549048161915159},
    {1.5, 0.1, 0.10374145234616938803},
    {1.5, 0.25, 0.27570050864482282272},
    {1.5, 0.4, 0.47341216923664706637},
    {1.5, 0.49, 0.60882157481289359924},
    {1.5, 0.4999999, 0.62483685959458006297},
    {1.5, 0.5, 0.62483702081991385363},
    {1.5, 0.5000001, 0.62483718204526919988},
    {1.5, 0.51, 0.64106894718365080684},
    {1.5, 0.6, 0.79820885144423313308},
    {1.5, 0.75, 1.1226474407920957302},
    {1.5, 0.9, 1.6144385285663397256},
    {1.5, 0.99, 2.2716600770079991348},
    {1.5, 0.999, 2.5017084653413556287},
    {1.5, 0.999999, 2.6088319004525340238},
    {1.5, 0.999999999, 2.6122632503230720277},
    {1.5, 0.999999999999, 2.6123718038184567985},
    {1.5, 1.0, 2.6123753486854883433},
    {2.5, 1e-12, 1.0000000000001767566e-12},
    {2.5, 1e-06, 1.0000001767767594014e-6},
    {2.5, 0.001, 0.0010001768408765944676},
    {2.5, 0.01, 0.01001774213385984616},
    {2.5, 0.1, 0.10183523303960216437},
    {2.5, 0.25, 0.26219377042855159843},
    {2.5, 0.4, 0.43343732478344085264},
    {2.5, 0.49, 0.54253656034088220911},
    {2.5, 0.4999999, 0.55499715375011175143},
    {2.5, 0.5, 0.55499727871751229321},
    {2.5, 0.5000001, 0.55499740368492001721},
    {2.5, 0.51, 0.56753051734886946221},
    {2.5, 0.6, 0.68385315932807376473},
    {2.5, 0.75, 0.89499662025886429793},
    {2.5, 0.9, 1.1390030252021567946},
    {2.5, 0.99, 1.317539425958727709},
    {2.5, 0.999, 1.3389476332802494862},
    {2.5, 0.999999, 1.3414846472368056264},
    {2.5, 0.999999999, 1.3414872546386166361},
    {2.5, 0.999999999999, 1.3414872572483048646},
    {2.5, 1.0, 1.3414872572509171798},
};

// Li_s(exp(-x)), argument x = -ln z (the form used as mu -> 0-). s = 1/2 and -1/2 enter the likelihood
// derivatives, s = 2 the mean force.
constexpr Ref kByX[] = {
    {1.5, 1e-14, 2.6123749941947327658},      {1.5, 1e-10, 2.6123398997545056839},
    {1.5, 1e-06, 2.6088319013380821779},      {1.5, 0.001, 2.5017357749274747548},
    {1.5, 0.05, 1.8924682899715682004},       {1.5, 0.3, 1.0996183735800639461},
    {1.5, 0.69, 0.62738073643244865081},      {1.5, 0.6931471805599453, 0.62483702081991387233},
    {1.5, 0.7, 0.61934423868643003953},       {1.5, 1.0, 0.4284407345998380098},
    {1.5, 5.0, 0.0067540574280074988073},     {1.5, 40.0, 4.2483542552915890017e-18},
    {2.5, 1e-14, 1.341487257250891056},       {2.5, 1e-10, 1.3414872569896820082},
    {2.5, 1e-06, 1.3414846472381101183},      {2.5, 0.001, 1.3389488849758425678},
    {2.5, 0.05, 1.235469552968837234},        {2.5, 0.3, 0.88131060117512143556},
    {2.5, 0.69, 0.55696775289550740473},      {2.5, 0.6931471805599453, 0.5549972787175123077},
    {2.5, 0.7, 0.55073423978677721139},       {2.5, 1.0, 0.39572801038033758072},
    {2.5, 5.0, 0.0067459923369391401717},     {2.5, 40.0, 4.2483542552915889985e-18},
    {0.5, 1e-14, 17724537.048700651474},      {0.5, 1e-10, 177243.9247360428107},
    {0.5, 1e-06, 1770.9934966045926928},      {0.5, 0.001, 54.589765528650656703},
    {0.5, 0.05, 6.4766623648774304198},       {0.5, 0.3, 1.8368709446410432064},
    {0.5, 0.69, 0.81038314528581613642},      {0.5, 0.6931471805599453, 0.80612672304285229257},
    {0.5, 0.7, 0.79697092357395808794},       {0.5, 1.0, 0.50603011987293613704},
    {0.5, 5.0, 0.006770227246899131247},      {0.5, 40.0, 4.2483542552915890081e-18},
    {-0.5, 1e-14, 8.8622692545275801522e+20}, {-0.5, 1e-10, 886226925452757.75733},
    {-0.5, 1e-06, 886226925.24487187431},     {-0.5, 0.001, 28024.748221254124881},
    {-0.5, 0.05, 79.059944540079147396},      {-0.5, 0.3, 5.1935269387794061252},
    {-0.5, 0.69, 1.3576775723378813993},      {-0.5, 0.6931471805599453, 1.3472537527357507686},
    {-0.5, 0.7, 1.3249647818245775959},       {-0.5, 1.0, 0.70724071848680379075},
    {-0.5, 5.0, 0.0068026861874401472038},    {-0.5, 40.0, 4.2483542552915890209e-18},
    {2.0, 1e-14, 1.6449340668478940746},      {2.0, 1e-10, 1.6449340644456413435},
    {2.0, 1e-06, 1.6449192513374184722},      {2.0, 0.001, 1.6370260615831331881},
    {2.0, 0.05, 1.4445241892599372157},       {2.0, 0.3, 0.96161705697241386243},
    {2.0, 0.69, 0.58442694858485738659},      {2.0, 0.6931471805599453, 0.58224052646501252198},
    {2.0, 0.7, 0.57751388783441727784},       {2.0, 1.0, 0.40875428734889626903},
    {2.0, 5.0, 0.0067493311000530421657},     {2.0, 40.0, 4.2483542552915889998e-18},
};

// Required: ~1e-12 relative; the implementation reaches ~1e-15, so 1e-13 still leaves margin.
constexpr double kRelTol = 1e-13;

TEST(Polylog, MatchesMpmathAcrossZ) {
  for (const Ref& r : kByZ) {
    const double v = es::polylog(r.s, r.arg);
    EXPECT_NEAR(v / r.value, 1.0, kRelTol) << "Li_" << r.s << "(" << r.arg << ")";
  }
}

TEST(Polylog, NegExpFormMatchesMpmath) {
  for (const Ref& r : kByX) {
    const double v = es::polylogNegExp(r.s, r.arg);
    EXPECT_NEAR(v / r.value, 1.0, kRelTol) << "Li_" << r.s << "(exp(-" << r.arg << "))";
    EXPECT_NEAR(es::logPolylogNegExp(r.s, r.arg), std::log(r.value),
                kRelTol * std::fabs(std::log(r.value)) + 1e-15)
        << "ln Li_" << r.s << "(exp(-" << r.arg << "))";
    EXPECT_NEAR(es::polylogNegExpScaled(r.s, r.arg) * std::exp(-r.arg) / r.value, 1.0, kRelTol);
  }
}

TEST(Polylog, ZetaValuesAtOne) {
  // Li_{3/2}(1) = zeta(3/2) = 2.6123753, Li_{5/2}(1) = zeta(5/2) = 1.3414873.
  // Tolerance: gsl_sf_zeta is good to ~2e-15 relative.
  EXPECT_NEAR(es::polylog(1.5, 1.0) / 2.6123753486854883433, 1.0, 4e-15);
  EXPECT_NEAR(es::polylogNegExp(2.5, 0.0) / 1.3414872572509171798, 1.0, 4e-15);
}

TEST(Polylog, ContinuousAcrossTheSwitch) {
  // Either side of x = ln 2 the two methods must agree: compare them at neighbouring doubles. The
  // expansion carries ~1e-14 there (see polylog.h), hence 3e-14.
  for (double s : {-0.5, 0.5, 1.5, 2.0, 2.5}) {
    const double x0 = std::log(2.0);
    const double below = es::polylogNegExp(s, std::nextafter(x0, 0.0));  // expansion
    const double above = es::polylogNegExp(s, x0);                       // series
    EXPECT_NEAR(below / above, 1.0, 3e-14) << "s = " << s;
  }
}

TEST(Polylog, ClosedFormsForIntegerOrders) {
  // Li_1(z) = -ln(1 - z), Li_0(z) = z / (1 - z): exercise the integer branch of the expansion.
  for (double z : {1e-9, 0.2, 0.5, 0.7, 0.99, 1.0 - 1e-9}) {
    EXPECT_NEAR(es::polylog(1.0, z) / -std::log1p(-z), 1.0, 1e-13) << z;
    EXPECT_NEAR(es::polylog(0.0, z) / (z / (1.0 - z)), 1.0, 1e-12) << z;
  }
  // Li_2(1/2) = pi^2/12 - ln^2(2)/2.
  const double ln2 = std::log(2.0);
  EXPECT_NEAR(es::polylog(2.0, 0.5), M_PI * M_PI / 12.0 - 0.5 * ln2 * ln2, 1e-15);
}

TEST(Polylog, LogFormDoesNotUnderflow) {
  // ln Li_{3/2}(e^-x) -> -x for large x: finite where Li itself underflows to 0.
  EXPECT_NEAR(es::logPolylogNegExp(1.5, 800.0), -800.0, 1e-12);
  EXPECT_EQ(es::polylogNegExp(1.5, 800.0), 0.0);
  EXPECT_EQ(es::polylog(1.5, 0.0), 0.0);
}

TEST(Polylog, RejectsOutOfDomainWithClearMessage) {
  EXPECT_THROW(es::polylog(1.5, 1.5), es::InvalidInput);
  EXPECT_THROW(es::polylog(1.5, -0.1), es::InvalidInput);
  EXPECT_THROW(es::polylog(1.5, NAN), es::InvalidInput);
  EXPECT_THROW(es::polylog(1.0, 1.0), es::InvalidInput);  // diverges
  EXPECT_THROW(es::polylogNegExp(0.5, 0.0), es::InvalidInput);
  EXPECT_THROW(es::polylogNegExp(1.5, -1e-3), es::InvalidInput);
  try {
    es::polylog(1.5, 1.25);
    FAIL() << "no exception";
  } catch (const es::InvalidInput& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("1.25"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0 <= z <= 1"), std::string::npos) << msg;
  }
}

}  // namespace
