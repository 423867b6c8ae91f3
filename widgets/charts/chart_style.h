// Shared look of every chart of the workbench: palette, fonts, pens, tick choice and number formats.
// Used by FigureChart (and through it by the figure renderer and the live widgets) and by FitTable.
#pragma once

#include <QColor>
#include <QFont>
#include <QString>
#include <Qt>
#include <string>

namespace elaston::charts {

/// Okabe & Ito's colour-blind-safe palette, ordered for a white background (blue, vermillion, bluish
/// green, reddish purple, orange, sky blue, black, yellow); index wraps around.
QColor paletteColor(int index);
/// "#rrggbb" (or any name QColor accepts); throws std::invalid_argument for a string it does not accept.
QColor parseColor(const std::string& text);

/// Sizes in pixels for a figure; scale 1 is an 800 x 600 figure (ticks 15 px, axis titles 17 px).
struct ChartMetrics {
  double scale = 1.0;
  int tickFontPx() const;
  int axisTitleFontPx() const;
  int titleFontPx() const;
  int legendFontPx() const;
  double markerSize() const;     ///< scatter marker diameter
  double lineWidth() const;      ///< fitted laws
  double errorBarWidth() const;  ///< error-bar stroke
  double errorBarCap() const;    ///< half width of an error bar's cap
  double frameWidth() const;     ///< plot frame and axis lines
};
/// The scale that makes fonts readable at a given figure size: s = min(width / 800, height / 600) from
/// 800 x 600 up, sqrt(s) below (small figures keep readable text), clamped to [0.6, 4].
double metricsScaleFor(int width, int height);
/// A sans-serif font (the application's family) of the given pixel size. Pixel sizes, not points, so a
/// figure looks the same on a screen, in a PNG and in an SVG of any resolution.
QFont chartFont(int pixelSize, bool bold = false);

/// Plain text to the rich text QtCharts shows (titles, axis titles and legend entries are HTML there):
/// escapes <, > and &, and turns a small TeX-like markup into HTML: x^{2} and x_{i} (braces required)
/// become a superscript and a subscript. "E/<E>" therefore shows as written.
QString toChartRichText(const std::string& text);
QString toChartRichText(const QString& text);

/// A "nice" step (1, 2 or 5 times a power of ten) that splits `span` into about `target` intervals.
double niceStep(double span, int target);
/// printf format for the tick labels of a linear axis over [lo, hi] with major step `step`:
/// fixed decimals just fine enough for the step, scientific for magnitudes >= 1e6 or < 1e-3.
QString linearLabelFormat(double lo, double hi, double step);
/// printf format for the decade labels of a log axis over [lo, hi]: "%g" (0.0001, 0.01, 1, 100) when every
/// decade is within [1e-4, 1e5], otherwise "%.0e" (1e-05, 1e+06) so the labels of one axis agree.
QString logLabelFormat(double lo, double hi);

/// "5.13 ± 0.12": the error to two significant digits and the value to the same decimal place; a common
/// power of ten for very large or small numbers ("(5.13 ± 0.12)×10⁻⁴"). An error that is not finite or
/// not > 0 gives the value alone to four significant digits, an error below 1e-6 of the value the value
/// to seven. NaN gives "—", infinities "∞" / "-∞".
QString formatValueError(double value, double error);
/// The value to `digits` significant digits (scientific below 1e-3 or from 1e5 on); NaN gives "—".
QString formatNumber(double value, int digits = 4);

}  // namespace elaston::charts
