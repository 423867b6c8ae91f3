// Weighted nonlinear least squares of the BE / MB laws to histogram densities (histogram_fit.h).
#include "elaston/stats/histogram_fit.h"

#include <gsl/gsl_errno.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "elaston/stats/polylog.h"
#include "nlls.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

using detail::NllsProblem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// x = -beta mu below this: mu has run to 0- (the law then changes on the energy scale x / beta, far below
// any bin). Above kXDegenerate BE equals MB to exp(-20) = 2e-9 relative: mu has run to -inf.
constexpr double kXAtBound = 1e-6;
constexpr double kXDegenerate = 20.0;
constexpr double kCrit95 = 2.705543454095404;  // one-sided 95% for a parameter on a bound
// A standard error above this many times its parameter's magnitude: the parameter is not determined.
constexpr double kMaxRelativeError = 10.0;

double rSquared(const NllsProblem& p, double a, const std::vector<double>& s) {
  double mean = 0.0;
  for (double y : p.bins.y) mean += y;
  mean /= static_cast<double>(p.bins.size());
  double res = 0.0, tot = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    res += (p.bins.y[i] - a * s[i]) * (p.bins.y[i] - a * s[i]);
    tot += (p.bins.y[i] - mean) * (p.bins.y[i] - mean);
  }
  return 1.0 - res / tot;
}

// ln of the letter's normalisation C / A, and its derivatives in (beta, mu).
struct Norm {
  double logC, dBeta, dMu;
};
Norm letterNorm(const NllsProblem& p, double beta, double mu) {
  const double force = p.variable == FitVariable::Force ? -std::log(p.kn * std::sqrt(2.0 * p.kn)) : 0.0;
  if (p.model == ModelKind::MaxwellBoltzmann)
    return {1.5 * std::log(beta) - detail::kLnGamma32 + force, 1.5 / beta, 0.0};
  const double x = -beta * mu;
  const double r =
      x > 0.0 ? polylogNegExpScaled(0.5, x) / polylogNegExpScaled(1.5, x) : HUGE_VAL;  // Li_1/2 / Li_3/2
  return {1.5 * std::log(beta) - detail::kLnGamma32 - logPolylogNegExp(1.5, x) + force, 1.5 / beta - r * mu,
          -r * beta};
}

NllsProblem makeProblem(const char* where, const Histogram& h, ModelKind model, const HistogramFitOptions& o,
                        std::size_t nParams) {
  initGsl();
  if (model == ModelKind::Gamma)
    detail::fail(where, "model = Gamma is not a histogram model; accepted: BoseEinstein, MaxwellBoltzmann");
  if (o.variable == FitVariable::Force)
    detail::requirePositive(where, "kn (required for force histograms)", o.kn);
  NllsProblem p;
  p.model = model;
  p.variable = o.variable;
  p.kn = o.kn;
  p.binModel = o.binModel;
  p.bins = detail::usableBins(h, o.minCount);
  if (o.weights == HistogramWeights::Unweighted) p.bins.sigma.assign(p.bins.size(), 1.0);
  if (p.bins.size() < nParams + 1)
    detail::fail(where, "the histogram has " + std::to_string(p.bins.size()) +
                            " usable bins after merging to >= " + std::to_string(o.minCount) +
                            " counts; the fit needs at least " + std::to_string(nParams + 1));
  if (p.bins.lo.front() < 0.0)
    detail::fail(where, "the histogram starts at " + detail::fmt(p.bins.lo.front()) +
                            "; accepted: edges >= 0 (energies and forces are non-negative)");
  return p;
}

void fillLetterAmplitude(const NllsProblem& p, HistogramFit& fit) {
  const Norm nm = letterNorm(p, fit.beta, fit.model == ModelKind::BoseEinstein ? fit.mu : 0.0);
  fit.letterAmplitude = fit.amplitude * std::exp(nm.logC);
  double rel2 = fit.covariance(0, 0) / (fit.amplitude * fit.amplitude);
  if (!fit.amplitudeOnly && !fit.muAtBound && !fit.degenerateToMB) {
    const Eigen::Vector3d g(1.0 / fit.amplitude, nm.dBeta, nm.dMu);
    const int k = fit.model == ModelKind::BoseEinstein ? 3 : 2;
    rel2 = g.head(k).dot(fit.covariance.topLeftCorner(k, k) * g.head(k));
  }
  fit.letterAmplitudeError = std::fabs(fit.letterAmplitude) * std::sqrt(rel2);
}

// Start values: beta matched to the histogram's mean energy, for a few fugacities (BE); the best chi2 wins.
std::vector<double> startValues(const NllsProblem& p) {
  double sumW = 0.0, sumE = 0.0;
  for (std::size_t i = 0; i < p.bins.size(); ++i) {
    const double w = p.bins.y[i] * (p.bins.hi[i] - p.bins.lo[i]);
    const double c = 0.5 * (p.bins.lo[i] + p.bins.hi[i]);
    sumW += w;
    sumE += w * (p.variable == FitVariable::Force ? c * c / (2.0 * p.kn) : c);
  }
  const double meanE = sumE / sumW;
  if (p.parameterCount() == 2) {
    const double x = p.model == ModelKind::BoseEinstein ? p.fixedX : HUGE_VAL;
    const double ratio = std::isinf(x) ? 1.0 : polylogNegExpScaled(2.5, x) / polylogNegExpScaled(1.5, x);
    return {1.0, std::log(1.5 * ratio / meanE)};
  }
  std::vector<double> start{1.0, std::log(1.5 / meanE), 0.0}, s;
  double best = HUGE_VAL;
  for (double x : {0.003, 0.03, 0.3, 1.0, 3.0}) {
    const double beta = 1.5 * polylogNegExpScaled(2.5, x) / polylogNegExpScaled(1.5, x) / meanE;
    detail::binShape(p, beta, x, s);
    const double chi2 = detail::weightedChi2(p, 1.0, s);
    if (chi2 < best) {
      best = chi2;
      start = {1.0, std::log(beta), std::log(x / beta)};
    }
  }
  return start;
}

// The fit's chi2: with model weights the Poisson deviance it minimises (G^2), else the weighted chi2.
double fitChi2(const NllsProblem& p, bool poisson, double a, const std::vector<double>& s) {
  return poisson ? detail::poissonDeviance(p, a, s) : detail::weightedChi2(p, a, s);
}

// chi2 of the BE fit with x = -beta mu held at fixedX (0: mu = 0; inf: the MB limit): with model weights
// the deviance at its own maximum-likelihood point (so the rise is the likelihood-ratio statistic), else
// with the same weights as the free fit.
double constrainedChi2(const NllsProblem& p, double fixedX, bool poisson, int maxIterations) {
  NllsProblem q = p;
  q.fixedX = fixedX;
  try {
    const detail::NllsRun r = detail::runNlls(q, startValues(q), poisson, maxIterations);
    if (r.status != GSL_SUCCESS) return kNaN;
    std::vector<double> s;
    detail::binShape(q, q.beta(r.params), q.x(r.params), s);
    return fitChi2(q, poisson, r.params[0], s);
  } catch (const InvalidInput&) {
    return kNaN;
  }
}

// The last word on fitHistogram's ok (histogram_fit.h): a fit has determined its parameters only if the
// standard error of each one it estimates is a finite number > 0 and, for the scale parameters A and beta
// (positive by construction), at most kMaxRelativeError times the parameter's magnitude. mu (when it is
// not at a bound) needs a finite error only: a mu near 0 with a larger error is an answer (mu is
// consistent with 0), not a failure. Otherwise ok = false and the message names the parameters; the
// values and errors stay as computed.
void requireDeterminedParameters(HistogramFit& fit, bool muEstimated) {
  std::string bad;
  auto check = [&](const char* name, double value, double error, bool relative) {
    if (std::isfinite(error) && error > 0.0 && (!relative || error <= kMaxRelativeError * std::fabs(value)))
      return;
    bad += (bad.empty() ? "" : ", ") + std::string(name) + " = " + detail::fmt(value) + " \u00b1 " +
           detail::fmt(error);
  };
  check("A", fit.amplitude, fit.amplitudeError, true);
  check("beta", fit.beta, fit.betaError, true);
  if (muEstimated) check("mu", fit.mu, fit.muError, false);
  if (bad.empty()) return;
  fit.ok = false;
  fit.message += "; parameters not determined (an error not finite and > 0, or for A and beta above " +
                 detail::fmt(kMaxRelativeError) + " times the value): " + bad;
}

}  // namespace

HistogramFit fitHistogram(const Histogram& histogram, ModelKind model, const HistogramFitOptions& options) {
  const bool be = model == ModelKind::BoseEinstein;
  const std::size_t np = be ? 3 : 2;
  NllsProblem prob = makeProblem("fitHistogram", histogram, model, options, np);
  const std::size_t n = prob.bins.size();
  HistogramFit fit;
  fit.model = model;
  fit.variable = options.variable;
  fit.binsUsed = n;
  fit.dof = n - np;
  const bool poisson = options.weights == HistogramWeights::Model;
  const detail::NllsRun run = detail::runNlls(prob, startValues(prob), poisson, options.maxIterations);
  fit.iterations = run.iterations;
  fit.amplitude = run.params[0];
  fit.beta = prob.beta(run.params);
  const double x = prob.x(run.params);
  fit.mu = be ? -std::exp(run.params[2]) : kNaN;
  fit.muAtBound = be && x < kXAtBound;
  fit.degenerateToMB = be && x > kXDegenerate;
  if (run.status != GSL_SUCCESS && !(run.status == GSL_EMAXITER && (fit.muAtBound || fit.degenerateToMB))) {
    fit.ok = false;
    fit.message = std::string("fitHistogram: GSL trust-region solver stopped: ") + gsl_strerror(run.status) +
                  " after " + std::to_string(fit.iterations) + " iterations";
    return fit;
  }
  std::vector<double> s;
  detail::binShape(prob, fit.beta, x, s);
  fit.chi2 = fitChi2(prob, poisson, fit.amplitude, s);
  fit.chi2PerDof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : kNaN;
  fit.errorScale = std::sqrt(fit.chi2PerDof);
  fit.rSquared = rSquared(prob, fit.amplitude, s);
  const double scale2 = fit.chi2PerDof;

  bool fullCovariance = run.covarianceStatus == GSL_SUCCESS;
  if (be && fullCovariance) {
    // Is a bound excluded? Only worth a constrained refit when the estimate is near it (Wald, 5 sigma).
    const auto c = [&](std::size_t a, std::size_t b) { return run.covariance[a * np + b] * scale2; };
    const double sigmaX = x * std::sqrt(std::max(0.0, c(1, 1) + c(2, 2) + 2.0 * c(1, 2)));
    // Poisson weights: chi2/dof below 1 does not shrink the test; unweighted, SS/dof is the only scale.
    const double s2 = options.weights == HistogramWeights::Unweighted ? scale2 : std::max(1.0, scale2);
    if (!fit.muAtBound && x < 5.0 * sigmaX) {
      fit.deltaChi2MuZero = constrainedChi2(prob, 0.0, poisson, options.maxIterations) - fit.chi2;
      fit.muAtBound = fit.deltaChi2MuZero < kCrit95 * s2;
    }
    if (!fit.degenerateToMB && sigmaX > 0.2) {
      fit.deltaChi2MB = constrainedChi2(prob, HUGE_VAL, poisson, options.maxIterations) - fit.chi2;
      fit.degenerateToMB = fit.deltaChi2MB < kCrit95 * s2;
    }
  }
  const bool flagged = fit.muAtBound || fit.degenerateToMB;
  fit.covariance.setConstant(kNaN);
  if (flagged || !fullCovariance) {
    // mu is not identified (or the full covariance failed): errors of (A, beta) with theta held fixed.
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < n; ++i)
      for (Eigen::Index a = 0; a < 2; ++a)
        for (Eigen::Index b = 0; b < 2; ++b)
          jtj(a, b) += run.jacobian[i * np + static_cast<std::size_t>(a)] *
                       run.jacobian[i * np + static_cast<std::size_t>(b)];
    const Eigen::Matrix2d c = jtj.inverse() * scale2;
    fit.covariance(0, 0) = c(0, 0);
    fit.covariance(0, 1) = fit.covariance(1, 0) = c(0, 1) * fit.beta;
    fit.covariance(1, 1) = c(1, 1) * fit.beta * fit.beta;
    fit.message = "converged in " + std::to_string(fit.iterations) + " iterations";
    if (fit.muAtBound) fit.message += "; mu at its bound 0- (not excluded at 95%): muError not given";
    if (fit.degenerateToMB)
      fit.message += "; BE indistinguishable from its MB limit mu -> -inf: muError not given";
    if (!fullCovariance) fit.message += "; full covariance failed, errors at fixed mu";
  } else {
    const Eigen::Vector3d d(1.0, fit.beta, be ? fit.mu : 0.0);  // d(A, beta, mu) / d(A, ln beta, theta)
    for (std::size_t a = 0; a < np; ++a)
      for (std::size_t b = 0; b < np; ++b)
        fit.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
            run.covariance[a * np + b] * scale2 * d(static_cast<Eigen::Index>(a)) *
            d(static_cast<Eigen::Index>(b));
    fit.message = "converged in " + std::to_string(fit.iterations) + " iterations";
  }
  fit.amplitudeError = std::sqrt(fit.covariance(0, 0));
  fit.betaError = std::sqrt(fit.covariance(1, 1));
  fit.muError = (be && !flagged && fullCovariance) ? std::sqrt(fit.covariance(2, 2)) : kNaN;
  fit.ok = true;
  fillLetterAmplitude(prob, fit);
  requireDeterminedParameters(fit, be && !flagged && fullCovariance);
  return fit;
}

HistogramFit fitHistogramAmplitude(const Histogram& histogram, ModelKind model, double beta, double mu,
                                   const HistogramFitOptions& options) {
  constexpr const char* where = "fitHistogramAmplitude";
  detail::requirePositive(where, "beta", beta);
  const bool be = model == ModelKind::BoseEinstein;
  if (be) detail::requireInRange(where, "mu", mu, -HUGE_VAL, 0.0);
  NllsProblem prob = makeProblem(where, histogram, model, options, 1);
  HistogramFit fit;
  fit.model = model;
  fit.variable = options.variable;
  fit.amplitudeOnly = true;
  fit.binsUsed = prob.bins.size();
  fit.dof = prob.bins.size() - 1;
  fit.beta = beta;
  fit.mu = be ? mu : kNaN;
  std::vector<double> s;
  detail::binShape(prob, beta, be ? -beta * mu : HUGE_VAL, s);
  // Linear in A: weighted least squares in closed form. With model weights the first round replaces the
  // observed variances by the predicted ones, sigma_i^2 = A P_i / (N width_i); after that the weights change
  // only by the common factor A, which leaves the estimate unchanged, so the loop ends at once.
  auto solveA = [&] {
    double swgg = 0.0, swgy = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double w = 1.0 / (prob.bins.sigma[i] * prob.bins.sigma[i]);
      swgg += w * s[i] * s[i];
      swgy += w * s[i] * prob.bins.y[i];
    }
    return std::pair{swgy / swgg, swgg};
  };
  auto [a, swgg] = solveA();
  if (!(swgg > 0.0) || !std::isfinite(a)) {
    fit.message = "fitHistogramAmplitude: the fixed law has no weight on the histogram's bins";
    return fit;
  }
  if (options.weights == HistogramWeights::Model && a > 0.0) {
    for (int round = 0; round < 20; ++round) {
      for (std::size_t i = 0; i < s.size(); ++i)
        prob.bins.sigma[i] = std::sqrt(std::max(a * s[i], 1e-300) * prob.bins.invNW[i]);
      const auto [a2, w2] = solveA();
      const bool done = std::fabs(a2 - a) <= 1e-12 * std::fabs(a);
      a = a2;
      swgg = w2;
      if (done) break;
    }
  }
  fit.amplitude = a;
  // With model weights, the deviance as for fitHistogram (the amplitude above is its minimum too).
  fit.chi2 = fitChi2(prob, options.weights == HistogramWeights::Model && a > 0.0, fit.amplitude, s);
  fit.chi2PerDof = fit.chi2 / static_cast<double>(fit.dof);
  fit.errorScale = std::sqrt(fit.chi2PerDof);
  fit.covariance.setConstant(kNaN);
  fit.covariance(0, 0) = fit.chi2PerDof / swgg;
  fit.amplitudeError = std::sqrt(fit.covariance(0, 0));
  fit.rSquared = rSquared(prob, fit.amplitude, s);
  fit.ok = true;
  fit.message = "linear least squares (beta and mu fixed)";
  fillLetterAmplitude(prob, fit);
  return fit;
}

LetterProcedureFit fitLetterProcedure(const Histogram& forces, const Histogram& energies, ModelKind model,
                                      double kn, HistogramFitOptions options) {
  LetterProcedureFit out;
  options.kn = kn;
  options.variable = FitVariable::Force;
  out.forceFit = fitHistogram(forces, model, options);
  out.energyFit.model = model;
  out.energyFit.amplitudeOnly = true;
  if (!out.forceFit.ok) {
    out.energyFit.message = "not attempted: the force fit failed (" + out.forceFit.message + ")";
    return out;
  }
  options.variable = FitVariable::Energy;
  if (model == ModelKind::BoseEinstein && !std::isfinite(out.forceFit.mu)) {
    // The force fit ran all the way to BE's MB limit (mu = -inf, exp(theta) overflowed): the normalised
    // BE law is then the normalised MB law, so the energy step fits that shape's amplitude.
    out.energyFit =
        fitHistogramAmplitude(energies, ModelKind::MaxwellBoltzmann, out.forceFit.beta, 0.0, options);
    out.energyFit.model = ModelKind::BoseEinstein;
    out.energyFit.mu = out.forceFit.mu;
    out.energyFit.message += "; BE at its MB limit mu = -inf: the energy step used the limiting (MB) shape";
    return out;
  }
  out.energyFit = fitHistogramAmplitude(energies, model, out.forceFit.beta,
                                        model == ModelKind::BoseEinstein ? out.forceFit.mu : 0.0, options);
  return out;
}

}  // namespace elaston::stats
