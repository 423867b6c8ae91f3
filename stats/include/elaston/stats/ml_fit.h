#pragma once
/// \file ml_fit.h
/// Unbinned maximum-likelihood fits of the energy laws to raw energies (E_i > 0).
///
/// Errors come from the observed information (the exact Hessian of ln L at the estimate).
/// Input policy: fewer than kMinMlSamples energies, any energy not finite or <= 0, or all energies equal
/// throw InvalidInput (naming the bad value); a fit that does not converge returns ok == false.
///
/// Boundaries of the Bose-Einstein fit (README "Boundary flags"). mu lives in (-inf, 0]:
///  - mu -> 0- is the NORMAL case for real packings (docs/findings.md). The fit converges there. If mu = 0 is
///    not excluded, i.e. 2 [ln L_max - ln L(mu = 0)] < 2.706 (one-sided 95% for a bound), `atBoundary` is
///    set, muError is NaN (a symmetric error is meaningless at a bound) and `muLowerLimit95` gives the
///    one-sided limit mu > muLowerLimit95 from the profile likelihood.
///  - mu -> -inf is the MB limit, where beta and mu decouple from the data. If the MB limit is not
///    excluded (2 [ln L_max - ln L_MB] < 2.706), `degenerateToMB` is set, muError is NaN and
///    `muUpperLimit95` gives mu < muUpperLimit95; if the maximum is at the limit itself, mu = -inf.
///  - In both cases the parameter count stays k = 2 for AICc/BIC (see model.h, parameterCount()).

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "elaston/stats/model.h"

namespace elaston::stats {

/// Minimum number of energies for any unbinned fit.
inline constexpr std::size_t kMinMlSamples = 10;

struct MlOptions {
  bool computeKs = true;      ///< KS distance of the data against the fitted law (one cdf call per value)
  bool computeLimits = true;  ///< one-sided profile-likelihood limits when a boundary flag is set (BE)
  int maxIterations = 200;
};

struct BoseEinsteinMlFit {
  bool ok = false;
  std::string message;  ///< what happened, including which boundary flag applies and why
  int iterations = 0;
  double beta = std::numeric_limits<double>::quiet_NaN();
  double betaError = std::numeric_limits<double>::quiet_NaN();
  double mu = std::numeric_limits<double>::quiet_NaN();       ///< MLE; -inf if the maximum is the MB limit
  double muError = std::numeric_limits<double>::quiet_NaN();  ///< NaN when a boundary flag is set
  double fugacityLog = std::numeric_limits<double>::quiet_NaN();  ///< x = -beta mu
  /// Covariance of (beta, mu); with a boundary flag set only (0,0) is given (beta at fixed mu).
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool atBoundary = false;
  double muLowerLimit95 = std::numeric_limits<double>::quiet_NaN();  ///< mu > this (95%), if atBoundary
  bool degenerateToMB = false;
  double muUpperLimit95 = std::numeric_limits<double>::quiet_NaN();  ///< mu < this (95%), if degenerateToMB
  /// 2 [ln L_max - ln L(mu = 0)]: computed when the estimate is near the bound, NaN otherwise.
  double lrAgainstMuZero = std::numeric_limits<double>::quiet_NaN();
  /// 2 [ln L_BE,max - ln L_MB,max] >= 0: the BE-vs-MB likelihood-ratio statistic (MB is the limit s = 1).
  double lrAgainstMB = std::numeric_limits<double>::quiet_NaN();
  FitQuality quality;  ///< k = 2
};

struct MaxwellBoltzmannMlFit {
  bool ok = false;
  std::string message;
  double beta = std::numeric_limits<double>::quiet_NaN();       ///< closed form 3 / (2 <E>)
  double betaError = std::numeric_limits<double>::quiet_NaN();  ///< beta / sqrt(1.5 n)
  FitQuality quality;                                           ///< k = 1
};

struct GammaMlFit {
  bool ok = false;
  std::string message;
  int iterations = 0;
  double shape = std::numeric_limits<double>::quiet_NaN();
  double shapeError = std::numeric_limits<double>::quiet_NaN();
  double rate = std::numeric_limits<double>::quiet_NaN();
  double rateError = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix2d covariance =
      Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< (shape, rate)
  FitQuality quality;                                                       ///< k = 2
};

/// Maximum likelihood for Bose-Einstein (beta, mu). Projected Newton on (ln beta, s = sqrt(1 - e^{beta mu}))
/// in R x [0, 1] with exact derivatives; ~10 passes over the data (1e6 energies: see bench_stats).
BoseEinsteinMlFit fitBoseEinsteinMl(std::span<const double> energies, const MlOptions& options = {});

/// Maximum likelihood for Maxwell-Boltzmann: beta = 3 / (2 <E>) (closed form).
MaxwellBoltzmannMlFit fitMaxwellBoltzmannMl(std::span<const double> energies, const MlOptions& options = {});

/// Maximum likelihood for the gamma law: Newton on ln k - psi(k) = ln<E> - <ln E>, rate = k / <E>.
GammaMlFit fitGammaMl(std::span<const double> energies, const MlOptions& options = {});

/// ln L of the data under each law (same validation as the fits; parameters as in distributions.h).
double boseEinsteinLogLikelihood(std::span<const double> energies, double beta, double mu);
double maxwellBoltzmannLogLikelihood(std::span<const double> energies, double beta);
double gammaLogLikelihood(std::span<const double> energies, double shape, double rate);

}  // namespace elaston::stats
