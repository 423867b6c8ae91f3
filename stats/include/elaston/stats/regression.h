#pragma once
/// \file regression.h
/// Ordinary least-squares straight line y = intercept + slope x (GSL gsl_fit_linear), for <E> vs 1/beta.

#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace elaston::stats {

struct LinearRegression {
  bool ok = false;
  std::string message;
  std::size_t n = 0;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double slope = nan, slopeError = nan;
  double intercept = nan, interceptError = nan;
  double covariance = nan;   ///< cov(intercept, slope)
  double rSquared = nan;     ///< 1 - SS_res / SS_tot (NaN if all y are equal)
  double residualStd = nan;  ///< sqrt(SS_res / (n - 2))
};

/// Errors from the scatter about the line (n - 2 degrees of freedom); with n = 2 the line is exact and the
/// errors are NaN (ok stays true, the message says so). Throws InvalidInput for sizes that differ, n < 2,
/// non-finite values (index named) or all x equal.
LinearRegression fitLine(std::span<const double> x, std::span<const double> y);

}  // namespace elaston::stats
