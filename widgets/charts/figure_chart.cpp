// FigureChart: the chart's set-up and restyling, and its series: checked, styled (marker shapes and dash
// patterns counted per style), filtered for the axes' scales and updated in place. The axes are in
// figure_chart_axes.cpp, the legend in figure_chart_legend.cpp, the error bars and frame in
// figure_chart_items.cpp.
#include "charts/figure_chart.h"

#include <QBrush>
#include <QGraphicsLayout>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "charts/figure_chart_items.h"

namespace elaston::charts {

using pipeline::AxisScale;
using pipeline::FigureSeries;
using pipeline::FigureSpec;

namespace {

constexpr std::array<QScatterSeries::MarkerShape, 6> kMarkerShapes = {
    QScatterSeries::MarkerShapeCircle,   QScatterSeries::MarkerShapeRectangle,
    QScatterSeries::MarkerShapeTriangle, QScatterSeries::MarkerShapeRotatedRectangle,
    QScatterSeries::MarkerShapePentagon, QScatterSeries::MarkerShapeStar};
constexpr std::array<Qt::PenStyle, 5> kLineStyles = {Qt::SolidLine, Qt::DashLine, Qt::DashDotLine,
                                                     Qt::DotLine, Qt::DashDotDotLine};

template <class T, std::size_t N>
T cycle(const std::array<T, N>& a, int i) {
  return a[static_cast<std::size_t>(i) % N];
}

}  // namespace

FigureChart::FigureChart(QGraphicsItem* parent) : QChart(parent) {
  setBackgroundRoundness(0);
  setDropShadowEnabled(false);
  setBackgroundBrush(Qt::white);
  setBackgroundPen(Qt::NoPen);
  setPlotAreaBackgroundVisible(true);
  setPlotAreaBackgroundBrush(Qt::white);
  setPlotAreaBackgroundPen(Qt::NoPen);
  setTitleBrush(Qt::black);
  // The background fills the whole chart (QGraphicsLayout's default contents margins would leave a frame of
  // the view's colour round it); the space round the plot comes from setMargins() in restyle().
  if (layout()) layout()->setContentsMargins(0, 0, 0, 0);
  setAnimationOptions(QChart::NoAnimation);
  legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
  legend()->setLabelColor(Qt::black);
  legend()->setShowToolTips(true);

  errorBars_ = new ErrorBarItem(this);
  frame_ = new FrameItem(this);
  connect(this, &QChart::plotAreaChanged, this, [this](const QRectF&) {
    errorBars_->geometryChanged();
    frame_->geometryChanged();
    updateLegendPlacement();
  });
  connect(this, &QGraphicsWidget::geometryChanged, this, [this] { updateRanges(); });

  createAxes();
  switchAxes();
  restyle();
}

FigureChart::~FigureChart() {
  // ~QChart still removes series and axes, which can signal a new plot area: by then this class's members
  // are gone, so its handlers must not run.
  disconnect(this, nullptr, this, nullptr);
}

void FigureChart::validate(const FigureSeries& s) const {
  if (s.x.size() != s.y.size()) {
    throw std::invalid_argument("figure series \"" + s.name + "\": x has " + std::to_string(s.x.size()) +
                                " values, y " + std::to_string(s.y.size()));
  }
  if (!s.yError.empty() && s.yError.size() != s.y.size()) {
    throw std::invalid_argument("figure series \"" + s.name + "\": yError has " +
                                std::to_string(s.yError.size()) + " values, y " + std::to_string(s.y.size()));
  }
  if (!s.color.empty()) parseColor(s.color);
}

FigureChart::Entry FigureChart::makeEntry(const FigureSeries& s, int index) {
  Entry e;
  if (s.style == FigureSeries::Style::Points) {
    e.series = new QScatterSeries(this);
  } else {
    e.series = new QLineSeries(this);
  }
  e.color = s.color.empty() ? paletteColor(index) : parseColor(s.color);
  e.series->setName(toChartRichText(s.name));
  return e;
}

void FigureChart::assignStyleSlots() {
  int points = 0, lines = 0;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const bool isPoints = spec_.series[i].style == FigureSeries::Style::Points;
    entries_[i].styleSlot = isPoints ? points++ : lines++;
    if (spec_.series[i].color.empty()) entries_[i].color = paletteColor(static_cast<int>(i));
    styleSeries(static_cast<int>(i));
  }
}

void FigureChart::styleSeries(int index) {
  Entry& e = entries_[static_cast<std::size_t>(index)];
  if (auto* scatter = qobject_cast<QScatterSeries*>(e.series)) {
    scatter->setMarkerShape(cycle(kMarkerShapes, e.styleSlot));
    scatter->setMarkerSize(metrics_.markerSize());
    scatter->setColor(e.color);
    QPen border(e.color.darker(135), std::max(1.0, 0.8 * metrics_.scale));
    scatter->setPen(border);
  } else {
    QPen pen(e.color, metrics_.lineWidth(), cycle(kLineStyles, e.styleSlot));
    pen.setCapStyle(e.styleSlot == 0 ? Qt::RoundCap : Qt::FlatCap);
    pen.setJoinStyle(Qt::RoundJoin);
    e.series->setPen(pen);
  }
  // A series without a name has no legend entry.
  const auto markers = legend()->markers(e.series);
  for (auto* m : markers) m->setVisible(!spec_.series[static_cast<std::size_t>(index)].name.empty());
}

bool FigureChart::keep(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  if (spec_.xScale == AxisScale::Log && x <= 0.0) return false;
  if (spec_.yScale == AxisScale::Log && y <= 0.0) return false;
  return true;
}

QList<QPointF> FigureChart::filtered(int index) {
  const FigureSeries& s = spec_.series[static_cast<std::size_t>(index)];
  Entry& e = entries_[static_cast<std::size_t>(index)];
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(s.x.size()));
  e.bars.clear();
  const bool bars = s.style == FigureSeries::Style::Points && !s.yError.empty();
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!keep(s.x[i], s.y[i])) continue;
    points.append(QPointF(s.x[i], s.y[i]));
    if (bars && std::isfinite(s.yError[i]) && s.yError[i] > 0.0) {
      e.bars.push_back({s.x[i], s.y[i] - s.yError[i], s.y[i] + s.yError[i]});
    }
  }
  e.kept = static_cast<int>(points.size());
  return points;
}

void FigureChart::refreshSeries(int index) {
  entries_[static_cast<std::size_t>(index)].series->replace(filtered(index));
  errorBars_->update();
}

void FigureChart::refreshAllSeries() {
  for (int i = 0; i < figureSeriesCount(); ++i) refreshSeries(i);
}

void FigureChart::restyle() {
  setTitleFont(chartFont(metrics_.titleFontPx()));
  const int m = static_cast<int>(std::lround(14.0 * metrics_.scale));
  setMargins(QMargins(m, m, static_cast<int>(std::lround(24.0 * metrics_.scale)), m));
  legend()->setFont(chartFont(metrics_.legendFontPx()));
  legend()->setBrush(QColor(255, 255, 255, 235));
  legend()->setPen(QPen(QColor(0xB0, 0xB0, 0xB0), 1.0));
  legend()->setBackgroundVisible(true);
  for (int i = 0; i < figureSeriesCount(); ++i) styleSeries(i);
  styleAxes();
  errorBars_->update();
  frame_->update();
  updateLegendPlacement();
}

void FigureChart::setMetricsScale(double scale) {
  metrics_.scale = std::clamp(std::isfinite(scale) ? scale : 1.0, 0.3, 8.0);
  restyle();
}

void FigureChart::setLabels(const std::string& title, const std::string& xLabel, const std::string& yLabel) {
  spec_.title = title;
  spec_.xLabel = xLabel;
  spec_.yLabel = yLabel;
  setTitle(toChartRichText(title));
  styleAxes();
}

void FigureChart::setScales(AxisScale x, AxisScale y) {
  if (x == spec_.xScale && y == spec_.yScale) return;
  spec_.xScale = x;
  spec_.yScale = y;
  switchAxes();
}

void FigureChart::setRanges(std::optional<double> xMin, std::optional<double> xMax,
                            std::optional<double> yMin, std::optional<double> yMax) {
  spec_.xMin = xMin;
  spec_.xMax = xMax;
  spec_.yMin = yMin;
  spec_.yMax = yMax;
  updateRanges();
}

void FigureChart::setSpec(const FigureSpec& spec) {
  for (const auto& s : spec.series) validate(s);
  clearFigureSeries();
  const bool scalesChanged = spec.xScale != spec_.xScale || spec.yScale != spec_.yScale;
  spec_ = spec;
  spec_.series.clear();
  setTitle(toChartRichText(spec_.title));
  if (scalesChanged) switchAxes();
  styleAxes();
  for (const auto& s : spec.series) {
    spec_.series.push_back(s);
    const int i = static_cast<int>(entries_.size());
    entries_.push_back(makeEntry(s, i));
    refreshSeries(i);
    QChart::addSeries(entries_.back().series);
    entries_.back().series->attachAxis(xAxis_);
    entries_.back().series->attachAxis(yAxis_);
  }
  assignStyleSlots();
  updateRanges();
}

int FigureChart::addFigureSeries(const FigureSeries& series) {
  validate(series);
  spec_.series.push_back(series);
  const int i = static_cast<int>(entries_.size());
  entries_.push_back(makeEntry(series, i));
  refreshSeries(i);
  QChart::addSeries(entries_.back().series);
  entries_.back().series->attachAxis(xAxis_);
  entries_.back().series->attachAxis(yAxis_);
  assignStyleSlots();
  updateRanges();
  return i;
}

void FigureChart::setSeriesData(int index, std::vector<double> x, std::vector<double> y,
                                std::vector<double> yError) {
  if (index < 0 || index >= figureSeriesCount()) {
    throw std::out_of_range("FigureChart::setSeriesData: no series " + std::to_string(index));
  }
  FigureSeries candidate;
  candidate.name = spec_.series[static_cast<std::size_t>(index)].name;
  candidate.x = std::move(x);
  candidate.y = std::move(y);
  candidate.yError = std::move(yError);
  validate(candidate);
  FigureSeries& s = spec_.series[static_cast<std::size_t>(index)];
  s.x = std::move(candidate.x);
  s.y = std::move(candidate.y);
  s.yError = std::move(candidate.yError);
  refreshSeries(index);
  updateRanges();
}

void FigureChart::appendPoint(int index, double x, double y, double yError) {
  if (index < 0 || index >= figureSeriesCount()) {
    throw std::out_of_range("FigureChart::appendPoint: no series " + std::to_string(index));
  }
  FigureSeries& s = spec_.series[static_cast<std::size_t>(index)];
  Entry& e = entries_[static_cast<std::size_t>(index)];
  if (!s.yError.empty() || std::isfinite(yError)) {
    s.yError.resize(s.y.size(), std::numeric_limits<double>::quiet_NaN());
    s.yError.push_back(yError);
  }
  s.x.push_back(x);
  s.y.push_back(y);
  if (keep(x, y)) {
    e.series->append(x, y);
    ++e.kept;
    if (s.style == FigureSeries::Style::Points && std::isfinite(yError) && yError > 0.0) {
      e.bars.push_back({x, y - yError, y + yError});
    }
  }
  updateRanges();
}

void FigureChart::setSeriesName(int index, const std::string& name) {
  if (index < 0 || index >= figureSeriesCount()) {
    throw std::out_of_range("FigureChart::setSeriesName: no series " + std::to_string(index));
  }
  spec_.series[static_cast<std::size_t>(index)].name = name;
  entries_[static_cast<std::size_t>(index)].series->setName(toChartRichText(name));
  styleSeries(index);
  updateLegendPlacement();
}

void FigureChart::removeFigureSeries(int index) {
  if (index < 0 || index >= figureSeriesCount()) {
    throw std::out_of_range("FigureChart::removeFigureSeries: no series " + std::to_string(index));
  }
  QXYSeries* s = entries_[static_cast<std::size_t>(index)].series;
  QChart::removeSeries(s);
  delete s;
  entries_.erase(entries_.begin() + index);
  spec_.series.erase(spec_.series.begin() + index);
  assignStyleSlots();
  updateRanges();
}

void FigureChart::clearFigureSeries() {
  for (auto& e : entries_) {
    QChart::removeSeries(e.series);
    delete e.series;
  }
  entries_.clear();
  spec_.series.clear();
  errorBars_->update();
  updateRanges();
}

int FigureChart::findFigureSeries(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.series.size(); ++i) {
    if (spec_.series[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

QXYSeries* FigureChart::xySeries(int index) const {
  if (index < 0 || index >= figureSeriesCount()) return nullptr;
  return entries_[static_cast<std::size_t>(index)].series;
}

QColor FigureChart::seriesColor(int index) const {
  if (index < 0 || index >= figureSeriesCount()) return {};
  return entries_[static_cast<std::size_t>(index)].color;
}

int FigureChart::errorBarCount(int index) const {
  if (index < 0 || index >= figureSeriesCount()) return 0;
  return static_cast<int>(entries_[static_cast<std::size_t>(index)].bars.size());
}

}  // namespace elaston::charts
