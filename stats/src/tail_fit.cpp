// Stretched-exponential tail fit of normalised forces (tail_fit.h).
#include "elaston/stats/tail_fit.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

struct TailData {
  std::vector<double> f;  // tail values f_i > f0
  double sumLogF = 0.0;
  double f0 = 1.0, gamma = 0.0;
  int evaluations = 0;
};

// ln L in (ln c, ln alpha); -inf where undefined.
double tailLogL(TailData& d, double lnC, double lnAlpha) {
  ++d.evaluations;
  const double c = std::exp(lnC), alpha = std::exp(lnAlpha);
  if (!std::isfinite(c) || !std::isfinite(alpha) || alpha > 50.0) return -HUGE_VAL;
  const double a = (d.gamma + 1.0) / alpha;
  double sumPow = 0.0;
  for (double v : d.f) sumPow += std::pow(v, alpha);
  double logZ;
  try {
    logZ = -std::log(alpha) - a * lnC + detail::logUpperGamma(a, c * std::pow(d.f0, alpha));
  } catch (const NumericalError&) {
    return -HUGE_VAL;
  }
  const double n = static_cast<double>(d.f.size());
  const double v = d.gamma * d.sumLogF - c * sumPow - n * logZ;
  return std::isfinite(v) ? v : -HUGE_VAL;
}

double negLogL(const gsl_vector* v, void* p) {
  TailData& d = *static_cast<TailData*>(p);
  const double l = tailLogL(d, gsl_vector_get(v, 0), gsl_vector_get(v, 1));
  return std::isfinite(l) ? -l : 1e300;
}

// Gradient and Hessian of ln L in (ln c, ln alpha) by central differences.
void derivatives(TailData& d, const Eigen::Vector2d& p, Eigen::Vector2d& g, Eigen::Matrix2d& h) {
  const double e = 1e-4;
  auto f = [&](double dx, double dy) { return tailLogL(d, p(0) + dx, p(1) + dy); };
  const double f00 = f(0, 0);
  const double fp0 = f(e, 0), fm0 = f(-e, 0), f0p = f(0, e), f0m = f(0, -e);
  g << (fp0 - fm0) / (2 * e), (f0p - f0m) / (2 * e);
  h(0, 0) = (fp0 - 2 * f00 + fm0) / (e * e);
  h(1, 1) = (f0p - 2 * f00 + f0m) / (e * e);
  h(0, 1) = h(1, 0) = (f(e, e) - f(e, -e) - f(-e, e) + f(-e, -e)) / (4 * e * e);
}

}  // namespace

TailFit fitForceTail(std::span<const double> forces, const TailFitOptions& options) {
  initGsl();
  constexpr const char* where = "fitForceTail";
  detail::requirePositive(where, "threshold", options.threshold);
  if (!(std::isfinite(options.prefactorPower) && options.prefactorPower > -1.0))
    detail::fail(where, "prefactorPower = " + detail::fmt(options.prefactorPower) +
                            " is invalid; accepted: finite and > -1");
  if (forces.empty()) detail::fail(where, "no forces given");
  double sum = 0.0;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    if (!(std::isfinite(forces[i]) && forces[i] >= 0.0))
      detail::fail(where, "forces[" + std::to_string(i) + "] = " + detail::fmt(forces[i]) +
                              " is invalid; accepted: finite and >= 0");
    sum += forces[i];
  }
  TailFit fit;
  fit.n = forces.size();
  fit.threshold = options.threshold;
  fit.prefactorPower = options.prefactorPower;
  fit.meanForce = sum / static_cast<double>(forces.size());
  if (!(fit.meanForce > 0.0))
    detail::fail(where, "all forces are 0; the normalisation f = F/<F> needs <F> > 0");
  TailData d;
  d.f0 = options.threshold;
  d.gamma = options.prefactorPower;
  for (double v : forces)
    if (v / fit.meanForce > d.f0) d.f.push_back(v / fit.meanForce);
  fit.nTail = d.f.size();
  if (d.f.size() < std::max<std::size_t>(options.minTailPoints, 3))
    detail::fail(where, std::to_string(d.f.size()) + " forces lie above threshold " + detail::fmt(d.f0) +
                            " <F>; at least " +
                            std::to_string(std::max<std::size_t>(options.minTailPoints, 3)) +
                            " are needed (a lower threshold or more contacts)");
  bool allEqual = true;
  for (double v : d.f) allEqual = allEqual && v == d.f[0];
  if (allEqual) detail::fail(where, "all tail forces are equal; the tail shape is undefined");
  for (double v : d.f) d.sumLogF += std::log(v);

  // Nelder-Mead in (ln c, ln alpha) from the exponential tail (alpha = 1, c = 1 / mean excess), then Newton.
  double excess = 0.0;
  for (double v : d.f) excess += v - d.f0;
  excess /= static_cast<double>(d.f.size());
  std::unique_ptr<gsl_multimin_fminimizer, void (*)(gsl_multimin_fminimizer*)> nm(
      gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 2), gsl_multimin_fminimizer_free);
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> x(gsl_vector_alloc(2), gsl_vector_free),
      step(gsl_vector_alloc(2), gsl_vector_free);
  if (!nm || !x || !step) throw NumericalError("fitForceTail: GSL allocation failed");
  gsl_vector_set(x.get(), 0, std::log(1.0 / std::max(excess, 1e-6)));
  gsl_vector_set(x.get(), 1, 0.0);
  gsl_vector_set_all(step.get(), 0.3);
  gsl_multimin_function fn{negLogL, 2, &d};
  int status = gsl_multimin_fminimizer_set(nm.get(), &fn, x.get(), step.get());
  for (int it = 0; it < 2000 && status == GSL_SUCCESS; ++it) {
    status = gsl_multimin_fminimizer_iterate(nm.get());
    if (status != GSL_SUCCESS) break;
    if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(nm.get()), 1e-7) == GSL_SUCCESS) break;
  }
  if (status != GSL_SUCCESS) {
    fit.message = std::string("fitForceTail: simplex minimiser failed: ") + gsl_strerror(status);
    return fit;
  }
  Eigen::Vector2d p(gsl_vector_get(nm->x, 0), gsl_vector_get(nm->x, 1));
  Eigen::Vector2d g;
  Eigen::Matrix2d h;
  bool converged = false;
  for (int it = 0; it < 20; ++it) {
    derivatives(d, p, g, h);
    if (!(h(0, 0) < 0.0 && h.determinant() > 0.0)) break;
    const Eigen::Vector2d dp = -h.inverse() * g;
    if (g.dot(-dp) < 1e-10) {
      converged = true;
      break;
    }
    const double l0 = tailLogL(d, p(0), p(1));
    double t = 1.0;
    while (t > 1e-6 && !(tailLogL(d, p(0) + t * dp(0), p(1) + t * dp(1)) >= l0)) t *= 0.5;
    if (t <= 1e-6) {
      converged = g.dot(-dp) < 1e-6;
      break;
    }
    p += t * dp;
  }
  fit.evaluations = d.evaluations;
  fit.c = std::exp(p(0));
  fit.alpha = std::exp(p(1));
  fit.logLikelihood = tailLogL(d, p(0), p(1));
  if (!converged) {
    fit.message = "fitForceTail: Newton polish did not converge (ln L not concave at the simplex optimum)";
    return fit;
  }
  // Covariance of (ln c, ln alpha) = (-H)^-1, then to (alpha, c).
  const Eigen::Matrix2d cl = (-h).inverse();
  Eigen::Matrix2d jac;  // d(alpha, c) / d(ln c, ln alpha)
  jac << 0.0, fit.alpha, fit.c, 0.0;
  fit.covariance = jac * cl * jac.transpose();
  fit.alphaError = std::sqrt(fit.covariance(0, 0));
  fit.cError = std::sqrt(fit.covariance(1, 1));
  fit.correlation = fit.covariance(0, 1) / (fit.alphaError * fit.cError);
  fit.ok = true;
  fit.message = "maximum likelihood on " + std::to_string(fit.nTail) + " tail forces, " +
                std::to_string(fit.evaluations) + " likelihood evaluations";
  return fit;
}

}  // namespace elaston::stats
