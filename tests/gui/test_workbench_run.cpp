// The workbench window with a running sample, on screen (Xvfb): a sample of 1e4 spheres running with the
// view, the live charts and the fits all on (frames arrive, each further on; the fits follow them; the
// event loop turns between them; a Pause is answered), resetting and closing mid-run (the worker threads
// end), and a blow-up the sample goes on from. These tests check what happens, never how fast: the
// event-loop gaps, frames per second, the cost of a live update and the time to close are measured by
// bench/gui (docs/performance.md). Their time limits only stop a hang.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QTest>
#include <QTimer>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "charts/histogram_chart.h"
#include "window/control_panel.h"
#include "window/main_window.h"
#include "window/session_controller.h"
#include "workbench_fixture.h"

using namespace elaston;
using namespace elaston::window;
using namespace gui_test;

TEST_F(Workbench, ASampleOf1e4SpheresRunsWithFramesAndFitsArrivingAndAnswersAPause) {
  rebuildAt(21, 0.8);
  ASSERT_GE(w->shownFrame()->status.spheres, 10000);
  // The view draws the strong network only, and says so where there is room for it.
  EXPECT_TRUE(w->pickLabel()->text().contains("showing the strong force network"))
      << w->pickLabel()->text().toStdString();
  const auto generation = w->shownFrame()->status.generation;
  w->action(MainWindow::Action::Run)->trigger();
  ASSERT_TRUE(waitFrame([](const LiveFrame& f) { return f.status.running && f.status.step > 0; }, 60000));
  std::vector<LiveStatus> frames;
  std::vector<std::shared_ptr<const LiveFits>> fits;
  std::vector<std::int64_t> ticksAtFrame;
  int ticks = 0;
  QTimer tick;  // a GUI-thread timer: it fires only when the event loop turns
  tick.setInterval(10);
  QObject::connect(&tick, &QTimer::timeout, [&] { ++ticks; });
  auto c1 = QObject::connect(w.get(), &MainWindow::frameShown, [&](std::shared_ptr<const LiveFrame> f) {
    frames.push_back(f->status);
    ticksAtFrame.push_back(ticks);
  });
  auto c2 = QObject::connect(w.get(), &MainWindow::fitsShown,
                             [&](std::shared_ptr<const LiveFits> f) { fits.push_back(std::move(f)); });
  tick.start();
  const bool enough = QTest::qWaitFor([&] { return frames.size() >= 12 && fits.size() >= 3; }, 600000);
  tick.stop();
  QObject::disconnect(c1);
  QObject::disconnect(c2);
  ASSERT_TRUE(enough) << frames.size() << " frames and " << fits.size() << " fits shown";
  // Frames of the running sample, each further on than the one before.
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].generation, generation) << "frame " << i;
    EXPECT_TRUE(frames[i].running) << "frame " << i;
    if (i > 0) {
      EXPECT_GT(frames[i].step, frames[i - 1].step) << "frame " << i;
    }
  }
  // The fits follow the frames: each of a newer step of this sample, finite, and on the energy chart.
  for (std::size_t i = 0; i < fits.size(); ++i) {
    EXPECT_EQ(fits[i]->generation, generation) << "fits " << i;
    EXPECT_LE(fits[i]->step, frames.back().step) << "fits " << i;
    if (i > 0) {
      EXPECT_GT(fits[i]->step, fits[i - 1]->step) << "fits " << i;
    }
    ASSERT_TRUE(fits[i]->ok) << fits[i]->message;
    EXPECT_TRUE(std::isfinite(fits[i]->energyModels.boseEinstein.beta)) << "fits " << i;
  }
  EXPECT_EQ(w->shownFits(), fits.back());
  EXPECT_GE(w->energyChart()->curveNames().size(), 2u);
  // The event loop turned between the frames (the timer fired between most pairs of them), not only to
  // show them.
  int turned = 0;
  for (std::size_t i = 1; i < ticksAtFrame.size(); ++i) turned += ticksAtFrame[i] > ticksAtFrame[i - 1];
  EXPECT_GE(turned, static_cast<int>(ticksAtFrame.size() - 1) / 2) << ticks << " ticks";
  // The window answers: a Pause stops the run, and it stays where it stopped.
  w->action(MainWindow::Action::Pause)->trigger();
  ASSERT_TRUE(waitFrame([](const LiveFrame& f) { return !f.status.running; }, 120000)) << "no pause";
  const auto paused = w->shownFrame()->status.step;
  EXPECT_GE(paused, frames.back().step);
  QTest::qWait(300);
  EXPECT_EQ(w->shownFrame()->status.step, paused);
}

TEST_F(Workbench, ClosingOrResettingMidRunStopsTheWorkerCleanly) {
  w->action(MainWindow::Action::Run)->trigger();
  ASSERT_TRUE(waitFrame([](const LiveFrame& f) { return f.status.running && f.status.step > 0; }, 60000));
  // Reset mid-run: a new sample, at rest.
  const auto gen = w->shownFrame()->status.generation;
  w->action(MainWindow::Action::Reset)->trigger();
  ASSERT_TRUE(waitFrame([&](const LiveFrame& f) { return f.status.generation > gen; }, 60000));
  EXPECT_EQ(w->shownFrame()->status.step, 0);
  EXPECT_FALSE(w->shownFrame()->status.running);
  // Pause and run again, then close while running.
  w->action(MainWindow::Action::Run)->trigger();
  ASSERT_TRUE(waitFrame([](const LiveFrame& f) { return f.status.running && f.status.step > 0; }, 60000));
  w->action(MainWindow::Action::Pause)->trigger();
  ASSERT_TRUE(waitFrame([](const LiveFrame& f) { return !f.status.running; }, 30000));
  const auto paused = w->shownFrame()->status.step;
  QTest::qWait(300);
  EXPECT_EQ(w->shownFrame()->status.step, paused);
  w->action(MainWindow::Action::Run)->trigger();
  ASSERT_TRUE(
      waitFrame([&](const LiveFrame& f) { return f.status.running && f.status.step > paused; }, 60000));
  // Closing mid-run stops the simulation and fit threads: close() returns once both have finished their
  // work (QThread::wait), and the system threads are gone moments later (Qt's threads are detached: they
  // still unwind after wait() returns).
  ASSERT_EQ(threadsNamed("elaston-"), 2) << "the session's two worker threads";
  {
    const HangGuard guard("closing the window mid-run", std::chrono::seconds(300));
    w->close();
  }
  EXPECT_TRUE(w->controller()->isShutDown());
  EXPECT_TRUE(QTest::qWaitFor([] { return threadsNamed("elaston-") == 0; }, 60000))
      << threadsNamed("elaston-") << " worker thread(s) outlived the window's close";
  EXPECT_FALSE(w->isVisible());
  {
    const HangGuard guard("destroying the closed window", std::chrono::seconds(300));
    w.reset();
  }
}

// A blow-up in the window (Kn = 5 at p = 100: p R / Kn = 10). The panel says why and what to do (the
// status bar's message had no room and was not seen), shows the values of the state the sample went back
// to (it kept the blown-up ones), and the sample goes on from there (Run stayed disabled for good).
TEST_F(Workbench, ABlowUpIsExplainedAndTheSampleGoesOnFromItsLastGoodState) {
  QElapsedTimer clock;
  clock.start();
  rebuildAt(5, 0.8);
  runToEquilibrium();
  std::printf("[ blow-up ] %lld ms: at rest at p = 1\n", (long long)clock.elapsed());
  ControlPanel* c = w->controlPanel();
  const auto gen = w->shownFrame()->status.generation;
  c->pressureBox()->setValue(100);  // p R / Kn = 5e-3 at Kn = 1e4: relaxes
  ASSERT_TRUE(waitFrame(
      [](const LiveFrame& f) {
        return f.status.pressure == 100 && !f.status.running && f.status.status == RunStatus::Converged;
      },
      180000));
  std::printf("[ blow-up ] %lld ms: p = 100 at rest after step %lld\n", (long long)clock.elapsed(),
              (long long)w->shownFrame()->status.step);
  c->knBox()->setValue(5);  // the run goes on at once (it was running): p R / Kn = 10
  ASSERT_TRUE(waitFrame(
      [](const LiveFrame& f) { return f.status.status == RunStatus::BlewUp && !f.status.running; }, 120000))
      << runStatusName(w->shownFrame()->status.status);
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
  const LiveStatus back = w->shownFrame()->status;
  std::printf("[ blow-up ] %lld ms: blew up, back at step %lld\n", (long long)clock.elapsed(),
              (long long)back.step);
  EXPECT_EQ(back.generation, gen);  // the same sample, not a rebuild
  const auto* message = c->findChild<QLabel*>(QStringLiteral("panelMessage"));
  ASSERT_NE(message, nullptr);
  EXPECT_TRUE(message->isVisible());
  const std::string text = message->text().toStdString();
  EXPECT_NE(text.find("at p = 100, Kn = 5"), std::string::npos) << text;
  EXPECT_NE(text.find("p R / kn = 10"), std::string::npos) << text;
  EXPECT_NE(text.find("lower the pressure or raise kn"), std::string::npos) << text;
  EXPECT_NE(text.find("Back at the last good state: step " + std::to_string(back.step)), std::string::npos)
      << text;
  // The panel holds the state's values, as the status and a saved file do.
  EXPECT_EQ(c->knBox()->value(), back.kn);
  EXPECT_EQ(c->pressureBox()->value(), back.pressure);
  EXPECT_EQ(w->currentSetup().experiment.config.material.kn, back.kn);
  EXPECT_TRUE(w->action(MainWindow::Action::Run)->isEnabled());
  // What the message asks for: a stiffer contact. The sample goes on from its last good state.
  c->knBox()->setValue(2e4);
  w->action(MainWindow::Action::Run)->trigger();
  ASSERT_TRUE(waitFrame(
      [](const LiveFrame& f) {
        return f.status.kn == 2e4 && !f.status.running && f.status.status == RunStatus::Converged;
      },
      180000))
      << runStatusName(w->shownFrame()->status.status) << ": " << w->shownFrame()->status.message;
  EXPECT_EQ(w->shownFrame()->status.generation, gen);
  EXPECT_GE(w->shownFrame()->status.step, back.step);
  std::printf("[ blow-up ] %lld ms: went on to equilibrium at step %lld\n", (long long)clock.elapsed(),
              (long long)w->shownFrame()->status.step);
  for (int i = 0; i < 3; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
  EXPECT_FALSE(message->isVisible());
}
