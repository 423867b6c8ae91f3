#include "elaston/stats/sampling.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

// Devroye (1986, X.6.1) rejection sampler for P(k) ~ k^{-a}, a = 3/2; returned as a double (the variate
// is unbounded: X = floor(U^-2) can exceed 2^63). Acceptance about 0.8.
double zipf32(Rng& rng) {
  constexpr double b = 1.41421356237309504880;  // 2^(a - 1)
  for (;;) {
    const double u = rng.uniform();
    const double v = rng.uniform();
    const double x = std::floor(1.0 / (u * u));
    const double t = std::sqrt(1.0 + 1.0 / x);
    // x (t - 1) = 1 / (t + 1) without the cancellation of t - 1 for huge x.
    if (v / (t + 1.0) / (b - 1.0) <= t / b) return x;
  }
}

double gamma32(Rng& rng) {
  const double g = rng.normal();
  return rng.exponential() + 0.5 * g * g;
}

void checkMapInput(const char* where, std::span<const double> values, const char* name, double kn) {
  detail::requirePositive(where, "kn", kn);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(std::isfinite(values[i]) && values[i] >= 0.0))
      detail::fail(where, std::string(name) + "[" + std::to_string(i) + "] = " + detail::fmt(values[i]) +
                              " is invalid; accepted: finite and >= 0");
}

}  // namespace

std::vector<double> sampleBoseEinstein(const BoseEinsteinEnergy& law, std::size_t n, Rng& rng) {
  const double x = law.fugacityLog();
  const double beta = law.beta();
  std::vector<double> out(n);
  for (double& e : out) {
    double k;
    for (;;) {
      k = zipf32(rng);
      // Thinning by z^{k-1} = exp(-x (k - 1)) turns k^{-3/2} into z^k k^{-3/2}; acceptance >= 1/zeta(3/2).
      if (x == 0.0 || rng.uniform() <= std::exp(-x * (k - 1.0))) break;
    }
    e = gamma32(rng) / (k * beta);
  }
  return out;
}

std::vector<double> sampleMaxwellBoltzmann(const MaxwellBoltzmannEnergy& law, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  for (double& e : out) e = gamma32(rng) / law.beta();
  return out;
}

std::vector<double> sampleGamma(const GammaEnergy& law, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  for (double& e : out) e = rng.gamma(law.shape()) / law.rate();
  return out;
}

std::vector<double> sampleStretchedExponentialTail(double c, double alpha, double threshold, double power,
                                                   std::size_t n, Rng& rng) {
  initGsl();
  constexpr const char* where = "sampleStretchedExponentialTail";
  detail::requirePositive(where, "c", c);
  detail::requirePositive(where, "alpha", alpha);
  detail::requireInRange(where, "threshold", threshold, 0.0, HUGE_VAL);
  if (!(std::isfinite(power) && power > -1.0))
    detail::fail(where, "power = " + detail::fmt(power) + " is invalid; accepted: finite and > -1");
  const double a = (power + 1.0) / alpha;
  const double t0 = c * std::pow(threshold, alpha);
  const double q0 = gsl_cdf_gamma_Q(t0, a, 1.0);
  if (!(q0 > 0.0))
    detail::fail(where, "threshold = " + detail::fmt(threshold) +
                            " leaves no probability in the tail (c threshold^alpha too large)");
  std::vector<double> out(n);
  for (double& f : out) {
    const double t = gsl_cdf_gamma_Qinv(rng.uniform() * q0, a, 1.0);
    if (!std::isfinite(t)) throw NumericalError(std::string(where) + ": gsl_cdf_gamma_Qinv failed");
    f = std::max(threshold, std::pow(t / c, 1.0 / alpha));
  }
  return out;
}

std::vector<double> forcesFromEnergies(std::span<const double> energies, double kn) {
  checkMapInput("forcesFromEnergies", energies, "energies", kn);
  std::vector<double> out(energies.size());
  for (std::size_t i = 0; i < energies.size(); ++i) out[i] = std::sqrt(2.0 * kn * energies[i]);
  return out;
}

std::vector<double> energiesFromForces(std::span<const double> forces, double kn) {
  checkMapInput("energiesFromForces", forces, "forces", kn);
  std::vector<double> out(forces.size());
  for (std::size_t i = 0; i < forces.size(); ++i) out[i] = forces[i] * forces[i] / (2.0 * kn);
  return out;
}

}  // namespace elaston::stats
