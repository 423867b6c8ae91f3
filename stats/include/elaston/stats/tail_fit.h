#pragma once
/// \file tail_fit.h
/// Tail of the normalised force f = F / <F>: P(f) ~ f^gamma exp(-c f^alpha) for f > threshold, fitted by
/// unbinned maximum likelihood on the tail values with the density normalised on (threshold, inf):
///   Z = c^(-(gamma+1)/alpha) Gamma((gamma+1)/alpha, c f0^alpha) / alpha   (upper incomplete gamma).
///
/// Why it matters: the BE force law P(F) ~ F^2 / (exp(beta (F^2/(2 Kn) - mu)) - 1) has a
/// Gaussian tail, alpha = 2, while published 3D packings show exp(-c f^1.7) and experiments exponential
/// tails. Two cautions the number cannot hide (measured, tests/stats/test_tail_fit.cpp):
///  - the prefactor matters: with gamma = 0 (the published form) the F^2 prefactor of the BE/MB force
///    laws is absorbed into the exponent and alpha comes out ABOVE 2 (about 2.4 for f0 = 1 on BE forces);
///    with gamma = 2 an MB force tail gives alpha = 2;
///  - the BE law is Gaussian only asymptotically: the Bose factor 1/(e^y - 1) = e^-y / (1 - e^-y) steepens
///    the start of the tail, so with gamma = 2 a BE force tail gives alpha BELOW 2 at accessible thresholds
///    (about 1.5 at f0 = 1, 1.7 at f0 = 1.5-2 for the letter's beta, mu).
///  So "BE predicts alpha = 2" is an asymptotic statement. To confront data with BE, apply this same
///  estimator (same gamma, same threshold) to forces sampled from the fitted BE law and compare the two
///  alphas, rather than comparing with 2.
/// Errors from the observed information (Hessian of ln L by central differences at the maximum).

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace elaston::stats {

struct TailFitOptions {
  double threshold = 1.0;       ///< f0: the tail is f = F/<F> > threshold (> 0)
  double prefactorPower = 0.0;  ///< gamma (> -1): 0 = exp(-c f^alpha); 2 = the BE/MB force law's F^2
  std::size_t minTailPoints = 20;
};

struct TailFit {
  bool ok = false;
  std::string message;
  int evaluations = 0;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double alpha = nan, alphaError = nan;
  double c = nan, cError = nan;
  double correlation = nan;                                     ///< between alpha and c (strong: quote both)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Constant(nan);  ///< of (alpha, c)
  std::size_t n = 0;                                            ///< forces given
  std::size_t nTail = 0;                                        ///< forces above threshold <F>
  double threshold = nan, prefactorPower = nan;
  double meanForce = nan;  ///< <F> over all forces
  double logLikelihood = nan;
};

/// Forces must be finite and >= 0 with a positive mean; at least minTailPoints values above the
/// threshold, not all equal. Bad input throws InvalidInput; non-convergence returns ok == false.
TailFit fitForceTail(std::span<const double> forces, const TailFitOptions& options = {});

}  // namespace elaston::stats
