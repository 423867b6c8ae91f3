// Mueth-Jaeger-Nagel force law, the q-model law, and the BE/MB force laws in f (force_laws.h).
#include <cmath>
#include <limits>

#include "elaston/stats/force_laws.h"
#include "quantile.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxC = 1e3;

void checkB(const char* where, double b) {
  if (!(std::isfinite(b) && b <= 1.0))
    detail::fail(where, "b = " + detail::fmt(b) +
                            " is invalid; accepted: finite and <= 1 (P(0) = a (1 - b) must not be negative)");
}

void checkC(const char* where, double c) {
  if (!(std::isfinite(c) && c > 0.0 && c <= kMaxC))
    detail::fail(
        where, "c = " + detail::fmt(c) + " is invalid; accepted: finite, in (0, " + detail::fmt(kMaxC) + "]");
}

// 1/a = 1/c - b I(c) = (1 - b)/c + b (1/c - I(c)): both terms >= 0 for 0 <= b <= 1; for b < 0 a sum of
// positives. 1/c - I(c) = int e^{-cf} (1 - e^{-f^2}) df > 0.
double inverseAmplitude(double b, double c) {
  const double i = muethGaussianIntegral(c);
  return b >= 0.0 ? (1.0 - b) / c + b * (1.0 / c - i) : 1.0 / c - b * i;
}
}  // namespace

double muethGaussianIntegral(double c) {
  if (!(c >= 0.0))
    detail::fail("muethGaussianIntegral", "c = " + detail::fmt(c) + " is invalid; accepted: >= 0");
  return 0.5 * detail::kSqrtPi * detail::erfcx(0.5 * c);
}

// ---- Mueth, Jaeger, Nagel ---------------------------------------------------------------------------

MuethLaw::MuethLaw(double b, double c) : b_(b), c_(c) {
  checkB("MuethLaw", b);
  checkC("MuethLaw", c);
  a_ = 1.0 / inverseAmplitude(b, c);
  logA_ = std::log(a_);
}

MuethLaw MuethLaw::withUnitMean(double b) {
  checkB("MuethLaw::withUnitMean", b);
  // mean(c) falls from ~1/c (c -> 0) to ~(1..3)/c (c -> inf): bisection on ln c in [ln 1e-3, ln kMaxC].
  double lo = std::log(1e-3), hi = std::log(kMaxC);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (MuethLaw(b, std::exp(mid)).mean() > 1.0 ? lo : hi) = mid;
  }
  const MuethLaw law(b, std::exp(0.5 * (lo + hi)));
  if (!(std::fabs(law.mean() - 1.0) < 1e-9))
    detail::fail("MuethLaw::withUnitMean", "b = " + detail::fmt(b) +
                                               " has no member with mean 1 for c in [1e-3, 1e3]; accepted: b "
                                               "<= 1 and not far below 0");
  return law;
}

double MuethLaw::logPdf(double f) const {
  if (std::isnan(f)) return f;
  if (f < 0.0 || f == kInf) return -kInf;
  // 1 - b e^{-f^2} = (1 - b) + b (1 - e^{-f^2}), accurate as b -> 1 and f -> 0.
  const double w = (1.0 - b_) + b_ * (-std::expm1(-f * f));
  if (w <= 0.0) return -kInf;
  return logA_ + std::log(w) - c_ * f;
}

double MuethLaw::sf(double f) const {
  if (std::isnan(f)) return f;
  if (f <= 0.0) return 1.0;
  if (f == kInf) return 0.0;
  // int_f^inf e^{-t^2 - c t} dt = e^{-f^2 - c f} (sqrt(pi)/2) erfcx(f + c/2).
  const double g = std::exp(-f * f) * 0.5 * detail::kSqrtPi * detail::erfcx(f + 0.5 * c_);
  const double bracket = b_ >= 0.0 ? (1.0 - b_) / c_ + b_ * (1.0 / c_ - g) : 1.0 / c_ - b_ * g;
  return a_ * std::exp(-c_ * f) * bracket;
}

double MuethLaw::cdf(double f) const {
  if (std::isnan(f)) return f;
  if (f <= 0.0) return 0.0;
  return 1.0 - sf(f);
}

double MuethLaw::mean() const {
  const double j1 = 0.5 * (1.0 - c_ * muethGaussianIntegral(c_));
  return a_ * (1.0 / (c_ * c_) - b_ * j1);
}

double MuethLaw::quantile(double p) const {
  return detail::invertCdf("MuethLaw::quantile", *this, p, mean());
}

// ---- q-model ----------------------------------------------------------------------------------------

namespace {
double checkedN(double n) {
  detail::requirePositive("QModelLaw", "N", n);
  return n;
}
}  // namespace

QModelLaw::QModelLaw(double n) : gamma_(checkedN(n), n) {}

// ---- BE and MB in f ---------------------------------------------------------------------------------

BoseEinsteinForce boseEinsteinInF(double betaTilde, double muTilde) {
  return BoseEinsteinForce(BoseEinsteinEnergy(betaTilde, muTilde), 0.5);
}

MaxwellBoltzmannForce maxwellBoltzmannInF(double betaTilde) {
  return MaxwellBoltzmannForce(MaxwellBoltzmannEnergy(betaTilde), 0.5);
}

namespace {
void checkConversion(const char* where, double beta, double mu, double meanForce, double kn) {
  detail::requirePositive(where, "beta", beta);
  if (!(mu <= 0.0))
    detail::fail(where,
                 "mu = " + detail::fmt(mu) + " is invalid; accepted: <= 0 (-inf allowed: the MB limit)");
  detail::requirePositive(where, "meanForce", meanForce);
  detail::requirePositive(where, "kn", kn);
}
}  // namespace

BoseEinsteinParameters boseEinsteinToF(double beta, double mu, double meanForce, double kn) {
  checkConversion("boseEinsteinToF", beta, mu, meanForce, kn);
  const double unitEnergy = meanForce * meanForce / (2.0 * kn);  // energy of a contact carrying <F>
  return {beta * unitEnergy, mu / unitEnergy};
}

BoseEinsteinParameters boseEinsteinFromF(double betaTilde, double muTilde, double meanForce, double kn) {
  checkConversion("boseEinsteinFromF", betaTilde, muTilde, meanForce, kn);
  const double unitEnergy = meanForce * meanForce / (2.0 * kn);
  return {betaTilde / unitEnergy, muTilde * unitEnergy};
}

}  // namespace elaston::stats
