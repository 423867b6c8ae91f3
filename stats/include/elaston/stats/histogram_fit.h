#pragma once
/// \file histogram_fit.h
/// The letter's method: weighted nonlinear least squares of a normalised law times an amplitude to
/// histogram densities (GSL trust-region Levenberg-Marquardt), and its two-step procedure. R^2 is given as
/// the letter quotes it, but R^2 close to 1 does not tell BE from MB: chi2/dof and the unbinned fits of
/// ml_fit.h do. The model, the weights and errors, the bin models, the bound tests, bad input and when a
/// fit counts as determined: stats/README.md, "The letter's histogram fit".

#include <Eigen/Core>
#include <limits>
#include <string>

#include "elaston/stats/histogram.h"
#include "elaston/stats/model.h"

namespace elaston::stats {

enum class FitVariable { Energy, Force };
enum class BinModel { Integrated, Center };
/// Observed: sigma_i from the observed counts (Neyman chi2, the letter's; biased: bins that fluctuate down
/// get too much weight, ~1.4 sigma on beta for 1e5 energies in 200 bins). Model (default): sigma_i^2 from
/// the counts the fitted law predicts, and the estimate is where those weights are self-consistent, the
/// binned Poisson likelihood maximum. It is found by minimising the Poisson deviance from the Observed
/// solution; iterating the weights instead (IRLS) reaches the same point when it converges, but diverged
/// for MB on a force histogram peaked at zero (beta = 1.3e5 +- 1.8e15 instead of the maximum's 175).
/// Then chi2 is the Poisson deviance G^2 = 2 sum (m_i - n_i + n_i ln(n_i / m_i)) that the fit minimises (the
/// Pearson sum is dominated by tail bins where a law that fits badly predicts 1e-20 of a count), the errors
/// come from the expected Fisher information (J^T W J with the predicted sigmas) scaled by G^2/dof, and the
/// bound tests below compare deviances at each constrained maximum (likelihood ratios).
/// Unweighted: every bin weighs the same (sigma_i = 1, plain least squares on the densities): the fit that
/// maximises R^2, the letter's figure of merit, whatever its statistical worth (the bulk bins dominate,
/// the tail counts for nothing). Errors from the residual variance, bound tests on Delta SS / (SS/dof).
enum class HistogramWeights { Model, Observed, Unweighted };

struct HistogramFitOptions {
  FitVariable variable = FitVariable::Energy;
  double kn = std::numeric_limits<double>::quiet_NaN();  ///< spring stiffness; required for Force
  BinModel binModel = BinModel::Integrated;
  HistogramWeights weights = HistogramWeights::Model;
  std::size_t minCount = 5;  ///< merge adjacent bins until each holds at least this many counts (>= 1)
  int maxIterations = 500;
};

struct HistogramFit {
  ModelKind model = ModelKind::BoseEinstein;
  FitVariable variable = FitVariable::Energy;
  bool ok = false;      ///< converged (fitHistogram: and every parameter estimated determined, see above)
  std::string message;  ///< how it converged, the flags, or why ok is false
  int iterations = 0;
  bool amplitudeOnly = false;  ///< beta and mu were fixed (second step of the letter's procedure)
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double amplitude = nan, amplitudeError = nan;  ///< A multiplying the normalised law
  /// The letter's constant C in P(E) = C sqrt(E) / (exp(beta (E - mu)) - 1) (force: C F^2 / (...);
  /// MB: C sqrt(E) exp(-beta E)), C = A times the law's normalisation.
  double letterAmplitude = nan, letterAmplitudeError = nan;
  double beta = nan, betaError = nan;
  double mu = nan, muError = nan;  ///< NaN for MB
  /// Covariance of (A, beta, mu) scaled by chi2/dof (MB: the mu row/column is NaN; amplitudeOnly: only
  /// (0,0)).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Constant(nan);
  double chi2 = nan;
  std::size_t dof = 0;
  double chi2PerDof = nan;
  double errorScale = nan;  ///< sqrt(chi2/dof), already applied to the errors
  double rSquared = nan;
  std::size_t binsUsed = 0;
  bool muAtBound = false;
  bool degenerateToMB = false;
  double deltaChi2MuZero = nan;  ///< chi2(mu = 0) - chi2 (BE; computed when x is within ~5 sigma of 0)
  double deltaChi2MB = nan;      ///< chi2(MB limit) - chi2 (BE; computed when sigma_x > 0.2)
};

/// Fits BE (A, beta, mu) or MB (A, beta) to the histogram of energies or (options.variable = Force,
/// options.kn given) of forces. ModelKind::Gamma is not a histogram model here (InvalidInput).
HistogramFit fitHistogram(const Histogram& histogram, ModelKind model,
                          const HistogramFitOptions& options = {});

/// Only the amplitude free, beta (and mu for BE) fixed: a linear weighted least-squares problem, solved
/// exactly. mu is ignored for MB.
HistogramFit fitHistogramAmplitude(const Histogram& histogram, ModelKind model, double beta, double mu,
                                   const HistogramFitOptions& options = {});

/// The letter's two steps: fit the force histogram for (A, beta, mu), then the energy histogram with
/// beta and mu fixed and only the amplitude free.
struct LetterProcedureFit {
  HistogramFit forceFit;
  HistogramFit energyFit;
};
LetterProcedureFit fitLetterProcedure(const Histogram& forces, const Histogram& energies, ModelKind model,
                                      double kn, HistogramFitOptions options = {});

}  // namespace elaston::stats
