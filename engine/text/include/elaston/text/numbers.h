// Numbers as text, in the C conventions whatever the locale: a decimal point, no digit grouping, "nan",
// "inf" and "-inf" for the non-finite values. Every number the project writes to a file or reads from one
// (or from the command line) goes through these functions, so a desktop whose LC_NUMERIC uses a decimal
// comma (de_DE, fr_FR, ...) writes and reads the same bytes as the C locale.
//
// Formatting is std::to_chars (specified "as if by printf in the C locale"); parsing is std::from_chars.
// Nothing here reads or changes the process's locale.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace elaston::text {

/// The shortest text that reads back as the same double ("0.1", "1e-05", "nan", "inf", "-inf").
std::string shortest(double x);
/// printf's %.17g in the C locale (17 significant digits: reads back exactly).
std::string exact(double x);

/// One argument of format(): an integer, a double, a character or a string.
struct FormatArg {
  enum class Kind { Signed, Unsigned, Double, Char, String };
  Kind kind = Kind::Signed;
  long long i = 0;
  unsigned long long u = 0;
  double d = 0;
  char c = 0;
  std::string_view s;
};

namespace detail {
template <class T>
FormatArg toArg(const T& v) {
  using U = std::remove_cvref_t<T>;
  FormatArg a{};
  if constexpr (std::is_same_v<U, char>) {
    a.kind = FormatArg::Kind::Char;
    a.c = v;
  } else if constexpr (std::is_same_v<U, bool>) {
    a.kind = FormatArg::Kind::Signed;
    a.i = v ? 1 : 0;
  } else if constexpr (std::is_integral_v<U> && std::is_signed_v<U>) {
    a.kind = FormatArg::Kind::Signed;
    a.i = static_cast<long long>(v);
  } else if constexpr (std::is_integral_v<U>) {
    a.kind = FormatArg::Kind::Unsigned;
    a.u = static_cast<unsigned long long>(v);
  } else if constexpr (std::is_floating_point_v<U>) {
    a.kind = FormatArg::Kind::Double;
    a.d = static_cast<double>(v);
  } else if constexpr (std::is_enum_v<U>) {
    a.kind = FormatArg::Kind::Signed;
    a.i = static_cast<long long>(v);
  } else {
    a.kind = FormatArg::Kind::String;
    a.s = std::string_view(v);
  }
  return a;
}
std::string formatArgs(std::string_view fmt, const FormatArg* args, std::size_t count);
}  // namespace detail

/// printf-style formatting in the C locale: flags "-+ 0#", a width and a precision (digits or '*'),
/// the length modifiers h l ll z j t L (ignored: the argument's own type is used), and the conversions
/// d i u o x X c s f F e E g G a A %. Doubles go through std::to_chars. A conversion that does not fit
/// its argument, a missing argument or the grouping flag "'" throws std::invalid_argument (a programming
/// error, caught by the tests that run the format).
template <class... A>
std::string format(std::string_view fmt, const A&... args) {
  if constexpr (sizeof...(A) == 0) {
    return detail::formatArgs(fmt, nullptr, 0);
  } else {
    const FormatArg a[] = {detail::toArg(args)...};
    return detail::formatArgs(fmt, a, sizeof...(A));
  }
}

/// Parses a whole string as a double in the C conventions: optional spaces around it, an optional sign
/// ('+' or '-'), then decimal digits with an optional '.' and exponent, or "inf", "infinity", "nan"
/// (any case). Returns nothing for anything else: "1,5", "1.5x", "", "0x10", a value out of the
/// double's range ("1e999").
std::optional<double> parseDouble(std::string_view s);
/// Parses a whole string as a signed 64-bit integer (optional spaces and sign, decimal digits only).
std::optional<std::int64_t> parseInt64(std::string_view s);
/// Parses a whole string as an unsigned 64-bit integer (optional spaces and '+', decimal digits only).
std::optional<std::uint64_t> parseUInt64(std::string_view s);

}  // namespace elaston::text
