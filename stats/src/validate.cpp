#include "validate.h"

#include <cmath>

#include "elaston/stats/errors.h"
#include "elaston/text/numbers.h"

namespace elaston::stats::detail {

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";
  return text::shortest(v);
}

void fail(std::string_view where, const std::string& what) {
  throw InvalidInput(std::string(where) + ": " + what);
}

void requirePositive(std::string_view where, std::string_view name, double v) {
  if (!(std::isfinite(v) && v > 0.0))
    fail(where, std::string(name) + " = " + fmt(v) + " is invalid; accepted: finite and > 0");
}

void requireInRange(std::string_view where, std::string_view name, double v, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    fail(where, std::string(name) + " = " + fmt(v) + " is invalid; accepted: finite, in [" + fmt(lo) + ", " +
                    fmt(hi) + "]");
}

void requireFinite(std::string_view where, std::string_view name, double v) {
  if (!std::isfinite(v)) fail(where, std::string(name) + " = " + fmt(v) + " is invalid; accepted: finite");
}

namespace {
void requireCount(std::string_view where, std::string_view name, std::size_t n, std::size_t minCount) {
  if (n < minCount)
    fail(where, std::to_string(n) + " " + std::string(name) + " given; at least " + std::to_string(minCount) +
                    " are needed");
}
}  // namespace

void requirePositiveSample(std::string_view where, std::string_view name, std::span<const double> data,
                           std::size_t minCount, bool requireSpread) {
  requireCount(where, name, data.size(), minCount);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data[i];
    if (!(std::isfinite(v) && v > 0.0))
      fail(where, std::string(name) + "[" + std::to_string(i) + "] = " + fmt(v) +
                      " is invalid; accepted: finite and > 0 (drop zero-energy contacts before fitting)");
  }
  if (requireSpread && !data.empty()) {
    bool allEqual = true;
    for (double v : data) allEqual = allEqual && (v == data[0]);
    if (allEqual)
      fail(where, "all " + std::to_string(data.size()) + " " + std::string(name) + " equal " + fmt(data[0]) +
                      "; a fit needs at least two distinct values");
  }
}

void requireFiniteSample(std::string_view where, std::string_view name, std::span<const double> data,
                         std::size_t minCount) {
  requireCount(where, name, data.size(), minCount);
  for (std::size_t i = 0; i < data.size(); ++i)
    if (!std::isfinite(data[i]))
      fail(where, std::string(name) + "[" + std::to_string(i) + "] = " + fmt(data[i]) +
                      " is invalid; accepted: finite");
}

}  // namespace elaston::stats::detail
