// FigureChart: the data model under the renderer and the live charts (raw data kept, filtered copy drawn,
// in-place updates, styles, legend placement, bad input).
#include <gtest/gtest.h>

#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "charts/chart_style.h"
#include "charts/figure_chart.h"
#include "charts_test_util.h"

using namespace elaston;
using charts::FigureChart;
using pipeline::AxisScale;
using Style = pipeline::FigureSeries::Style;

namespace {

pipeline::FigureSpec twoSeries() {
  pipeline::FigureSpec spec;
  spec.xLabel = "x";
  spec.yLabel = "y";
  spec.series = {
      {"data", Style::Points, {0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 4.0, 9.0}, {0.1, 0.2, 0.0, NAN}, ""},
      {"law", Style::Line, {0.0, 1.5, 3.0}, {0.0, 2.25, 9.0}, {}, ""}};
  return spec;
}

}  // namespace

TEST(FigureChart, DrawsAFilteredCopyAndKeepsTheRawData) {
  FigureChart c;
  c.setSpec(twoSeries());
  ASSERT_EQ(c.figureSeriesCount(), 2);
  EXPECT_NE(qobject_cast<QScatterSeries*>(c.xySeries(0)), nullptr);
  EXPECT_NE(qobject_cast<QLineSeries*>(c.xySeries(1)), nullptr);
  EXPECT_EQ(c.xySeries(0)->count(), 4);
  EXPECT_EQ(c.errorBarCount(0), 2);  // errors 0 and NaN draw no bar
  EXPECT_EQ(c.errorBarCount(1), 0);  // lines have none

  c.setScales(AxisScale::Log, AxisScale::Log);  // x = 0 and y = 0 cannot be drawn
  EXPECT_EQ(qobject_cast<QLogValueAxis*>(c.xAxis()) != nullptr, true);
  EXPECT_EQ(c.xySeries(0)->count(), 3);
  EXPECT_EQ(c.xySeries(1)->count(), 2);
  EXPECT_EQ(c.errorBarCount(0), 1);
  EXPECT_EQ(c.figureSpec().series[0].x.size(), 4u);
  // The log axes span the points (1..9 in y, with the bar on y = 1) in whole or part decades.
  auto* y = qobject_cast<QLogValueAxis*>(c.yAxis());
  ASSERT_NE(y, nullptr);
  EXPECT_LE(y->min(), 0.8);
  EXPECT_GE(y->max(), 9.0);
  // The hidden linear axes are not shown.
  int visible = 0;
  for (QAbstractAxis* a : c.axes()) visible += a->isVisible() ? 1 : 0;
  EXPECT_EQ(visible, 2);

  c.setScales(AxisScale::Linear, AxisScale::Linear);
  EXPECT_NE(qobject_cast<QValueAxis*>(c.yAxis()), nullptr);
  EXPECT_EQ(c.xySeries(0)->count(), 4);
}

TEST(FigureChart, RangesFollowThePointsNotTheLaws) {
  FigureChart c;
  pipeline::FigureSpec spec = twoSeries();
  spec.series[1].y = {0.0, 1e6, 9.0};  // a law that runs off (diverges at some x)
  c.setSpec(spec);
  auto* y = qobject_cast<QValueAxis*>(c.yAxis());
  ASSERT_NE(y, nullptr);
  EXPECT_LT(y->max(), 12.0);
  EXPECT_GE(y->max(), 9.0);
  EXPECT_LT(y->min(), 0.0);  // a point at 0 exactly: padded below so its marker shows whole
  // Fixed ranges win.
  c.setRanges(-1.0, 5.0, 0.0, 20.0);
  auto* x = qobject_cast<QValueAxis*>(c.xAxis());
  EXPECT_DOUBLE_EQ(x->min(), -1.0);
  EXPECT_DOUBLE_EQ(x->max(), 5.0);
  EXPECT_DOUBLE_EQ(y->max(), 20.0);
  // Only lines: they decide.
  spec.series.erase(spec.series.begin());
  spec.series[0].y = {0.0, 2.25, 9.0};
  c.setSpec(spec);
  y = qobject_cast<QValueAxis*>(c.yAxis());
  EXPECT_GE(y->max(), 9.0);
}

TEST(FigureChart, UpdatesInPlace) {
  FigureChart c;
  c.setSpec(twoSeries());
  QXYSeries* s = c.xySeries(0);
  int replaced = 0;
  QObject::connect(s, &QXYSeries::pointsReplaced, [&] { ++replaced; });
  c.setSeriesData(0, {1.0, 2.0}, {3.0, 4.0}, {0.5, 0.5});
  EXPECT_EQ(c.xySeries(0), s);
  EXPECT_EQ(replaced, 1);
  EXPECT_EQ(s->count(), 2);
  EXPECT_EQ(s->at(1), QPointF(2.0, 4.0));
  EXPECT_EQ(c.errorBarCount(0), 2);
  c.appendPoint(0, 3.0, 5.0);
  EXPECT_EQ(s->count(), 3);
  EXPECT_EQ(c.figureSpec().series[0].yError.size(), 3u);  // padded with NaN for the new point
  EXPECT_TRUE(std::isnan(c.figureSpec().series[0].yError[2]));
  EXPECT_EQ(c.errorBarCount(0), 2);
  EXPECT_THROW(c.setSeriesData(0, {1.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(c.setSeriesData(5, {}, {}), std::out_of_range);
  EXPECT_EQ(s->count(), 3);  // unchanged by the rejected update
}

TEST(FigureChart, StylesColoursAndLegend) {
  FigureChart c;
  pipeline::FigureSpec spec = twoSeries();
  spec.series.push_back({"", Style::Points, {1.0}, {1.0}, {}, "#123456"});
  spec.series.push_back({"second points", Style::Points, {2.0}, {2.0}, {}, ""});
  c.setSpec(spec);
  EXPECT_EQ(c.seriesColor(0), charts::paletteColor(0));
  EXPECT_EQ(c.seriesColor(1), charts::paletteColor(1));
  EXPECT_EQ(c.seriesColor(2), QColor("#123456"));
  // Points series take different marker shapes in turn.
  EXPECT_NE(qobject_cast<QScatterSeries*>(c.xySeries(0))->markerShape(),
            qobject_cast<QScatterSeries*>(c.xySeries(3))->markerShape());
  // The unnamed series has no legend entry.
  EXPECT_FALSE(c.legend()->markers(c.xySeries(2)).first()->isVisible());
  EXPECT_TRUE(c.legend()->markers(c.xySeries(3)).first()->isVisible());
  EXPECT_EQ(c.findFigureSeries("law"), 1);
  EXPECT_EQ(c.findFigureSeries("none"), -1);

  c.setLegendPlacement(charts::LegendPlacement::Top);
  EXPECT_TRUE(c.legend()->isAttachedToChart());
  EXPECT_EQ(c.legend()->alignment(), Qt::AlignTop);
  c.setLegendPlacement(charts::LegendPlacement::Hidden);
  EXPECT_FALSE(c.legend()->isVisible());
  c.setLegendPlacement(charts::LegendPlacement::Inside);
  EXPECT_FALSE(c.legend()->isAttachedToChart());
  EXPECT_TRUE(c.legend()->isVisible());

  c.removeFigureSeries(0);
  EXPECT_EQ(c.figureSeriesCount(), 3);
  EXPECT_EQ(c.figureSpec().series[0].name, "law");
  EXPECT_EQ(c.seriesColor(0), charts::paletteColor(0));  // colours follow the order

  pipeline::FigureSpec bad = twoSeries();
  bad.series[0].color = "#nothex";
  EXPECT_THROW(c.setSpec(bad), std::invalid_argument);
  EXPECT_EQ(c.figureSeriesCount(), 3);  // left as it was
}

TEST(FigureChart, InsideLegendAvoidsThePoints) {
  // Points along the top edge from the left to the middle: the legend must not go top left or top right
  // over them if a corner is free.
  FigureChart c;
  c.resize(800, 600);
  pipeline::FigureSpec spec;
  pipeline::FigureSeries pts{"points", Style::Points, {}, {}, {}, ""};
  for (int i = 0; i <= 20; ++i) {
    pts.x.push_back(i / 20.0);
    pts.y.push_back(1.0);  // a row along the top
  }
  spec.series = {pts};
  spec.yMin = 0.0;
  spec.yMax = 1.05;
  c.setSpec(spec);
  c.updateLegendPlacement();
  const QRectF area = c.plotArea();
  ASSERT_FALSE(area.isEmpty());
  const QRectF lg = c.legend()->geometry();
  EXPECT_GT(lg.top(), area.center().y()) << "legend over the points at the top";
}

TEST(FigureChart, InsideLegendAvoidsTheErrorBars) {
  // The sweep tab's <E> against 1/beta: points low on the left, one far right whose error bar reaches up
  // into the top-right corner. The legend used to go there, over the bar (only the markers were
  // counted); the top-left corner is free.
  FigureChart c;
  c.resize(600, 340);
  pipeline::FigureSpec spec;
  pipeline::FigureSeries pts{"samples",           Style::Points,       {0.0, 0.007, 0.058},
                             {0.0, 0.005, 0.044}, {0.0, 0.003, 0.021}, ""};
  spec.series = {pts};
  spec.xMin = 0.0;
  spec.xMax = 0.06;
  spec.yMin = 0.0;
  spec.yMax = 0.066;
  c.setSpec(spec);
  c.updateLegendPlacement();
  const QRectF area = c.plotArea();
  ASSERT_FALSE(area.isEmpty());
  const QRectF lg = c.legend()->geometry();
  EXPECT_LT(lg.center().x(), area.center().x()) << "legend over the right-hand point's error bar";
  EXPECT_LT(lg.center().y(), area.center().y()) << "legend over the points at the bottom left";
}

TEST(FigureChart, ARangeChangedByDecadesNeverLaysOutMoreThanAFewTicks) {
  // The live energy histogram going from E ~ 1e-4 to E ~ 10 in one update (a fast relaxation to 100x
  // the pressure while the fits lagged behind): the new range was set under the old tick interval, and
  // QtCharts laid out 1e5 tick labels at once (the window froze for ~150 s). Every range the axis
  // takes is checked against the interval in place at that moment; then the other way round.
  FigureChart c;
  c.resize(800, 600);
  pipeline::FigureSpec spec;
  pipeline::FigureSeries pts{"points", Style::Points, {0.0, 0.5e-4, 1e-4}, {1.0, 2.0, 3.0}, {}, ""};
  spec.series = {pts};
  c.setSpec(spec);
  auto* x = qobject_cast<QValueAxis*>(c.axes(Qt::Horizontal).value(0));
  ASSERT_NE(x, nullptr);
  double most = 0;
  QObject::connect(x, &QValueAxis::rangeChanged, [&](qreal lo, qreal hi) {
    if (x->tickInterval() > 0) most = std::max(most, (hi - lo) / x->tickInterval());
  });
  QObject::connect(x, &QValueAxis::tickIntervalChanged, [&](qreal step) {
    if (step > 0) most = std::max(most, (x->max() - x->min()) / step);
  });
  c.setSeriesData(0, {0.0, 5.0, 10.0}, {1.0, 2.0, 3.0});
  EXPECT_LT(most, 20.0) << "ticks laid out at once going up";
  EXPECT_NEAR(x->max(), 10.5, 1.0);
  most = 0;
  c.setSeriesData(0, {0.0, 0.5e-4, 1e-4}, {1.0, 2.0, 3.0});
  EXPECT_LT(most, 20.0) << "ticks laid out at once going down";
  EXPECT_LT(x->max(), 2e-4);
}
