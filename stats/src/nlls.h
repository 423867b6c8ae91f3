#pragma once
// Internal: the weighted least-squares machinery behind histogram_fit.h (GSL gsl_multifit_nlinear).

#include <cstddef>
#include <limits>
#include <vector>

#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"

namespace elaston::stats::detail {

/// Non-empty, merged bins as fit data.
struct FitBins {
  std::vector<double> lo, hi, center, y, sigma;
  std::vector<double> invNW;  // 1 / (N width): Var(density) = expected density * invNW (Poisson)
  std::size_t size() const { return y.size(); }
};
FitBins usableBins(const Histogram& h, std::size_t minCount);

/// A least-squares problem. Parameters: (A, ln beta, theta = ln(-mu)) for BE with free mu; (A, ln beta)
/// for MB or for BE with x = -beta mu fixed at fixedX (fixedX = +inf is the MB limit).
struct NllsProblem {
  ModelKind model = ModelKind::BoseEinstein;
  FitVariable variable = FitVariable::Energy;
  double kn = 0.0;
  BinModel binModel = BinModel::Integrated;
  FitBins bins;
  double fixedX = std::numeric_limits<double>::quiet_NaN();
  /// Residuals are the Poisson deviance residuals of the bins' counts (unit weights), so the solver
  /// minimises the binned Poisson deviance itself; otherwise they are A P_i - y_i with weights 1/sigma_i^2.
  bool deviance = false;
  std::size_t parameterCount() const;
  double beta(const std::vector<double>& p) const;
  double x(const std::vector<double>& p) const;  // +inf for MB
};

/// The normalised law averaged over (or sampled in) each bin.
void binShape(const NllsProblem& p, double beta, double x, std::vector<double>& out);
double weightedChi2(const NllsProblem& p, double a, const std::vector<double>& shape);
/// The binned Poisson deviance (likelihood-ratio chi2, G^2) of amplitude a times the shape against the
/// bins' counts: 2 sum (m_i - n_i + n_i ln(n_i / m_i)).
double poissonDeviance(const NllsProblem& p, double a, const std::vector<double>& shape);

struct NllsRun {
  int status = 0;  // GSL status
  int iterations = 0;
  std::vector<double> params;
  std::vector<double> jacobian;    // weighted, n x p row-major, at the solution
  std::vector<double> covariance;  // (J^T W J)^-1 from gsl_multifit_nlinear_covar, p x p (unscaled)
  int covarianceStatus = 0;
};

/// Trust-region LM from `start` with the sigmas of p.bins. With poisson, the first solution starts a second
/// solve that minimises the binned Poisson deviance (the estimate that model weights, iterated to their
/// fixed point, would give; iterating them diverges where the law predicts almost nothing in bins that
/// hold counts); the sigmas of p.bins are then the Poisson values the fitted law predicts, and the
/// Jacobian and covariance are those of the least-squares problem with these weights at the solution
/// (the expected Fisher information).
NllsRun runNlls(NllsProblem& p, const std::vector<double>& start, bool poisson, int maxIterations);

}  // namespace elaston::stats::detail
