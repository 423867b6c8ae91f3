// Number formats, rich text, ticks and palette of chart_style.h.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "charts/chart_style.h"
#include "charts_test_util.h"

using namespace elaston::charts;

TEST(ChartStyle, ValueWithErrorToTwoSignificantDigits) {
  EXPECT_EQ(formatValueError(5.1298, 0.1234), "5.13 ± 0.12");
  EXPECT_EQ(formatValueError(-0.02134, 0.00421), "-0.0213 ± 0.0042");
  EXPECT_EQ(formatValueError(1234.5, 156.0), "1230 ± 160");
  EXPECT_EQ(formatValueError(12.0, 3.3), "12.0 ± 3.3");
  EXPECT_EQ(formatValueError(123456.0, 1234.0), "(1.235 ± 0.012)×10⁵");  // one power of ten for both
  EXPECT_EQ(formatValueError(2.5e-5, 1.1e-6), "(2.50 ± 0.11)×10⁻⁵");
  EXPECT_EQ(formatValueError(0.75, NAN), "0.7500");
  EXPECT_EQ(formatValueError(0.75, 0.0), "0.7500");
  EXPECT_EQ(formatValueError(0.77, 1.1e-16), "0.7700000");  // an exact fit
  EXPECT_EQ(formatValueError(NAN, 0.1), "—");
  EXPECT_EQ(formatValueError(-INFINITY, NAN), "-∞");
}

TEST(ChartStyle, Numbers) {
  EXPECT_EQ(formatNumber(3.14159, 3), "3.14");
  EXPECT_EQ(formatNumber(0.0), "0");
  EXPECT_EQ(formatNumber(2.5e-5, 2), "2.5×10⁻⁵");
  EXPECT_EQ(formatNumber(123456.0, 3), "1.23×10⁵");
  EXPECT_EQ(formatNumber(NAN), "—");
}

TEST(ChartStyle, RichTextEscapesAndKnowsSuperscriptsAndSubscripts) {
  EXPECT_EQ(toChartRichText(std::string("E/<E>")), "E/&lt;E&gt;");
  EXPECT_EQ(toChartRichText(std::string("p R/K_{n} = 10^{-4}")), "p R/K<sub>n</sub> = 10<sup>-4</sup>");
  EXPECT_EQ(toChartRichText(std::string("a & b")), "a &amp; b");
  EXPECT_EQ(toChartRichText(std::string("x^2 and y_{")), "x^2 and y_{");  // no group: literal
  EXPECT_EQ(toChartRichText(std::string("e^{-x^{2}}")), "e<sup>-x<sup>2</sup></sup>");
}

TEST(ChartStyle, TicksAndLabelFormats) {
  EXPECT_DOUBLE_EQ(niceStep(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(7.3, 6), 1.0);
  EXPECT_DOUBLE_EQ(niceStep(0.0042, 5), 0.001);
  EXPECT_DOUBLE_EQ(niceStep(350.0, 6), 50.0);
  EXPECT_EQ(linearLabelFormat(0.0, 1.0, 0.2), "%.1f");
  EXPECT_EQ(linearLabelFormat(0.0, 500.0, 100.0), "%.0f");
  EXPECT_EQ(linearLabelFormat(0.0, 0.05, 0.01), "%.2f");
  EXPECT_EQ(linearLabelFormat(0.0, 5e-6, 1e-6), "%.0e");
  // An energy axis at p = 1, Kn = 1e4 (E up to ~8e-4): plain decimals, not 0e+00, 2e-04, ...
  EXPECT_EQ(linearLabelFormat(0.0, 8e-4, 2e-4), "%.4f");
  EXPECT_EQ(linearLabelFormat(0.0, 5e-5, 1e-5), "%.0e");
  EXPECT_EQ(linearLabelFormat(0.0, 2.5e6, 5e5), "%.1e");
  EXPECT_EQ(logLabelFormat(1e-3, 1e2), "%g");
  EXPECT_EQ(logLabelFormat(1e-4, 1e5), "%g");
  EXPECT_EQ(logLabelFormat(1e-6, 1.0), "%.0e");
  // The decades shown decide, not the range's ends: 5e-5 .. 1 shows 1e-4 ... 1, all with plain digits.
  EXPECT_EQ(logLabelFormat(5e-5, 1.0), "%g");
  EXPECT_EQ(logLabelFormat(0.05, 3e5), "%g");
  EXPECT_EQ(logLabelFormat(5e-6, 1.0), "%.0e");
  EXPECT_EQ(logLabelFormat(0.05, 1.2e6), "%.0e");
}

TEST(ChartStyle, PaletteIsDistinctAndColoursParse) {
  std::set<QRgb> colours;
  for (int i = 0; i < 8; ++i) colours.insert(paletteColor(i).rgb());
  EXPECT_EQ(colours.size(), 8u);
  EXPECT_EQ(paletteColor(0), paletteColor(8));
  EXPECT_EQ(paletteColor(0), QColor(0x00, 0x72, 0xB2));  // Okabe-Ito blue first
  EXPECT_EQ(parseColor("#ff00ff"), QColor(255, 0, 255));
  EXPECT_THROW(parseColor("not-a-colour"), std::invalid_argument);
}

TEST(ChartStyle, MetricsScaleKeepsSmallFiguresReadable) {
  EXPECT_DOUBLE_EQ(metricsScaleFor(800, 600), 1.0);
  EXPECT_DOUBLE_EQ(metricsScaleFor(1600, 1200), 2.0);
  EXPECT_NEAR(metricsScaleFor(400, 300), std::sqrt(0.5), 1e-12);
  ChartMetrics m;
  m.scale = metricsScaleFor(400, 300);
  EXPECT_GE(m.tickFontPx(), 10);
}
