// The two items FigureChart draws over QtCharts' own: the error bars of its Points series and the frame
// round the plot area. Private to the chart (figure_chart*.cpp); they read its drawing state as friends.
#pragma once

#include <QGraphicsItem>
#include <QRectF>

#include "charts/figure_chart.h"

namespace elaston::charts {

/// Vertical error bars of every Points series, drawn through the chart's own mapping (so they sit exactly
/// on the markers) and clipped to the plot area. A bar reaching <= 0 on a log axis runs to the bottom edge
/// without a cap there.
class ErrorBarItem : public QGraphicsItem {
 public:
  explicit ErrorBarItem(FigureChart* chart);
  QRectF boundingRect() const override { return chart_->plotArea().adjusted(-2, -2, 2, 2); }
  void geometryChanged() {
    prepareGeometryChange();
    update();
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;

 private:
  FigureChart* chart_;
};

/// The black frame around the plot area (all four sides, as in a journal figure), over the series.
class FrameItem : public QGraphicsItem {
 public:
  explicit FrameItem(FigureChart* chart);
  QRectF boundingRect() const override { return chart_->plotArea().adjusted(-4, -4, 4, 4); }
  void geometryChanged() {
    prepareGeometryChange();
    update();
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;

 private:
  FigureChart* chart_;
};

}  // namespace elaston::charts
