// The workbench window end to end, on screen (Xvfb): start-up sample, a small sample run to equilibrium
// with finite fits on the charts, live pressure changes, rebuilds, exports, save and open, a screenshot
// against a committed baseline, the 3D view with its colour bar, refused values, and a sweep run from the
// window. A running sample's frames, fits and shutdown: test_workbench_run.cpp.
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <memory>

#include "charts/chart_style.h"
#include "charts/fit_table.h"
#include "charts/histogram_chart.h"
#include "charts/sweep_chart.h"
#include "elaston/sample.h"
#include "elaston/view3d/force_network_view.h"
#include "pipeline/files.h"
#include "window/control_panel.h"
#include "window/main_window.h"
#include "window/session_controller.h"
#include "workbench_fixture.h"

using namespace elaston;
using namespace elaston::window;
using namespace gui_test;

TEST_F(Workbench, StartsWithThePaperPresetsFirstSampleReadyToRun) {
  const SessionSetup expected = presetSetup("paper");
  const SessionSetup shown = w->currentSetup();
  EXPECT_EQ(shown.task.id, expected.task.id);
  EXPECT_EQ(shown.task.seed, expected.task.seed);
  EXPECT_EQ(shown.task.pressure, expected.experiment.pressures().front());
  EXPECT_EQ(w->shownFrame()->status.spheres, static_cast<std::int64_t>(spheresOf(expected)));
  EXPECT_FALSE(w->shownFrame()->status.running);
  EXPECT_EQ(w->shownFrame()->status.step, 0);
  EXPECT_TRUE(w->action(MainWindow::Action::Run)->isEnabled());
  EXPECT_EQ(w->controlPanel()->pressureBox()->value(), shown.task.pressure);
  EXPECT_EQ(w->controlPanel()->keepBox()->value(), 0.8);
  EXPECT_EQ(w->controlPanel()->sizeBox()->value(), 10.0);
  EXPECT_EQ(w->action(MainWindow::Action::Run)->shortcut(), QKeySequence(QStringLiteral("Ctrl+R")));
  EXPECT_EQ(w->action(MainWindow::Action::Open)->shortcut(), QKeySequence(QKeySequence::Open));
  EXPECT_EQ(w->action(MainWindow::Action::Quit)->shortcut(), QKeySequence(QKeySequence::Quit));
}

// A laptop screen: 1280 px at 125% scaling is 1024 logical pixels. The window used to need 1253 (a group
// box's long title and the sweep panels side by side set its minimum); now it fits, and every tab's
// content fits across the tab.
TEST_F(Workbench, FitsALaptopScreen) {
  EXPECT_LE(w->minimumSizeHint().width(), 1024);
  w->resize(1024, 680);
  QApplication::processEvents();
  EXPECT_EQ(w->width(), 1024);
  for (int t = 0; t < w->tabs()->count(); ++t) {
    w->tabs()->setCurrentIndex(t);
    QApplication::processEvents();
    QWidget* page = w->tabs()->currentWidget();
    EXPECT_LE(page->minimumSizeHint().width(), page->width()) << "tab " << t;
  }
  w->tabs()->setCurrentIndex(0);
}

TEST_F(Workbench, RunsASmallSampleToEquilibriumAndTheChartsHoldFiniteFits) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  const auto& fr = *w->shownFrame();
  EXPECT_LT(fr.status.unbalancedForce, w->currentSetup().experiment.config.tolerances.unbalancedForce);
  EXPECT_DOUBLE_EQ(fr.status.progress, 1.0);
  // The packing in a line under the view: phi, z, the load-bearing network's z and excess coordination
  // (>= 0: the relaxed packing is rigid) and the rattlers, from the shown frame.
  {
    ASSERT_TRUE(fr.snapshot);
    const Observables& o = fr.snapshot->observables;
    const QString text = w->packingLabel()->text();
    EXPECT_TRUE(text.contains(QStringLiteral("φ\u00a0=\u00a0") + charts::formatNumber(o.packingFraction, 4)))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("load-bearing: z\u00a0=\u00a0") +
                              charts::formatNumber(o.coordinationNonRattler, 3)))
        << text.toStdString();
    ASSERT_TRUE(std::isfinite(o.excessCoordination));
    EXPECT_GE(o.excessCoordination, 0.0);
    EXPECT_TRUE(
        text.contains(QStringLiteral("ΔZ\u00a0=\u00a0") + charts::formatNumber(o.excessCoordination, 2)))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("%1\u00a0rattlers").arg(o.rattlers))) << text.toStdString();
    EXPECT_LE(w->packingLabel()->minimumSizeHint().width(), 200) << "it wraps, it does not widen the window";
  }
  const LiveFits& f = *w->shownFits();
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_TRUE(std::isfinite(f.energyModels.boseEinstein.beta) && f.energyModels.boseEinstein.beta > 0);
  EXPECT_TRUE(std::isfinite(f.energyModels.maxwellBoltzmann.beta) &&
              f.energyModels.maxwellBoltzmann.beta > 0);
  // The energy chart: the histogram and both fitted laws, with finite points.
  const auto spec = w->energyChart()->figureSpec();
  ASSERT_GE(spec.series.size(), 3u);
  EXPECT_GT(spec.series[0].x.size(), 3u);
  const auto names = w->energyChart()->curveNames();
  EXPECT_NE(std::find(names.begin(), names.end(), charts::HistogramChart::kBoseEinsteinCurve), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), charts::HistogramChart::kMaxwellBoltzmannCurve),
            names.end());
  int finite = 0;
  for (std::size_t i = 1; i < spec.series.size(); ++i)
    for (double y : spec.series[i].y) finite += std::isfinite(y) && y > 0;
  EXPECT_GT(finite, 50);
  EXPECT_GE(w->forceChart()->curveNames().size(), 1u);
  // The fit tables: BE, MB, gamma with finite AICc; the force laws.
  ASSERT_GE(w->energyFitTable()->rows().size(), 3u);
  for (const auto& r : w->energyFitTable()->rows()) {
    if (r.ok) {
      EXPECT_TRUE(std::isfinite(r.aicc)) << r.model;
    }
  }
  EXPECT_TRUE(std::isfinite(w->energyFitTable()->rows()[0].rSquared));
  EXPECT_GE(w->forceLawTable()->rows().size(), 5u);
  // The fits tab at the window's size: every column of both tables in view (the criteria used to sit
  // behind a sideways scroll bar).
  w->tabs()->setCurrentIndex(1);
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
  EXPECT_TRUE(w->energyFitTable()->fitsItsWidth());
  EXPECT_TRUE(w->forceLawTable()->fitsItsWidth());
  // On a 1024 x 680 screen every row of both tables is in view (the tab scrolls as a whole; each table
  // used to shrink to a row and a half behind its own scroll bar), and the status bar's progress text is
  // on one line.
  const QSize size = w->size();
  w->resize(1024, 680);
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
  EXPECT_TRUE(w->energyFitTable()->showsEveryRow());
  EXPECT_TRUE(w->forceLawTable()->showsEveryRow());
  auto* bar = w->statusBar()->findChild<QProgressBar*>();
  ASSERT_NE(bar, nullptr);
  EXPECT_GE(bar->width(), bar->fontMetrics().horizontalAdvance(bar->text()) + 8) << bar->width();
  w->resize(size);
  QCoreApplication::processEvents();
  w->tabs()->setCurrentIndex(0);
}

TEST_F(Workbench, ChangingThePressureLiveChangesTheFittedBeta) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  const double b1 = beta();
  const auto fit1 = w->shownFits()->energyModels;
  const auto n1 = w->shownFits()->contacts;
  const auto gen = w->shownFrame()->status.generation;
  const double p1 = w->shownFrame()->status.pressure;
  const auto step1 = w->shownFrame()->status.step;
  w->controlPanel()->pressureBox()->setValue(10 * p1);
  // Same sample (no rebuild), new target, relaxed again: the run stays armed at rest and starts again.
  ASSERT_TRUE(waitFrame(
      [&](const LiveFrame& f) {
        return f.status.pressure == 10 * p1 && f.status.step > step1 && !f.status.running &&
               f.status.status == RunStatus::Converged;
      },
      180000))
      << "last: p = " << w->shownFrame()->status.pressure << " step " << w->shownFrame()->status.step << " "
      << runStatusName(w->shownFrame()->status.status) << (w->shownFrame()->status.running ? " running" : "");
  waitFits();
  EXPECT_EQ(w->shownFrame()->status.generation, gen);
  EXPECT_NEAR(w->shownFrame()->status.meanStress, 10 * p1, 0.05 * 10 * p1);
  const double b2 = beta();
  const auto fit2 = w->shownFits()->energyModels;
  // Linear springs: F ~ p at a fixed contact network and E = F^2 / (2 Kn) ~ p^2, so beta (~ 1/<E>) falls
  // by about 100 for 10x the pressure: the exponent log(b1 / b2) / log(10) is 2. Measured on this sample
  // (p 1 -> 10, 259 -> 272 contacts): 1.947. The fits' standard errors (BE ML, ~8%) give +-0.05 on it,
  // an upper bound (both fits see the same packing, so their errors are correlated); the extra contacts
  // share the load and account for most of the shortfall (-2 log10(272 / 259) = -0.04). Asserted to
  // +-0.15 (3 sigma): E ~ p (exponent 1) or E ~ p^1.5 fails.
  const double exponent = std::log(b1 / b2) / std::log(10.0);
  const double exponentError =
      std::hypot(fit1.boseEinstein.betaError / b1, fit2.boseEinstein.betaError / b2) / std::log(10.0);
  std::printf("beta %g +- %g at p = %g (%zu contacts), %g +- %g at %g (%zu): exponent %.4f +- %.4f\n", b1,
              fit1.boseEinstein.betaError, p1, n1, b2, fit2.boseEinstein.betaError, 10 * p1,
              w->shownFits()->contacts, exponent, exponentError);
  EXPECT_NEAR(exponent, 2.0, 0.15) << "beta " << b1 << " at p = " << p1 << ", " << b2 << " at " << 10 * p1;
}

// True triaxial from the panel: sigma_z / p raised to 2 on the resting sample. The walls take the new
// loads and the sample relaxes to them: at equilibrium every wall stress is within the stopping rule's
// 1% of p * ratio, and the Love-Weber stress of the contacts carries the same anisotropy (to 5%: the
// contact sum and the walls' forces over their areas are two measures of one stress).
TEST_F(Workbench, ATrueTriaxialLoadSetInThePanelIsCarriedByTheWallsAndTheContacts) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  const auto gen = w->shownFrame()->status.generation;
  const auto step1 = w->shownFrame()->status.step;
  const double p = w->shownFrame()->status.pressure;
  w->controlPanel()->stressRatioBox(2)->setValue(2.0);
  EXPECT_EQ(w->currentSetup().experiment.stressRatio[2], 2.0);
  ASSERT_TRUE(waitFrame(
      [&](const LiveFrame& f) {
        return f.status.step > step1 && !f.status.running && f.status.status == RunStatus::Converged;
      },
      180000))
      << "not relaxed to the triaxial load; last step " << w->shownFrame()->status.step;
  const auto& o = w->shownFrame()->snapshot->observables;
  EXPECT_EQ(w->shownFrame()->status.generation, gen) << "the sample was rebuilt";
  const double want[3] = {p, p, 2 * p};
  for (int wall = 0; wall < 6; ++wall)
    EXPECT_NEAR(o.wallStress[static_cast<std::size_t>(wall)], want[wall / 2], 0.01 * want[wall / 2]) << wall;
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(o.stress[static_cast<std::size_t>(a)][static_cast<std::size_t>(a)], want[a], 0.05 * want[a])
        << "sigma_" << a << a;
  // A ratio the boxes can only show rounded (from a file) is kept as it is when something else changes.
  SessionSetup fine = w->controlPanel()->setup();
  fine.experiment.stressRatio = {1.0, 1.0, 1.23456};
  w->controlPanel()->setSetup(fine);
  w->controlPanel()->knBox()->setValue(2e4);
  EXPECT_EQ(w->controlPanel()->setup().experiment.stressRatio[2], 1.23456);
  // A ratio the experiment refuses (all zero) is refused in the panel and named.
  for (int a = 0; a < 3; ++a) w->controlPanel()->stressRatioBox(a)->setValue(0.0);
  const auto* message = w->controlPanel()->findChild<QLabel*>(QStringLiteral("panelMessage"));
  ASSERT_NE(message, nullptr);
  EXPECT_TRUE(message->text().contains("stressRatio")) << message->text().toStdString();
  EXPECT_GT(w->currentSetup().experiment.stressRatio[2], 0.0);
}

TEST_F(Workbench, ChangingTheThinningRebuildsTheSampleWithTheExpectedSpheres) {
  rebuildAt(5, 0.8);
  const auto n08 = w->shownFrame()->status.spheres;
  const auto gen = w->shownFrame()->status.generation;
  w->controlPanel()->keepBox()->setValue(0.5);
  ASSERT_TRUE(waitFrame([&](const LiveFrame& f) { return f.status.generation > gen; }, 60000));
  SessionSetup s = w->currentSetup();
  EXPECT_EQ(s.experiment.sample.keep, 0.5);
  EXPECT_EQ(w->shownFrame()->status.spheres, static_cast<std::int64_t>(spheresOf(s)));
  EXPECT_EQ(static_cast<std::int64_t>(w->shownFrame()->snapshot->positions.size()),
            w->shownFrame()->status.spheres);
  EXPECT_LT(w->shownFrame()->status.spheres, n08);
  EXPECT_NEAR(static_cast<double>(w->shownFrame()->status.spheres), 0.5 * 150, 25);  // L = 5: 150 sites
}

TEST_F(Workbench, ExportWritesReadablePngSvgCsvAndTheNetwork) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  const QString out = dir.filePath("export");
  ASSERT_EQ(w->exportCharts(out, 900, 650), QString());
  for (const char* stem : {"energy_histogram", "force_histogram"}) {
    QImage img(out + "/" + stem + ".png");
    ASSERT_FALSE(img.isNull()) << stem;
    EXPECT_EQ(img.size(), QSize(900, 650));
    EXPECT_GT(distinctColours(img), 20) << stem;
    QSvgRenderer svg(out + "/" + stem + ".svg");
    EXPECT_TRUE(svg.isValid()) << stem;
    EXPECT_EQ(svg.viewBox().size(), QSize(900, 650));
  }
  ASSERT_EQ(w->exportHistogramsCsv(out), QString());
  for (const char* stem : {"energy_histogram", "force_histogram"}) {
    const auto t = pipeline::parseCsv(pipeline::readFile((out + "/" + stem + ".csv").toStdString()), stem);
    EXPECT_GE(t.column("x"), 0);
    EXPECT_GT(t.rows.size(), 10u);
  }
  ASSERT_EQ(w->exportElastonsCsv(out + "/elastons.csv"), QString());
  const auto el = pipeline::parseCsv(pipeline::readFile((out + "/elastons.csv").toStdString()), "elastons");
  EXPECT_EQ(el.rows.size(), w->shownFrame()->snapshot->elastons.size());
  EXPECT_GE(el.column("energy"), 0);
  // The network for ParaView: a VTKHDF file (its content is checked with VTK's reader in
  // tests/statefile/test_network_file); a folder that does not exist is named.
  ASSERT_EQ(w->exportNetwork(out + "/network.vtkhdf"), QString());
  const std::string net = pipeline::readFile((out + "/network.vtkhdf").toStdString());
  EXPECT_EQ(net.rfind("\x89HDF\r\n\x1a\n", 0), 0u) << "not an HDF5 file";
  EXPECT_NE(net.find("UnstructuredGrid"), std::string::npos);
  EXPECT_TRUE(w->exportNetwork(dir.filePath("nope/network.vtkhdf")).contains("does not exist"));
  ASSERT_EQ(w->exportViewImage(out + "/view.png", 640, 480), QString());
  QImage view(out + "/view.png");
  ASSERT_FALSE(view.isNull());
  EXPECT_EQ(view.size(), QSize(640, 480));
  EXPECT_GT(distinctColours(view), 30);
}

TEST_F(Workbench, SaveThenOpenRestoresTheSameSample) {
  rebuildAt(5, 0.8);
  w->controlPanel()->stressRatioBox(2)->setValue(1.5);  // a true triaxial sample: the file keeps the load
  w->controlPanel()->stepSizeBox()->setValue(300);
  w->action(MainWindow::Action::Step)->trigger();
  ASSERT_TRUE(waitFrame([](const LiveFrame& f) { return f.status.step >= 300 && !f.status.running; }, 60000));
  const auto saved = *w->shownFrame();
  const QString path = dir.filePath("sample.h5");
  QSignalSpy spy(w.get(), &MainWindow::sampleSaved);
  w->saveSample(path);
  ASSERT_TRUE(spy.wait(30000));
  EXPECT_EQ(spy.at(0).at(0).toString(), path);
  EXPECT_EQ(spy.at(0).at(1).value<quint64>(), saved.status.stateHash);
  // Something else, then the file again.
  rebuildAt(6, 0.7);
  EXPECT_NE(w->shownFrame()->status.stateHash, saved.status.stateHash);
  const auto gen = w->shownFrame()->status.generation;
  ASSERT_EQ(w->openSample(path), QString());
  ASSERT_TRUE(waitFrame([&](const LiveFrame& f) { return f.status.generation > gen; }, 30000));
  EXPECT_EQ(w->shownFrame()->status.stateHash, saved.status.stateHash);
  EXPECT_EQ(w->shownFrame()->status.step, saved.status.step);
  EXPECT_EQ(w->shownFrame()->status.spheres, saved.status.spheres);
  EXPECT_EQ(w->controlPanel()->sizeBox()->value(), 5.0);
  EXPECT_EQ(w->controlPanel()->keepBox()->value(), 0.8);
  EXPECT_EQ(w->controlPanel()->stressRatioBox(2)->value(), 1.5);
  EXPECT_EQ(w->currentSetup().experiment.stressRatio[2], 1.5);
  EXPECT_EQ(w->shownFrame()->status.pressure, saved.status.pressure);
  // And it continues: the opened sample relaxes.
  runToEquilibrium();
  // A file that is not a state is refused with a message naming it.
  QFile junk(dir.filePath("junk.h5"));
  ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
  junk.write("not hdf5");
  junk.close();
  const QString err = w->openSample(dir.filePath("junk.h5"));
  EXPECT_TRUE(err.contains("junk.h5")) << err.toStdString();
}

TEST_F(Workbench, ScreenshotAfterAFixedSeedRunMatchesTheBaseline) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  w->tabs()->setCurrentIndex(0);
  for (int i = 0; i < 10; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(30);
  }
  const QImage shot = w->grab().toImage();
  QDir().mkpath(ELASTON_GUI_OUTPUT_DIR);
  shot.save(QStringLiteral(ELASTON_GUI_OUTPUT_DIR "/workbench.png"));
  const QString baseline = QStringLiteral(ELASTON_GUI_BASELINE_DIR "/workbench.png");
  QImage base(baseline);
  if (base.isNull()) {
    QDir().mkpath(ELASTON_GUI_BASELINE_DIR);
    shot.save(baseline);
    FAIL() << "no baseline: wrote " << baseline.toStdString() << "; look at it and commit it";
  }
  ASSERT_EQ(shot.size(), base.size());
  const ImageDiff d = compareImages(shot, base);
  std::printf("[ screenshot ] mean |diff| %.3f / 255, %.4f of pixels far off\n", d.meanAbs, d.farFraction);
  EXPECT_LT(d.meanAbs, 4.0);
  EXPECT_LT(d.farFraction, 0.02);
}

TEST_F(Workbench, TheViewIsNotBlankAndShowsTheColourBar) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
  const QImage img = w->view()->grabFramebuffer();
  ASSERT_FALSE(img.isNull());
  EXPECT_GT(distinctColours(img), 60);
  EXPECT_GT(w->view()->drawnChainCount(), 50);
  EXPECT_EQ(w->view()->drawnSphereCount(), w->shownFrame()->status.spheres);
  int bands = 0;
  for (double t : {0.05, 0.3, 0.5, 0.7, 0.95})
    bands += countNear(img, view3d::energyColor(t), view3d::scalarBarRegion()) > 40;
  EXPECT_GE(bands, 4) << "colour bar";
  // The threshold slider thins the chains out.
  const auto all = w->view()->drawnChainCount();
  w->view()->setChainThreshold(1.5);
  EXPECT_LT(w->view()->drawnChainCount(), all);
}

TEST_F(Workbench, OutOfRangeValuesAreRefusedAtTheControl) {
  ControlPanel* c = w->controlPanel();
  const double p = c->pressureBox()->value();
  EXPECT_TRUE(c->pressureBox()->toolTip().contains("Accepted"));
  EXPECT_TRUE(c->keepBox()->toolTip().contains("Accepted"));
  const auto* message = c->findChild<QLabel*>(QStringLiteral("panelMessage"));
  ASSERT_NE(message, nullptr);
  // Typed values out of range do not reach the sample, and the panel says what was refused and why
  // (Qt alone puts the old value back without a word).
  c->pressureBox()->selectAll();
  QTest::keyClicks(c->pressureBox(), "-5");
  QTest::keyClick(c->pressureBox(), Qt::Key_Return);
  EXPECT_EQ(c->pressureBox()->value(), p);
  EXPECT_TRUE(message->isVisibleTo(c));
  for (const char* part : {"Pressure p = -5", "0.0001 to 1e+06", "Kept"})
    EXPECT_TRUE(message->text().contains(QString::fromUtf8(part))) << message->text().toStdString();
  // A refused keystroke: "1.7" cannot be typed into a field that ends at 1.
  c->keepBox()->selectAll();
  QTest::keyClicks(c->keepBox(), "1.7");
  EXPECT_TRUE(message->text().contains("Kept fraction accepts 0.05 to 1")) << message->text().toStdString();
  QTest::keyClick(c->keepBox(), Qt::Key_Return);
  EXPECT_LE(c->keepBox()->value(), 1.0);
  EXPECT_EQ(w->currentSetup().task.pressure, p);
  // Below the range at focus-out, in an integer field (focus moves only in the active window).
  w->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(w.get()));
  const int seed = c->seedBox()->value();
  c->seedBox()->setFocus();
  c->seedBox()->selectAll();
  QTest::keyClicks(c->seedBox(), "0");
  c->pressureBox()->setFocus();
  QApplication::processEvents();
  EXPECT_EQ(c->seedBox()->value(), seed);
  EXPECT_TRUE(message->text().contains("Seed = 0; accepted: 1 to 2147483647. Kept " + QString::number(seed)))
      << message->text().toStdString();
  // A Kn the engine refuses through the worker (live): reported, the sample goes on.
  QSignalSpy err(w->controller(), &SessionController::error);
  w->controller()->setKn(-1);
  ASSERT_TRUE(err.wait(10000));
  EXPECT_TRUE(err.at(0).at(0).toString().contains("material.kn")) << err.at(0).at(0).toString().toStdString();
}

// The sweep dialog says what it refuses, and Return on a refused value does not run the sweep with the
// old one (the dialog's default button used to take the Return after Qt had put the old value back).
TEST_F(Workbench, TheSweepDialogSaysWhatItRefusesAndDoesNotGoOnWithTheOldValue) {
  bool checked = false;
  QTimer::singleShot(300, [&] {
    auto* dlg = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    ASSERT_NE(dlg, nullptr) << "no sweep dialog";
    for (QLineEdit* e : dlg->findChildren<QLineEdit*>())  // the folder: a scratch one, should it run
      if (!qobject_cast<QAbstractSpinBox*>(e->parentWidget())) e->setText(dir.filePath("sweep"));
    const auto boxes = dlg->findChildren<LogSpinBox*>();
    ASSERT_EQ(boxes.size(), 2);
    LogSpinBox* first = boxes[0];
    const double before = first->value();
    first->selectAll();
    QTest::keyClicks(first, "-3");
    QTest::keyClick(first, Qt::Key_Return);
    const auto* message = dlg->findChild<QLabel*>(QStringLiteral("sweepDialogMessage"));
    ASSERT_NE(message, nullptr);
    EXPECT_TRUE(message->text().contains("First pressure = -3")) << message->text().toStdString();
    EXPECT_TRUE(message->text().contains("accepted: 0.0001 to 1e+06")) << message->text().toStdString();
    EXPECT_TRUE(dlg->isVisible()) << "the dialog went on";
    EXPECT_FALSE(w->sweepRunning());
    EXPECT_EQ(first->value(), before);
    checked = true;
    dlg->reject();
  });
  w->action(MainWindow::Action::RunSweep)->trigger();
  EXPECT_TRUE(checked);
  EXPECT_FALSE(w->sweepRunning());
  EXPECT_FALSE(QDir(dir.filePath("sweep")).exists());
}

TEST_F(Workbench, RunsASweepFromTheWindowIntoTheSameFolderAsElastonRun) {
  pipeline::Experiment e = w->currentSetup().experiment;
  e.sample.lx = e.sample.ly = e.sample.lz = 4;
  e.sweep.pressures.clear();
  e.sweep.pressureFrom = 10;
  e.sweep.pressureTo = 40;
  e.sweep.pressureCount = 2;
  e.sweep.samples = 2;
  e.outputs.bootstrapReplicas = 0;
  e.outputs.figureWidth = 640;
  e.outputs.figureHeight = 480;
  const QString out = dir.filePath("study");
  QSignalSpy done(w.get(), &MainWindow::sweepFinished);
  QString why;
  ASSERT_TRUE(w->startSweep(e, out, 2, &why)) << why.toStdString();
  EXPECT_TRUE(w->sweepRunning());
  EXPECT_FALSE(w->startSweep(e, out, 2, &why));
  ASSERT_TRUE(done.wait(300000));
  ASSERT_TRUE(done.at(0).at(0).toBool()) << done.at(0).at(1).toString().toStdString();
  for (const char* f : {"experiment.json", "summary.csv", "fits.csv", "report.html"})
    EXPECT_TRUE(QFile::exists(out + "/" + f)) << f;
  EXPECT_TRUE(QFile::exists(out + "/samples/p01_s01/result.json"));
  EXPECT_FALSE(QDir(out + "/figures").entryList({"*.png"}).isEmpty());
  EXPECT_FALSE(QDir(out + "/histograms").entryList({"*.csv"}).isEmpty());
  const auto summary =
      pipeline::parseCsv(pipeline::readFile((out + "/summary.csv").toStdString()), "summary");
  EXPECT_EQ(summary.rows.size(), 4u);
  EXPECT_FALSE(w->sweepChart()->samples().empty());
  // The tab says so (the status line under the charts used to be in no layout: never shown).
  w->tabs()->setCurrentIndex(2);
  QCoreApplication::processEvents();
  const auto* status = w->findChild<QLabel*>(QStringLiteral("sweepStatus"));
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(status->isVisible());
  EXPECT_TRUE(status->text().startsWith("Sweep finished: 4 samples")) << status->text().toStdString();
  w->tabs()->setCurrentIndex(0);
  for (const auto& n : w->lastSweepNotes()) std::printf("[ sweep note ] %s\n", n.toStdString().c_str());
}
