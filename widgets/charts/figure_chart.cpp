#include "charts/figure_chart.h"

#include <QBrush>
#include <QGraphicsItem>
#include <QGraphicsLayout>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QPen>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace elaston::charts {

using pipeline::AxisScale;
using pipeline::FigureSeries;
using pipeline::FigureSpec;

namespace {

// QtCharts stacks its items at fixed z values: plot-area background 0, grid 2, axes 3, every series 4,
// legend 5. Error bars go under the markers, the frame over the series and under the legend.
constexpr double kErrorBarZ = 3.9;
constexpr double kFrameZ = 4.5;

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

bool finite(double v) {
  return std::isfinite(v);
}

}  // namespace

/// Vertical error bars of every Points series, drawn through the chart's own mapping (so they sit exactly
/// on the markers) and clipped to the plot area. A bar reaching <= 0 on a log axis runs to the bottom edge
/// without a cap there.
class ErrorBarItem : public QGraphicsItem {
 public:
  explicit ErrorBarItem(FigureChart* chart) : QGraphicsItem(chart), chart_(chart) { setZValue(kErrorBarZ); }
  QRectF boundingRect() const override { return chart_->plotArea().adjusted(-2, -2, 2, 2); }
  void geometryChanged() {
    prepareGeometryChange();
    update();
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    const QRectF area = chart_->plotArea();
    if (area.isEmpty()) return;
    painter->save();
    painter->setClipRect(area);
    painter->setRenderHint(QPainter::Antialiasing, true);
    const double cap = chart_->metrics_.errorBarCap();
    const bool yLog = chart_->spec_.yScale == AxisScale::Log;
    auto* yLogAxis = qobject_cast<QLogValueAxis*>(chart_->yAxis_);
    const double floorValue = yLog && yLogAxis ? yLogAxis->min() * 1e-3 : 0.0;
    for (const auto& e : chart_->entries_) {
      if (e.bars.empty() || !e.series->isVisible()) continue;
      QPen pen(e.color, chart_->metrics_.errorBarWidth());
      pen.setCapStyle(Qt::FlatCap);
      painter->setPen(pen);
      for (const auto& b : e.bars) {
        double lo = b.lo;
        bool lowCap = true;
        if (yLog && lo <= 0.0) {
          lo = floorValue;
          lowCap = false;
        }
        const QPointF p = chart_->mapToPosition(QPointF(b.x, lo), e.series);
        const QPointF q = chart_->mapToPosition(QPointF(b.x, b.hi), e.series);
        if (!finite(p.x()) || !finite(p.y()) || !finite(q.y())) continue;
        painter->drawLine(p, q);
        if (lowCap) painter->drawLine(QPointF(p.x() - cap, p.y()), QPointF(p.x() + cap, p.y()));
        painter->drawLine(QPointF(q.x() - cap, q.y()), QPointF(q.x() + cap, q.y()));
      }
    }
    painter->restore();
  }

 private:
  FigureChart* chart_;
};

/// The black frame around the plot area (all four sides, as in a journal figure), over the series.
class FrameItem : public QGraphicsItem {
 public:
  explicit FrameItem(FigureChart* chart) : QGraphicsItem(chart), chart_(chart) { setZValue(kFrameZ); }
  QRectF boundingRect() const override { return chart_->plotArea().adjusted(-4, -4, 4, 4); }
  void geometryChanged() {
    prepareGeometryChange();
    update();
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    const QRectF area = chart_->plotArea();
    if (area.isEmpty()) return;
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, false);
    QPen pen(Qt::black, chart_->metrics_.frameWidth());
    pen.setJoinStyle(Qt::MiterJoin);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(area);
    painter->restore();
  }

 private:
  FigureChart* chart_;
};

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
  if (!finite(x) || !finite(y)) return false;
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
    if (bars && finite(s.yError[i]) && s.yError[i] > 0.0) {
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

void FigureChart::createAxes() {
  // Both kinds for both directions, made once: a scale switch hides one and shows the other, so no axis
  // item is ever deleted under a scene that is still being drawn (QtCharts deletes removed axes' items
  // later, from the event loop).
  for (auto [axes, alignment] : {std::pair{&xAxes_, Qt::AlignBottom}, std::pair{&yAxes_, Qt::AlignLeft}}) {
    auto* linear = new QValueAxis;
    linear->setTickType(QValueAxis::TicksDynamic);
    auto* log = new QLogValueAxis;
    log->setBase(10.0);
    (*axes)[0] = linear;
    (*axes)[1] = log;
    addAxis(linear, alignment);
    addAxis(log, alignment);
  }
}

void FigureChart::switchAxes() {
  QAbstractAxis* x = xAxes_[spec_.xScale == AxisScale::Log ? 1 : 0];
  QAbstractAxis* y = yAxes_[spec_.yScale == AxisScale::Log ? 1 : 0];
  for (auto& e : entries_) {
    for (QAbstractAxis* a : e.series->attachedAxes()) e.series->detachAxis(a);
  }
  xAxis_ = x;
  yAxis_ = y;
  // Data first, filtered for the new scales, so no point <= 0 ever meets a log axis.
  refreshAllSeries();
  for (QAbstractAxis* a : {xAxes_[0], xAxes_[1], yAxes_[0], yAxes_[1]}) a->setVisible(a == x || a == y);
  for (auto& e : entries_) {
    e.series->attachAxis(xAxis_);
    e.series->attachAxis(yAxis_);
  }
  styleAxes();
  updateRanges();
}

void FigureChart::styleAxes() {
  QPen grid(QColor(0xE3, 0xE3, 0xE3), 1.0);
  grid.setCosmetic(true);
  QPen line(Qt::black, metrics_.frameWidth());
  const std::array<std::pair<QAbstractAxis*, const std::string*>, 2> axes = {
      std::pair{xAxis_, &spec_.xLabel}, std::pair{yAxis_, &spec_.yLabel}};
  for (auto [axis, label] : axes) {
    axis->setLabelsFont(chartFont(metrics_.tickFontPx()));
    axis->setLabelsColor(Qt::black);
    axis->setTitleFont(chartFont(metrics_.axisTitleFontPx()));
    axis->setTitleBrush(Qt::black);
    axis->setTitleText(toChartRichText(*label));
    axis->setTitleVisible(!label->empty());
    axis->setGridLinePen(grid);
    axis->setLinePen(line);
    axis->setShadesVisible(false);
    axis->setMinorGridLineVisible(false);
  }
}

void FigureChart::updateRanges() {
  if (!xAxis_ || !yAxis_) return;
  bool anyPoints = false;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (spec_.series[i].style == FigureSeries::Style::Points && entries_[i].kept > 0) anyPoints = true;
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  double xLo = inf, xHi = -inf, yLo = inf, yHi = -inf;
  double xPointLo = inf, yPointLo = inf;  // without error bars
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const FigureSeries& s = spec_.series[i];
    if (anyPoints && s.style != FigureSeries::Style::Points) continue;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!keep(s.x[k], s.y[k])) continue;
      xLo = std::min(xLo, s.x[k]);
      xHi = std::max(xHi, s.x[k]);
      yLo = std::min(yLo, s.y[k]);
      yHi = std::max(yHi, s.y[k]);
      xPointLo = std::min(xPointLo, s.x[k]);
      yPointLo = std::min(yPointLo, s.y[k]);
    }
    for (const auto& b : entries_[i].bars) {
      yHi = std::max(yHi, b.hi);
      if (spec_.yScale == AxisScale::Linear || b.lo > 0.0) yLo = std::min(yLo, b.lo);
    }
  }
  const QSizeF size = this->size();
  const int xTarget = size.width() > 0 ? std::clamp(static_cast<int>(size.width() / 130.0), 3, 8) : 6;
  const int yTarget = size.height() > 0 ? std::clamp(static_cast<int>(size.height() / 85.0), 3, 8) : 6;

  auto apply = [](QAbstractAxis* axis, AxisScale scale, double lo, double hi, bool positive,
                  std::optional<double> fixedLo, std::optional<double> fixedHi, int target) {
    const bool hasData = lo <= hi;
    if (scale == AxisScale::Log) {
      auto* a = static_cast<QLogValueAxis*>(axis);
      if (!hasData) lo = 1.0, hi = 10.0;
      // 4% of the span in log space each side; an end within a quarter decade of a decade goes to the
      // decade; fewer than two decade ticks inside: both ends to whole decades.
      const double da = std::log10(lo), db = std::log10(hi);
      const double pad = std::max(0.04 * (db - da), 0.03);
      double la = da - pad, lb = db + pad;
      if (la - std::floor(la) < 0.25) la = std::floor(la);
      if (std::ceil(lb) - lb < 0.25) lb = std::ceil(lb);
      if (std::floor(lb) - std::ceil(la) < 1.0) {
        la = std::floor(la);
        lb = std::ceil(lb);
      }
      double l = std::pow(10.0, la);
      double h = std::pow(10.0, lb);
      if (fixedLo && *fixedLo > 0.0 && finite(*fixedLo)) l = *fixedLo;
      if (fixedHi && *fixedHi > 0.0 && finite(*fixedHi)) h = *fixedHi;
      if (!(h > l)) h = l * 10.0;
      a->setLabelFormat(logLabelFormat(l, h));
      // QtCharts finds the decades with ceil(ln(min) / ln(10)) and floor(ln(max) / ln(10)): at an exact
      // decade the rounding of ln(1e-3) / ln(10) = -2.9999999999999996 loses its tick and label. Nudge
      // the ends outwards by a relative 1e-9 (invisible).
      l *= 1.0 - 1e-9;
      h *= 1.0 + 1e-9;
      // One label per decade while they fit (about `target` of them); beyond that every 2nd, 3rd ...
      // decade (base 10^k), so that "1e+00" is not elided to "1e..." by QtCharts on a 15-decade axis.
      // Minor ticks at 2..9 of each decade when there are few decades.
      const double decades = std::log10(h / l);
      const int stride = std::max(1, static_cast<int>(std::ceil(decades / (target + 1) - 1e-9)));
      a->setBase(std::pow(10.0, stride));
      a->setMinorTickCount(stride == 1 && decades <= 6.0 ? 8 : 0);
      a->setRange(l, h);
      return;
    }
    auto* a = static_cast<QValueAxis*>(axis);
    if (!hasData) lo = 0.0, hi = 1.0;
    if (lo == hi) {
      const double d = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
      lo -= d;
      hi += d;
    }
    const double pad = 0.05 * (hi - lo);
    double l = lo - pad, h = hi + pad;
    if (positive && l < 0.0) l = 0.0;  // data > 0 (densities, energies): the axis starts at 0
    if (fixedLo && finite(*fixedLo)) l = *fixedLo;
    if (fixedHi && finite(*fixedHi)) h = *fixedHi;
    if (!(h > l)) h = l + 1.0;
    const double step = niceStep(h - l, target);
    // QtCharts lays out the ticks of each change at once: a new range under the old interval (or the
    // old range under the new one) can mean (h - l) / step of them. A live histogram going from
    // E ~ 1e-4 to E ~ 10 in one frame made 1e5 tick labels and froze the window for minutes. So the
    // coarser of the two intervals is always in place when a range is set.
    if (step > a->tickInterval()) {
      a->setTickInterval(step);
      a->setRange(l, h);
    } else {
      a->setRange(l, h);
      a->setTickInterval(step);
    }
    a->setTickAnchor(l <= 0.0 && h >= 0.0 ? 0.0 : std::ceil(l / step) * step);
    const double lead = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    a->setMinorTickCount(lead < 1.5 ? 4 : lead < 3.5 ? 1 : 4);
    a->setLabelFormat(linearLabelFormat(l, h, step));
  };
  apply(xAxis_, spec_.xScale, xLo, xHi, xPointLo > 0.0, spec_.xMin, spec_.xMax, xTarget);
  apply(yAxis_, spec_.yScale, yLo, yHi, yPointLo > 0.0, spec_.yMin, spec_.yMax, yTarget);
  errorBars_->update();
  updateLegendPlacement();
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

void FigureChart::setLegendPlacement(LegendPlacement placement) {
  legendPlacement_ = placement;
  updateLegendPlacement();
}

void FigureChart::updateLegendPlacement() {
  if (placingLegend_) return;
  placingLegend_ = true;
  QLegend* lg = legend();
  int visibleMarkers = 0;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (!spec_.series[i].name.empty()) ++visibleMarkers;
  }
  if (legendPlacement_ == LegendPlacement::Hidden || visibleMarkers == 0) {
    lg->setVisible(false);
    placingLegend_ = false;
    return;
  }
  lg->setVisible(true);
  if (legendPlacement_ == LegendPlacement::Top || legendPlacement_ == LegendPlacement::Right) {
    if (!lg->isAttachedToChart()) lg->attachToChart();
    lg->setAlignment(legendPlacement_ == LegendPlacement::Top ? Qt::AlignTop : Qt::AlignRight);
    placingLegend_ = false;
    return;
  }
  if (lg->isAttachedToChart()) lg->detachFromChart();
  lg->setAlignment(Qt::AlignLeft);  // one entry per row
  const QRectF area = plotArea();
  if (area.width() < 10 || area.height() < 10) {
    placingLegend_ = false;
    return;
  }
  // The legend's layout reports the largest entry; entries are stacked, one per row.
  if (lg->layout()) {
    const double m = std::max(3.0, 6.0 * metrics_.scale);
    lg->layout()->setContentsMargins(m, 0.6 * m, m, 0.6 * m);
    lg->layout()->updateGeometry();  // drop size hints cached before a font change
  }
  const QSizeF entry = lg->layout() ? lg->layout()->effectiveSizeHint(Qt::PreferredSize) : QSizeF(120, 20);
  qreal left = 0, top = 0, right = 0, bottom = 0;
  if (lg->layout()) lg->layout()->getContentsMargins(&left, &top, &right, &bottom);
  const double entryHeight = std::max(1.0, entry.height() - top - bottom);
  // QtCharts' detached layout starts a new column when the next entry would pass bottom - bottom margin of
  // the already shrunk rectangle, i.e. it counts the bottom margin twice: leave room for it.
  QSizeF box(entry.width() + 6.0 * metrics_.scale, visibleMarkers * entryHeight + top + 2.0 * bottom + 1.0);
  box = box.boundedTo(area.size());
  const double inset = 8.0 * metrics_.scale;

  // Pixel position of a data point, from the axis ranges and the plot area.
  auto toPixel = [&](double x, double y) {
    auto frac = [](QAbstractAxis* axis, AxisScale s, double v) {
      double lo = 0, hi = 1;
      if (auto* la = qobject_cast<QLogValueAxis*>(axis)) {
        lo = la->min(), hi = la->max();
      } else if (auto* va = qobject_cast<QValueAxis*>(axis)) {
        lo = va->min(), hi = va->max();
      }
      if (s == AxisScale::Log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
      return (v - lo) / (hi - lo);
    };
    return QPointF(area.left() + frac(xAxis_, spec_.xScale, x) * area.width(),
                   area.bottom() - frac(yAxis_, spec_.yScale, y) * area.height());
  };
  const std::array<QPointF, 4> corners = {
      QPointF(area.right() - inset - box.width(), area.top() + inset),
      QPointF(area.left() + inset, area.top() + inset),
      QPointF(area.right() - inset - box.width(), area.bottom() - inset - box.height()),
      QPointF(area.left() + inset, area.bottom() - inset - box.height())};
  int best = 0;
  double bestScore = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 4; ++c) {
    const QRectF r(corners[static_cast<std::size_t>(c)], box);
    const QRectF grown = r.adjusted(-metrics_.markerSize(), -metrics_.markerSize(), metrics_.markerSize(),
                                    metrics_.markerSize());
    double score = 0;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const FigureSeries& s = spec_.series[i];
      const bool isPoints = s.style == FigureSeries::Style::Points;
      int inside = 0;
      for (std::size_t k = 0; k < s.x.size(); ++k) {
        if (!keep(s.x[k], s.y[k])) continue;
        const QPointF at = toPixel(s.x[k], s.y[k]);
        bool covered = grown.contains(at);
        // A point's error bar counts as the point: a legend over it hides the bar.
        if (!covered && isPoints && k < s.yError.size() && std::isfinite(s.yError[k]) && s.yError[k] > 0) {
          const double e = s.yError[k];
          const double barTop = toPixel(s.x[k], s.y[k] + e).y();
          const double lo = s.y[k] - e;
          const double barBottom = keep(s.x[k], lo) ? toPixel(s.x[k], lo).y() : area.bottom();
          covered = at.x() >= grown.left() && at.x() <= grown.right() &&
                    std::max(barTop, grown.top()) <= std::min(barBottom, grown.bottom());
        }
        if (covered) ++inside;
      }
      // Every covered data point counts; a curve through the box counts as a few points.
      score += isPoints ? inside : (inside > 0 ? 3.0 : 0.0);
    }
    if (score < bestScore) {
      bestScore = score;
      best = c;
    }
  }
  lg->setGeometry(QRectF(corners[static_cast<std::size_t>(best)], box));
  lg->update();
  placingLegend_ = false;
}

int FigureChart::typesetExponentLabels() {
  // "1e-05", "2.5e+06", "-1.0e-03": what the printf formats of chart_style.h give outside 1e-4 .. 1e5.
  static const QRegularExpression exponential(
      QStringLiteral("^\\s*(-?)([0-9]+(?:\\.[0-9]+)?)e([+-])0*([0-9]+)\\s*$"));
  const QRectF area = plotArea();
  int done = 0;
  const QList<QGraphicsItem*> top = childItems();
  std::vector<QGraphicsItem*> stack(top.begin(), top.end());
  while (!stack.empty()) {
    QGraphicsItem* item = stack.back();
    stack.pop_back();
    for (QGraphicsItem* c : item->childItems()) stack.push_back(c);
    auto* text = dynamic_cast<QGraphicsTextItem*>(item);
    if (!text || !text->isVisible()) continue;
    const auto m = exponential.match(text->toPlainText());
    if (!m.hasMatch()) continue;
    const QRectF before = text->mapRectToScene(text->boundingRect());
    // Axis labels only: left of the plot area (y) or below it (x).
    const bool yLabel = before.right() <= area.left() + 1.0;
    const bool xLabel = before.top() >= area.bottom() - 1.0;
    if (!yLabel && !xLabel) continue;
    const QString sign = m.captured(1).isEmpty() ? QString() : QStringLiteral("−");
    const QString mantissa = m.captured(2);
    const QString exponent = (m.captured(3) == u'-' ? QStringLiteral("−") : QString()) + m.captured(4);
    QString html;
    if (mantissa.toDouble() == 0.0) {
      html = QStringLiteral("0");
    } else if (mantissa == u'1' && (yLabel ? spec_.yScale : spec_.xScale) == AxisScale::Log) {
      html = sign + QStringLiteral("10<sup>") + exponent + QStringLiteral("</sup>");
    } else {
      html = sign + mantissa + QStringLiteral("×10<sup>") + exponent + QStringLiteral("</sup>");
    }
    text->setTextWidth(-1);
    text->setHtml(html);
    const QRectF after = text->mapRectToScene(text->boundingRect());
    // Keep the right edge and vertical centre (y axis) or the centre and top (x axis).
    const double dx = yLabel ? before.right() - after.right() : before.center().x() - after.center().x();
    const double dy = yLabel ? before.center().y() - after.center().y() : before.top() - after.top();
    text->moveBy(dx, dy);
    ++done;
  }
  return done;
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
  if (!s.yError.empty() || finite(yError)) {
    s.yError.resize(s.y.size(), std::numeric_limits<double>::quiet_NaN());
    s.yError.push_back(yError);
  }
  s.x.push_back(x);
  s.y.push_back(y);
  if (keep(x, y)) {
    e.series->append(x, y);
    ++e.kept;
    if (s.style == FigureSeries::Style::Points && finite(yError) && yError > 0.0) {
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
