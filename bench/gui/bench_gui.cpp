// Timed run of the workbench window (MainWindow) under the display it finds (Xvfb + llvmpipe software
// GL on these machines; the program re-executes itself under xvfb-run when there is no display). The
// figures the window's tests used to assert on, measured instead of asserted (tests check what happens,
// benchmarks how fast):
//
//   live run  a sample of L x L x L cells (default 21: 10,123 spheres) running with the 3D view, the live
//             charts and the fits all on, observed for S seconds after a 3 s warm-up (the figures of
//             the run itself, not of its start):
//             - the GUI thread's event-loop gaps: the time between two ticks of a 10 ms timer (max, 50th,
//               90th and 99th percentile; the window's target: no gap over 100 ms at 1e4 spheres);
//             - frames/s shown (the worker publishes at most 5 a second), new pictures/s on screen (the view
//               paces them by their cost) and window composes/s (each also redraws the GL view),
//               fits/s shown, steps/s of the simulation, and the fit worker's time per fit;
//             - the events the GUI thread handled (each top-level QApplication::notify, timed): the longest
//               one and the 99th percentile; those that put new fits on the charts and those that drew a
//               new picture: the cost of a live update in place (median, max).
//             The observed span runs the application's own event loop (QEventLoop::exec, which blocks for
//             events as the program does), not QTest::qWait (which polls and sleeps 10 ms at a time).
//   change    ms from a new pressure typed into the panel (live, mid-run) to the first frame carrying it;
//   close     ms of closing the window mid-run (the worker stops at its next check interval; both
//             threads are joined before close() returns);
//   chart     ms per update of a lone HistogramChart (200-bin energy histogram, BE and MB fits, drawn):
//             median and max of 20 (a figure the chart tests used to assert to be under 100 ms).
//
// Options: --size L (cells a side, default 21), --seconds S (default 10), --runs N (fresh windows, default
// 3),
// --smoke (L = 8, 0.5 s warm-up, 2 s, one run: checks that it runs). Noisy machines: compare figures of one
// run.
#include <QApplication>
#include <QChartView>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "charts/histogram_chart.h"
#include "charts_test_data.h"  // tests/charts: the synthetic BE energies the chart tests use
#include "elaston/sample.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/text/numbers.h"
#include "elaston/view3d/display.h"
#include "elaston/view3d/force_network_view.h"
#include "window/control_panel.h"
#include "window/main_window.h"
#include "window/session_controller.h"

using namespace elaston;
using namespace elaston::window;

namespace {

struct Spread {
  double max = 0, p50 = 0, p90 = 0, p99 = 0;
  std::size_t n = 0;
};

Spread spreadOf(std::vector<double> v) {
  Spread s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  s.max = v.back();
  s.p50 = at(0.5);
  s.p90 = at(0.9);
  s.p99 = at(0.99);
  return s;
}

struct RunFigures {
  std::int64_t spheres = 0;
  Spread gaps, events, fitEvents, pictureEvents;
  double framesPerSecond = 0, picturesPerSecond = 0, composesPerSecond = 0, fitsPerSecond = 0,
         stepsPerSecond = 0;
  double fitSeconds = 0;              ///< the fit worker's median time per fit
  double changeMs = -1, closeMs = 0;  ///< changeMs < 0: at rest before the change could be made
  bool closedMidRun = false;
  double observed = 0;  ///< seconds the instruments ran
};

bool waitFor(const std::function<bool()>& pred, int ms) {
  return QTest::qWaitFor(pred, ms);
}

/// The QApplication whose top-level event deliveries in the GUI thread are timed while `timing` is set. The
/// flags mark what a delivery did (set by the window's signals while it runs); each timed delivery is filed
/// under them.
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    // The worker threads' events pass through here too (their own event loops): only the GUI thread's.
    if (QThread::currentThread() != guiThread_) return QApplication::notify(receiver, event);
    if (!timing || depth_ > 0) {
      ++depth_;
      const bool r = QApplication::notify(receiver, event);
      --depth_;
      return r;
    }
    QElapsedTimer t;
    t.start();
    ++depth_;
    const bool r = QApplication::notify(receiver, event);
    --depth_;
    const double ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
    events.push_back(ms);
    if (fitsShown) fitEvents.push_back(ms);
    if (pictureShown) pictureEvents.push_back(ms);
    fitsShown = pictureShown = false;
    return r;
  }
  bool timing = false, fitsShown = false, pictureShown = false;
  std::vector<double> events, fitEvents, pictureEvents;

 private:
  QThread* const guiThread_ = QThread::currentThread();
  int depth_ = 0;  ///< nesting of deliveries in the GUI thread
};

TimedApplication* timedApp() {
  return static_cast<TimedApplication*>(QCoreApplication::instance());
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "bench_gui: %s\n", what.c_str());
  std::exit(1);
}

void print(const std::string& line) {
  std::fputs(line.c_str(), stdout);
}

std::int64_t spheresOf(const SessionSetup& s) {
  SampleSpec spec = s.experiment.sample;
  spec.seed = s.task.seed;
  return static_cast<std::int64_t>(buildHcpSample(spec).positions.size());
}

RunFigures liveRun(double size, double seconds, double warmup) {
  QTemporaryDir dir;
  WorkbenchOptions o;
  o.settingsPath = dir.filePath("settings.ini");
  auto w = std::make_unique<MainWindow>(o);
  w->resize(1280, 860);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get())) fail("the window was never exposed");
  if (!waitFor([&] { return w->shownFrame() != nullptr; }, 60000)) fail("no first frame");
  // The sample of the given size, as the panel builds it.
  const auto gen0 = w->shownFrame()->status.generation;
  w->controlPanel()->sizeBox()->setValue(size);
  w->controlPanel()->keepBox()->setValue(0.8);
  // Both edits coalesce into one rebuild: wait until the last one is the one shown.
  if (!waitFor(
          [&] {
            const auto f = w->shownFrame();
            const SessionSetup s = w->currentSetup();
            return f->status.generation > gen0 && s.experiment.sample.lx == size &&
                   s.experiment.sample.keep == 0.8 && f->status.spheres == spheresOf(s);
          },
          120000))
    fail("no rebuilt sample");
  RunFigures r;
  r.spheres = w->shownFrame()->status.spheres;
  w->action(MainWindow::Action::Run)->trigger();
  if (!waitFor([&] { return w->shownFrame()->status.running && w->shownFrame()->status.step > 0; }, 60000))
    fail("the run did not start");
  QTest::qWait(
      static_cast<int>(1000 * warmup));  // the first VTK render of a new scene costs ~1 s; the first fits

  // Instruments: a 10 ms timer's gaps, the signals counted, and the GUI thread's events timed.
  TimedApplication* app = timedApp();
  app->events.clear();
  app->fitEvents.clear();
  app->pictureEvents.clear();
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0;
  std::vector<double> gaps, fitSeconds;
  QTimer tick;
  tick.setInterval(10);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    gaps.push_back(static_cast<double>(now - last));
    last = now;
  });
  int frames = 0, pictures = 0, fits = 0;
  std::vector<QMetaObject::Connection> links;
  links.push_back(QObject::connect(w.get(), &MainWindow::frameShown, [&] { ++frames; }));
  links.push_back(QObject::connect(w.get(), &MainWindow::fitsShown, [&](std::shared_ptr<const LiveFits> f) {
    ++fits;
    app->fitsShown = true;
    fitSeconds.push_back(f->seconds);
  }));
  // Every compose of the window swaps the GL view's buffers; one with a snapshot not drawn before shows a
  // new picture of the packing.
  std::shared_ptr<const Snapshot> drawn = w->view()->snapshot();
  int composes = 0;
  links.push_back(QObject::connect(w->view(), &QOpenGLWidget::frameSwapped, [&] {
    ++composes;
    if (auto now = w->view()->snapshot(); now != drawn) {
      drawn = std::move(now);
      ++pictures;
      app->pictureShown = true;
    }
  }));
  const auto step0 = w->shownFrame()->status.step;
  tick.start();
  app->timing = true;
  {
    QEventLoop loop;
    QTimer::singleShot(static_cast<int>(1000 * seconds), &loop, &QEventLoop::quit);
    loop.exec();
  }
  app->timing = false;
  tick.stop();
  const double span = static_cast<double>(clock.elapsed()) * 1e-3;
  r.observed = span;
  for (const auto& c : links) QObject::disconnect(c);
  r.gaps = spreadOf(gaps);
  r.events = spreadOf(app->events);
  r.fitEvents = spreadOf(app->fitEvents);
  r.pictureEvents = spreadOf(app->pictureEvents);
  r.framesPerSecond = frames / span;
  r.picturesPerSecond = pictures / span;
  r.composesPerSecond = composes / span;
  r.fitsPerSecond = fits / span;
  r.stepsPerSecond = static_cast<double>(w->shownFrame()->status.step - step0) / span;
  r.fitSeconds = spreadOf(fitSeconds).p50;

  // A live change mid-run: from the panel to the first frame that carries it.
  if (w->shownFrame()->status.running) {
    const double p = 1.5 * w->shownFrame()->status.pressure;
    QElapsedTimer t;
    t.start();
    w->controlPanel()->pressureBox()->setValue(p);
    const double asked = w->controlPanel()->pressureBox()->value();  // the box may round
    if (waitFor([&] { return w->shownFrame()->status.pressure == asked; }, 60000))
      r.changeMs = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  }
  // Close, mid-run unless the sample came to rest (a small one does; 1e4 spheres take far longer).
  r.closedMidRun = w->shownFrame()->status.running;
  QElapsedTimer t;
  t.start();
  w->close();
  r.closeMs = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  if (!w->controller()->isShutDown()) fail("the window closed without shutting its session down");
  w.reset();
  return r;
}

Spread chartUpdates() {
  charts::HistogramChart w;
  w.resize(800, 520);
  w.show();
  QApplication::processEvents();
  std::vector<double> ms;
  for (int k = 0; k < 20; ++k) {
    const auto h = charts_test::energyHistogram(charts_test::boseEinsteinEnergies(4000, 50 + k % 10), 200);
    const auto be = stats::fitHistogram(h, stats::ModelKind::BoseEinstein);
    const auto mb = stats::fitHistogram(h, stats::ModelKind::MaxwellBoltzmann);
    QElapsedTimer t;
    t.start();
    w.setHistogram(h);
    w.setFitCurves(be, mb);
    w.chartView()->viewport()->repaint();  // draw it, as the screen would
    ms.push_back(static_cast<double>(t.nsecsElapsed()) * 1e-6);
  }
  return spreadOf(ms);
}

}  // namespace

int main(int argc, char** argv) {
  double size = 21, seconds = 10, warmup = 3;
  int runs = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke") {
      size = 8;
      seconds = 2;
      warmup = 0.5;
      runs = 1;
    } else if (a == "--size" && i + 1 < argc) {
      size = text::parseDouble(argv[++i]).value_or(-1);
    } else if (a == "--seconds" && i + 1 < argc) {
      seconds = text::parseDouble(argv[++i]).value_or(-1);
    } else if (a == "--runs" && i + 1 < argc) {
      runs = static_cast<int>(std::clamp<std::int64_t>(text::parseInt64(argv[++i]).value_or(0), 0, 100));
    } else {
      std::fprintf(stderr, "usage: bench_gui [--smoke] [--size L] [--seconds S] [--runs N]\n");
      return 2;
    }
  }
  if (!(size >= 2 && size <= 60) || !(seconds >= 1 && seconds <= 600) || runs < 1) {
    std::fputs(
        text::format("bench_gui: --size accepts 2 to 60 cells, --seconds 1 to 600, --runs 1 to 100; got "
                     "%g, %g and %d\n",
                     size, seconds, runs)
            .c_str(),
        stderr);
    return 2;
  }
  if (!view3d::reexecUnderXvfbIfNeeded(argc, argv)) {
    std::fprintf(stderr, "bench_gui: no X display and no working xvfb-run; the window needs one\n");
    return 1;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  view3d::ForceNetworkView::prepareApplication();
  TimedApplication app(argc, argv);
  print(
      text::format("bench_gui: MainWindow 1280x860, lattice %g cells a side, %g s observed a run, %d runs\n",
                   size, seconds, runs));
  double worstGap = 0;
  for (int k = 1; k <= runs; ++k) {
    const RunFigures r = liveRun(size, seconds, warmup);
    worstGap = std::max(worstGap, r.gaps.max);
    print(text::format("run %d: %lld spheres, observed %.1f s while running\n", k,
                       static_cast<long long>(r.spheres), r.observed));
    print(text::format(
        "  event-loop gaps (10 ms timer, %zu ticks): max %.0f ms, 50th %.0f, 90th %.0f, 99th %.0f\n",
        r.gaps.n, r.gaps.max, r.gaps.p50, r.gaps.p90, r.gaps.p99));
    print(
        text::format("  shown: %.2f frames/s, %.2f new pictures/s (%.2f window composes/s), %.2f fits/s; "
                     "%.0f steps/s; fit "
                     "worker %.3f s a fit\n",
                     r.framesPerSecond, r.picturesPerSecond, r.composesPerSecond, r.fitsPerSecond,
                     r.stepsPerSecond, r.fitSeconds));
    print(
        text::format("  GUI-thread events (%zu): max %.1f ms, 99th %.1f; putting fits on the charts (%zu): "
                     "median %.1f ms, "
                     "max %.1f; drawing a new picture (%zu): median %.1f ms, max %.1f\n",
                     r.events.n, r.events.max, r.events.p99, r.fitEvents.n, r.fitEvents.p50, r.fitEvents.max,
                     r.pictureEvents.n, r.pictureEvents.p50, r.pictureEvents.max));
    const std::string change =
        r.changeMs < 0 ? std::string("not measured (at rest)") : text::format("%.0f ms", r.changeMs);
    print(text::format("  live pressure change to its first frame: %s; close %s: %.0f ms\n", change,
                       r.closedMidRun ? "mid-run" : "at rest", r.closeMs));
  }
  print(
      text::format("largest event-loop gap over %d runs: %.0f ms (the window's target at 1e4 spheres: "
                   "at most 100 ms)\n",
                   runs, worstGap));
  const Spread c = chartUpdates();
  print(text::format(
      "HistogramChart update (200 bins, BE + MB curves, drawn): %.1f ms median, %.1f ms max of %zu\n", c.p50,
      c.max, c.n));
  return 0;
}
