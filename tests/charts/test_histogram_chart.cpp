// HistogramChart: axis modes keep the data and swap the axis types, updates are replace()s, fitted
// curves come from the stats fits, export goes through the renderer.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChartView>
#include <QImage>
#include <QLogValueAxis>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QToolButton>
#include <QValueAxis>
#include <cmath>

#include "charts/histogram_chart.h"
#include "charts_test_data.h"
#include "charts_test_util.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/sampling.h"

using namespace elaston;
using charts::AxisMode;
using charts::HistogramChart;

namespace {

QAbstractAxis::AxisType typeOf(QAbstractAxis* a) {
  return a ? a->type() : QAbstractAxis::AxisTypeNoAxis;
}

int positiveCount(const std::vector<double>& v) {
  int n = 0;
  for (double x : v) n += x > 0.0 ? 1 : 0;
  return n;
}

void saveGrab(QWidget& w, const char* name) {
  const QByteArray dir = qgetenv("ELASTON_CHARTS_TEST_OUT");
  if (!dir.isEmpty()) w.grab().save(QString::fromLocal8Bit(dir) + u'/' + QString::fromLatin1(name));
}

}  // namespace

TEST(HistogramChart, AxisModesKeepTheDataAndSwapTheAxisTypes) {
  HistogramChart w;
  w.resize(800, 520);
  w.show();
  // Five bins, one empty (density 0): drawn on linear axes, left out (not lost) on a log axis.
  const std::vector<double> x = {0.1, 0.3, 0.5, 0.7, 0.9}, y = {2.0, 1.0, 0.0, 0.25, 0.125},
                            e = {0.2, 0.1, 0.0, 0.05, 0.04};
  w.setHistogramData(x, y, e);
  w.setCurve("law", {0.05, 0.5, 1.0}, {3.0, 0.5, 0.1});
  QApplication::processEvents();
  ASSERT_EQ(w.axisMode(), AxisMode::LinLog);  // the default: the letter's figures
  EXPECT_EQ(typeOf(w.chart()->xAxis()), QAbstractAxis::AxisTypeValue);
  EXPECT_EQ(typeOf(w.chart()->yAxis()), QAbstractAxis::AxisTypeLogValue);
  EXPECT_EQ(w.chart()->xySeries(0)->count(), 4);

  int modeChanges = 0;
  QObject::connect(&w, &HistogramChart::axisModeChanged, [&](AxisMode) { ++modeChanges; });
  w.modeButton(AxisMode::Linear)->click();  // the switch above the chart
  EXPECT_EQ(w.axisMode(), AxisMode::Linear);
  EXPECT_EQ(typeOf(w.chart()->xAxis()), QAbstractAxis::AxisTypeValue);
  EXPECT_EQ(typeOf(w.chart()->yAxis()), QAbstractAxis::AxisTypeValue);
  EXPECT_EQ(w.chart()->xySeries(0)->count(), 5);
  EXPECT_EQ(w.chart()->errorBarCount(0), 4);

  w.setAxisMode(AxisMode::LogLog);
  EXPECT_TRUE(w.modeButton(AxisMode::LogLog)->isChecked());
  EXPECT_EQ(typeOf(w.chart()->xAxis()), QAbstractAxis::AxisTypeLogValue);
  EXPECT_EQ(typeOf(w.chart()->yAxis()), QAbstractAxis::AxisTypeLogValue);
  EXPECT_EQ(w.chart()->xySeries(0)->count(), 4);
  EXPECT_EQ(w.chart()->xySeries(1)->count(), 3);
  EXPECT_EQ(modeChanges, 2);
  QApplication::processEvents();
  saveGrab(w, "histogram_modes_loglog.png");

  w.setAxisMode(AxisMode::Linear);
  const auto& spec = w.chart()->figureSpec();
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_EQ(spec.series[0].x, x);
  EXPECT_EQ(spec.series[0].y, y);
  EXPECT_EQ(spec.series[0].yError, e);
  EXPECT_EQ(w.chart()->xySeries(0)->count(), 5);
  EXPECT_EQ(w.chart()->xySeries(0)->at(2), QPointF(0.5, 0.0));
  EXPECT_EQ(w.figureSpec().xScale, pipeline::AxisScale::Linear);
  EXPECT_EQ(w.figureSpec().yScale, pipeline::AxisScale::Linear);
}

TEST(HistogramChart, UpdatesReplaceTheSeriesInPlace) {
  HistogramChart w;
  w.resize(640, 420);
  w.show();
  const auto energies = charts_test::boseEinsteinEnergies(5000);
  w.setHistogram(charts_test::energyHistogram(energies));
  QXYSeries* s = w.chart()->xySeries(0);
  int replaced = 0, added = 0;
  QObject::connect(s, &QXYSeries::pointsReplaced, [&] { ++replaced; });
  QObject::connect(s, &QXYSeries::pointAdded, [&](int) { ++added; });
  for (int k = 1; k <= 3; ++k) {
    const auto h =
        charts_test::energyHistogram(charts_test::boseEinsteinEnergies(1000 * k, 100 + k), 20 + 10 * k);
    w.setHistogram(h);
    EXPECT_EQ(w.chart()->xySeries(0), s) << "the series must be kept, not recreated";
    std::vector<double> d;
    for (std::size_t i = 0; i < h.size(); ++i) d.push_back(h.density(i));
    EXPECT_EQ(s->count(), positiveCount(d));  // lin-log: empty bins left out
  }
  EXPECT_EQ(replaced, 3);
  EXPECT_EQ(added, 0);
}

TEST(HistogramChart, FittedLawsFromTheStatsFits) {
  HistogramChart w;
  w.resize(800, 520);
  w.setLabels("Elastic energy per contact", "E", "P(E)");
  const auto energies = charts_test::boseEinsteinEnergies(20000);
  const auto h = charts_test::energyHistogram(energies);
  w.setHistogram(h);
  const auto be = stats::fitHistogram(h, stats::ModelKind::BoseEinstein);
  const auto mb = stats::fitHistogram(h, stats::ModelKind::MaxwellBoltzmann);
  ASSERT_TRUE(be.ok) << be.message;
  ASSERT_TRUE(mb.ok) << mb.message;
  w.setFitCurves(be, mb);
  EXPECT_EQ(w.curveNames(), (std::vector<std::string>{HistogramChart::kBoseEinsteinCurve,
                                                      HistogramChart::kMaxwellBoltzmannCurve}));
  const auto& spec = w.chart()->figureSpec();
  // The BE curve is A P_BE(E): at E = 1 (about five bins in) it is within a few percent of the histogram.
  const auto& c = spec.series[1];
  std::size_t k = 0;
  while (c.x[k] < 1.0) ++k;
  const double expected = be.amplitude * stats::BoseEinsteinEnergy(be.beta, be.mu).pdf(c.x[k]);
  EXPECT_NEAR(c.y[k], expected, 1e-12 * expected);
  std::size_t bin = 0;
  while (h.upperEdge(bin) < c.x[k]) ++bin;
  EXPECT_NEAR(c.y[k], h.density(bin), 0.1 * h.density(bin));
  // Curves are sampled in ln E too: on log-log axes they reach well below the first bin centre.
  w.setAxisMode(AxisMode::LogLog);
  EXPECT_GT(w.chart()->xySeries(1)->count(), 150);
  EXPECT_LT(w.chart()->xySeries(1)->at(0).x(), 0.5 * h.center(0));

  // The unbinned fits in the same way (normalised laws); a failed fit removes its curve.
  w.setFitCurves(stats::compareModels(energies));
  EXPECT_EQ(w.curveNames().size(), 2u);
  stats::HistogramFit failed = mb;
  failed.ok = false;
  w.setFitCurves(be, failed);
  EXPECT_EQ(w.curveNames(), std::vector<std::string>{HistogramChart::kBoseEinsteinCurve});
  w.setFitCurves(be, mb);
  w.show();
  QApplication::processEvents();
  saveGrab(w, "histogram_widget_loglog.png");
  w.setAxisMode(AxisMode::LinLog);
  QApplication::processEvents();
  saveGrab(w, "histogram_widget_linlog.png");
}

TEST(HistogramChart, ExportsThroughTheRenderer) {
  QTemporaryDir tmp;
  const QByteArray keep = qgetenv("ELASTON_CHARTS_TEST_OUT");
  const QString dir = keep.isEmpty() ? tmp.path() : QString::fromLocal8Bit(keep);
  HistogramChart w;
  w.setLabels("Contact energies (BE sample, n = 20000)", "E", "P(E)");
  const auto energies = charts_test::boseEinsteinEnergies(20000);
  const auto h = charts_test::energyHistogram(energies);
  w.setHistogram(h);
  w.setFitCurves(stats::fitHistogram(h, stats::ModelKind::BoseEinstein),
                 stats::fitHistogram(h, stats::ModelKind::MaxwellBoltzmann));
  for (AxisMode m : {AxisMode::Linear, AxisMode::LinLog, AxisMode::LogLog}) {
    w.setAxisMode(m);
    const QString base = dir + "/histogram_" + charts::toString(m);
    w.exportFigure((base + ".png").toStdString(), (base + ".svg").toStdString(), 900, 600);
    const QImage im(base + ".png");
    ASSERT_EQ(im.size(), QSize(900, 600)) << base.toStdString();
    // The histogram's colour (palette 0) and the BE curve's (palette 1) are in the figure.
    EXPECT_GT(charts_test::countNear(im, w.chart()->seriesColor(0)), 100);
    EXPECT_GT(charts_test::countTinted(im, w.chart()->seriesColor(1)), 100);
    QSvgRenderer svg(base + ".svg");
    EXPECT_TRUE(svg.isValid());
    EXPECT_EQ(svg.viewBox(), QRect(0, 0, 900, 600));
  }
}

// The window's live view: a histogram and its two fitted laws replaced a few times a second, each update
// drawn. Every update shows its own data and its own fits in the series drawn from the start. How long an
// update takes is bench/gui's to measure (docs/performance.md), not a test's.
TEST(HistogramChart, ALiveSequenceOfUpdatesShowsEachHistogramAndItsOwnFits) {
  HistogramChart w;
  w.resize(800, 520);
  w.show();
  QApplication::processEvents();
  QXYSeries* drawn = w.chart()->xySeries(0);
  for (int k = 0; k < 10; ++k) {
    const auto h = charts_test::energyHistogram(charts_test::boseEinsteinEnergies(4000, 50 + k), 200);
    const auto be = stats::fitHistogram(h, stats::ModelKind::BoseEinstein);
    const auto mb = stats::fitHistogram(h, stats::ModelKind::MaxwellBoltzmann);
    ASSERT_TRUE(be.ok && mb.ok) << be.message << mb.message;
    w.setHistogram(h);
    w.setFitCurves(be, mb);
    w.chartView()->viewport()->repaint();  // draw it, as the screen would
    const auto& spec = w.chart()->figureSpec();
    ASSERT_EQ(spec.series.size(), 3u) << "update " << k;
    std::vector<double> density;
    for (std::size_t i = 0; i < h.size(); ++i) density.push_back(h.density(i));
    EXPECT_EQ(spec.series[0].y, density) << "update " << k;
    if (k == 0) drawn = w.chart()->xySeries(0);
    EXPECT_EQ(w.chart()->xySeries(0), drawn) << "update " << k << ": the series must be kept, not recreated";
    EXPECT_EQ(drawn->count(), positiveCount(density)) << "update " << k;  // lin-log: empty bins left out
    // Both curves are this update's fits: A P(E) with its own A, beta and mu, at a point near E = 1.
    EXPECT_EQ(w.curveNames(), (std::vector<std::string>{HistogramChart::kBoseEinsteinCurve,
                                                        HistogramChart::kMaxwellBoltzmannCurve}));
    for (std::size_t c = 1; c <= 2; ++c) {
      const auto& fit = c == 1 ? be : mb;
      const auto& curve = spec.series[c];
      std::size_t j = 0;
      while (j + 1 < curve.x.size() && curve.x[j] < 1.0) ++j;
      const double expected =
          c == 1 ? fit.amplitude * stats::BoseEinsteinEnergy(fit.beta, fit.mu).pdf(curve.x[j])
                 : fit.amplitude * stats::MaxwellBoltzmannEnergy(fit.beta).pdf(curve.x[j]);
      EXPECT_NEAR(curve.y[j], expected, 1e-12 * expected) << "update " << k << ", curve " << c;
    }
  }
}

TEST(HistogramChart, ForceHistogramWithTheLettersForceFit) {
  const double kn = 1e4;
  const auto energies = charts_test::boseEinsteinEnergies(20000);
  const auto forces = stats::forcesFromEnergies(energies, kn);
  stats::HistogramOptions o;
  o.bins = 50;
  o.lo = 0.0;
  const auto fh = stats::Histogram::fromData(forces, o);
  const auto eh = charts_test::energyHistogram(energies);
  const auto be = stats::fitLetterProcedure(fh, eh, stats::ModelKind::BoseEinstein, kn);
  const auto mb = stats::fitLetterProcedure(fh, eh, stats::ModelKind::MaxwellBoltzmann, kn);
  ASSERT_TRUE(be.forceFit.ok) << be.forceFit.message;
  HistogramChart w;
  w.setLabels("Contact forces", "F", "P(F)");
  w.setHistogram(fh, "forces");
  EXPECT_THROW(w.setFitCurves(be.forceFit, mb.forceFit), std::invalid_argument);  // a force law needs kn
  w.setFitCurves(be.forceFit, mb.forceFit, kn);
  ASSERT_EQ(w.curveNames().size(), 2u);
  // A P_F(F) of the fitted force law, near the histogram where the data are dense.
  const auto& c = w.chart()->figureSpec().series[1];
  const stats::BoseEinsteinForce law(stats::BoseEinsteinEnergy(be.forceFit.beta, be.forceFit.mu), kn);
  const double fMean = law.mean();
  std::size_t k = 0;
  while (c.x[k] < fMean) ++k;
  EXPECT_NEAR(c.y[k], be.forceFit.amplitude * law.pdf(c.x[k]), 1e-12 * c.y[k]);
  std::size_t bin = 0;
  while (fh.upperEdge(bin) < c.x[k]) ++bin;
  EXPECT_NEAR(c.y[k], fh.density(bin), 0.1 * fh.density(bin));
  EXPECT_EQ(w.chart()->figureSpec().series[0].name, "forces");
}
