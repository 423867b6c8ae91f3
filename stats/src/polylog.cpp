#include "elaston/stats/polylog.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_sf_zeta.h>

#include <cmath>
#include <limits>
#include <string>

#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "validate.h"

namespace elaston::stats {
namespace {

constexpr double kLn2 = 0.69314718055994530942;
constexpr double kInf = std::numeric_limits<double>::infinity();

double zetaChecked(double s) {
  gsl_sf_result r;
  const int status = gsl_sf_zeta_e(s, &r);
  if (status != GSL_SUCCESS)
    throw NumericalError("polylog: gsl_sf_zeta(" + detail::fmt(s) + ") failed: " + gsl_strerror(status));
  return r.val;
}

double gammaChecked(double s) {
  gsl_sf_result r;
  const int status = gsl_sf_gamma_e(s, &r);
  if (status != GSL_SUCCESS)
    throw NumericalError("polylog: gsl_sf_gamma(" + detail::fmt(s) + ") failed: " + gsl_strerror(status));
  return r.val;
}

bool isPositiveInteger(double s) {
  return s >= 1.0 && s == std::floor(s) && s < 1e6;
}

// sum_{k>=1} z^{k-1} k^{-s} for 0 <= z <= 1/2: all terms positive, so the sum is accurate to rounding.
double scaledSeries(double s, double z) {
  if (z == 0.0) return 1.0;
  // For s < 0 the terms grow until k ~ -s / ln(1/z); never stop before that peak.
  const double peak = s < 0.0 ? -s / -std::log(z) : 0.0;
  double sum = 1.0;
  double zk = 1.0;
  for (int k = 2; k < 100000; ++k) {
    zk *= z;
    const double term = zk * std::exp(-s * std::log(static_cast<double>(k)));
    sum += term;
    if (term < 1e-17 * sum && k > peak) break;
  }
  return sum;
}

// The expansion around z = 1 in x = -ln z, 0 < x < ln 2 (|x| < 2 pi is the radius of convergence).
double nearOneExpansion(double s, double x) {
  double sum = 0.0;
  int kSpecial = -1;
  if (isPositiveInteger(s)) {
    const int n = static_cast<int>(s);
    kSpecial = n - 1;
    double harmonic = 0.0;
    double factorial = 1.0;
    for (int j = 1; j <= n - 1; ++j) {
      harmonic += 1.0 / j;
      factorial *= j;
    }
    sum += std::pow(-x, n - 1) / factorial * (harmonic - std::log(x));
  } else {
    sum += gammaChecked(1.0 - s) * std::pow(x, s - 1.0);
  }
  double power = 1.0;  // (-x)^k / k!
  int smallTerms = 0;
  for (int k = 0; k < 200; ++k) {
    if (k > 0) power *= -x / k;
    if (k == kSpecial) continue;
    const double term = zetaChecked(s - k) * power;
    sum += term;
    // zeta vanishes at negative even integers: require two consecutive negligible terms.
    if (std::fabs(term) < 1e-17 * std::fabs(sum)) {
      if (++smallTerms >= 2) break;
    } else {
      smallTerms = 0;
    }
  }
  return sum;
}

void checkDomain(const char* where, double s, double x) {
  if (std::isnan(s) || std::isinf(s))
    detail::fail(where, "s = " + detail::fmt(s) + " is invalid; accepted: finite real s");
  if (std::isnan(x) || x < 0.0)
    detail::fail(where, "x = -ln z = " + detail::fmt(x) + " is invalid; accepted: x >= 0 (0 <= z <= 1)");
  if (x == 0.0 && !(s > 1.0))
    detail::fail(where, "Li_s(1) diverges for s = " + detail::fmt(s) + "; accepted at z = 1: s > 1");
}

}  // namespace

double polylogNegExpScaled(double s, double x) {
  initGsl();
  checkDomain("polylogNegExpScaled", s, x);
  if (x == kInf) return 1.0;
  if (x >= kLn2) return scaledSeries(s, std::exp(-x));
  if (x == 0.0) return zetaChecked(s);
  return nearOneExpansion(s, x) * std::exp(x);
}

double polylogNegExp(double s, double x) {
  initGsl();
  checkDomain("polylogNegExp", s, x);
  if (x == kInf) return 0.0;
  if (x >= kLn2) {
    const double z = std::exp(-x);
    return z * scaledSeries(s, z);
  }
  if (x == 0.0) return zetaChecked(s);
  return nearOneExpansion(s, x);
}

double logPolylogNegExp(double s, double x) {
  initGsl();
  checkDomain("logPolylogNegExp", s, x);
  if (x == kInf) return -kInf;
  if (x >= kLn2) return -x + std::log(scaledSeries(s, std::exp(-x)));
  return std::log(polylogNegExp(s, x));
}

double polylog(double s, double z) {
  initGsl();
  if (std::isnan(z) || z < 0.0 || z > 1.0)
    detail::fail("polylog", "z = " + detail::fmt(z) + " is invalid; accepted: 0 <= z <= 1");
  if (std::isnan(s) || std::isinf(s))
    detail::fail("polylog", "s = " + detail::fmt(s) + " is invalid; accepted: finite real s");
  if (z == 1.0 && !(s > 1.0))
    detail::fail("polylog", "Li_s(1) diverges for s = " + detail::fmt(s) + "; accepted at z = 1: s > 1");
  if (z == 0.0) return 0.0;
  if (z <= 0.5) return z * scaledSeries(s, z);
  // z - 1 is exact for z in [1/2, 1] (Sterbenz), so x = -log1p(z - 1) keeps every digit of the given z.
  return polylogNegExp(s, -std::log1p(z - 1.0));
}

}  // namespace elaston::stats
