#pragma once
/// \file histogram.h
/// A value-type histogram with linear or logarithmic bins, normalised densities and Poisson errors.
///
/// density_i = count_i / (N width_i) with N = total(): every finite value given, including those outside
/// the range, so the densities estimate the pdf itself (the letter's "normalized histogram").
/// densityError_i = sqrt(count_i) / (N width_i) (Poisson). An empty bin has error 0: never put it on a
/// log axis or into a weighted fit; bins(true) drops empty bins, mergedToMinCount() merges them away.
///
/// Automatic bin rule (bins = 0): Freedman-Diaconis on the binned coordinate (the values for linear
/// bins, their logarithms for logarithmic bins): width h = 2 IQR n^(-1/3), bins = ceil(range / h),
/// clamped to [minAutoBins, maxAutoBins] (default 10..200); if the IQR is 0, Sturges' ceil(log2 n) + 1.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace elaston::stats {

enum class BinScale { Linear, Logarithmic };

struct HistogramOptions {
  BinScale scale = BinScale::Linear;
  std::size_t bins = 0;                                  ///< 0: the automatic rule above
  double lo = std::numeric_limits<double>::quiet_NaN();  ///< lower edge; NaN: the data minimum
  double hi = std::numeric_limits<double>::quiet_NaN();  ///< upper edge; NaN: the data maximum
  std::size_t minAutoBins = 10;
  std::size_t maxAutoBins = 200;
};

/// One bin, as returned by Histogram::bins().
struct HistogramBin {
  double lo = 0.0, hi = 0.0;
  double center = 0.0;  ///< arithmetic mid-point (linear) or geometric mean of the edges (logarithmic)
  std::size_t count = 0;
  double density = 0.0;
  double densityError = 0.0;
};

class Histogram {
 public:
  /// Bins `data`. Throws InvalidInput for: no data; a value that is not finite (index named); with
  /// logarithmic bins a value <= 0 or lo <= 0; lo >= hi; all values equal when the range is automatic.
  /// Values outside an explicit [lo, hi] are counted in underflow()/overflow(); hi itself is in the last bin.
  static Histogram fromData(std::span<const double> data, const HistogramOptions& options = {});
  /// Bins `data` on given edges (strictly increasing, at least two; positive for logarithmic centers).
  static Histogram fromEdges(std::span<const double> data, std::vector<double> edges,
                             BinScale scale = BinScale::Linear);

  std::size_t size() const { return counts_.size(); }
  BinScale scale() const { return scale_; }
  const std::vector<double>& edges() const { return edges_; }
  const std::vector<std::size_t>& counts() const { return counts_; }
  std::size_t total() const { return total_; }  ///< all values given: in range + underflow + overflow
  std::size_t underflow() const { return underflow_; }
  std::size_t overflow() const { return overflow_; }

  double lowerEdge(std::size_t i) const { return edges_[i]; }
  double upperEdge(std::size_t i) const { return edges_[i + 1]; }
  double width(std::size_t i) const { return edges_[i + 1] - edges_[i]; }
  double center(std::size_t i) const;
  double density(std::size_t i) const;
  double densityError(std::size_t i) const;

  /// All bins, or only the non-empty ones (for log axes and weighted fits).
  std::vector<HistogramBin> bins(bool dropEmpty = false) const;
  /// Adjacent bins merged left to right until each holds at least minCount values (a short remainder at
  /// the right end joins the last merged bin). Keeps the total; variable widths; same scale.
  Histogram mergedToMinCount(std::size_t minCount) const;

 private:
  Histogram() = default;
  std::vector<double> edges_;
  std::vector<std::size_t> counts_;
  std::size_t total_ = 0, underflow_ = 0, overflow_ = 0;
  BinScale scale_ = BinScale::Linear;
};

/// The automatic rule on already transformed values (log values for log bins) within [lo, hi].
std::size_t autoBinCount(std::span<const double> values, double lo, double hi, std::size_t minBins,
                         std::size_t maxBins);

}  // namespace elaston::stats
