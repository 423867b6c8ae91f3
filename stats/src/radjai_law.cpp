// Radjai's force law in f = F/<F> (force_laws.h).
#include <cmath>
#include <limits>

#include "elaston/stats/force_laws.h"
#include "validate.h"

namespace elaston::stats {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

void checkA(const char* where, double a) {
  if (!(std::isfinite(a) && a < 1.0))
    detail::fail(where, "a = " + detail::fmt(a) +
                            " is invalid; accepted: finite and < 1 (f^(-a) must be integrable at f = 0)");
}
}  // namespace

RadjaiLaw::RadjaiLaw(double a, double b) : a_(a), b_(b) {
  checkA("RadjaiLaw", a);
  detail::requirePositive("RadjaiLaw", "b", b);
  // C = 1 / (A + B), A = int_0^1 f^-a df = 1/(1-a), B = int_1^inf e^{b(1-f)} df = 1/b.
  c_ = 1.0 / (1.0 / (1.0 - a) + 1.0 / b);
  logC_ = std::log(c_);
}

RadjaiLaw RadjaiLaw::withUnitMean(double a) {
  checkA("RadjaiLaw::withUnitMean", a);
  // mean = C (1/(2-a) + B + B^2) = 1 = C (A + B)  <=>  B^2 = A - 1/(2-a) > 0 for every a < 1.
  const double bInv = std::sqrt(1.0 / (1.0 - a) - 1.0 / (2.0 - a));
  return RadjaiLaw(a, 1.0 / bInv);
}

double RadjaiLaw::logPdf(double f) const {
  if (std::isnan(f)) return f;
  if (f < 0.0 || f == kInf) return -kInf;
  if (f >= 1.0) return logC_ + b_ * (1.0 - f);
  if (f == 0.0) return a_ > 0.0 ? kInf : (a_ == 0.0 ? logC_ : -kInf);
  return logC_ - a_ * std::log(f);
}

double RadjaiLaw::cdf(double f) const {
  if (std::isnan(f)) return f;
  if (f <= 0.0) return 0.0;
  if (f < 1.0) return c_ * std::pow(f, 1.0 - a_) / (1.0 - a_);
  return 1.0 - sf(f);
}

double RadjaiLaw::sf(double f) const {
  if (std::isnan(f)) return f;
  if (f <= 0.0) return 1.0;
  if (f < 1.0) return 1.0 - cdf(f);
  return c_ * std::exp(b_ * (1.0 - f)) / b_;
}

double RadjaiLaw::mean() const {
  return c_ * (1.0 / (2.0 - a_) + 1.0 / b_ + 1.0 / (b_ * b_));
}

double RadjaiLaw::quantile(double p) const {
  if (!(p >= 0.0 && p <= 1.0))
    detail::fail("RadjaiLaw::quantile", "p = " + detail::fmt(p) + " is invalid; accepted: 0 <= p <= 1");
  const double bigA = 1.0 / (1.0 - a_);
  const double below = c_ * bigA;  // P(f < 1)
  if (p <= below) return std::pow(p / below, bigA);
  if (p == 1.0) return kInf;
  // sf = C e^{b(1-f)} / b = 1 - p.
  return 1.0 + std::log(c_ / (b_ * (1.0 - p))) / b_;
}

}  // namespace elaston::stats
