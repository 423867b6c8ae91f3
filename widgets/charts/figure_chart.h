// FigureChart: a QChart that draws an elaston::pipeline::FigureSpec (figure_spec.h) the way a physics
// paper would: framed plot area, light grid, readable pixel-size fonts, Okabe-Ito colours, points as
// markers with vertical error bars, fitted laws as lines, log axes with decade labels, the legend inside
// the plot in the corner with the fewest points. The figure renderer and the live widgets (HistogramChart,
// SweepChart) all draw through this class, so an exported figure looks like the widget.
//
// Data model: the chart keeps the raw data of every series (figureSpec() returns it unchanged) and draws a
// filtered copy: points that are not finite, or <= 0 on a log axis, are left out (QLogValueAxis would drop
// the whole series otherwise). Updates go through QXYSeries::replace() (or append()), never clear+append,
// so a live update costs one pass over the points. Ranges not fixed in the spec are fitted to the data of
// the Points series (with their error bars) when there are any, otherwise to the Line series: a fitted law
// that diverges at 0 or falls to 1e-30 in its tail does not decide the axes; it is clipped to them.
//
// GUI thread only, like every QObject in a scene.
#pragma once

#include <QChart>
#include <QPointF>
#include <QRectF>
#include <QXYSeries>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "charts/chart_style.h"
#include "pipeline/figure_spec.h"

namespace elaston::charts {

class ErrorBarItem;
class FrameItem;

/// Where the legend goes. Inside: in the corner of the plot area that covers the fewest points (ties:
/// top right, top left, bottom right, bottom left). Top / Right: outside the plot area.
enum class LegendPlacement { Inside, Top, Right, Hidden };

class FigureChart : public QChart {
  Q_OBJECT

 public:
  explicit FigureChart(QGraphicsItem* parent = nullptr);
  ~FigureChart() override;

  /// Replaces labels, scales, ranges and series by the spec's (the size fields are not used here: see
  /// setMetricsScale). Throws std::invalid_argument for a malformed spec (x, y or yError sizes that
  /// differ, a colour that is not a colour); the chart is then left as it was.
  void setSpec(const pipeline::FigureSpec& spec);
  /// The current raw data, labels, scales and ranges (width and height as last set through setSpec).
  const pipeline::FigureSpec& figureSpec() const { return spec_; }

  void setLabels(const std::string& title, const std::string& xLabel, const std::string& yLabel);
  /// Swaps the axes (QValueAxis / QLogValueAxis) keeping every series' data; refilters and refits.
  void setScales(pipeline::AxisScale x, pipeline::AxisScale y);
  pipeline::AxisScale xScale() const { return spec_.xScale; }
  pipeline::AxisScale yScale() const { return spec_.yScale; }
  /// Fixed ranges (nullopt: fitted to the data). A bound <= 0 on a log axis is ignored (fitted).
  void setRanges(std::optional<double> xMin, std::optional<double> xMax, std::optional<double> yMin,
                 std::optional<double> yMax);

  /// Appends a series (style, colour and name from `series`); returns its index. Throws
  /// std::invalid_argument like setSpec.
  int addFigureSeries(const pipeline::FigureSeries& series);
  /// New data for series `index` (its style, name and colour stay): one QXYSeries::replace().
  /// yError empty or the size of y. Throws std::invalid_argument for sizes that differ, std::out_of_range
  /// for a bad index.
  void setSeriesData(int index, std::vector<double> x, std::vector<double> y,
                     std::vector<double> yError = {});
  /// One more point for series `index` (QXYSeries::append; the ranges are refitted). yError NaN: none.
  void appendPoint(int index, double x, double y, double yError = std::numeric_limits<double>::quiet_NaN());
  void setSeriesName(int index, const std::string& name);
  void removeFigureSeries(int index);
  void clearFigureSeries();
  int figureSeriesCount() const { return static_cast<int>(entries_.size()); }
  /// Index of the first series with this name, or -1.
  int findFigureSeries(const std::string& name) const;

  /// The QtCharts series drawing series `index` (a QScatterSeries for Points, a QLineSeries for Line).
  QXYSeries* xySeries(int index) const;
  /// The colour series `index` is drawn in.
  QColor seriesColor(int index) const;
  /// Error bars drawn for series `index` (points kept and with a finite error > 0).
  int errorBarCount(int index) const;
  /// The axes shown (a QValueAxis or a QLogValueAxis each).
  QAbstractAxis* xAxis() const { return xAxis_; }
  QAbstractAxis* yAxis() const { return yAxis_; }

  /// Fonts, markers and pens in pixels times this factor (1: an 800 x 600 figure; metricsScaleFor()).
  void setMetricsScale(double scale);
  const ChartMetrics& metrics() const { return metrics_; }
  void setLegendPlacement(LegendPlacement placement);
  LegendPlacement legendPlacement() const { return legendPlacement_; }

  /// Places the legend again (Inside) after the plot area or the data changed; also called by the chart
  /// itself on every change. Public so a renderer can call it after a synchronous layout.
  void updateLegendPlacement();

  /// Typesets the tick labels QtCharts printed in exponent form (see linearLabelFormat and logLabelFormat):
  /// "1e-05" on a log axis as 10⁻⁵, "2.5e+06" as 2.5×10⁶, with a real superscript, in place and keeping
  /// their alignment. QtCharts writes its labels afresh at every layout, so call this after the last layout,
  /// right before painting (the renderer does); live charts keep the printf labels. Returns the number of
  /// labels typeset.
  int typesetExponentLabels();

 private:
  struct Bar {
    double x, lo, hi;
  };
  /// Drawing state of spec_.series[i] (same index).
  struct Entry {
    QXYSeries* series = nullptr;
    QColor color;
    int styleSlot = 0;      ///< marker shape (Points) or dash pattern (Line), counted per style
    std::vector<Bar> bars;  ///< error bars of the kept points
    int kept = 0;           ///< points drawn
  };

  void validate(const pipeline::FigureSeries& s) const;
  Entry makeEntry(const pipeline::FigureSeries& s, int index);
  void styleSeries(int index);
  void assignStyleSlots();
  void createAxes();
  void switchAxes();
  void styleAxes();
  bool keep(double x, double y) const;
  QList<QPointF> filtered(int index);
  void refreshSeries(int index);
  void refreshAllSeries();
  void updateRanges();
  void restyle();
  friend class ErrorBarItem;
  friend class FrameItem;

  pipeline::FigureSpec spec_;  ///< the raw data, labels, scales, ranges; entries_[i] draws spec_.series[i]
  std::vector<Entry> entries_;
  std::array<QAbstractAxis*, 2> xAxes_{}, yAxes_{};  ///< [0] QValueAxis, [1] QLogValueAxis
  QAbstractAxis* xAxis_ = nullptr;                   ///< the one shown
  QAbstractAxis* yAxis_ = nullptr;
  ErrorBarItem* errorBars_ = nullptr;
  FrameItem* frame_ = nullptr;
  ChartMetrics metrics_;
  LegendPlacement legendPlacement_ = LegendPlacement::Inside;
  bool placingLegend_ = false;
};

}  // namespace elaston::charts
