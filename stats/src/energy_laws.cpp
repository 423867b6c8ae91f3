// Maxwell-Boltzmann and free-shape gamma energy laws, and the force-law parameter check (distributions.h).
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_gamma.h>

#include <cmath>
#include <limits>
#include <string>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "quantile.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLn2 = 0.69314718055994530942;

double gammaIncChecked(bool upper, double a, double y) {
  initGsl();
  gsl_sf_result r;
  const int status = upper ? gsl_sf_gamma_inc_Q_e(a, y, &r) : gsl_sf_gamma_inc_P_e(a, y, &r);
  if (status != GSL_SUCCESS)
    throw NumericalError(std::string("GammaEnergy: gsl_sf_gamma_inc_") + (upper ? "Q" : "P") + "(" +
                         detail::fmt(a) + ", " + detail::fmt(y) + ") failed: " + gsl_strerror(status));
  return r.val;
}
}  // namespace

void detail::checkKn(const char* where, double kn) {
  detail::requirePositive(where, "kn", kn);
}

// ---- Maxwell-Boltzmann ------------------------------------------------------------------------------

MaxwellBoltzmannEnergy::MaxwellBoltzmannEnergy(double beta) : beta_(beta) {
  detail::requirePositive("MaxwellBoltzmannEnergy", "beta", beta);
}

double MaxwellBoltzmannEnergy::logPdf(double e) const {
  if (std::isnan(e)) return e;
  if (e <= 0.0 || e == kInf) return -kInf;
  return 1.5 * std::log(beta_) - detail::kLnGamma32 + 0.5 * std::log(e) - beta_ * e;
}

double MaxwellBoltzmannEnergy::logPdfSqrt(double t) const {
  if (std::isnan(t)) return t;
  if (t <= 0.0 || t == kInf) return -kInf;
  return kLn2 + 1.5 * std::log(beta_) - detail::kLnGamma32 + 2.0 * std::log(t) - beta_ * t * t;
}

double MaxwellBoltzmannEnergy::cdf(double e) const {
  if (std::isnan(e)) return e;
  return e <= 0.0 ? 0.0 : (e == kInf ? 1.0 : detail::gammaP32(beta_ * e));
}

double MaxwellBoltzmannEnergy::sf(double e) const {
  if (std::isnan(e)) return e;
  return e <= 0.0 ? 1.0 : (e == kInf ? 0.0 : detail::gammaQ32(beta_ * e));
}

double MaxwellBoltzmannEnergy::meanSqrt() const {
  return 1.0 / (detail::kGamma32 * std::sqrt(beta_));
}

double MaxwellBoltzmannEnergy::quantile(double p) const {
  return detail::invertCdf("MaxwellBoltzmannEnergy::quantile", *this, p, mean());
}

// ---- Gamma ------------------------------------------------------------------------------------------

GammaEnergy::GammaEnergy(double shape, double rate) : shape_(shape), rate_(rate) {
  detail::requirePositive("GammaEnergy", "shape", shape);
  detail::requirePositive("GammaEnergy", "rate", rate);
  lnGammaShape_ = detail::lnGamma(shape);
}

double GammaEnergy::logPdf(double e) const {
  if (std::isnan(e)) return e;
  if (e < 0.0 || e == kInf) return -kInf;
  const double head = shape_ * std::log(rate_) - lnGammaShape_;
  if (e == 0.0) return shape_ < 1.0 ? kInf : (shape_ == 1.0 ? head : -kInf);
  return head + (shape_ - 1.0) * std::log(e) - rate_ * e;
}

double GammaEnergy::logPdfSqrt(double t) const {
  if (std::isnan(t)) return t;
  if (t < 0.0 || t == kInf) return -kInf;
  const double head = kLn2 + shape_ * std::log(rate_) - lnGammaShape_;
  const double power = 2.0 * shape_ - 1.0;
  if (t == 0.0) return power > 0.0 ? -kInf : (power == 0.0 ? head : kInf);
  return head + power * std::log(t) - rate_ * t * t;
}

double GammaEnergy::cdf(double e) const {
  if (std::isnan(e)) return e;
  return e <= 0.0 ? 0.0 : (e == kInf ? 1.0 : gammaIncChecked(false, shape_, rate_ * e));
}

double GammaEnergy::sf(double e) const {
  if (std::isnan(e)) return e;
  return e <= 0.0 ? 1.0 : (e == kInf ? 0.0 : gammaIncChecked(true, shape_, rate_ * e));
}

double GammaEnergy::meanSqrt() const {
  return std::exp(detail::lnGamma(shape_ + 0.5) - lnGammaShape_) / std::sqrt(rate_);
}

double GammaEnergy::quantile(double p) const {
  return detail::invertCdf("GammaEnergy::quantile", *this, p, mean());
}

}  // namespace elaston::stats
