#include "elaston/stats/regression.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>

#include <cmath>
#include <string>

#include "elaston/stats/gsl_init.h"
#include "validate.h"

namespace elaston::stats {

LinearRegression fitLine(std::span<const double> x, std::span<const double> y) {
  initGsl();
  constexpr const char* where = "fitLine";
  if (x.size() != y.size())
    detail::fail(where, "x has " + std::to_string(x.size()) + " values and y " + std::to_string(y.size()) +
                            "; accepted: equal sizes");
  detail::requireFiniteSample(where, "x", x, 2);
  detail::requireFiniteSample(where, "y", y, 2);
  bool allEqual = true;
  for (double v : x) allEqual = allEqual && v == x[0];
  if (allEqual) detail::fail(where, "all x equal " + detail::fmt(x[0]) + "; the slope is undefined");
  LinearRegression r;
  r.n = x.size();
  double c0, c1, cov00, cov01, cov11, sumsq;
  const int status =
      gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  if (status != GSL_SUCCESS) {
    r.message = std::string("gsl_fit_linear failed: ") + gsl_strerror(status);
    return r;
  }
  r.intercept = c0;
  r.slope = c1;
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double tss = 0.0;
  for (double v : y) tss += (v - mean) * (v - mean);
  r.rSquared = tss > 0.0 ? 1.0 - sumsq / tss : LinearRegression::nan;
  r.ok = true;
  if (r.n > 2) {
    // gsl_fit_linear estimates the covariance from the scatter about the line (sumsq / (n - 2)).
    r.interceptError = std::sqrt(cov00);
    r.slopeError = std::sqrt(cov11);
    r.covariance = cov01;
    r.residualStd = std::sqrt(sumsq / static_cast<double>(r.n - 2));
    r.message = "least squares on " + std::to_string(r.n) + " points";
  } else {
    r.message = "2 points: the line is exact, no error estimate";
  }
  return r;
}

}  // namespace elaston::stats
