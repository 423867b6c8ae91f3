#pragma once
/// \file force_law_fit.h
/// Unbinned maximum-likelihood fits of the force laws of force_laws.h to normalised forces f = F / <F>.
///
/// Input: the values f_i as given (finite, > 0, at least kMinMlSamples, not all equal; otherwise
/// InvalidInput naming the first bad value). Nothing is renormalised here: compareForceLaws()
/// (force_law_comparison.h) divides raw forces by their sample mean first. Zero forces (touching spheres)
/// have zero density under the BE, MB and q-model (N > 1) laws and are rejected here, as by the energy fits;
/// compareForceLaws() drops them with a count, as analyseEnsemble() drops zero energies.
/// Every log-likelihood below is ln L = sum_i ln P(f_i) on the same variable f, so the laws compare
/// directly. Errors come from the observed information (the Hessian of ln L at the estimate, exact
/// analytic derivatives); a fit that does not converge returns ok == false with a message.
///
/// - Radjai: closed-form MLE. With L = -sum_{f_i < 1} ln f_i, D = sum_{f_i >= 1} (f_i - 1) and A = 1/(1-a),
///   B = 1/b the score equations n A^2 = L (A + B), n B^2 = D (A + B) give
///     A = (L + sqrt(L D)) / n,  B = (D + sqrt(L D)) / n,
///   so a < 1 and b > 0 always (no boundary). It needs values on both sides of f = 1 (ok == false if not).
/// - q-model: Newton on ln N - psi(N) = <f> - 1 - <ln f> (> 0 by ln f <= f - 1); with <f> = 1 this is the
///   gamma-shape equation, so on normalised data N equals the shape of a free gamma fit.
///   Error: 1 / sqrt(n (psi'(N) - 1/N)).
/// - Mueth: projected Newton in (b, c) on b <= 1, c > 0 (Levenberg-damped where ln L is not concave,
///   Armijo line search). If the maximum lies on b = 1 (the data vanish at f -> 0 at least like f^2, e.g.
///   BE-like data), `bAtBound` is set, b = 1, bError is NaN and cError is given at fixed b. a = 1/(1/c - b
///   I(c)) follows from (b, c); its error by the delta method. The law is an exponential family in c with
///   statistic -f, so the c-score equation is <f>_law = <f>_data: the fitted law's mean equals the sample
///   mean (1 on normalised data), as for the q-model; Radjai's and BE's fitted means need not.
/// - BE and MB in f: the energy fits of ml_fit.h applied to eps = f^2 (E in units of <F>^2 / (2 Kn)),
///   with ln L_f = ln L_eps + sum_i ln(2 f_i) (the Jacobian). All boundary flags of the BE fit (mu -> 0-,
///   the MB limit) carry over unchanged; the KS distance is the same on f and on f^2 (a monotone map).

#include <Eigen/Core>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "elaston/stats/ml_fit.h"
#include "elaston/stats/model.h"

namespace elaston::stats {

/// One fitted parameter, for tables (fits.csv, the GUI's fit table).
struct ParameterEstimate {
  std::string name;
  double value = std::numeric_limits<double>::quiet_NaN();
  double error = std::numeric_limits<double>::quiet_NaN();  ///< NaN when not given (at a bound, derived)
};

struct RadjaiFit {
  bool ok = false;
  std::string message;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double a = nan, aError = nan;
  double b = nan, bError = nan;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Constant(nan);  ///< of (a, b)
  std::size_t below = 0;                                        ///< values f < 1
  double lawMean = nan;  ///< mean of the fitted law (not constrained to 1)
  FitQuality quality;    ///< on f; k = 2
};

struct QModelFit {
  bool ok = false;
  std::string message;
  int iterations = 0;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double n = nan, nError = nan;  ///< N (real)
  FitQuality quality;            ///< on f; k = 1. The law's mean is 1.
};

struct MuethFit {
  bool ok = false;
  std::string message;
  int iterations = 0;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double a = nan, aError = nan;  ///< derived from (b, c)
  double b = nan, bError = nan;  ///< bError NaN if bAtBound
  double c = nan, cError = nan;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Constant(nan);  ///< of (b, c); only (1,1) if bAtBound
  bool bAtBound = false;  ///< the maximum is on the bound b = 1 (P(0) = 0)
  double lawMean = nan;
  FitQuality quality;  ///< on f; k = 2 (also at the bound: it was reached by fitting)
};

struct BoseEinsteinForceFit {
  bool ok = false;
  std::string message;
  /// The fit of eps = f^2 to BoseEinsteinEnergy(beta~, mu~): beta, mu, errors, covariance and every
  /// boundary flag are those of the law in f (dimensionless); ml.quality is on eps.
  BoseEinsteinMlFit ml;
  double lawMean = std::numeric_limits<double>::quiet_NaN();
  FitQuality quality;  ///< on f; k = 2
};

struct MaxwellBoltzmannForceFit {
  bool ok = false;
  std::string message;
  MaxwellBoltzmannMlFit ml;  ///< beta~ = 3 / (2 <f^2>)
  double lawMean = std::numeric_limits<double>::quiet_NaN();
  FitQuality quality;  ///< on f; k = 1
};

RadjaiFit fitRadjaiMl(std::span<const double> f, const MlOptions& options = {});
QModelFit fitQModelMl(std::span<const double> f, const MlOptions& options = {});
MuethFit fitMuethMl(std::span<const double> f, const MlOptions& options = {});
BoseEinsteinForceFit fitBoseEinsteinInF(std::span<const double> f, const MlOptions& options = {});
MaxwellBoltzmannForceFit fitMaxwellBoltzmannInF(std::span<const double> f, const MlOptions& options = {});

/// ln L of f under each law (same validation as the fits; parameters validated as in force_laws.h).
double radjaiLogLikelihood(std::span<const double> f, double a, double b);
double qModelLogLikelihood(std::span<const double> f, double n);
double muethLogLikelihood(std::span<const double> f, double b, double c);

}  // namespace elaston::stats
