// Maximum-likelihood fits of the Maxwell-Boltzmann and gamma laws (ml_fit.h).
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_psi.h>

#include <cmath>
#include <string>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "elaston/stats/ml_fit.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

struct Sums {
  double n = 0.0, sumE = 0.0, sumLogE = 0.0;
};

Sums sums(std::span<const double> e) {
  Sums s;
  s.n = static_cast<double>(e.size());
  for (double v : e) {
    s.sumE += v;
    s.sumLogE += std::log(v);
  }
  return s;
}

double psi(int order, double k) {
  gsl_sf_result r;
  const int status = order == 0 ? gsl_sf_psi_e(k, &r) : gsl_sf_psi_1_e(k, &r);
  if (status != GSL_SUCCESS)
    throw NumericalError("fitGammaMl: polygamma(" + std::to_string(order) + ", " + detail::fmt(k) +
                         ") failed: " + gsl_strerror(status));
  return r.val;
}

double gammaLogL(const Sums& s, double k, double r) {
  return s.n * (k * std::log(r) - detail::lnGamma(k)) + (k - 1.0) * s.sumLogE - r * s.sumE;
}

}  // namespace

MaxwellBoltzmannMlFit fitMaxwellBoltzmannMl(std::span<const double> energies, const MlOptions& options) {
  initGsl();
  detail::requirePositiveSample("fitMaxwellBoltzmannMl", "energies", energies, kMinMlSamples);
  const Sums s = sums(energies);
  MaxwellBoltzmannMlFit fit;
  fit.beta = 1.5 * s.n / s.sumE;
  fit.betaError = fit.beta / std::sqrt(1.5 * s.n);  // observed information 1.5 n / beta^2
  fit.quality.n = energies.size();
  fit.quality.parameters = parameterCount(ModelKind::MaxwellBoltzmann);
  fit.quality.logLikelihood =
      s.n * (1.5 * std::log(fit.beta) - detail::kLnGamma32) + 0.5 * s.sumLogE - fit.beta * s.sumE;
  completeQuality(fit.quality);
  if (options.computeKs) {
    const MaxwellBoltzmannEnergy law(fit.beta);
    fit.quality.ks = ksDistance(energies, [&](double e) { return law.cdf(e); });
  }
  fit.ok = true;
  fit.message = "closed form beta = 3 / (2 <E>)";
  return fit;
}

GammaMlFit fitGammaMl(std::span<const double> energies, const MlOptions& options) {
  initGsl();
  detail::requirePositiveSample("fitGammaMl", "energies", energies, kMinMlSamples);
  const Sums s = sums(energies);
  const double mean = s.sumE / s.n;
  // ln k - psi(k) = c with c = ln<E> - <ln E> > 0 (Jensen; > 0 strictly since the values are not all equal).
  const double c = std::log(mean) - s.sumLogE / s.n;
  GammaMlFit fit;
  if (!(c > 0.0)) {
    fit.message = "fitGammaMl: ln<E> - <ln E> = " + detail::fmt(c) + " is not > 0 (data nearly constant)";
    return fit;
  }
  double k = (3.0 - c + std::sqrt((c - 3.0) * (c - 3.0) + 24.0 * c)) / (12.0 * c);  // Minka's start
  bool converged = false;
  for (int it = 1; it <= options.maxIterations; ++it) {
    fit.iterations = it;
    const double f = std::log(k) - psi(0, k) - c;
    const double df = 1.0 / k - psi(1, k);  // < 0
    double next = k - f / df;
    if (!(next > 0.0)) next = 0.5 * k;
    const double step = std::fabs(next - k);
    k = next;
    if (step <= 1e-14 * k) {
      converged = true;
      break;
    }
  }
  fit.shape = k;
  fit.rate = k / mean;
  fit.quality.n = energies.size();
  fit.quality.parameters = parameterCount(ModelKind::Gamma);
  fit.quality.logLikelihood = gammaLogL(s, fit.shape, fit.rate);
  completeQuality(fit.quality);
  if (!converged) {
    fit.message = "fitGammaMl: Newton on the shape did not converge in " + std::to_string(fit.iterations) +
                  " iterations (last shape " + detail::fmt(k) + ")";
    return fit;
  }
  // Observed information n [[psi1(k), -1/r], [-1/r, k/r^2]] and its inverse.
  const double r = fit.rate;
  const double i11 = s.n * psi(1, k), i12 = -s.n / r, i22 = s.n * k / (r * r);
  const double det = i11 * i22 - i12 * i12;
  fit.covariance << i22 / det, -i12 / det, -i12 / det, i11 / det;
  fit.shapeError = std::sqrt(fit.covariance(0, 0));
  fit.rateError = std::sqrt(fit.covariance(1, 1));
  if (options.computeKs) {
    const GammaEnergy law(fit.shape, fit.rate);
    fit.quality.ks = ksDistance(energies, [&](double e) { return law.cdf(e); });
  }
  fit.ok = true;
  fit.message = "converged in " + std::to_string(fit.iterations) + " Newton iterations";
  return fit;
}

double maxwellBoltzmannLogLikelihood(std::span<const double> energies, double beta) {
  detail::requirePositiveSample("maxwellBoltzmannLogLikelihood", "energies", energies, 1, false);
  detail::requirePositive("maxwellBoltzmannLogLikelihood", "beta", beta);
  const Sums s = sums(energies);
  return s.n * (1.5 * std::log(beta) - detail::kLnGamma32) + 0.5 * s.sumLogE - beta * s.sumE;
}

double gammaLogLikelihood(std::span<const double> energies, double shape, double rate) {
  detail::requirePositiveSample("gammaLogLikelihood", "energies", energies, 1, false);
  detail::requirePositive("gammaLogLikelihood", "shape", shape);
  detail::requirePositive("gammaLogLikelihood", "rate", rate);
  return gammaLogL(sums(energies), shape, rate);
}

}  // namespace elaston::stats
