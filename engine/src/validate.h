// Range checks with messages that name the parameter, its value and the accepted range.
#pragma once

#include <cmath>
#include <string>

#include "elaston/text/numbers.h"
#include "elaston/types.h"

namespace elaston::detail {

enum class Bound { Open, Closed };

inline std::string fmt(double v) {
  return text::format("%.10g", v);
}

/// Throws InvalidParameter unless lo (<|<=) value (<|<=) hi.
inline void requireRange(const char* name, double value, double lo, Bound loB, double hi, Bound hiB) {
  const bool okLo = loB == Bound::Open ? value > lo : value >= lo;
  const bool okHi = hiB == Bound::Open ? value < hi : value <= hi;
  if (!(okLo && okHi) || std::isnan(value)) {
    std::string msg = std::string(name) + " = " + fmt(value) + " is out of range: accepted " +
                      (loB == Bound::Open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) +
                      (hiB == Bound::Open || std::isinf(hi) ? ")" : "]");
    throw InvalidParameter(msg);
  }
}
inline void requirePositive(const char* name, double v) {
  requireRange(name, v, 0, Bound::Open, INFINITY, Bound::Open);
}
inline void requireNonNegative(const char* name, double v) {
  requireRange(name, v, 0, Bound::Closed, INFINITY, Bound::Open);
}

}  // namespace elaston::detail
