// The workbench tests' fixture and helpers: a window with its own settings file shown at a fixed size,
// waits for frames and fits, pixel checks, and a guard that turns a hang into a failure with a message.
#pragma once

#include <gtest/gtest.h>

#include <QImage>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "elaston/sample.h"
#include "window/control_panel.h"
#include "window/main_window.h"
#include "window/session_controller.h"

namespace gui_test {

using namespace elaston;
using namespace elaston::window;

// Pixel helpers
// -----------------------------------------------------------------------------------------------

inline int distinctColours(const QImage& in) {
  const QImage img = in.convertToFormat(QImage::Format_RGB32);
  QSet<int> c;
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x)
      c.insert(((qRed(line[x]) >> 3) << 10) | ((qGreen(line[x]) >> 3) << 5) | (qBlue(line[x]) >> 3));
  }
  return static_cast<int>(c.size());
}

inline int countNear(const QImage& in, const std::array<double, 3>& rgb01,
                     const std::array<double, 4>& region, double tol = 28) {
  const QImage img = in.convertToFormat(QImage::Format_RGB32);
  const int x0 = static_cast<int>(region[0] * img.width()), x1 = static_cast<int>(region[2] * img.width());
  const int y0 = static_cast<int>((1 - region[3]) * img.height()),
            y1 = static_cast<int>((1 - region[1]) * img.height());
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(img.height(), y1); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = std::max(0, x0); x < std::min(img.width(), x1); ++x) {
      const double dr = qRed(line[x]) - 255 * rgb01[0], dg = qGreen(line[x]) - 255 * rgb01[1],
                   db = qBlue(line[x]) - 255 * rgb01[2];
      if (std::sqrt(dr * dr + dg * dg + db * db) < tol) ++n;
    }
  }
  return n;
}

struct ImageDiff {
  double meanAbs = 0;      ///< mean |difference| per channel, 0..255
  double farFraction = 0;  ///< pixels whose largest channel difference exceeds 64
};

inline ImageDiff compareImages(const QImage& a0, const QImage& b0) {
  const QImage a = a0.convertToFormat(QImage::Format_RGB32), b = b0.convertToFormat(QImage::Format_RGB32);
  ImageDiff d;
  double sum = 0;
  long far = 0;
  for (int y = 0; y < a.height(); ++y) {
    const auto* la = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const auto* lb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
    for (int x = 0; x < a.width(); ++x) {
      const int dr = std::abs(qRed(la[x]) - qRed(lb[x])), dg = std::abs(qGreen(la[x]) - qGreen(lb[x])),
                db = std::abs(qBlue(la[x]) - qBlue(lb[x]));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 64) ++far;
    }
  }
  const double n = static_cast<double>(a.width()) * a.height();
  d.meanAbs = sum / (3 * n);
  d.farFraction = static_cast<double>(far) / n;
  return d;
}

inline std::size_t spheresOf(const SessionSetup& s) {
  SampleSpec spec = s.experiment.sample;
  spec.seed = s.task.seed;
  return buildHcpSample(spec).positions.size();
}

// The fixture: a window with its own settings file, shown at a fixed size
// --------------------------------------

class Workbench : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir.isValid());
    WorkbenchOptions o;
    o.settingsPath = dir.filePath("settings.ini");
    w = std::make_unique<MainWindow>(o);
    w->resize(1280, 860);
    w->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    ASSERT_TRUE(waitFrame([](const LiveFrame&) { return true; }, 60000)) << "no first frame";
  }
  void TearDown() override {
    if (w) w->close();
    w.reset();
  }

  bool waitFrame(const std::function<bool(const LiveFrame&)>& pred, int ms) {
    return QTest::qWaitFor([&] { return w->shownFrame() && pred(*w->shownFrame()); }, ms);
  }
  /// Sets the lattice size and thinning through the panel and waits for the rebuilt sample.
  void rebuildAt(double L, double keep) {
    const auto gen = w->shownFrame()->status.generation;
    w->controlPanel()->sizeBox()->setValue(L);
    w->controlPanel()->keepBox()->setValue(keep);
    ASSERT_TRUE(waitFrame([&](const LiveFrame& f) { return f.status.generation > gen; }, 60000))
        << "no rebuild";
    // Both edits are coalesced into one rebuild; wait until the last one is the one shown.
    ASSERT_TRUE(waitFrame(
        [&](const LiveFrame& f) {
          return f.status.spheres == static_cast<std::int64_t>(spheresOf(w->currentSetup())) &&
                 w->currentSetup().experiment.sample.lx == L &&
                 w->currentSetup().experiment.sample.keep == keep;
        },
        60000));
  }
  /// Runs to equilibrium and waits for the fits of the resting state.
  void runToEquilibrium(int ms = 180000) {
    w->action(MainWindow::Action::Run)->trigger();
    ASSERT_TRUE(waitFrame(
        [](const LiveFrame& f) { return !f.status.running && f.status.status == RunStatus::Converged; }, ms))
        << "not at equilibrium; last status "
        << (w->shownFrame() ? runStatusName(w->shownFrame()->status.status) : "none") << " at step "
        << (w->shownFrame() ? w->shownFrame()->status.step : -1);
    waitFits();
  }
  void waitFits() {
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
          auto f = w->shownFits();
          auto fr = w->shownFrame();
          return f && fr && f->generation == fr->status.generation && f->step == fr->status.step;
        },
        60000))
        << "no fits of the shown frame";
  }
  double beta() const { return w->shownFits()->energyModels.boseEinstein.beta; }

  QTemporaryDir dir;
  std::unique_ptr<MainWindow> w;
};

// Hangs and threads
// -----------------------------------------------------------------------------------------------

/// Aborts the test program with a message naming `what` when the guard is still alive after `limit`: a
/// call that never returns (a thread that is never joined) fails instead of hanging until CTest's
/// timeout. Only a guard against hanging; how long the call takes is bench/gui's to measure.
class HangGuard {
 public:
  HangGuard(std::string what, std::chrono::seconds limit)
      : what_(std::move(what)), watcher_([this, limit] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (!done_.wait_for(lock, limit, [this] { return finished_; })) {
            std::fprintf(stderr, "hang: %s did not return within %lld s\n", what_.c_str(),
                         static_cast<long long>(limit.count()));
            std::abort();
          }
        }) {}
  HangGuard(const HangGuard&) = delete;
  HangGuard& operator=(const HangGuard&) = delete;
  ~HangGuard() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = true;
    }
    done_.notify_one();
    watcher_.join();
  }

 private:
  std::string what_;
  std::mutex mutex_;
  std::condition_variable done_;
  bool finished_ = false;
  std::thread watcher_;
};

/// The threads of this process whose name starts with `prefix` (Linux: /proc/self/task/*/comm). Qt names
/// a QThread's system thread after its objectName (the session's are "elaston-simulation" and
/// "elaston-fits", cut to 15 characters by the kernel).
inline int threadsNamed(const std::string& prefix) {
  int n = 0;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream in(task.path() / "comm");
    std::string name;
    if (std::getline(in, name) && name.rfind(prefix, 0) == 0) ++n;
  }
  return n;
}

}  // namespace gui_test
