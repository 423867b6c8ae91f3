// SweepChart: the ensemble over pressures, growing as samples finish.
#pragma once

#include <QWidget>
#include <limits>
#include <string>
#include <vector>

#include "charts/figure_chart.h"
#include "elaston/stats/ensemble.h"
#include "elaston/stats/regression.h"
#include "pipeline/figure_spec.h"

class QBoxLayout;
class QChartView;

namespace elaston::charts {

/// One finished sample (or one pooled pressure) of a sweep.
struct SweepPoint {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double work = nan;  ///< W = p (V(p_first) - V(p))
  double beta = nan, betaError = nan;
  double meanEnergy = nan, meanEnergyError = nan;  ///< <E>; error optional
  double pressure = nan;
  int sampleId = -1;
};

/// Two panels, side by side when the widget is at least as wide as tall, else one above the other: beta
/// against W with error bars, and <E> against 1/beta with the least-squares straight line (stats::fitLine,
/// refitted on every append once two distinct 1/beta exist). Points are appended with QXYSeries::append() as
/// samples finish; the line is one replace(). Points whose beta is not finite and > 0 are kept in samples()
/// but not drawn on the second panel. Each panel exports itself through QtChartsFigureRenderer. GUI thread
/// only.
class SweepChart : public QWidget {
  Q_OBJECT

 public:
  enum class Panel { BetaVsWork, EnergyVsInverseBeta };

  explicit SweepChart(QWidget* parent = nullptr);
  ~SweepChart() override;

  void appendSample(const SweepPoint& point);
  /// Replaces everything by these points (one replace() per series).
  void setSamples(std::vector<SweepPoint> points);
  /// One point per pressure from an ensemble analysis (pooled BE ML beta and <E>, the analysis's W), and
  /// the analysis's own line <E> against 1/beta.
  void setEnsemble(const stats::EnsembleAnalysis& analysis);
  void clear();

  const std::vector<SweepPoint>& samples() const { return points_; }
  /// The straight line <E> = intercept + slope / beta drawn on the second panel (ok false: none yet).
  const stats::LinearRegression& line() const { return line_; }

  /// Axis labels (plain text with the ^{} _{} markup of chart_style.h).
  void setLabels(const std::string& workLabel, const std::string& betaLabel, const std::string& energyLabel,
                 const std::string& inverseBetaLabel);

  FigureChart* chart(Panel panel) const;
  QChartView* chartView(Panel panel) const;

  pipeline::FigureSpec figureSpec(Panel panel, int width = 800, int height = 600) const;
  /// PNG and/or SVG of one panel (QtChartsFigureRenderer::write: atomic, throws std::runtime_error).
  void exportFigure(Panel panel, const std::string& pngPath, const std::string& svgPath, int width = 800,
                    int height = 600) const;

  /// True when the panels are side by side (the widget is at least as wide as tall, and two fit across).
  bool sideBySide() const;
  /// One panel's: the panels stack when two do not fit across.
  QSize minimumSizeHint() const override;

 signals:
  void lineChanged();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void refitLine();
  void updateLineSeries();

  QBoxLayout* layout_ = nullptr;
  QChartView* betaView_ = nullptr;
  QChartView* energyView_ = nullptr;
  FigureChart* betaChart_ = nullptr;
  FigureChart* energyChart_ = nullptr;
  std::vector<SweepPoint> points_;
  stats::LinearRegression line_;
  bool lineFromAnalysis_ = false;
};

}  // namespace elaston::charts
