// Maximum-likelihood fits in f with closed forms or one-dimensional Newton: Radjai, q-model, and the BE and
// MB force laws through the energy fits on eps = f^2 (force_law_fit.h).
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/force_law_fit.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/gsl_init.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sufficient statistics of Radjai's law: n, L = -sum_{f<1} ln f, D = sum_{f>=1} (f - 1).
struct RadjaiSums {
  double n = 0.0, logBelow = 0.0, excessAbove = 0.0;
  std::size_t below = 0;
};

RadjaiSums radjaiSums(std::span<const double> f) {
  RadjaiSums s;
  s.n = static_cast<double>(f.size());
  for (double v : f) {
    if (v < 1.0) {
      s.logBelow -= std::log(v);
      ++s.below;
    } else {
      s.excessAbove += v - 1.0;
    }
  }
  return s;
}

// ln L = n ln C - a sum_{f<1} ln f - b D = -n ln(A + B) + a L - b D.
double radjaiLogL(const RadjaiSums& s, double a, double b) {
  return -s.n * std::log(1.0 / (1.0 - a) + 1.0 / b) + a * s.logBelow - b * s.excessAbove;
}

struct QSums {
  double n = 0.0, sumF = 0.0, sumLogF = 0.0;
};

QSums qSums(std::span<const double> f) {
  QSums s;
  s.n = static_cast<double>(f.size());
  for (double v : f) {
    s.sumF += v;
    s.sumLogF += std::log(v);
  }
  return s;
}

double qLogL(const QSums& s, double n) {
  return s.n * (n * std::log(n) - detail::lnGamma(n)) + (n - 1.0) * s.sumLogF - n * s.sumF;
}

double sumLogJacobian(std::span<const double> f) {
  double s = 0.0;
  for (double v : f) s += std::log(2.0 * v);
  return s;
}

std::vector<double> squares(std::span<const double> f) {
  std::vector<double> e(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) e[i] = f[i] * f[i];
  return e;
}

// The energy fit's quality carried to f: same n, k and KS; ln L plus the Jacobian.
FitQuality qualityInF(const FitQuality& onEps, double logJacobian) {
  FitQuality q = onEps;
  q.logLikelihood = onEps.logLikelihood + logJacobian;
  completeQuality(q);
  return q;
}

}  // namespace

RadjaiFit fitRadjaiMl(std::span<const double> f, const MlOptions& options) {
  detail::requirePositiveSample("fitRadjaiMl", "f", f, kMinMlSamples);
  const RadjaiSums s = radjaiSums(f);
  RadjaiFit fit;
  fit.below = s.below;
  fit.quality.n = f.size();
  fit.quality.parameters = 2;
  if (!(s.logBelow > 0.0) || !(s.excessAbove > 0.0)) {
    fit.message = "fitRadjaiMl: " + std::to_string(s.below) + " of " + std::to_string(f.size()) +
                  " values lie below f = 1 and the rest at or above it; the law needs values on both sides "
                  "of its break at f = 1 (no maximum-likelihood estimate)";
    return fit;
  }
  const double root = std::sqrt(s.logBelow * s.excessAbove);
  const double bigA = (s.logBelow + root) / s.n, bigB = (s.excessAbove + root) / s.n;
  fit.a = 1.0 - 1.0 / bigA;
  fit.b = 1.0 / bigB;
  // Observed information, exact: with dA/da = A^2, dB/db = -B^2,
  //   d2 lnL/da2 = -n A^3 (A + 2B) / (A+B)^2, d2/db2 = -n B^3 (2A + B) / (A+B)^2, d2/dadb = -n A^2 B^2 /
  //   (A+B)^2.
  const double sum2 = (bigA + bigB) * (bigA + bigB);
  Eigen::Matrix2d info;
  info(0, 0) = s.n * bigA * bigA * bigA * (bigA + 2.0 * bigB) / sum2;
  info(1, 1) = s.n * bigB * bigB * bigB * (2.0 * bigA + bigB) / sum2;
  info(0, 1) = info(1, 0) = s.n * bigA * bigA * bigB * bigB / sum2;
  fit.covariance = info.inverse();
  fit.aError = std::sqrt(fit.covariance(0, 0));
  fit.bError = std::sqrt(fit.covariance(1, 1));
  const RadjaiLaw law(fit.a, fit.b);
  fit.lawMean = law.mean();
  fit.quality.logLikelihood = radjaiLogL(s, fit.a, fit.b);
  completeQuality(fit.quality);
  if (options.computeKs) fit.quality.ks = ksDistance(f, [&](double v) { return law.cdf(v); });
  fit.ok = true;
  fit.message = "closed form (" + std::to_string(s.below) + " values below f = 1)";
  return fit;
}

double radjaiLogLikelihood(std::span<const double> f, double a, double b) {
  detail::requirePositiveSample("radjaiLogLikelihood", "f", f, 1, false);
  const RadjaiLaw law(a, b);  // validates a and b
  return radjaiLogL(radjaiSums(f), law.a(), law.b());
}

QModelFit fitQModelMl(std::span<const double> f, const MlOptions& options) {
  initGsl();
  constexpr const char* where = "fitQModelMl";
  detail::requirePositiveSample(where, "f", f, kMinMlSamples);
  const QSums s = qSums(f);
  // ln N - psi(N) = r, r = <f> - 1 - <ln f> > 0 (ln f <= f - 1, strict as the values are not all equal).
  const double r = s.sumF / s.n - 1.0 - s.sumLogF / s.n;
  QModelFit fit;
  fit.quality.n = f.size();
  fit.quality.parameters = 1;
  if (!(r > 0.0)) {
    fit.message = "fitQModelMl: <f> - 1 - <ln f> = " + detail::fmt(r) + " is not > 0 (data nearly constant)";
    return fit;
  }
  // Start: ln N - psi(N) ~ 1/(2N) + 1/(12 N^2) (Minka's approximation solved for N).
  double n = (3.0 - r + std::sqrt((r - 3.0) * (r - 3.0) + 24.0 * r)) / (12.0 * r);
  bool converged = false;
  for (int it = 1; it <= options.maxIterations; ++it) {
    fit.iterations = it;
    const double g = std::log(n) - detail::polygamma(where, 0, n) - r;
    const double dg = 1.0 / n - detail::polygamma(where, 1, n);  // < 0
    double next = n - g / dg;
    if (!(next > 0.0)) next = 0.5 * n;
    const double step = std::fabs(next - n);
    n = next;
    if (step <= 1e-14 * n) {
      converged = true;
      break;
    }
  }
  fit.n = n;
  fit.quality.logLikelihood = qLogL(s, n);
  completeQuality(fit.quality);
  if (!converged) {
    fit.message = "fitQModelMl: Newton on N did not converge in " + std::to_string(fit.iterations) +
                  " iterations (last N " + detail::fmt(n) + ")";
    return fit;
  }
  // -d2 lnL/dN2 = n (psi'(N) - 1/N) > 0.
  fit.nError = 1.0 / std::sqrt(s.n * (detail::polygamma(where, 1, n) - 1.0 / n));
  if (options.computeKs) {
    const QModelLaw law(n);
    fit.quality.ks = ksDistance(f, [&](double v) { return law.cdf(v); });
  }
  fit.ok = true;
  fit.message = "converged in " + std::to_string(fit.iterations) + " Newton iterations";
  return fit;
}

double qModelLogLikelihood(std::span<const double> f, double n) {
  detail::requirePositiveSample("qModelLogLikelihood", "f", f, 1, false);
  const QModelLaw law(n);  // validates N
  return qLogL(qSums(f), law.n());
}

BoseEinsteinForceFit fitBoseEinsteinInF(std::span<const double> f, const MlOptions& options) {
  detail::requirePositiveSample("fitBoseEinsteinInF", "f", f, kMinMlSamples);
  const std::vector<double> eps = squares(f);
  BoseEinsteinForceFit fit;
  fit.ml = fitBoseEinsteinMl(eps, options);
  fit.ok = fit.ml.ok;
  fit.message = fit.ml.message;
  fit.quality = qualityInF(fit.ml.quality, sumLogJacobian(f));
  if (fit.ml.ok) {
    if (std::isinf(fit.ml.mu))
      fit.lawMean = maxwellBoltzmannInF(fit.ml.beta).mean();
    else
      fit.lawMean = ForceLaw<BoseEinsteinEnergy>(
                        BoseEinsteinEnergy::fromFugacityLog(fit.ml.beta, fit.ml.fugacityLog), 0.5)
                        .mean();
  }
  return fit;
}

MaxwellBoltzmannForceFit fitMaxwellBoltzmannInF(std::span<const double> f, const MlOptions& options) {
  detail::requirePositiveSample("fitMaxwellBoltzmannInF", "f", f, kMinMlSamples);
  const std::vector<double> eps = squares(f);
  MaxwellBoltzmannForceFit fit;
  fit.ml = fitMaxwellBoltzmannMl(eps, options);
  fit.ok = fit.ml.ok;
  fit.message = fit.ml.message;
  fit.quality = qualityInF(fit.ml.quality, sumLogJacobian(f));
  if (fit.ml.ok) fit.lawMean = maxwellBoltzmannInF(fit.ml.beta).mean();
  return fit;
}

}  // namespace elaston::stats
