// FigureChart's legend: inside the plot area in the corner that covers the fewest points (error bars
// included), or outside it on top or to the right.
#include <QGraphicsLayout>
#include <QLegend>
#include <QLogValueAxis>
#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "charts/figure_chart.h"

namespace elaston::charts {

using pipeline::AxisScale;
using pipeline::FigureSeries;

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

}  // namespace elaston::charts
