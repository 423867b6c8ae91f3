#include "elaston/text/numbers.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace elaston::text {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string nonFinite(double x) {
  if (std::isnan(x)) return std::signbit(x) ? "-nan" : "nan";
  return x > 0 ? "inf" : "-inf";
}

[[noreturn]] void misuse(std::string_view fmt, const std::string& why) {
  throw std::invalid_argument("text::format(\"" + std::string(fmt) + "\"): " + why);
}

// `s` with `piece` put in at `at` (built by appending: GCC 12's -Wrestrict misreads string::insert).
std::string spliced(const std::string& s, std::size_t at, std::string_view piece) {
  std::string out;
  out.reserve(s.size() + piece.size());
  out.append(s, 0, at);
  out.append(piece);
  out.append(s, at, std::string::npos);
  return out;
}

std::string conversion(char c) {
  std::string out = "%";
  out.push_back(c);
  return out;
}

struct Spec {
  bool left = false, plus = false, space = false, zero = false, alt = false;
  int width = -1;
  int precision = -1;
  char conv = 0;
};

// Pads `body` (a number's text with its sign first, if any) to the spec's width.
std::string pad(std::string body, const Spec& sp, bool numeric) {
  if (sp.width < 0 || static_cast<int>(body.size()) >= sp.width) return body;
  const std::size_t fill = static_cast<std::size_t>(sp.width) - body.size();
  if (sp.left) return body + std::string(fill, ' ');
  if (sp.zero && numeric) {
    std::size_t at = (!body.empty() && (body[0] == '-' || body[0] == '+' || body[0] == ' ')) ? 1 : 0;
    if (body.size() >= at + 2 && body[at] == '0' && (body[at + 1] == 'x' || body[at + 1] == 'X')) at += 2;
    std::string out(body, 0, at);
    out.append(fill, '0');
    out.append(body, at, std::string::npos);
    return out;
  }
  return std::string(fill, ' ') + body;
}

std::string formatDouble(double x, const Spec& sp, std::string_view fmt) {
  std::string digits;
  if (!std::isfinite(x)) {
    digits = nonFinite(x);
  } else {
    char buf[400];
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(sp.conv)));
    std::chars_format f = std::chars_format::general;
    int precision = sp.precision < 0 ? 6 : sp.precision;
    if (lower == 'f') f = std::chars_format::fixed;
    if (lower == 'e') f = std::chars_format::scientific;
    if (lower == 'a') f = std::chars_format::hex;
    std::to_chars_result r{};
    if (lower == 'a' && sp.precision < 0)
      r = std::to_chars(buf, buf + sizeof buf, x, f);
    else
      r = std::to_chars(buf, buf + sizeof buf, x, f, precision);
    if (r.ec != std::errc()) misuse(fmt, "a number does not fit 400 characters");
    digits.assign(buf, r.ptr);
    if (lower == 'a') digits = spliced(digits, digits[0] == '-' ? 1 : 0, "0x");
    if (sp.alt && lower == 'g' && digits.find('.') == std::string::npos) {
      // %#g keeps the decimal point (and trailing zeros, not reproduced here: unused in the project).
      const auto e = digits.find_first_of("eE");
      digits = spliced(digits, e == std::string::npos ? digits.size() : e, ".");
    }
  }
  if (std::isupper(static_cast<unsigned char>(sp.conv)))
    for (char& c : digits) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (digits[0] != '-') {
    if (sp.plus)
      digits = spliced(digits, 0, "+");
    else if (sp.space)
      digits = spliced(digits, 0, " ");
  }
  return pad(std::move(digits), sp, std::isfinite(x));
}

}  // namespace

std::string shortest(double x) {
  if (!std::isfinite(x)) return nonFinite(x);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string exact(double x) {
  if (!std::isfinite(x)) return nonFinite(x);
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  return std::string(buf, r.ptr);
}

namespace detail {

std::string formatArgs(std::string_view fmt, const FormatArg* args, std::size_t count) {
  std::string out;
  out.reserve(fmt.size() + 16 * count);
  std::size_t next = 0;
  auto take = [&]() -> const FormatArg& {
    if (next >= count) misuse(fmt, "more conversions than arguments");
    return args[next++];
  };
  auto takeInt = [&]() -> int {
    const FormatArg& a = take();
    if (a.kind == FormatArg::Kind::Signed) return static_cast<int>(a.i);
    if (a.kind == FormatArg::Kind::Unsigned) return static_cast<int>(a.u);
    misuse(fmt, "'*' needs an integer argument");
  };
  for (std::size_t i = 0; i < fmt.size(); ++i) {
    const char c = fmt[i];
    if (c != '%') {
      out += c;
      continue;
    }
    if (++i >= fmt.size()) misuse(fmt, "a lone '%' at the end");
    if (fmt[i] == '%') {
      out += '%';
      continue;
    }
    Spec sp;
    for (; i < fmt.size(); ++i) {
      const char f = fmt[i];
      if (f == '-')
        sp.left = true;
      else if (f == '+')
        sp.plus = true;
      else if (f == ' ')
        sp.space = true;
      else if (f == '0')
        sp.zero = true;
      else if (f == '#')
        sp.alt = true;
      else if (f == '\'')
        misuse(fmt, "the grouping flag ' is not allowed (files use no digit grouping)");
      else
        break;
    }
    if (i < fmt.size() && fmt[i] == '*') {
      sp.width = takeInt();
      if (sp.width < 0) sp.left = true, sp.width = -sp.width;
      ++i;
    } else {
      for (; i < fmt.size() && std::isdigit(static_cast<unsigned char>(fmt[i])); ++i)
        sp.width = (sp.width < 0 ? 0 : sp.width * 10) + (fmt[i] - '0');
    }
    if (i < fmt.size() && fmt[i] == '.') {
      ++i;
      sp.precision = 0;
      if (i < fmt.size() && fmt[i] == '*') {
        sp.precision = takeInt();
        ++i;
      } else {
        for (; i < fmt.size() && std::isdigit(static_cast<unsigned char>(fmt[i])); ++i)
          sp.precision = sp.precision * 10 + (fmt[i] - '0');
      }
    }
    while (i < fmt.size() && std::string_view("hlLqjzt").find(fmt[i]) != std::string_view::npos) ++i;
    if (i >= fmt.size()) misuse(fmt, "a conversion without its letter");
    sp.conv = fmt[i];
    const FormatArg& a = take();
    switch (sp.conv) {
      case 'f':
      case 'F':
      case 'e':
      case 'E':
      case 'g':
      case 'G':
      case 'a':
      case 'A': {
        if (a.kind != FormatArg::Kind::Double)
          misuse(fmt, conversion(sp.conv) + " needs a floating-point argument");
        out += formatDouble(a.d, sp, fmt);
        break;
      }
      case 'd':
      case 'i':
      case 'u':
      case 'o':
      case 'x':
      case 'X': {
        if (a.kind != FormatArg::Kind::Signed && a.kind != FormatArg::Kind::Unsigned)
          misuse(fmt, conversion(sp.conv) + " needs an integer argument");
        // Integers have no locale-dependent characters without the ' flag; snprintf formats them.
        std::string spec = "%";
        if (sp.left) spec += '-';
        if (sp.plus) spec += '+';
        if (sp.space) spec += ' ';
        if (sp.zero) spec += '0';
        if (sp.alt) spec += '#';
        if (sp.width >= 0) spec += std::to_string(sp.width);
        if (sp.precision >= 0) {
          spec += '.';
          spec += std::to_string(sp.precision);
        }
        char buf[96];
        const bool sgn = sp.conv == 'd' || sp.conv == 'i';
        spec += "ll";
        spec += sp.conv;
        int n = 0;
        if (sgn)
          n = std::snprintf(buf, sizeof buf, spec.c_str(),
                            a.kind == FormatArg::Kind::Signed ? a.i : static_cast<long long>(a.u));
        else
          n = std::snprintf(buf, sizeof buf, spec.c_str(),
                            a.kind == FormatArg::Kind::Unsigned ? a.u : static_cast<unsigned long long>(a.i));
        if (n < 0 || n >= static_cast<int>(sizeof buf))
          misuse(fmt, "an integer field wider than 95 characters");
        out.append(buf, static_cast<std::size_t>(n));
        break;
      }
      case 'c': {
        if (a.kind != FormatArg::Kind::Char) misuse(fmt, "%c needs a char argument");
        out += pad(std::string(1, a.c), sp, false);
        break;
      }
      case 's': {
        if (a.kind != FormatArg::Kind::String) misuse(fmt, "%s needs a string argument");
        std::string s(a.s);
        if (sp.precision >= 0 && static_cast<std::size_t>(sp.precision) < s.size())
          s.resize(static_cast<std::size_t>(sp.precision));
        out += pad(std::move(s), sp, false);
        break;
      }
      default:
        misuse(fmt, "the conversion " + conversion(sp.conv) + " is not supported");
    }
  }
  if (next != count) misuse(fmt, "more arguments than conversions");
  return out;
}

}  // namespace detail

std::optional<double> parseDouble(std::string_view s) {
  s = trim(s);
  bool negative = false;
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
    negative = s.front() == '-';
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return std::nullopt;  // "+-1"
  }
  if (s.empty()) return std::nullopt;
  // from_chars takes no "0x" prefix in general format: "0x10" stops at 'x' and is refused below.
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return negative ? -v : v;
}

std::optional<std::int64_t> parseInt64(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parseUInt64(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '-' || s.front() == '+') return std::nullopt;
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace elaston::text
