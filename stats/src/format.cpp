#include "elaston/stats/format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include "elaston/text/numbers.h"

namespace elaston::stats {

std::string figureNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  const double a = std::abs(x);
  // %.3g writes 1000 as "1e+03"; within [1e3, 1e5) plain digits read better.
  if (a >= 1e3 && a < 1e5) return text::format("%.0f", x);
  if (a >= 1e-3 && a < 1e5) return text::format("%.3g", x);
  return text::format("%.2e", x);
}

std::string withError(double value, double error) {
  if (!std::isfinite(value) || !std::isfinite(error) || !(error > 0)) return figureNumber(value);
  const int last = static_cast<int>(std::floor(std::log10(error))) - 1;  // place of the last digit kept
  // The larger of |value| and error sets the notation and the exponent (an error far above the value
  // must not blow up the mantissas).
  const double a = std::max(std::abs(value), error);
  if (last >= -6 && last <= 3 && a >= 1e-3 && a < 1e6) {
    const int decimals = std::max(0, -last);
    return text::format("%.*f \u00b1 %.*f", decimals, value, decimals, error);
  }
  const int k = static_cast<int>(std::floor(std::log10(a)));
  const double scale = std::pow(10.0, k);
  const int decimals = std::max(0, k - last);
  return text::format("(%.*f \u00b1 %.*f)e%+03d", decimals, value / scale, decimals, error / scale, k);
}

const char* displayName(ModelKind model) {
  switch (model) {
    case ModelKind::BoseEinstein:
      return "Bose-Einstein";
    case ModelKind::MaxwellBoltzmann:
      return "Maxwell-Boltzmann";
    case ModelKind::Gamma:
      return "Gamma";
  }
  return "?";
}

const char* displayName(ForceLawKind law) {
  switch (law) {
    case ForceLawKind::BoseEinstein:
      return "Bose-Einstein";
    case ForceLawKind::MaxwellBoltzmann:
      return "Maxwell-Boltzmann";
    case ForceLawKind::Radjai:
      return "Radjai";
    case ForceLawKind::QModel:
      return "q-model";
    case ForceLawKind::Mueth:
      return "Mueth-Jaeger-Nagel";
  }
  return "?";
}

std::string reasonText(const std::string& message) {
  // An identifier (letters, digits, '_', ':' as in a qualified name, starting with a letter) that has a
  // capital or a '_' inside it (a function name, not an English word such as "note"), then ": ".
  const std::size_t colon = message.find(": ");
  if (colon == std::string::npos || colon == 0) return message;
  const std::string head = message.substr(0, colon);
  if (!std::isalpha(static_cast<unsigned char>(head[0]))) return message;
  bool code = false;
  for (std::size_t i = 0; i < head.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(head[i]);
    if (!(std::isalnum(ch) || ch == '_' || ch == ':')) return message;
    if (i > 0 && (std::isupper(ch) || ch == '_' || ch == ':')) code = true;
  }
  return code ? message.substr(colon + 2) : message;
}

}  // namespace elaston::stats
