#include "charts/histogram_chart.h"

#include <QButtonGroup>
#include <QChartView>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <stdexcept>

#include "charts/qtcharts_figure_renderer.h"

namespace elaston::charts {

using pipeline::AxisScale;
using pipeline::FigureSeries;

const char* toString(AxisMode mode) {
  switch (mode) {
    case AxisMode::Linear:
      return "linear";
    case AxisMode::LinLog:
      return "lin-log";
    case AxisMode::LogLog:
      return "log-log";
  }
  return "?";
}

namespace {

std::pair<AxisScale, AxisScale> scalesOf(AxisMode mode) {
  switch (mode) {
    case AxisMode::Linear:
      return {AxisScale::Linear, AxisScale::Linear};
    case AxisMode::LinLog:
      return {AxisScale::Linear, AxisScale::Log};
    case AxisMode::LogLog:
      return {AxisScale::Log, AxisScale::Log};
  }
  return {AxisScale::Linear, AxisScale::Linear};
}

}  // namespace

HistogramChart::HistogramChart(QWidget* parent) : QWidget(parent) {
  chart_ = new FigureChart;
  chart_->setMetricsScale(0.8);
  pipeline::FigureSpec spec;
  spec.xLabel = "E";
  spec.yLabel = "P(E)";
  std::tie(spec.xScale, spec.yScale) = scalesOf(mode_);
  FigureSeries points;
  points.name = "contacts";
  points.style = FigureSeries::Style::Points;
  spec.series.push_back(points);
  chart_->setSpec(spec);

  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing, true);
  view_->setFrameShape(QFrame::NoFrame);
  view_->setBackgroundBrush(Qt::white);
  view_->setMinimumSize(320, 240);

  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(6, 4, 6, 0);
  bar->addWidget(new QLabel(tr("Axes:"), this));
  modes_ = new QButtonGroup(this);
  modes_->setExclusive(true);
  for (AxisMode m : {AxisMode::Linear, AxisMode::LinLog, AxisMode::LogLog}) {
    auto* b = new QToolButton(this);
    b->setText(QString::fromLatin1(toString(m)));
    b->setCheckable(true);
    b->setAutoRaise(true);
    b->setToolTip(tr("Show the histogram on %1 axes").arg(QString::fromLatin1(toString(m))));
    b->setChecked(m == mode_);
    modes_->addButton(b, static_cast<int>(m));
    bar->addWidget(b);
  }
  bar->addStretch(1);
  connect(modes_, &QButtonGroup::idClicked, this, [this](int id) { setAxisMode(static_cast<AxisMode>(id)); });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(view_, 1);
}

HistogramChart::~HistogramChart() = default;

void HistogramChart::setLabels(const std::string& title, const std::string& xLabel,
                               const std::string& yLabel) {
  chart_->setLabels(title, xLabel, yLabel);
}

void HistogramChart::setHistogram(const stats::Histogram& histogram, const std::string& name) {
  std::vector<double> x, y, e;
  x.reserve(histogram.size());
  y.reserve(histogram.size());
  e.reserve(histogram.size());
  for (std::size_t i = 0; i < histogram.size(); ++i) {
    x.push_back(histogram.center(i));
    y.push_back(histogram.density(i));
    e.push_back(histogram.densityError(i));
  }
  range_ = curveRange(histogram);
  setHistogramData(std::move(x), std::move(y), std::move(e), name);
}

void HistogramChart::setHistogramData(std::vector<double> x, std::vector<double> y,
                                      std::vector<double> yError, const std::string& name) {
  if (chart_->figureSpec().series[0].name != name) chart_->setSeriesName(0, name);
  chart_->setSeriesData(0, std::move(x), std::move(y), std::move(yError));
}

void HistogramChart::setCurve(const std::string& name, std::vector<double> x, std::vector<double> y) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("HistogramChart::setCurve \"" + name + "\": x has " +
                                std::to_string(x.size()) + " values, y " + std::to_string(y.size()));
  }
  int i = chart_->findFigureSeries(name);
  // Index 0 is the histogram: a curve of the same name is still a separate series.
  if (i == 0) {
    for (int k = 1; k < chart_->figureSeriesCount(); ++k) {
      if (chart_->figureSpec().series[static_cast<std::size_t>(k)].name == name) i = k;
    }
    if (i == 0) i = -1;
  }
  if (i < 0) {
    FigureSeries s;
    s.name = name;
    s.style = FigureSeries::Style::Line;
    s.x = std::move(x);
    s.y = std::move(y);
    chart_->addFigureSeries(s);
    return;
  }
  chart_->setSeriesData(i, std::move(x), std::move(y));
}

bool HistogramChart::removeCurve(const std::string& name) {
  for (int k = 1; k < chart_->figureSeriesCount(); ++k) {
    if (chart_->figureSpec().series[static_cast<std::size_t>(k)].name == name) {
      chart_->removeFigureSeries(k);
      return true;
    }
  }
  return false;
}

void HistogramChart::clearCurves() {
  while (chart_->figureSeriesCount() > 1) chart_->removeFigureSeries(chart_->figureSeriesCount() - 1);
}

std::vector<std::string> HistogramChart::curveNames() const {
  std::vector<std::string> names;
  const auto& series = chart_->figureSpec().series;
  for (std::size_t k = 1; k < series.size(); ++k) names.push_back(series[k].name);
  return names;
}

void HistogramChart::setFitCurves(const stats::HistogramFit& boseEinstein,
                                  const stats::HistogramFit& maxwellBoltzmann, double kn) {
  const std::pair<const stats::HistogramFit*, const char*> fits[] = {
      {&boseEinstein, kBoseEinsteinCurve}, {&maxwellBoltzmann, kMaxwellBoltzmannCurve}};
  for (const auto& [fit, name] : fits) {
    Curve c = histogramFitCurve(*fit, range_, kn);
    if (c.x.empty()) {
      removeCurve(name);
    } else {
      setCurve(name, std::move(c.x), std::move(c.y));
    }
  }
}

void HistogramChart::setFitCurves(const stats::ModelComparison& comparison) {
  Curve be = boseEinsteinCurve(comparison.boseEinstein, range_);
  Curve mb = maxwellBoltzmannCurve(comparison.maxwellBoltzmann, range_);
  if (be.x.empty()) {
    removeCurve(kBoseEinsteinCurve);
  } else {
    setCurve(kBoseEinsteinCurve, std::move(be.x), std::move(be.y));
  }
  if (mb.x.empty()) {
    removeCurve(kMaxwellBoltzmannCurve);
  } else {
    setCurve(kMaxwellBoltzmannCurve, std::move(mb.x), std::move(mb.y));
  }
}

void HistogramChart::setAxisMode(AxisMode mode) {
  if (auto* b = modeButton(mode); b && !b->isChecked()) b->setChecked(true);
  if (mode == mode_) return;
  mode_ = mode;
  const auto [x, y] = scalesOf(mode);
  chart_->setScales(x, y);
  emit axisModeChanged(mode);
}

QToolButton* HistogramChart::modeButton(AxisMode mode) const {
  return qobject_cast<QToolButton*>(modes_->button(static_cast<int>(mode)));
}

pipeline::FigureSpec HistogramChart::figureSpec(int width, int height) const {
  pipeline::FigureSpec spec = chart_->figureSpec();
  spec.width = width;
  spec.height = height;
  return spec;
}

void HistogramChart::exportFigure(const std::string& pngPath, const std::string& svgPath, int width,
                                  int height) const {
  QtChartsFigureRenderer().write(figureSpec(width, height), pngPath, svgPath);
}

}  // namespace elaston::charts
