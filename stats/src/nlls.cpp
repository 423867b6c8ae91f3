#include "nlls.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"

namespace elaston::stats::detail {
namespace {

template <class Law>
void fill(const Law& law, const NllsProblem& p, std::vector<double>& out) {
  const FitBins& b = p.bins;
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

std::vector<double> toVector(const gsl_vector* v) {
  std::vector<double> out(v->size);
  for (std::size_t j = 0; j < v->size; ++j) out[j] = gsl_vector_get(v, j);
  return out;
}

// The Poisson deviance residual of a bin holding `count` values where `expected` are predicted:
// sign(expected - count) sqrt(2 (expected - count + count ln(count / expected))), written with
// t = expected / count as sqrt(2 count (t - 1 - ln t)), by its series in u = t - 1 near t = 1 so that it
// stays accurate there. An expected count that underflowed to 0 is taken as 1e-300 of the count: a large,
// finite residual (ln t, not log1p(u): 1e-300 - 1 rounds to -1).
double devianceResidual(double count, double expected) {
  const double t = std::max(expected / count, 1e-300), u = t - 1.0;
  const double g =
      std::fabs(u) < 1e-3 ? u * u * (0.5 - u * (1.0 / 3.0 - u * (0.25 - 0.2 * u))) : u - std::log(t);
  return std::copysign(std::sqrt(2.0 * count * std::max(g, 0.0)), u);
}

// A trial point where the law cannot be evaluated (beta overflowing, say) gets this residual in every bin
// it fails in: a step there is rejected like any step that raises the cost, where an error status would
// end the solve.
constexpr double kFailedResidual = 1e100;

int residuals(const gsl_vector* v, void* params, gsl_vector* f) {
  const NllsProblem& p = *static_cast<const NllsProblem*>(params);
  try {
    const std::vector<double> q = toVector(v);
    std::vector<double> s;
    binShape(p, p.beta(q), p.x(q), s);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double r = p.deviance
                           ? devianceResidual(p.bins.y[i] / p.bins.invNW[i], q[0] * s[i] / p.bins.invNW[i])
                           : q[0] * s[i] - p.bins.y[i];
      gsl_vector_set(f, i, std::isfinite(r) ? r : kFailedResidual);
    }
    return GSL_SUCCESS;
  } catch (...) {  // never let an exception cross GSL's C frames (e.g. beta overflowing to inf)
    for (std::size_t i = 0; i < f->size; ++i) gsl_vector_set(f, i, kFailedResidual);
    return GSL_SUCCESS;
  }
}

template <class T>
using GslPtr = std::unique_ptr<T, void (*)(T*)>;

}  // namespace

FitBins usableBins(const Histogram& h, std::size_t minCount) {
  const Histogram merged = h.mergedToMinCount(std::max<std::size_t>(minCount, 1));
  FitBins b;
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

std::size_t NllsProblem::parameterCount() const {
  return (model == ModelKind::BoseEinstein && std::isnan(fixedX)) ? 3 : 2;
}

double NllsProblem::beta(const std::vector<double>& p) const {
  return std::exp(p[1]);
}

double NllsProblem::x(const std::vector<double>& p) const {
  if (model != ModelKind::BoseEinstein) return HUGE_VAL;
  if (!std::isnan(fixedX)) return fixedX;
  return beta(p) * std::exp(p[2]);
}

void binShape(const NllsProblem& p, double beta, double x, std::vector<double>& out) {
  if (p.model == ModelKind::BoseEinstein && !std::isinf(x)) {
    const auto e = BoseEinsteinEnergy::fromFugacityLog(beta, x);
    p.variable == FitVariable::Force ? fill(BoseEinsteinForce(e, p.kn), p, out) : fill(e, p, out);
  } else {
    const MaxwellBoltzmannEnergy e(beta);
    p.variable == FitVariable::Force ? fill(MaxwellBoltzmannForce(e, p.kn), p, out) : fill(e, p, out);
  }
}

double weightedChi2(const NllsProblem& p, double a, const std::vector<double>& s) {
  double chi2 = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = (a * s[i] - p.bins.y[i]) / p.bins.sigma[i];
    chi2 += r * r;
  }
  return chi2;
}

double poissonDeviance(const NllsProblem& p, double a, const std::vector<double>& s) {
  double d = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = devianceResidual(p.bins.y[i] / p.bins.invNW[i], a * s[i] / p.bins.invNW[i]);
    d += r * r;
  }
  return d;
}

NllsRun runNlls(NllsProblem& prob, const std::vector<double>& start, bool poisson, int maxIterations) {
  initGsl();
  const std::size_t n = prob.bins.size(), np = prob.parameterCount();
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.fdtype = GSL_MULTIFIT_NLINEAR_CTRDIFF;
  params.h_df = 6e-6;  // ~eps^(1/3): the right step for central differences
  GslPtr<gsl_multifit_nlinear_workspace> ws(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, np), gsl_multifit_nlinear_free);
  GslPtr<gsl_vector> x0(gsl_vector_alloc(np), gsl_vector_free), wts(gsl_vector_alloc(n), gsl_vector_free);
  GslPtr<gsl_matrix> covar(gsl_matrix_alloc(np, np), gsl_matrix_free);
  if (!ws || !x0 || !wts || !covar) throw NumericalError("fitHistogram: GSL allocation failed");
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = nullptr;  // finite-difference Jacobian (central)
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &prob;
  NllsRun run;
  // Sets up the problem at `from` (residuals, weights and Jacobian evaluated there) and, with iterate,
  // solves it. A solve that starts at an earlier optimum may find no trust-region step that lowers the
  // cost at all: GSL's driver then stops on its first iteration with GSL_EMAXITER (GSL_ENOPROG inside),
  // which for such a solve means the start is already the optimum, to rounding.
  auto solve = [&](const std::vector<double>& from, bool fromOptimum, bool iterate) {
    for (std::size_t j = 0; j < np; ++j) gsl_vector_set(x0.get(), j, from[j]);
    for (std::size_t i = 0; i < n; ++i)
      gsl_vector_set(wts.get(), i, prob.deviance ? 1.0 : 1.0 / (prob.bins.sigma[i] * prob.bins.sigma[i]));
    int st = gsl_multifit_nlinear_winit(x0.get(), wts.get(), &fdf, ws.get());
    if (st != GSL_SUCCESS || !iterate) return st;
    int info = 0;
    st = gsl_multifit_nlinear_driver(static_cast<std::size_t>(maxIterations), 1e-10, 1e-10, 0.0, nullptr,
                                     nullptr, &info, ws.get());
    const std::size_t niter = gsl_multifit_nlinear_niter(ws.get());
    run.iterations += static_cast<int>(niter);
    if (fromOptimum && st == GSL_EMAXITER && niter <= 1) st = GSL_SUCCESS;
    return st;
  };
  run.status = solve(start, false, true);
  if (poisson) {
    // The weighted solution (sigmas from the observed counts) starts the minimisation of the deviance.
    const std::vector<double> first =
        run.status == GSL_SUCCESS ? toVector(gsl_multifit_nlinear_position(ws.get())) : start;
    prob.deviance = true;
    run.status = solve(first, run.status == GSL_SUCCESS, true);
    prob.deviance = false;
    const std::vector<double> best = toVector(gsl_multifit_nlinear_position(ws.get()));
    // sigma_i^2 = A P_i / (N width_i) from the fitted law (a bin where it predicts nothing keeps its
    // observed sigma), then the weighted problem set up at the solution for its Jacobian.
    std::vector<double> sh;
    try {
      binShape(prob, prob.beta(best), prob.x(best), sh);
    } catch (const InvalidInput&) {
      sh.assign(n, 0.0);  // parameters out of range: every bin keeps its observed sigma
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double sigma = std::sqrt(best[0] * sh[i] * prob.bins.invNW[i]);
      if (std::isfinite(sigma) && sigma > 0.0) prob.bins.sigma[i] = sigma;
    }
    const int st = solve(best, true, false);
    if (run.status == GSL_SUCCESS && st != GSL_SUCCESS) run.status = st;
  }
  run.params = toVector(gsl_multifit_nlinear_position(ws.get()));
  const gsl_matrix* jac = gsl_multifit_nlinear_jac(ws.get());
  run.jacobian.resize(n * np);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < np; ++j) run.jacobian[i * np + j] = gsl_matrix_get(jac, i, j);
  run.covarianceStatus = gsl_multifit_nlinear_covar(jac, 0.0, covar.get());
  run.covariance.resize(np * np);
  for (std::size_t a = 0; a < np; ++a)
    for (std::size_t b = 0; b < np; ++b) run.covariance[a * np + b] = gsl_matrix_get(covar.get(), a, b);
  return run;
}

}  // namespace elaston::stats::detail
