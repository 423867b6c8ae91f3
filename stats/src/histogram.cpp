#include "elaston/stats/histogram.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "validate.h"

namespace elaston::stats {
namespace {

std::size_t findBin(const std::vector<double>& edges, double v) {
  // Bin i holds [edges[i], edges[i+1]); the last bin also holds its upper edge.
  const auto it = std::upper_bound(edges.begin(), edges.end(), v);
  const std::size_t k = static_cast<std::size_t>(it - edges.begin());
  return std::min(k == 0 ? 0 : k - 1, edges.size() - 2);
}

void checkValues(const char* where, std::span<const double> data, bool logScale) {
  if (data.empty()) detail::fail(where, "no data given; at least 1 value is needed");
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data[i];
    if (!std::isfinite(v))
      detail::fail(where,
                   "data[" + std::to_string(i) + "] = " + detail::fmt(v) + " is invalid; accepted: finite");
    if (logScale && !(v > 0.0))
      detail::fail(where, "data[" + std::to_string(i) + "] = " + detail::fmt(v) +
                              " is invalid for logarithmic bins; accepted: > 0");
  }
}

}  // namespace

std::size_t autoBinCount(std::span<const double> values, double lo, double hi, std::size_t minBins,
                         std::size_t maxBins) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values)
    if (x >= lo && x <= hi) v.push_back(x);
  const std::size_t n = v.size();
  const std::size_t lower = std::max<std::size_t>(1, minBins);
  const std::size_t upper = std::max(lower, maxBins);
  if (n < 2) return lower;
  std::sort(v.begin(), v.end());
  auto quantile = [&](double p) {
    const double pos = p * static_cast<double>(n - 1);
    const std::size_t i = static_cast<std::size_t>(pos);
    const double frac = pos - static_cast<double>(i);
    return i + 1 < n ? v[i] * (1.0 - frac) + v[i + 1] * frac : v[i];
  };
  const double iqr = quantile(0.75) - quantile(0.25);
  double bins;
  if (iqr > 0.0) {
    const double h = 2.0 * iqr / std::cbrt(static_cast<double>(n));
    bins = std::ceil((hi - lo) / h - 1e-9);  // a ratio within rounding of an integer adds no bin
  } else {
    bins = std::ceil(std::log2(static_cast<double>(n))) + 1.0;
  }
  // Compared as a double first: a range of 1e28 bin widths does not fit a size_t (undefined behaviour).
  if (bins >= static_cast<double>(upper)) return upper;
  return std::clamp(static_cast<std::size_t>(std::max(1.0, bins)), lower, upper);
}

Histogram Histogram::fromData(std::span<const double> data, const HistogramOptions& o) {
  constexpr const char* where = "Histogram::fromData";
  const bool logScale = o.scale == BinScale::Logarithmic;
  checkValues(where, data, logScale);
  const auto [mn, mx] = std::minmax_element(data.begin(), data.end());
  const double lo = std::isnan(o.lo) ? *mn : o.lo;
  const double hi = std::isnan(o.hi) ? *mx : o.hi;
  if (std::isnan(o.lo) && std::isnan(o.hi) && lo == hi)
    detail::fail(where, "all " + std::to_string(data.size()) + " values equal " + detail::fmt(lo) +
                            "; give an explicit range (lo, hi) to bin them");
  detail::requireFinite(where, "lo", lo);
  detail::requireFinite(where, "hi", hi);
  if (!(lo < hi))
    detail::fail(where, "lo = " + detail::fmt(lo) + ", hi = " + detail::fmt(hi) + "; accepted: lo < hi");
  if (logScale && !(lo > 0.0))
    detail::fail(where, "lo = " + detail::fmt(lo) + " is invalid for logarithmic bins; accepted: > 0");
  std::size_t nb = o.bins;
  if (nb == 0) {
    if (logScale) {
      std::vector<double> lv(data.size());
      std::transform(data.begin(), data.end(), lv.begin(), [](double v) { return std::log(v); });
      nb = autoBinCount(lv, std::log(lo), std::log(hi), o.minAutoBins, o.maxAutoBins);
    } else {
      nb = autoBinCount(data, lo, hi, o.minAutoBins, o.maxAutoBins);
    }
  }
  if (nb > 100000000) detail::fail(where, "bins = " + std::to_string(nb) + " is invalid; accepted: 1..1e8");
  std::vector<double> edges(nb + 1);
  for (std::size_t i = 0; i <= nb; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(nb);
    edges[i] = logScale ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
  }
  edges.front() = lo;
  edges.back() = hi;
  return fromEdges(data, std::move(edges), o.scale);
}

Histogram Histogram::fromEdges(std::span<const double> data, std::vector<double> edges, BinScale scale) {
  constexpr const char* where = "Histogram::fromEdges";
  const bool logScale = scale == BinScale::Logarithmic;
  checkValues(where, data, logScale);
  if (edges.size() < 2)
    detail::fail(where, std::to_string(edges.size()) + " edges given; at least 2 are needed");
  for (std::size_t i = 0; i < edges.size(); ++i) {
    detail::requireFinite(where, "edges[" + std::to_string(i) + "]", edges[i]);
    if (i > 0 && !(edges[i] > edges[i - 1]))
      detail::fail(where, "edges[" + std::to_string(i) + "] = " + detail::fmt(edges[i]) +
                              " is invalid; accepted: strictly increasing edges");
  }
  if (logScale && !(edges[0] > 0.0))
    detail::fail(where,
                 "edges[0] = " + detail::fmt(edges[0]) + " is invalid for logarithmic bins; accepted: > 0");
  Histogram h;
  h.scale_ = scale;
  h.edges_ = std::move(edges);
  h.counts_.assign(h.edges_.size() - 1, 0);
  h.total_ = data.size();
  for (double v : data) {
    if (v < h.edges_.front())
      ++h.underflow_;
    else if (v > h.edges_.back())
      ++h.overflow_;
    else
      ++h.counts_[findBin(h.edges_, v)];
  }
  return h;
}

double Histogram::center(std::size_t i) const {
  return scale_ == BinScale::Logarithmic ? std::sqrt(edges_[i] * edges_[i + 1])
                                         : 0.5 * (edges_[i] + edges_[i + 1]);
}

double Histogram::density(std::size_t i) const {
  return static_cast<double>(counts_[i]) / (static_cast<double>(total_) * width(i));
}

double Histogram::densityError(std::size_t i) const {
  return std::sqrt(static_cast<double>(counts_[i])) / (static_cast<double>(total_) * width(i));
}

std::vector<HistogramBin> Histogram::bins(bool dropEmpty) const {
  std::vector<HistogramBin> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) {
    if (dropEmpty && counts_[i] == 0) continue;
    out.push_back({edges_[i], edges_[i + 1], center(i), counts_[i], density(i), densityError(i)});
  }
  return out;
}

Histogram Histogram::mergedToMinCount(std::size_t minCount) const {
  Histogram h;
  h.scale_ = scale_;
  h.total_ = total_;
  h.underflow_ = underflow_;
  h.overflow_ = overflow_;
  h.edges_.push_back(edges_.front());
  std::size_t acc = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    acc += counts_[i];
    if (acc >= std::max<std::size_t>(minCount, 1)) {
      h.edges_.push_back(edges_[i + 1]);
      h.counts_.push_back(acc);
      acc = 0;
    }
  }
  if (acc > 0 || h.counts_.empty()) {
    if (h.counts_.empty()) {
      h.edges_.push_back(edges_.back());
      h.counts_.push_back(acc);
    } else {
      h.edges_.back() = edges_.back();
      h.counts_.back() += acc;
    }
  } else {
    h.edges_.back() = edges_.back();  // trailing empty bins join the last merged bin
  }
  return h;
}

}  // namespace elaston::stats
