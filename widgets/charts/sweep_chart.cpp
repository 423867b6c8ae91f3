#include "charts/sweep_chart.h"

#include <QBoxLayout>
#include <QChartView>
#include <QResizeEvent>
#include <algorithm>
#include <cmath>

#include "charts/chart_style.h"
#include "charts/qtcharts_figure_renderer.h"
#include "elaston/stats/errors.h"

namespace elaston::charts {

using pipeline::FigureSeries;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double inverseOf(double beta) {
  return std::isfinite(beta) && beta > 0.0 ? 1.0 / beta : kNan;
}

constexpr const char* kBetaTitle = "β against the work W";
constexpr const char* kEnergyTitle = "<E> against 1/β";

pipeline::FigureSpec panelSpec(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                               bool withLine) {
  pipeline::FigureSpec spec;
  spec.title = title;
  spec.xLabel = xLabel;
  spec.yLabel = yLabel;
  FigureSeries points;
  points.name = withLine ? "samples" : "";  // alone on its panel: no legend
  points.style = FigureSeries::Style::Points;
  spec.series.push_back(points);
  if (withLine) {
    FigureSeries line;
    line.name = "straight-line fit";
    line.style = FigureSeries::Style::Line;
    spec.series.push_back(line);
  }
  return spec;
}

constexpr int kPanelMinWidth = 280, kPanelMinHeight = 220;

QChartView* makeView(FigureChart* chart, QWidget* parent) {
  auto* v = new QChartView(chart, parent);
  v->setRenderHint(QPainter::Antialiasing, true);
  v->setFrameShape(QFrame::NoFrame);
  v->setBackgroundBrush(Qt::white);
  v->setMinimumSize(kPanelMinWidth, kPanelMinHeight);
  return v;
}

}  // namespace

SweepChart::SweepChart(QWidget* parent) : QWidget(parent) {
  betaChart_ = new FigureChart;
  energyChart_ = new FigureChart;
  for (FigureChart* c : {betaChart_, energyChart_}) c->setMetricsScale(0.8);

  // A sweep spans decades of beta and <E>: on linear axes all but the lowest pressures sit on zero.
  pipeline::FigureSpec betaSpec = panelSpec(kBetaTitle, "W", "β", false);
  betaSpec.yScale = pipeline::AxisScale::Log;
  pipeline::FigureSpec energySpec = panelSpec(kEnergyTitle, "1/β", "<E>", true);
  energySpec.xScale = energySpec.yScale = pipeline::AxisScale::Log;
  betaChart_->setSpec(betaSpec);
  energyChart_->setSpec(energySpec);

  betaView_ = makeView(betaChart_, this);
  energyView_ = makeView(energyChart_, this);
  auto* layout = layout_ = new QBoxLayout(QBoxLayout::LeftToRight, this);
  // The widget's minimum is one panel's (minimumSizeHint), not the side-by-side layout's: resizeEvent
  // stacks the panels when two do not fit across, so a narrow window keeps its sweep tab.
  layout->setSizeConstraint(QLayout::SetNoConstraint);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  layout->addWidget(betaView_, 1);
  layout->addWidget(energyView_, 1);
}

SweepChart::~SweepChart() = default;

void SweepChart::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Side by side when there is room, else one above the other: a panel narrower than it is tall squeezes
  // its legend over the points.
  const QSize s = event->size();
  const bool across = s.width() >= s.height() && s.width() >= 2 * kPanelMinWidth + layout_->spacing();
  layout_->setDirection(across ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
}

QSize SweepChart::minimumSizeHint() const {
  return {kPanelMinWidth, kPanelMinHeight};
}

bool SweepChart::sideBySide() const {
  return layout_->direction() == QBoxLayout::LeftToRight;
}

void SweepChart::setLabels(const std::string& workLabel, const std::string& betaLabel,
                           const std::string& energyLabel, const std::string& inverseBetaLabel) {
  betaChart_->setLabels(betaChart_->figureSpec().title, workLabel, betaLabel);
  energyChart_->setLabels(energyChart_->figureSpec().title, inverseBetaLabel, energyLabel);
}

void SweepChart::appendSample(const SweepPoint& p) {
  points_.push_back(p);
  betaChart_->appendPoint(0, p.work, p.beta, p.betaError);
  energyChart_->appendPoint(0, inverseOf(p.beta), p.meanEnergy, p.meanEnergyError);
  lineFromAnalysis_ = false;
  refitLine();
}

void SweepChart::setSamples(std::vector<SweepPoint> points) {
  points_ = std::move(points);
  std::vector<double> w, b, be, ib, e, ee;
  for (const auto& p : points_) {
    w.push_back(p.work);
    b.push_back(p.beta);
    be.push_back(p.betaError);
    ib.push_back(inverseOf(p.beta));
    e.push_back(p.meanEnergy);
    ee.push_back(p.meanEnergyError);
  }
  betaChart_->setSeriesData(0, std::move(w), std::move(b), std::move(be));
  energyChart_->setSeriesData(0, std::move(ib), std::move(e), std::move(ee));
  lineFromAnalysis_ = false;
  refitLine();
}

void SweepChart::setEnsemble(const stats::EnsembleAnalysis& analysis) {
  std::vector<SweepPoint> points;
  for (const auto& pa : analysis.pressures) {
    SweepPoint p;
    p.work = pa.work;
    p.pressure = pa.pressure;
    p.beta = pa.pooled.ml.boseEinstein.beta;
    p.betaError = pa.pooled.ml.boseEinstein.betaError;
    p.meanEnergy = pa.pooled.meanEnergy;
    p.meanEnergyError = pa.meanEnergy.sem;  // spread across the samples at this pressure
    points.push_back(p);
  }
  setSamples(std::move(points));
  line_ = analysis.meanEnergyVsInverseBeta;
  lineFromAnalysis_ = true;
  updateLineSeries();
}

void SweepChart::clear() {
  setSamples({});
}

void SweepChart::refitLine() {
  std::vector<double> x, y;
  for (const auto& p : points_) {
    const double ib = inverseOf(p.beta);
    if (std::isfinite(ib) && std::isfinite(p.meanEnergy)) {
      x.push_back(ib);
      y.push_back(p.meanEnergy);
    }
  }
  line_ = stats::LinearRegression{};
  const bool distinct = x.size() >= 2 && std::any_of(x.begin(), x.end(), [&](double v) { return v != x[0]; });
  if (distinct) {
    try {
      line_ = stats::fitLine(x, y);
    } catch (const stats::InvalidInput& e) {
      line_.ok = false;
      line_.message = e.what();
    }
  }
  updateLineSeries();
}

void SweepChart::updateLineSeries() {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : points_) {
    const double ib = inverseOf(p.beta);
    if (std::isfinite(ib) && std::isfinite(p.meanEnergy)) {
      lo = std::min(lo, ib);
      hi = std::max(hi, ib);
    }
  }
  if (line_.ok && std::isfinite(line_.slope) && std::isfinite(line_.intercept) && lo < hi) {
    // The straight line on logarithmic axes is a curve: sampled at log-spaced points, where it is > 0.
    const double a = lo / 1.1, b = hi * 1.1;
    std::vector<double> x, y;
    constexpr int kSamples = 48;
    for (int i = 0; i <= kSamples; ++i) {
      const double xi = a * std::pow(b / a, static_cast<double>(i) / kSamples);
      const double yi = line_.intercept + line_.slope * xi;
      if (yi > 0.0) {
        x.push_back(xi);
        y.push_back(yi);
      }
    }
    energyChart_->setSeriesData(1, std::move(x), std::move(y));
    energyChart_->setSeriesName(
        1, "fit: slope " + formatValueError(line_.slope, line_.slopeError).toStdString());
  } else {
    energyChart_->setSeriesData(1, {}, {});
    energyChart_->setSeriesName(1, "straight-line fit");
  }
  emit lineChanged();
}

FigureChart* SweepChart::chart(Panel panel) const {
  return panel == Panel::BetaVsWork ? betaChart_ : energyChart_;
}

QChartView* SweepChart::chartView(Panel panel) const {
  return panel == Panel::BetaVsWork ? betaView_ : energyView_;
}

pipeline::FigureSpec SweepChart::figureSpec(Panel panel, int width, int height) const {
  pipeline::FigureSpec spec = chart(panel)->figureSpec();
  spec.width = width;
  spec.height = height;
  return spec;
}

void SweepChart::exportFigure(Panel panel, const std::string& pngPath, const std::string& svgPath, int width,
                              int height) const {
  QtChartsFigureRenderer().write(figureSpec(panel, width, height), pngPath, svgPath);
}

}  // namespace elaston::charts
