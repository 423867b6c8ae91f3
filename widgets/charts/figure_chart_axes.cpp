// FigureChart's axes: both kinds made once and switched with the scales, their style, the ranges fitted
// to the data, and the exponent tick labels typeset for a rendered figure.
#include <QGraphicsTextItem>
#include <QLogValueAxis>
#include <QRegularExpression>
#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "charts/figure_chart.h"
#include "charts/figure_chart_items.h"

namespace elaston::charts {

using pipeline::AxisScale;
using pipeline::FigureSeries;
using pipeline::FigureSpec;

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
      if (fixedLo && *fixedLo > 0.0 && std::isfinite(*fixedLo)) l = *fixedLo;
      if (fixedHi && *fixedHi > 0.0 && std::isfinite(*fixedHi)) h = *fixedHi;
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
    if (fixedLo && std::isfinite(*fixedLo)) l = *fixedLo;
    if (fixedHi && std::isfinite(*fixedHi)) h = *fixedHi;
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

}  // namespace elaston::charts
