#include "charts/chart_style.h"

#include <QApplication>
#include <QFontInfo>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace elaston::charts {

QColor paletteColor(int index) {
  // Okabe, M. & Ito, K. (2008), "Color Universal Design"; yellow last (weak on white).
  static constexpr std::array<QRgb, 8> kPalette = {0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7,
                                                   0xE69F00, 0x56B4E9, 0x000000, 0xF0E442};
  const auto n = static_cast<int>(kPalette.size());
  const int i = ((index % n) + n) % n;
  return QColor(kPalette[static_cast<std::size_t>(i)]);
}

QColor parseColor(const std::string& text) {
  const QColor c = QColor::fromString(QString::fromStdString(text));
  if (!c.isValid()) throw std::invalid_argument("not a colour: \"" + text + "\" (expected #rrggbb)");
  return c;
}

int ChartMetrics::tickFontPx() const {
  return std::max(8, static_cast<int>(std::lround(15.0 * scale)));
}
int ChartMetrics::axisTitleFontPx() const {
  return std::max(9, static_cast<int>(std::lround(17.0 * scale)));
}
int ChartMetrics::titleFontPx() const {
  return std::max(10, static_cast<int>(std::lround(19.0 * scale)));
}
int ChartMetrics::legendFontPx() const {
  return std::max(8, static_cast<int>(std::lround(15.0 * scale)));
}
double ChartMetrics::markerSize() const {
  return std::max(5.0, 9.0 * scale);
}
double ChartMetrics::lineWidth() const {
  return std::max(1.2, 2.2 * scale);
}
double ChartMetrics::errorBarWidth() const {
  return std::max(1.0, 1.3 * scale);
}
double ChartMetrics::errorBarCap() const {
  return std::max(2.0, 3.5 * scale);
}
double ChartMetrics::frameWidth() const {
  return std::max(1.0, 1.2 * scale);
}

double metricsScaleFor(int width, int height) {
  // Proportional from 800 x 600 up (the same figure printed finer); below it text shrinks more slowly
  // than the figure (a small PNG is seen at 1:1 on a screen and must stay readable).
  const double s = std::min(width / 800.0, height / 600.0);
  return std::clamp(s >= 1.0 ? s : std::sqrt(s), 0.6, 4.0);
}

QFont chartFont(int pixelSize, bool bold) {
  // The family the application's font resolves to ("DejaVu Sans" rather than the alias "Sans Serif"),
  // so an SVG names a real font.
  QFont f(QFontInfo(QApplication::font()).family());
  f.setPixelSize(std::max(1, pixelSize));
  f.setBold(bold);
  f.setStyleHint(QFont::SansSerif);
  return f;
}

namespace {

// Converts text[pos, end) and advances pos; stops at an unmatched '}' when nested.
QString richTextPart(const QString& text, qsizetype& pos, bool nested) {
  QString out;
  while (pos < text.size()) {
    const QChar c = text[pos];
    if (nested && c == u'}') {
      ++pos;
      return out;
    }
    if ((c == u'^' || c == u'_') && pos + 1 < text.size() && text[pos + 1] == u'{') {
      // Only a closed group is markup; otherwise the characters are literal.
      qsizetype depth = 0, close = -1;
      for (qsizetype j = pos + 1; j < text.size(); ++j) {
        if (text[j] == u'{') ++depth;
        if (text[j] == u'}' && --depth == 0) {
          close = j;
          break;
        }
      }
      if (close > 0) {
        const QString tag = c == u'^' ? QStringLiteral("sup") : QStringLiteral("sub");
        pos += 2;
        out += u'<' + tag + u'>' + richTextPart(text, pos, true) + QStringLiteral("</") + tag + u'>';
        continue;
      }
    }
    if (c == u'\n') {
      out += QStringLiteral("<br>");
    } else {
      out += QString(c).toHtmlEscaped();
    }
    ++pos;
  }
  return out;
}

QString superscriptInteger(int n) {
  static const QString kDigits = QStringLiteral("⁰¹²³⁴⁵⁶⁷⁸⁹");
  QString s = QString::number(std::abs(n));
  QString out = n < 0 ? QStringLiteral("⁻") : QString();
  for (const QChar c : s) out += kDigits[c.digitValue()];
  return out;
}

}  // namespace

QString toChartRichText(const QString& text) {
  qsizetype pos = 0;
  return richTextPart(text, pos, false);
}
QString toChartRichText(const std::string& text) {
  return toChartRichText(QString::fromStdString(text));
}

double niceStep(double span, int target) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return nice * p;
}

QString linearLabelFormat(double lo, double hi, double step) {
  const double maxAbs = std::max(std::abs(lo), std::abs(hi));
  if (!(step > 0.0) || !std::isfinite(maxAbs)) return QStringLiteral("%g");
  // Plain decimals down to 1e-4 ("0.0002" reads better than "2e-04", and "0e+00" for the origin worse);
  // exponents below that and from 1e6.
  if (maxAbs >= 1e6 || (maxAbs > 0.0 && maxAbs < 1e-4)) {
    const int digits =
        std::max(0, static_cast<int>(std::floor(std::log10(maxAbs)) - std::floor(std::log10(step) + 1e-9)));
    return QStringLiteral("%.%1e").arg(std::min(digits, 6));
  }
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return QStringLiteral("%.%1f").arg(std::min(decimals, 9));
}

QString logLabelFormat(double lo, double hi) {
  // The labels are the decades inside [lo, hi]: plain digits ("0.0001" ... "10000") when every one of
  // them has them, else exponents for all ("1e-05"; a mixed axis reads badly). Judged on the range's
  // bounds, an axis from 5e-5 to 1 wrote "1e+00" ... "1e-04" for ticks that all have plain forms.
  if (!(lo > 0.0) || !(hi >= lo) || !std::isfinite(hi)) return QStringLiteral("%g");
  const double first = std::pow(10.0, std::ceil(std::log10(lo) - 1e-9));
  const double last = std::pow(10.0, std::floor(std::log10(hi) + 1e-9));
  return (first >= 0.999e-4 && last <= 1.001e5) ? QStringLiteral("%g") : QStringLiteral("%.0e");
}

QString formatNumber(double value, int digits) {
  if (std::isnan(value)) return QStringLiteral("—");
  if (std::isinf(value)) return value > 0 ? QStringLiteral("∞") : QStringLiteral("-∞");
  if (value == 0.0) return QStringLiteral("0");
  digits = std::clamp(digits, 1, 15);
  const int e = static_cast<int>(std::floor(std::log10(std::abs(value))));
  if (e >= 5 || e < -3) {
    const double m = value / std::pow(10.0, e);
    return QString::number(m, 'f', digits - 1) + QStringLiteral("×10") + superscriptInteger(e);
  }
  return QString::number(value, 'f', std::max(0, digits - 1 - e));
}

QString formatValueError(double value, double error) {
  if (std::isnan(value) || std::isinf(value) || !std::isfinite(error) || !(error > 0.0)) {
    return formatNumber(value, 4);
  }
  if (error < 1e-6 * std::abs(value)) return formatNumber(value, 7);  // exact to the digits shown
  const int errExp = static_cast<int>(std::floor(std::log10(error)));
  const double magnitude = std::max(std::abs(value), error);
  const int magExp = static_cast<int>(std::floor(std::log10(magnitude)));
  if (magExp >= 5 || magExp < -3) {
    const double scale = std::pow(10.0, magExp);
    const int decimals = std::clamp(magExp - (errExp - 1), 0, 12);
    return QStringLiteral("(%1 ± %2)×10%3")
        .arg(value / scale, 0, 'f', decimals)
        .arg(error / scale, 0, 'f', decimals)
        .arg(superscriptInteger(magExp));
  }
  const int lastDigit = errExp - 1;  // two significant digits of the error
  if (lastDigit >= 0) {
    const double unit = std::pow(10.0, lastDigit);
    return QStringLiteral("%1 ± %2")
        .arg(std::round(value / unit) * unit, 0, 'f', 0)
        .arg(std::round(error / unit) * unit, 0, 'f', 0);
  }
  return QStringLiteral("%1 ± %2").arg(value, 0, 'f', -lastDigit).arg(error, 0, 'f', -lastDigit);
}

}  // namespace elaston::charts
