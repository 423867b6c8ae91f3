// Weighted nonlinear least squares of the BE / MB laws to histogram densities (histogram_fit.h).
#include "elaston/stats/histogram_fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "elaston/stats/polylog.h"
#include "special.h"
#include "validate.h"

namespace elaston::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// x = -beta mu below this: mu has run to 0- (far below what any histogram resolves: the BE law changes
// on the energy scale x / beta, a tiny fraction of a bin).
constexpr double kXAtBound = 1e-6;
// Above this BE equals MB to ~exp(-20) = 2e-9 relative: the fit has run to mu -> -inf.
constexpr double kXDegenerate = 20.0;

struct Bins {
  std::vector<double> lo, hi, center, y, sigma;
  std::vector<double> invNW;  // 1 / (N width): Var(density) = expected density * invNW (Poisson)
  std::size_t size() const { return y.size(); }
};

Bins usableBins(const Histogram& h, std::size_t minCount) {
  const Histogram merged = h.mergedToMinCount(std::max<std::size_t>(minCount, 1));
  Bins b;
  for (const HistogramBin& bin : merged.bins(true)) {
    b.lo.push_back(bin.lo);
    b.hi.push_back(bin.hi);
    b.center.push_back(bin.center);
    b.y.push_back(bin.density);
    b.sigma.push_back(bin.densityError);
    b.invNW.push_back(1.0 / (static_cast<double>(merged.total()) * (bin.hi - bin.lo)));
  }
  return b;
}

struct Problem {
  ModelKind model;
  FitVariable variable;
  double kn;
  BinModel binModel;
  Bins bins;
};

template <class Law>
void fill(const Law& law, const Problem& p, std::vector<double>& out) {
  const Bins& b = p.bins;
  out.resize(b.size());
  if (p.binModel == BinModel::Center) {
    for (std::size_t i = 0; i < b.size(); ++i) out[i] = law.pdf(b.center[i]);
    return;
  }
  // Bin mass from the survival function at each edge, evaluated once per edge (merged bins are
  // contiguous): differences of sf keep the tail accurate; in the bulk 1 - sf loses nothing that matters
  // (absolute error 1e-16 on masses >= 1e-10).
  double sfLo = law.sf(b.lo[0]);
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (i > 0 && b.lo[i] != b.hi[i - 1]) sfLo = law.sf(b.lo[i]);
    const double sfHi = law.sf(b.hi[i]);
    out[i] = (sfLo - sfHi) / (b.hi[i] - b.lo[i]);
    sfLo = sfHi;
  }
}

// The normalised law averaged over (or sampled in) each bin, for beta and x = -beta mu.
void shape(const Problem& p, double beta, double x, std::vector<double>& out) {
  if (p.model == ModelKind::BoseEinstein) {
    const auto e = BoseEinsteinEnergy::fromFugacityLog(beta, x);
    p.variable == FitVariable::Force ? fill(BoseEinsteinForce(e, p.kn), p, out) : fill(e, p, out);
  } else {
    const MaxwellBoltzmannEnergy e(beta);
    p.variable == FitVariable::Force ? fill(MaxwellBoltzmannForce(e, p.kn), p, out) : fill(e, p, out);
  }
}

// Fit parameters: (A, ln beta, theta = ln(-mu)) for BE, (A, ln beta) for MB.
double betaOf(const gsl_vector* v) {
  return std::exp(gsl_vector_get(v, 1));
}
double xOf(const Problem& p, const gsl_vector* v) {
  return p.model == ModelKind::BoseEinstein ? betaOf(v) * std::exp(gsl_vector_get(v, 2)) : HUGE_VAL;
}

int residuals(const gsl_vector* v, void* params, gsl_vector* f) {
  const Problem& p = *static_cast<const Problem*>(params);
  try {
    std::vector<double> s;
    shape(p, betaOf(v), xOf(p, v), s);
    const double a = gsl_vector_get(v, 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double r = a * s[i] - p.bins.y[i];
      if (!std::isfinite(r)) return GSL_EDOM;
      gsl_vector_set(f, i, r);
    }
    return GSL_SUCCESS;
  } catch (...) {  // never let an exception cross GSL's C frames (e.g. beta overflowing to inf)
    return GSL_EDOM;
  }
}

double weightedChi2(const Problem& p, double a, const std::vector<double>& s) {
  double chi2 = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = (a * s[i] - p.bins.y[i]) / p.bins.sigma[i];
    chi2 += r * r;
  }
  return chi2;
}

double rSquared(const Problem& p, double a, const std::vector<double>& s) {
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

// ln of the law's normalisation C / A and its derivatives in (beta, mu) (for the letter's amplitude).
struct Norm {
  double logC, dBeta, dMu;
};
Norm letterNorm(const Problem& p, double beta, double mu) {
  const double forceFactor = p.variable == FitVariable::Force ? -std::log(p.kn * std::sqrt(2.0 * p.kn)) : 0.0;
  if (p.model == ModelKind::MaxwellBoltzmann)
    return {1.5 * std::log(beta) - detail::kLnGamma32 + forceFactor, 1.5 / beta, 0.0};
  const double x = -beta * mu;
  const double r =
      x > 0.0 ? polylogNegExpScaled(0.5, x) / polylogNegExpScaled(1.5, x) : HUGE_VAL;  // Li_1/2 / Li_3/2
  return {1.5 * std::log(beta) - detail::kLnGamma32 - logPolylogNegExp(1.5, x) + forceFactor,
          1.5 / beta - r * mu, -r * beta};
}

Problem makeProblem(const char* where, const Histogram& h, ModelKind model, const HistogramFitOptions& o,
                    std::size_t nParams) {
  initGsl();
  if (model == ModelKind::Gamma)
    detail::fail(where, "model = Gamma is not a histogram model; accepted: BoseEinstein, MaxwellBoltzmann");
  if (o.variable == FitVariable::Force)
    detail::requirePositive(where, "kn (required for force histograms)", o.kn);
  Problem p{model, o.variable, o.kn, o.binModel, usableBins(h, o.minCount)};
  if (p.bins.size() < nParams + 1)
    detail::fail(where, "the histogram has " + std::to_string(p.bins.size()) +
                            " usable bins after merging to >= " + std::to_string(o.minCount) +
                            " counts; the fit needs at least " + std::to_string(nParams + 1));
  if (o.variable == FitVariable::Energy && p.bins.lo.front() < 0.0)
    detail::fail(
        where, "the energy histogram starts at " + detail::fmt(p.bins.lo.front()) + "; accepted: edges >= 0");
  if (o.variable == FitVariable::Force && p.bins.lo.front() < 0.0)
    detail::fail(
        where, "the force histogram starts at " + detail::fmt(p.bins.lo.front()) + "; accepted: edges >= 0");
  return p;
}

void fillLetterAmplitude(const Problem& p, HistogramFit& fit) {
  const Norm nm = letterNorm(p, fit.beta, fit.model == ModelKind::BoseEinstein ? fit.mu : 0.0);
  fit.letterAmplitude = fit.amplitude * std::exp(nm.logC);
  double rel2;
  if (fit.amplitudeOnly || fit.muAtBound || fit.degenerateToMB || !std::isfinite(fit.covariance(1, 1))) {
    rel2 = fit.covariance(0, 0) / (fit.amplitude * fit.amplitude);
  } else {
    const Eigen::Vector3d g(1.0 / fit.amplitude, nm.dBeta, nm.dMu);
    const int k = fit.model == ModelKind::BoseEinstein ? 3 : 2;
    rel2 = g.head(k).dot(fit.covariance.topLeftCorner(k, k) * g.head(k));
  }
  fit.letterAmplitudeError = std::fabs(fit.letterAmplitude) * std::sqrt(rel2);
}

}  // namespace

HistogramFit fitHistogram(const Histogram& histogram, ModelKind model, const HistogramFitOptions& options) {
  const bool be = model == ModelKind::BoseEinstein;
  const std::size_t np = be ? 3 : 2;
  Problem prob = makeProblem("fitHistogram", histogram, model, options, np);
  const std::size_t n = prob.bins.size();
  HistogramFit fit;
  fit.model = model;
  fit.variable = options.variable;
  fit.binsUsed = n;
  fit.dof = n - np;

  // Start: beta matched to the histogram mean for a few fugacities; keep the best chi2.
  double sumW = 0.0, sumE = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = prob.bins.y[i] * (prob.bins.hi[i] - prob.bins.lo[i]);
    const double c = 0.5 * (prob.bins.lo[i] + prob.bins.hi[i]);
    sumW += w;
    sumE += w * (options.variable == FitVariable::Force ? c * c / (2.0 * options.kn) : c);
  }
  const double meanE = sumE / sumW;
  std::vector<double> start{1.0, std::log(1.5 / meanE), 0.0};
  if (be) {
    double bestChi2 = HUGE_VAL;
    std::vector<double> s;
    for (double x : {0.003, 0.03, 0.3, 1.0, 3.0}) {
      const double beta = 1.5 * polylogNegExpScaled(2.5, x) / polylogNegExpScaled(1.5, x) / meanE;
      shape(prob, beta, x, s);
      const double chi2 = weightedChi2(prob, 1.0, s);
      if (chi2 < bestChi2) {
        bestChi2 = chi2;
        start = {1.0, std::log(beta), std::log(x / beta)};
      }
    }
  }

  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.fdtype = GSL_MULTIFIT_NLINEAR_CTRDIFF;
  params.h_df = 6e-6;  // ~eps^(1/3): the right step for central differences
  std::unique_ptr<gsl_multifit_nlinear_workspace, void (*)(gsl_multifit_nlinear_workspace*)> ws(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, np), gsl_multifit_nlinear_free);
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> x0(gsl_vector_alloc(np), gsl_vector_free);
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> wts(gsl_vector_alloc(n), gsl_vector_free);
  std::unique_ptr<gsl_matrix, void (*)(gsl_matrix*)> covar(gsl_matrix_alloc(np, np), gsl_matrix_free);
  if (!ws || !x0 || !wts || !covar) throw NumericalError("fitHistogram: GSL allocation failed");
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = nullptr;  // finite-difference Jacobian (central)
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &prob;
  // refit: the start is the optimum for the previous weights. If then no trust-region step lowers the cost
  // at all, GSL's driver stops on its first iteration with GSL_EMAXITER (GSL_ENOPROG internally): here that
  // means the start is already the optimum for the new weights, to rounding.
  auto solve = [&](const std::vector<double>& from, bool refit) {
    for (std::size_t j = 0; j < np; ++j) gsl_vector_set(x0.get(), j, from[j]);
    for (std::size_t i = 0; i < n; ++i)
      gsl_vector_set(wts.get(), i, 1.0 / (prob.bins.sigma[i] * prob.bins.sigma[i]));
    int st = gsl_multifit_nlinear_winit(x0.get(), wts.get(), &fdf, ws.get());
    int info = 0;
    if (st == GSL_SUCCESS)
      st = gsl_multifit_nlinear_driver(static_cast<std::size_t>(options.maxIterations), 1e-10, 1e-10, 0.0,
                                       nullptr, nullptr, &info, ws.get());
    const std::size_t niter = gsl_multifit_nlinear_niter(ws.get());
    fit.iterations += static_cast<int>(niter);
    if (refit && st == GSL_EMAXITER && niter <= 1) st = GSL_SUCCESS;
    return st;
  };
  // Step 1: the letter's weights, sigma_i from the observed counts.
  int status = solve(start, false);
  // Step 2 (Weights::Model): sigma_i^2 = A P_i / (N width_i), the Poisson variance predicted by the current
  // fit, re-fitted until the weights stop changing. The fixed point solves sum (n_i - mu_i) mu_i' / mu_i = 0,
  // the binned Poisson likelihood equation: no Neyman bias from downward-fluctuating bins.
  if (options.weights == HistogramWeights::Model) {
    for (int round = 0; round < 20 && status == GSL_SUCCESS; ++round) {
      std::vector<double> prev(np), sh;
      const gsl_vector* cur = gsl_multifit_nlinear_position(ws.get());
      for (std::size_t j = 0; j < np; ++j) prev[j] = gsl_vector_get(cur, j);
      try {
        shape(prob, betaOf(cur), xOf(prob, cur), sh);
      } catch (const InvalidInput&) {
        break;  // parameters ran out of range: keep the previous solution and its status
      }
      bool usable = true;
      for (std::size_t i = 0; i < n; ++i) {
        const double var = prev[0] * sh[i] * prob.bins.invNW[i];
        if (!(var > 0.0) || !std::isfinite(var)) usable = false;
      }
      if (!usable) break;
      for (std::size_t i = 0; i < n; ++i)
        prob.bins.sigma[i] = std::sqrt(prev[0] * sh[i] * prob.bins.invNW[i]);
      status = solve(prev, true);
      const gsl_vector* now = gsl_multifit_nlinear_position(ws.get());
      double change = 0.0;
      for (std::size_t j = 0; j < np; ++j)
        change = std::max(change, std::fabs(gsl_vector_get(now, j) - prev[j]) / (1e-3 + std::fabs(prev[j])));
      if (change < 1e-9) break;
    }
  }
  const gsl_vector* xv = gsl_multifit_nlinear_position(ws.get());
  fit.amplitude = gsl_vector_get(xv, 0);
  fit.beta = betaOf(xv);
  const double x = xOf(prob, xv);
  fit.mu = be ? -std::exp(gsl_vector_get(xv, 2)) : kNaN;
  fit.muAtBound = be && x < kXAtBound;
  fit.degenerateToMB = be && x > kXDegenerate;
  const bool ranToBound = fit.muAtBound || fit.degenerateToMB;
  if (status != GSL_SUCCESS && !(status == GSL_EMAXITER && ranToBound)) {
    fit.ok = false;
    fit.message = std::string("fitHistogram: GSL trust-region solver stopped: ") + gsl_strerror(status) +
                  " after " + std::to_string(fit.iterations) + " iterations";
    return fit;
  }
  std::vector<double> s;
  shape(prob, fit.beta, x, s);
  fit.chi2 = weightedChi2(prob, fit.amplitude, s);
  fit.chi2PerDof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : kNaN;
  fit.errorScale = std::sqrt(fit.chi2PerDof);
  fit.rSquared = rSquared(prob, fit.amplitude, s);

  const gsl_matrix* jac = gsl_multifit_nlinear_jac(ws.get());
  const double scale2 = fit.chi2PerDof;
  fit.covariance.setConstant(kNaN);
  if (ranToBound) {
    // mu is not identified at its bound: errors of (A, beta) with theta held fixed.
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t a = 0; a < 2; ++a)
        for (std::size_t b = 0; b < 2; ++b)
          jtj(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) +=
              gsl_matrix_get(jac, i, a) * gsl_matrix_get(jac, i, b);
    const Eigen::Matrix2d c = jtj.inverse() * scale2;
    fit.covariance(0, 0) = c(0, 0);
    fit.covariance(0, 1) = fit.covariance(1, 0) = c(0, 1) * fit.beta;
    fit.covariance(1, 1) = c(1, 1) * fit.beta * fit.beta;
    fit.message = fit.muAtBound
                      ? "mu ran to its bound 0- (x = -beta mu < 1e-6): muError not given"
                      : "BE indistinguishable from MB (x = -beta mu > 20, mu -> -inf): muError not given";
  } else {
    status = gsl_multifit_nlinear_covar(jac, 0.0, covar.get());
    if (status != GSL_SUCCESS) {
      fit.ok = false;
      fit.message = std::string("fitHistogram: covariance failed: ") + gsl_strerror(status);
      return fit;
    }
    const Eigen::Vector3d d(1.0, fit.beta, be ? fit.mu : 0.0);  // d(A, beta, mu) / d(A, ln beta, theta)
    for (std::size_t a = 0; a < np; ++a)
      for (std::size_t b = 0; b < np; ++b)
        fit.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
            gsl_matrix_get(covar.get(), a, b) * scale2 * d(static_cast<Eigen::Index>(a)) *
            d(static_cast<Eigen::Index>(b));
    fit.message = "converged in " + std::to_string(fit.iterations) + " iterations";
  }
  fit.amplitudeError = std::sqrt(fit.covariance(0, 0));
  fit.betaError = std::sqrt(fit.covariance(1, 1));
  fit.muError = (be && !ranToBound) ? std::sqrt(fit.covariance(2, 2)) : kNaN;
  fit.ok = true;
  fillLetterAmplitude(prob, fit);
  return fit;
}

HistogramFit fitHistogramAmplitude(const Histogram& histogram, ModelKind model, double beta, double mu,
                                   const HistogramFitOptions& options) {
  constexpr const char* where = "fitHistogramAmplitude";
  detail::requirePositive(where, "beta", beta);
  const bool be = model == ModelKind::BoseEinstein;
  if (be) detail::requireInRange(where, "mu", mu, -HUGE_VAL, 0.0);
  Problem prob = makeProblem(where, histogram, model, options, 1);
  HistogramFit fit;
  fit.model = model;
  fit.variable = options.variable;
  fit.amplitudeOnly = true;
  fit.binsUsed = prob.bins.size();
  fit.dof = prob.bins.size() - 1;
  fit.beta = beta;
  fit.mu = be ? mu : kNaN;
  std::vector<double> s;
  shape(prob, beta, be ? -beta * mu : HUGE_VAL, s);
  double swgg = 0.0, swgy = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double w = 1.0 / (prob.bins.sigma[i] * prob.bins.sigma[i]);
    swgg += w * s[i] * s[i];
    swgy += w * s[i] * prob.bins.y[i];
  }
  if (!(swgg > 0.0)) {
    fit.message = "fitHistogramAmplitude: the fixed law has no weight on the histogram's bins";
    return fit;
  }
  fit.amplitude = swgy / swgg;
  fit.chi2 = weightedChi2(prob, fit.amplitude, s);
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
  out.energyFit = fitHistogramAmplitude(energies, model, out.forceFit.beta,
                                        model == ModelKind::BoseEinstein ? out.forceFit.mu : 0.0, options);
  return out;
}

}  // namespace elaston::stats
