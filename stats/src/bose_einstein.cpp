// Bose-Einstein energy law (distributions.h).
#include <array>
#include <cmath>
#include <limits>

#include "elaston/stats/distributions.h"
#include "elaston/stats/polylog.h"
#include "gauss_legendre.h"
#include "quantile.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLn2 = 0.69314718055994530942;

// k^{-3/2} for the mixture series (std::pow is the cost of the series otherwise).
double invK32(int k) {
  static const auto table = [] {
    std::array<double, 257> t{};
    for (std::size_t j = 1; j < t.size(); ++j) t[j] = std::pow(static_cast<double>(j), -1.5);
    return t;
  }();
  return k < 257 ? table[static_cast<std::size_t>(k)] : std::pow(static_cast<double>(k), -1.5);
}

// Integral over [0, T] of t^2 / (t^2 + x), accurate for every T, x >= 0 (series when T << sqrt(x)).
double poleIntegral(double t, double x) {
  if (x == 0.0) return t;
  const double r = t / std::sqrt(x);
  if (r < 0.1) {
    const double r2 = r * r;
    double sum = 0.0;
    double power = 1.0;
    for (int n = 0; n < 12; ++n) {
      sum += power / (2.0 * n + 3.0);
      power *= -r2;
    }
    return t * r2 * sum;
  }
  return t - std::sqrt(x) * std::atan(r);
}
}  // namespace

BoseEinsteinEnergy::BoseEinsteinEnergy(double beta, double mu, double x) : beta_(beta), mu_(mu), x_(x) {
  logNorm_ = 1.5 * std::log(beta_) - detail::kLnGamma32 - logPolylogNegExp(1.5, x_);
  scaledLi32_ = polylogNegExpScaled(1.5, x_);
}

BoseEinsteinEnergy::BoseEinsteinEnergy(double beta, double mu)
    : BoseEinsteinEnergy((detail::requirePositive("BoseEinsteinEnergy", "beta", beta),
                          detail::requireInRange("BoseEinsteinEnergy", "mu", mu, -kInf, 0.0), beta),
                         mu, -beta * mu) {}

BoseEinsteinEnergy BoseEinsteinEnergy::fromFugacityLog(double beta, double x) {
  detail::requirePositive("BoseEinsteinEnergy::fromFugacityLog", "beta", beta);
  detail::requireInRange("BoseEinsteinEnergy::fromFugacityLog", "x = -beta mu", x, 0.0, kInf);
  return BoseEinsteinEnergy(beta, x == 0.0 ? 0.0 : -x / beta, x);
}

double BoseEinsteinEnergy::logPdf(double e) const {
  if (std::isnan(e)) return e;
  if (e < 0.0) return -kInf;
  if (e == 0.0) return x_ > 0.0 ? -kInf : kInf;
  if (e == kInf) return -kInf;
  return logNorm_ + 0.5 * std::log(e) - detail::lnExpm1(beta_ * e + x_);
}

double BoseEinsteinEnergy::logPdfSqrt(double t) const {
  if (std::isnan(t)) return t;
  if (t < 0.0 || t == kInf) return -kInf;
  const double y = beta_ * t * t + x_;
  if (y == 0.0) {
    // t = 0 (or beta t^2 underflows) at mu = 0: t^2 / (e^{beta t^2} - 1) -> 1 / beta.
    return x_ > 0.0 ? -kInf : kLn2 + logNorm_ - std::log(beta_);
  }
  if (t == 0.0) return -kInf;
  return kLn2 + logNorm_ + 2.0 * std::log(t) - detail::lnExpm1(y);
}

// u = beta E. Returns the cdf (upper = false) or the survival function (upper = true).
double BoseEinsteinEnergy::cdfImpl(double u, bool upper) const {
  // Mixture form: 1/(e^y - 1) = sum_k e^{-k y}, so P(E) = sum_k w_k Gamma(3/2, rate k beta) with
  // w_k = z^k k^{-3/2} / Li_{3/2}(z) = z^{k-1} k^{-3/2} / scaledLi32.
  // Tail bounds: P(3/2, k u) <= k^{3/2} P(3/2, u) and Q(3/2, k u) <= Q(3/2, u), so term_j <= z^{j-1} term_1
  // and the rest after k terms is below term_1 z^k / (1 - z) (used when x >= 1). For u >= 1 the Q terms
  // fall faster than e^{-u} per step, so stopping at a term below 1e-17 of the sum is safe.
  auto mixture = [&](bool wantUpper, bool boundByZ) {
    const double z = std::exp(-x_);
    double sum = 0.0;
    double zk = 1.0;  // z^{k-1}
    for (int k = 1; k < 100000; ++k) {
      const double wk = zk * invK32(k);
      const double term = wk * (wantUpper ? detail::gammaQ32(k * u) : detail::gammaP32(k * u));
      sum += term;
      zk *= z;
      if (boundByZ ? zk < 1e-17 * (1.0 - z) : (k > 1 && term <= 1e-17 * sum)) break;
    }
    return sum / scaledLi32_;
  };
  if (x_ >= 1.0) return mixture(upper, true);
  if (u >= 1.0) {
    const double s = mixture(true, false);
    return upper ? s : 1.0 - s;
  }
  // x < 1 and u < 1: direct integral in t = sqrt(v) with the pole 1/(t^2 + x) of the Bose factor removed
  // analytically (no loss of accuracy as x -> 0, where the integrand peaks at t ~ sqrt(x)).
  const double t = std::sqrt(u);
  const double smooth =
      detail::integrateGL20([&](double s) { return s * s * detail::boseMinusPole(s * s + x_); }, 0.0, t);
  const double cdf = 2.0 * (poleIntegral(t, x_) + smooth) / (detail::kGamma32 * scaledLi32_ * std::exp(-x_));
  return upper ? 1.0 - cdf : cdf;
}

double BoseEinsteinEnergy::cdf(double e) const {
  if (std::isnan(e)) return e;
  if (e <= 0.0) return 0.0;
  if (e == kInf) return 1.0;
  return cdfImpl(beta_ * e, false);
}

double BoseEinsteinEnergy::sf(double e) const {
  if (std::isnan(e)) return e;
  if (e <= 0.0) return 1.0;
  if (e == kInf) return 0.0;
  return cdfImpl(beta_ * e, true);
}

double BoseEinsteinEnergy::mean() const {
  return 1.5 / beta_ * polylogNegExpScaled(2.5, x_) / scaledLi32_;
}

double BoseEinsteinEnergy::meanSqrt() const {
  return polylogNegExpScaled(2.0, x_) / (scaledLi32_ * detail::kGamma32 * std::sqrt(beta_));
}

double BoseEinsteinEnergy::quantile(double p) const {
  return detail::invertCdf("BoseEinsteinEnergy::quantile", *this, p, mean());
}

}  // namespace elaston::stats
