// SweepChart: samples are appended as they finish, the line <E> against 1/beta follows them.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChartView>
#include <QImage>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <cmath>

#include "charts/sweep_chart.h"
#include "charts_test_data.h"
#include "charts_test_util.h"
#include "elaston/stats/ensemble.h"

using namespace elaston;
using charts::SweepChart;
using charts::SweepPoint;
using Panel = SweepChart::Panel;

namespace {

/// On the exact line <E> = 0.02 + 0.77 / beta.
SweepPoint point(double work, double beta) {
  SweepPoint p;
  p.work = work;
  p.beta = beta;
  p.betaError = 0.03 * beta;
  p.meanEnergy = 0.02 + 0.77 / beta;
  p.meanEnergyError = 0.005;
  return p;
}

void saveGrab(QWidget& w, const char* name) {
  const QByteArray dir = qgetenv("ELASTON_CHARTS_TEST_OUT");
  if (!dir.isEmpty()) w.grab().save(QString::fromLocal8Bit(dir) + u'/' + QString::fromLatin1(name));
}

}  // namespace

TEST(SweepChart, PanelsGoOneAboveTheOtherWhenTheWidgetIsTall) {
  SweepChart w;
  w.resize(1000, 420);
  w.show();
  QApplication::processEvents();
  EXPECT_TRUE(w.sideBySide());
  const QRect b = w.chartView(Panel::BetaVsWork)->geometry(),
              e = w.chartView(Panel::EnergyVsInverseBeta)->geometry();
  EXPECT_LT(b.right(), e.left());
  // The window's sweep tab at 1280 px: ~590 x 680. Side by side each panel was 290 px wide, and the
  // legend of the second as wide as its plot, over the points.
  w.resize(590, 680);
  QApplication::processEvents();
  EXPECT_FALSE(w.sideBySide());
  const QRect b2 = w.chartView(Panel::BetaVsWork)->geometry(),
              e2 = w.chartView(Panel::EnergyVsInverseBeta)->geometry();
  EXPECT_LT(b2.bottom(), e2.top());
  EXPECT_GT(e2.width(), 500);
  // Wider than tall but too narrow for two panels (a small window): they stack too, and the widget asks
  // for one panel's width only (it asked for two, which made the window at least 1253 px wide).
  w.resize(500, 300);
  QApplication::processEvents();
  EXPECT_FALSE(w.sideBySide());
  EXPECT_LE(w.minimumSizeHint().width(), 300);
  EXPECT_GE(w.chartView(Panel::BetaVsWork)->width(), 280);
}

TEST(SweepChart, AppendsPointsAsSamplesFinish) {
  SweepChart w;
  w.resize(1000, 420);
  w.show();
  QXYSeries* beta = w.chart(Panel::BetaVsWork)->xySeries(0);
  QXYSeries* energy = w.chart(Panel::EnergyVsInverseBeta)->xySeries(0);
  int added = 0, replaced = 0;
  QObject::connect(beta, &QXYSeries::pointAdded, [&](int) { ++added; });
  QObject::connect(beta, &QXYSeries::pointsReplaced, [&] { ++replaced; });

  w.appendSample(point(0.0, 2.0));
  EXPECT_EQ(beta->count(), 1);
  EXPECT_FALSE(w.line().ok);  // one point: no line yet
  EXPECT_EQ(w.chart(Panel::EnergyVsInverseBeta)->xySeries(1)->count(), 0);

  w.appendSample(point(0.5, 3.0));
  w.appendSample(point(1.2, 4.5));
  EXPECT_EQ(added, 3);
  EXPECT_EQ(replaced, 0);  // appended, not rebuilt
  EXPECT_EQ(beta->count(), 3);
  EXPECT_EQ(energy->count(), 3);
  EXPECT_EQ(beta->at(2), QPointF(1.2, 4.5));
  EXPECT_NEAR(energy->at(1).x(), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(w.chart(Panel::BetaVsWork)->errorBarCount(0), 3);
  ASSERT_TRUE(w.line().ok);
  EXPECT_NEAR(w.line().slope, 0.77, 1e-12);
  EXPECT_NEAR(w.line().intercept, 0.02, 1e-12);
  // The fitted line spans the points and lies on <E> = 0.02 + 0.77 x, sampled densely: the panels have
  // logarithmic axes (beta; <E> and 1/beta), on which a straight line is a curve.
  EXPECT_EQ(w.chart(Panel::BetaVsWork)->yScale(), pipeline::AxisScale::Log);
  EXPECT_EQ(w.chart(Panel::EnergyVsInverseBeta)->xScale(), pipeline::AxisScale::Log);
  EXPECT_EQ(w.chart(Panel::EnergyVsInverseBeta)->yScale(), pipeline::AxisScale::Log);
  QXYSeries* line = w.chart(Panel::EnergyVsInverseBeta)->xySeries(1);
  ASSERT_GT(line->count(), 20);
  EXPECT_LT(line->at(0).x(), 1.0 / 4.5);
  EXPECT_GT(line->at(line->count() - 1).x(), 1.0 / 2.0);
  for (int i = 0; i < line->count(); ++i) EXPECT_NEAR(line->at(i).y(), 0.02 + 0.77 * line->at(i).x(), 1e-12);
  EXPECT_NE(w.chart(Panel::EnergyVsInverseBeta)->figureSpec().series[1].name.find("slope 0.77"),
            std::string::npos);

  // A sample whose fit failed (beta NaN) is kept but not drawn.
  SweepPoint bad = point(2.0, NAN);
  w.appendSample(bad);
  EXPECT_EQ(w.samples().size(), 4u);
  EXPECT_EQ(beta->count(), 3);
  EXPECT_EQ(energy->count(), 3);
  EXPECT_NEAR(w.line().slope, 0.77, 1e-12);

  w.appendSample(point(2.5, 6.0));
  EXPECT_EQ(beta->count(), 4);
  QApplication::processEvents();
  saveGrab(w, "sweep_widget.png");

  w.clear();
  EXPECT_EQ(beta->count(), 0);
  EXPECT_FALSE(w.line().ok);
}

TEST(SweepChart, EnsembleAndExport) {
  // Three pressures, two packings each: energies from BE laws with beta growing with the pressure index.
  std::vector<stats::EnsembleSample> samples;
  int id = 0;
  for (int k = 0; k < 3; ++k) {
    for (int s = 0; s < 2; ++s) {
      stats::Rng rng(static_cast<std::uint64_t>(10 * k + s + 1));
      stats::EnsembleSample e;
      e.pressure = 1e-4 * (k + 1);
      e.volume = 1000.0 - 5.0 * k - 0.1 * s;
      e.energies = stats::sampleBoseEinstein(stats::BoseEinsteinEnergy(2.0 + 2.0 * k, -0.01), 3000, rng);
      e.sampleId = id++;
      samples.push_back(std::move(e));
    }
  }
  stats::EnsembleOptions o;
  o.letterFits = false;
  const auto analysis = stats::analyseEnsemble(samples, o);
  ASSERT_EQ(analysis.pressures.size(), 3u);

  SweepChart w;
  w.setEnsemble(analysis);
  EXPECT_EQ(w.chart(Panel::BetaVsWork)->xySeries(0)->count(), 3);
  EXPECT_EQ(w.chart(Panel::EnergyVsInverseBeta)->xySeries(0)->count(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(w.chart(Panel::BetaVsWork)->xySeries(0)->at(k).y(),
                     analysis.pressures[static_cast<std::size_t>(k)].pooled.ml.boseEinstein.beta);
  }
  ASSERT_TRUE(w.line().ok);
  EXPECT_DOUBLE_EQ(w.line().slope, analysis.meanEnergyVsInverseBeta.slope);

  QTemporaryDir tmp;
  const QByteArray keep = qgetenv("ELASTON_CHARTS_TEST_OUT");
  const QString dir = keep.isEmpty() ? tmp.path() : QString::fromLocal8Bit(keep);
  w.setLabels("W", "β", "<E>", "1/β");
  // Titled panels; "<E>" in a title must not break the SVG (QSvgGenerator's <title> is not escaped).
  EXPECT_EQ(w.figureSpec(Panel::EnergyVsInverseBeta).title, "<E> against 1/β");
  for (auto [panel, name] :
       {std::pair{Panel::BetaVsWork, "sweep_beta"}, std::pair{Panel::EnergyVsInverseBeta, "sweep_energy"}}) {
    const QString base = dir + u'/' + QString::fromLatin1(name);
    w.exportFigure(panel, (base + ".png").toStdString(), (base + ".svg").toStdString(), 700, 500);
    const QImage im(base + ".png");
    ASSERT_EQ(im.size(), QSize(700, 500));
    EXPECT_GT(charts_test::countNear(im, w.chart(panel)->seriesColor(0)), 50);
    EXPECT_TRUE(QSvgRenderer(base + ".svg").isValid());
  }
}
