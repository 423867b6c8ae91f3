// Unbinned maximum-likelihood fit of the Bose-Einstein law (ml_fit.h), with honest boundary handling.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "be_likelihood.h"
#include "elaston/stats/distributions.h"
#include "elaston/stats/gsl_init.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/polylog.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// One-sided 95% critical value of 2 dlnL for a parameter on a bound (50:50 mixture of chi2_0 and chi2_1).
constexpr double kCrit95 = 2.705543454095404;

struct Point {
  double a = 0.0, s = 0.0;
  detail::BeEval ev;
};

struct NewtonResult {
  Point p;
  int iterations = 0;
  bool converged = false;
};

// Projected Newton for max ln L over (a, s) in R x [0, 1] (only a if fixS), Levenberg-damped whenever
// -H is not positive definite, with an Armijo backtracking line search.
NewtonResult maximise(const detail::BeData& d, double a0, double s0, bool fixS, int maxIter) {
  NewtonResult r;
  r.p = {a0, s0, detail::evaluateBe(d, a0, s0, true)};
  const double noise = 1e-13 * (std::fabs(r.p.ev.logL) + d.n);
  for (int it = 1; it <= maxIter; ++it) {
    r.iterations = it;
    const detail::BeEval& e = r.p.ev;
    const bool sFree = !fixS && !((r.p.s <= 0.0 && e.gs <= 0.0) || (r.p.s >= 1.0 && e.gs >= 0.0));
    double da = 0.0, ds = 0.0;
    if (sFree) {
      const double haa = -e.haa, hss = -e.hss, has = -e.has;  // -H
      const double daa = std::max(std::fabs(haa), 1e-300), dss = std::max(std::fabs(hss), 1e-300);
      for (double lambda = 0.0;; lambda = (lambda == 0.0 ? 1e-8 : 10.0 * lambda)) {
        const double A = haa + lambda * daa, C = hss + lambda * dss;
        const double det = A * C - has * has;
        if (A > 0.0 && det > 0.0) {
          da = (C * e.ga - has * e.gs) / det;
          ds = (A * e.gs - has * e.ga) / det;
          break;
        }
        if (lambda > 1e30) return r;  // no usable curvature: give up (converged = false)
      }
    } else {
      const double A = -e.haa > 0.0 ? -e.haa : std::max(std::fabs(e.haa), 1.0);
      da = e.ga / A;
    }
    const double decrement = e.ga * da + e.gs * ds;
    if (decrement < 1e-10) {
      r.converged = true;
      return r;
    }
    bool accepted = false;
    for (double t = 1.0; t > 1e-12; t *= 0.5) {
      Point q;
      q.a = r.p.a + t * da;
      q.s = std::clamp(r.p.s + t * ds, 0.0, 1.0);
      q.ev = detail::evaluateBe(d, q.a, q.s, true);
      const double pred = e.ga * (q.a - r.p.a) + e.gs * (q.s - r.p.s);
      const double gain = q.ev.logL - r.p.ev.logL;
      if (std::isfinite(q.ev.logL) && gain >= 1e-4 * pred) {
        const bool tiny = std::fabs(q.a - r.p.a) < 1e-15 && std::fabs(q.s - r.p.s) < 1e-15;
        r.p = q;
        accepted = true;
        if (tiny) {
          r.converged = true;
          return r;
        }
        break;
      }
    }
    if (!accepted) {
      // No step improves ln L beyond rounding: converged if the predicted gain is at the noise level.
      r.converged = decrement < 1e3 * noise + 1e-6;
      return r;
    }
  }
  return r;
}

// Profile ln L at fixed s (beta re-optimised), warm-started at a.
Point profileAt(const detail::BeData& d, double s, double a, int maxIter) {
  return maximise(d, a, s, true, maxIter).p;
}

// Solves profile(s) = target for s between sIn (profile above target) and sOut (below), by safeguarded
// Newton with the envelope-theorem derivative d profile / ds = dlnL/ds at the profile point.
Point profileCrossing(const detail::BeData& d, double sIn, double sOut, double target, double a,
                      int maxIter) {
  double lo = sIn, hi = sOut;  // g(lo) > 0 > g(hi), lo and hi in either order
  // Near mu = 0 the profile varies on the scale of the estimate itself (s-hat ~ 1/N for BE data at mu = 0),
  // so when the bracket spans decades it is split geometrically, not arithmetically.
  auto split = [&] {
    const double mn = std::min(lo, hi), mx = std::max(lo, hi);
    return (mn > 0.0 && mx > 8.0 * mn) ? std::sqrt(mn * mx) : 0.5 * (mn + mx);
  };
  Point p = profileAt(d, split(), a, maxIter);
  for (int it = 0; it < 100; ++it) {
    const double g = p.ev.logL - target;
    if (std::fabs(g) < 1e-6) break;
    (g > 0.0 ? lo : hi) = p.s;
    const double mn = std::min(lo, hi), mx = std::max(lo, hi);
    if (mx - mn <= 1e-12 * mx) break;
    double next = p.ev.gs != 0.0 ? p.s - g / p.ev.gs : split();
    if (!(next > mn && next < mx)) next = split();
    p = profileAt(d, next, p.a, maxIter);
  }
  return p;
}

double muOf(double beta, double s) {
  if (s >= 1.0) return -kInf;
  if (s <= 0.0) return 0.0;
  return -detail::xOfS(s) / beta;
}

}  // namespace

BoseEinsteinMlFit fitBoseEinsteinMl(std::span<const double> energies, const MlOptions& options) {
  initGsl();
  detail::requirePositiveSample("fitBoseEinsteinMl", "energies", energies, kMinMlSamples);
  const detail::BeData data = detail::makeBeData(energies);
  const double mean = data.sumE / data.n;
  BoseEinsteinMlFit fit;

  // The MB limit (s = 1) in closed form: beta = 3 / (2 <E>).
  const double betaMB = 1.5 / mean;
  const double lnLMB = data.sumHalfLogE + data.n * (1.5 * std::log(betaMB) - detail::kLnGamma32 - 1.5);

  // Start: s = 1/2 with beta matched to the sample mean; for large samples a pre-fit on a strided
  // subsample (~25k values) gets the full-data Newton within a few passes of the optimum.
  double s0 = 0.5;
  const double x0 = detail::xOfS(s0);
  double a0 = std::log(1.5 * polylogNegExpScaled(2.5, x0) / polylogNegExpScaled(1.5, x0) / mean);
  if (energies.size() > 50000) {
    const std::size_t stride = energies.size() / 25000;
    std::vector<double> sub;
    sub.reserve(energies.size() / stride + 1);
    for (std::size_t i = 0; i < energies.size(); i += stride) sub.push_back(energies[i]);
    const detail::BeData subData = detail::makeBeData(sub);
    const NewtonResult pre = maximise(subData, a0, s0, false, options.maxIterations);
    if (pre.converged) {
      a0 = pre.p.a;
      s0 = std::clamp(pre.p.s, 1e-6, 1.0 - 1e-9);
    }
  }
  NewtonResult res = maximise(data, a0, s0, false, options.maxIterations);
  fit.iterations = res.iterations;
  Point best = res.p;
  if (lnLMB > best.ev.logL) {
    // The supremum is the MB limit itself (likelihood still rising as mu -> -inf).
    best.a = std::log(betaMB);
    best.s = 1.0;
    best.ev = detail::evaluateBe(data, best.a, best.s, true);
    res.converged = true;
  }
  fit.beta = std::exp(best.a);
  fit.mu = muOf(fit.beta, best.s);
  fit.fugacityLog = detail::xOfS(best.s);
  fit.quality.n = energies.size();
  fit.quality.parameters = parameterCount(ModelKind::BoseEinstein);
  fit.quality.logLikelihood = best.ev.logL;
  completeQuality(fit.quality);
  if (!res.converged || !std::isfinite(best.ev.logL)) {
    fit.ok = false;
    fit.message = "fitBoseEinsteinMl: Newton iteration did not converge in " +
                  std::to_string(res.iterations) + " iterations (last beta " + detail::fmt(fit.beta) +
                  ", mu " + detail::fmt(fit.mu) + ")";
    return fit;
  }
  fit.ok = true;
  const double lnLMax = best.ev.logL;
  // At s = 1 the BE likelihood is the MB likelihood (only the summation order differs): exactly 0 there.
  fit.lrAgainstMB = best.s >= 1.0 ? 0.0 : std::max(0.0, 2.0 * (lnLMax - lnLMB));
  fit.degenerateToMB = fit.lrAgainstMB < kCrit95;

  // Observed information in (a, s).
  const double iaa = -best.ev.haa, iss = -best.ev.hss, ias = -best.ev.has;
  const double det = iaa * iss - ias * ias;
  const bool pd = iaa > 0.0 && det > 0.0;
  const double sigmaS = pd ? std::sqrt(iaa / det) : kNaN;

  // Is mu = 0 excluded? Only worth a profile evaluation when s is within ~10 sigma of 0.
  Point at0;
  bool haveAt0 = false;
  if (!pd || best.s < 10.0 * sigmaS || best.s < 1e-3) {
    at0 = profileAt(data, 0.0, best.a, options.maxIterations);
    haveAt0 = true;
    fit.lrAgainstMuZero = std::max(0.0, 2.0 * (lnLMax - at0.ev.logL));
    fit.atBoundary = fit.lrAgainstMuZero < kCrit95;
  }

  std::string msg = "converged in " + std::to_string(res.iterations) + " Newton iterations";
  if (!fit.atBoundary && !fit.degenerateToMB && pd) {
    // Delta method from (a, s) to (beta, mu): dbeta/da = beta, dmu/da = x / beta, dmu/ds = -x'(s) / beta.
    const Eigen::Matrix2d cov{{iss / det, -ias / det}, {-ias / det, iaa / det}};
    Eigen::Matrix2d jac;
    jac << fit.beta, 0.0, fit.fugacityLog / fit.beta, -detail::dxdsOfS(best.s) / fit.beta;
    fit.covariance = jac * cov * jac.transpose();
    fit.betaError = std::sqrt(fit.covariance(0, 0));
    fit.muError = std::sqrt(fit.covariance(1, 1));
  } else {
    // beta's error at fixed mu (a symmetric mu error is meaningless at a bound).
    fit.betaError = iaa > 0.0 ? fit.beta / std::sqrt(iaa) : kNaN;
    fit.covariance(0, 0) = fit.betaError * fit.betaError;
    if (!fit.atBoundary && !fit.degenerateToMB)
      msg += "; observed information not positive definite: no errors";
  }
  const double target = lnLMax - 0.5 * kCrit95;
  if (fit.atBoundary) {
    msg += "; mu at its bound 0- (2 dlnL against mu = 0 is " + detail::fmt(fit.lrAgainstMuZero) +
           " < 2.706): muError not given, see muLowerLimit95";
    if (options.computeLimits) {
      if (lnLMB >= target) {
        fit.muLowerLimit95 = -kInf;  // the data do not bound mu at all
      } else {
        const Point p = profileCrossing(data, best.s, 1.0, target, best.a, options.maxIterations);
        fit.muLowerLimit95 = muOf(std::exp(p.a), p.s);
      }
    }
  }
  if (fit.degenerateToMB) {
    msg += "; BE indistinguishable from its MB limit mu -> -inf (2 dlnL against MB is " +
           detail::fmt(fit.lrAgainstMB) + " < 2.706): muError not given, see muUpperLimit95";
    if (options.computeLimits) {
      if (!haveAt0) at0 = profileAt(data, 0.0, best.a, options.maxIterations);
      if (at0.ev.logL >= target) {
        fit.muUpperLimit95 = 0.0;  // no constraint from above either
      } else {
        const Point p = profileCrossing(data, best.s, 0.0, target, best.a, options.maxIterations);
        fit.muUpperLimit95 = muOf(std::exp(p.a), p.s);
      }
    }
  }
  fit.message = msg;
  if (options.computeKs) {
    if (best.s >= 1.0) {
      const MaxwellBoltzmannEnergy law(fit.beta);
      fit.quality.ks = ksDistance(energies, [&](double e) { return law.cdf(e); });
    } else {
      const auto law = BoseEinsteinEnergy::fromFugacityLog(fit.beta, fit.fugacityLog);
      fit.quality.ks = ksDistance(energies, [&](double e) { return law.cdf(e); });
    }
  }
  return fit;
}

double boseEinsteinLogLikelihood(std::span<const double> energies, double beta, double mu) {
  detail::requirePositiveSample("boseEinsteinLogLikelihood", "energies", energies, 1, false);
  detail::requirePositive("boseEinsteinLogLikelihood", "beta", beta);
  detail::requireInRange("boseEinsteinLogLikelihood", "mu", mu, -kInf, 0.0);
  const detail::BeData data = detail::makeBeData(energies);
  return detail::evaluateBe(data, std::log(beta), detail::sOfX(-beta * mu), false).logL;
}

}  // namespace elaston::stats
