// HistogramChart: the live view of one histogram (energies or forces) with its fitted laws.
#pragma once

#include <QWidget>
#include <limits>
#include <string>
#include <vector>

#include "charts/figure_chart.h"
#include "charts/fit_curves.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/model_comparison.h"
#include "pipeline/figure_spec.h"

class QButtonGroup;
class QChartView;
class QToolButton;

namespace elaston::charts {

/// Axis modes of a histogram: P against x on linear axes, on a log P axis, on log-log axes.
enum class AxisMode { Linear, LinLog, LogLog };
const char* toString(AxisMode mode);  ///< "linear", "lin-log", "log-log"

/// One histogram as points with Poisson error bars (series 0, always present) and any number of named
/// curves drawn as lines (the fitted Bose-Einstein and Maxwell-Boltzmann laws first, by convention under
/// the names kBoseEinsteinCurve and kMaxwellBoltzmannCurve), with a linear / lin-log / log-log switch
/// above the chart. Every update is a QXYSeries::replace() of the series concerned; switching the mode
/// swaps the axes and keeps every series' data (points <= 0 are hidden on a log axis, not lost).
/// exportFigure() draws the same data through QtChartsFigureRenderer at a figure size of its own.
/// GUI thread only.
class HistogramChart : public QWidget {
  Q_OBJECT

 public:
  static constexpr const char* kBoseEinsteinCurve = "Bose-Einstein";
  static constexpr const char* kMaxwellBoltzmannCurve = "Maxwell-Boltzmann";

  explicit HistogramChart(QWidget* parent = nullptr);
  ~HistogramChart() override;

  void setLabels(const std::string& title, const std::string& xLabel, const std::string& yLabel);

  /// Densities of every bin at the bin centres with their Poisson errors (empty bins are points at 0: on
  /// a log axis they are left out).
  void setHistogram(const stats::Histogram& histogram, const std::string& name = "contacts");
  /// The same from plain arrays (yError empty or the size of y; throws std::invalid_argument otherwise).
  void setHistogramData(std::vector<double> x, std::vector<double> y, std::vector<double> yError,
                        const std::string& name = "contacts");

  /// Adds the curve `name`, or replaces its data if it exists (one replace()). Throws
  /// std::invalid_argument if x and y differ in size.
  void setCurve(const std::string& name, std::vector<double> x, std::vector<double> y);
  /// Removes the curve; false if there is none of that name.
  bool removeCurve(const std::string& name);
  void clearCurves();
  std::vector<std::string> curveNames() const;

  /// The fitted laws of the letter's histogram fits (histogram_fit.h) over the range of the histogram last
  /// given (setHistogram): y = A P(x) with A, beta, mu of each fit, as the curves kBoseEinsteinCurve and
  /// kMaxwellBoltzmannCurve. A fit that is not ok removes its curve. Force fits need kn.
  void setFitCurves(const stats::HistogramFit& boseEinstein, const stats::HistogramFit& maxwellBoltzmann,
                    double kn = std::numeric_limits<double>::quiet_NaN());
  /// The unbinned maximum-likelihood laws of an energy comparison (normalised, A = 1) in the same way.
  void setFitCurves(const stats::ModelComparison& comparison);

  AxisMode axisMode() const { return mode_; }
  void setAxisMode(AxisMode mode);

  FigureChart* chart() const { return chart_; }
  QChartView* chartView() const { return view_; }
  QToolButton* modeButton(AxisMode mode) const;

  /// What the chart shows, as a figure of the given size.
  pipeline::FigureSpec figureSpec(int width = 800, int height = 600) const;
  /// PNG and/or SVG of figureSpec() (QtChartsFigureRenderer::write: atomic, throws std::runtime_error).
  void exportFigure(const std::string& pngPath, const std::string& svgPath, int width = 800,
                    int height = 600) const;

 signals:
  void axisModeChanged(elaston::charts::AxisMode mode);

 private:
  QChartView* view_ = nullptr;
  FigureChart* chart_ = nullptr;
  QButtonGroup* modes_ = nullptr;
  AxisMode mode_ = AxisMode::LinLog;
  CurveRange range_;  ///< of the last histogram: where the fitted laws are drawn
};

}  // namespace elaston::charts
