// The two items FigureChart draws over QtCharts' own: the error bars of its Points series and the frame
// round the plot area. Private to the chart (figure_chart*.cpp); they read its drawing state as friends.
#pragma once

#include <QGraphicsItem>
#include <QRectF>

#include "charts/figure_chart.h"

namespace elaston::charts {

/// An item over the plot area of a FigureChart: its bounds are the plot area grown by `margin` pixels, and
/// the chart calls geometryChanged() when the plot area moves or changes size.
class PlotAreaItem : public QGraphicsItem {
 public:
  PlotAreaItem(FigureChart* chart, double z, double margin);
  QRectF boundingRect() const override {
    return chart_->plotArea().adjusted(-margin_, -margin_, margin_, margin_);
  }
  void geometryChanged() {
    prepareGeometryChange();
    update();
  }

 protected:
  FigureChart* chart_;

 private:
  double margin_;
};

/// Vertical error bars of every Points series, drawn through the chart's own mapping (so they sit exactly
/// on the markers) and clipped to the plot area. A bar reaching <= 0 on a log axis runs to the bottom edge
/// without a cap there.
class ErrorBarItem : public PlotAreaItem {
 public:
  explicit ErrorBarItem(FigureChart* chart);
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
};

/// The black frame around the plot area (all four sides, as in a journal figure), over the series.
class FrameItem : public PlotAreaItem {
 public:
  explicit FrameItem(FigureChart* chart);
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
};

}  // namespace elaston::charts
