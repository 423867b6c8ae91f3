#pragma once
/// \file model.h
/// Model identifiers and the information criteria / goodness-of-fit numbers shared by all fits.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace elaston::stats {

/// The candidate energy laws.
enum class ModelKind { BoseEinstein, MaxwellBoltzmann, Gamma };

/// "BoseEinstein", "MaxwellBoltzmann", "Gamma".
const char* toString(ModelKind model);

/// Number of free parameters of the unbinned law: BE 2 (beta, mu), MB 1 (beta), gamma 2 (shape, rate).
/// The BE count stays 2 even when mu ends at its bound mu -> 0- or runs to -inf: the bound was reached
/// by fitting, so the fit used the freedom (counting 1 would flatter BE; see README "Boundary flags").
int parameterCount(ModelKind model);

/// Quality numbers of an unbinned maximum-likelihood fit.
struct FitQuality {
  std::size_t n = 0;                                                ///< sample size
  int parameters = 0;                                               ///< free parameters k
  double logLikelihood = std::numeric_limits<double>::quiet_NaN();  ///< ln L at the estimate
  double aicc = std::numeric_limits<double>::quiet_NaN();           ///< -2 ln L + 2k + 2k(k+1)/(n-k-1)
  double bic = std::numeric_limits<double>::quiet_NaN();            ///< -2 ln L + k ln n
  double ks =
      std::numeric_limits<double>::quiet_NaN();  ///< Kolmogorov-Smirnov distance (NaN if not computed)
};

/// Small-sample corrected Akaike criterion; NaN when n <= k + 1 (undefined).
double aicc(double logLikelihood, int parameters, std::size_t n);
/// Bayesian (Schwarz) criterion.
double bic(double logLikelihood, int parameters, std::size_t n);
/// Fills aicc and bic of q from its logLikelihood, parameters and n.
void completeQuality(FitQuality& q);

/// KS distance sup |F_n - F| of already sorted data against a cdf: max over i of
/// max(i/n - F(x_(i)), F(x_(i)) - (i-1)/n). O(n) cdf calls.
template <class Cdf>
double ksDistanceSorted(std::span<const double> sorted, Cdf&& cdf) {
  const double n = static_cast<double>(sorted.size());
  double d = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double f = cdf(sorted[i]);
    d = std::max(d, std::max(static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n));
  }
  return d;
}

/// KS distance of unsorted data (copies and sorts). Note: with parameters fitted to the same data the
/// classical Kolmogorov p-value is wrong (too large); use the parametric bootstrap (model_comparison.h).
template <class Cdf>
double ksDistance(std::span<const double> data, Cdf&& cdf) {
  std::vector<double> s(data.begin(), data.end());
  std::sort(s.begin(), s.end());
  return ksDistanceSorted(std::span<const double>(s), cdf);
}

}  // namespace elaston::stats
