// FigureChart's error bars and frame, painted over QtCharts' items at z values between theirs.
#include "charts/figure_chart_items.h"

#include <QLogValueAxis>
#include <QPainter>
#include <QPen>
#include <cmath>

namespace elaston::charts {

using pipeline::AxisScale;

namespace {
// QtCharts stacks its items at fixed z values: plot-area background 0, grid 2, axes 3, every series 4,
// legend 5. Error bars go under the markers, the frame over the series and under the legend.
constexpr double kErrorBarZ = 3.9;
constexpr double kFrameZ = 4.5;
}  // namespace

PlotAreaItem::PlotAreaItem(FigureChart* chart, double z, double margin)
    : QGraphicsItem(chart), chart_(chart), margin_(margin) {
  setZValue(z);
}

ErrorBarItem::ErrorBarItem(FigureChart* chart) : PlotAreaItem(chart, kErrorBarZ, 2) {}

void ErrorBarItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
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
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(q.y())) continue;
      painter->drawLine(p, q);
      if (lowCap) painter->drawLine(QPointF(p.x() - cap, p.y()), QPointF(p.x() + cap, p.y()));
      painter->drawLine(QPointF(q.x() - cap, q.y()), QPointF(q.x() + cap, q.y()));
    }
  }
  painter->restore();
}

FrameItem::FrameItem(FigureChart* chart) : PlotAreaItem(chart, kFrameZ, 4) {}

void FrameItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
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

}  // namespace elaston::charts
