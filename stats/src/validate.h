#pragma once
// Internal: input validation that throws InvalidInput with a message naming the value and the range.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace elaston::stats::detail {

/// Shortest round-trip text for a double ("nan", "inf" included).
std::string fmt(double v);

[[noreturn]] void fail(std::string_view where, const std::string& what);

/// v must be finite and > 0.
void requirePositive(std::string_view where, std::string_view name, double v);
/// v must be finite and lie in [lo, hi] (inclusive bounds; use +-inf for open ends).
void requireInRange(std::string_view where, std::string_view name, double v, double lo, double hi);
/// v must be finite.
void requireFinite(std::string_view where, std::string_view name, double v);

/// Checks a data array: at least `minCount` values, each finite and > 0, and (if requireSpread) not all
/// equal. Throws InvalidInput naming the first bad index and value.
void requirePositiveSample(std::string_view where, std::string_view name, std::span<const double> data,
                           std::size_t minCount, bool requireSpread = true);

/// Checks a data array: at least `minCount` values, each finite (any sign).
void requireFiniteSample(std::string_view where, std::string_view name, std::span<const double> data,
                         std::size_t minCount);

}  // namespace elaston::stats::detail
