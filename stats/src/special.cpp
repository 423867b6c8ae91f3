#include "special.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_sf_psi.h>

#include <cmath>
#include <string>

#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "validate.h"

namespace elaston::stats::detail {

double lnExpm1(double y) {
  return y + std::log(-std::expm1(-y));
}

double boseMinusPole(double w) {
  if (w < 0.5) {
    // 1/(e^w - 1) = 1/w - 1/2 + sum_k B_{2k} w^{2k-1} / (2k)!; the terms fall like (w / 2 pi)^2.
    constexpr double c[] = {1.0 / 12.0,         -1.0 / 720.0,     1.0 / 30240.0,
                            -1.0 / 1209600.0,   1.0 / 47900160.0, -691.0 / 1307674368000.0,
                            1.0 / 74724249600.0};
    const double w2 = w * w;
    double sum = 0.0;
    for (int k = 6; k >= 0; --k) sum = sum * w2 + c[k];
    return -0.5 + w * sum;
  }
  return 1.0 / std::expm1(w) - 1.0 / w;
}

double gammaQ32(double y) {
  if (y <= 0.0) return 1.0;
  if (y < 1.0) return 1.0 - gammaP32(y);
  const double r = std::sqrt(y);
  return std::erfc(r) + 2.0 * r / kSqrtPi * std::exp(-y);
}

double gammaP32(double y) {
  if (y <= 0.0) return 0.0;
  if (y >= 1.0) return 1.0 - gammaQ32(y);
  // P(a, y) = y^a e^-y sum_n y^n / Gamma(a + n + 1), a = 3/2; Gamma(5/2) = 3 sqrt(pi) / 4.
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n < 60; ++n) {
    term *= y / (1.5 + n);
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return y * std::sqrt(y) * std::exp(-y) * sum / (0.75 * kSqrtPi);
}

double lnGamma(double a) {
  initGsl();
  gsl_sf_result r;
  const int status = gsl_sf_lngamma_e(a, &r);
  if (status != GSL_SUCCESS) throw NumericalError("lnGamma(" + fmt(a) + ") failed: " + gsl_strerror(status));
  return r.val;
}

double polygamma(const char* where, int order, double x) {
  initGsl();
  gsl_sf_result r;
  const int status = order == 0 ? gsl_sf_psi_e(x, &r) : gsl_sf_psi_1_e(x, &r);
  if (status != GSL_SUCCESS)
    throw NumericalError(std::string(where) + ": polygamma(" + std::to_string(order) + ", " + fmt(x) +
                         ") failed: " + gsl_strerror(status));
  return r.val;
}

double erfcx(double y) {
  if (y < 5.0) return std::exp(y * y) * std::erfc(y);
  // erfc(y) = exp(-y^2) / sqrt(pi) * 1 / (y + (1/2) / (y + 1 / (y + (3/2) / (y + 2 / (y + ...))))),
  // evaluated from the bottom; 40 levels are far more than enough for y >= 5.
  double t = y;
  for (int k = 40; k >= 1; --k) t = y + 0.5 * k / t;
  return 1.0 / (kSqrtPi * t);
}

double logUpperGamma(double a, double y) {
  initGsl();
  if (y < 100.0) {
    gsl_sf_result r;
    const int status = gsl_sf_gamma_inc_e(a, y, &r);
    if (status != GSL_SUCCESS || !(r.val > 0.0))
      throw NumericalError("logUpperGamma(" + fmt(a) + ", " + fmt(y) + ") failed: " + gsl_strerror(status));
    return std::log(r.val);
  }
  // Asymptotic series Gamma(a, y) ~ y^(a-1) e^-y sum_n (a-1)(a-2)...(a-n) / y^n, fine for y >= 100.
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n < 30; ++n) {
    term *= (a - n) / y;
    sum += term;
    if (std::fabs(term) < 1e-17 * std::fabs(sum)) break;
  }
  return (a - 1.0) * std::log(y) - y + std::log(sum);
}

}  // namespace elaston::stats::detail
