// Frames per second of the 3D force-network view (ForceNetworkView, 1280 x 800) under the display it
// finds (Xvfb + llvmpipe software GL in CI; the program re-executes itself under xvfb-run when there
// is no display). Scenes: thinned HCP samples of 1e4 and 1e5 spheres from the engine's builder with
// synthetic elastons between touching lattice neighbours and against the walls (about 4.8 contacts a
// sphere, more than a relaxed packing's ~3: the chain load is on the heavy side).
//
// Figures printed per scene:
//   rotate   frames/s while the left button drags the camera (best of three runs of N frames) (each mouse
//   move renders, as in use;
//            the chain ribbons are re-placed for the new view every frame), and the CPU time of a
//            frame summed over all threads (llvmpipe rasterises on worker threads): on a loaded
//            machine frames/s drop, the CPU time is the work. Split into the main thread ("main")
//            and the rest ("rast"), it gives "idle f/s" = 1000 / (main + rast / 2), an estimate of
//            the rate on an otherwise idle machine with two cores;
//   update   frames/s of setSnapshot + render (the GUI's live update of a running simulation);
//   snapshot the setSnapshot cost alone (ms), and a pick (ms).
// Options: --smoke (tiny scene, few frames: CTest checks that it runs), --frames N, --only TEXT (the
// scenes whose name contains TEXT), --figures DIR
// (relaxes the letter's L = 10 sample with the engine and writes the headless figures there, and the
// benchmarked views as PNGs).
#include <sys/resource.h>

#include <unistd.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "elaston/simulation.h"
#include "elaston/view3d/display.h"
#include "elaston/view3d/force_network_view.h"
#include "elaston/view3d/render_png.h"
#include "scenes.h"  // tests/view3d: the synthetic lattice scenes the tests use

using namespace elaston;
using namespace elaston::view3d;

namespace {

// CPU seconds of the whole process (every thread: llvmpipe rasterises in worker threads). On a loaded
// machine wall-clock frames/s drop with the load; CPU time per frame is the work itself.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// CPU seconds of the main thread (VTK, Qt, llvmpipe's vertex and setup stages) and of all the other
// threads (llvmpipe's rasterisers), from /proc (10 ms ticks; a run of frames spans seconds).
void threadCpu(double& mainSeconds, double& otherSeconds) {
  mainSeconds = otherSeconds = 0;
  const long tick = sysconf(_SC_CLK_TCK);
  const std::string self = std::to_string(getpid());
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream in(e.path() / "stat");
    std::string line;
    std::getline(in, line);
    const auto close = line.rfind(')');  // the command name may contain spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int i = 3; i <= 15 && rest >> field; ++i) {  // fields 14 and 15: utime, stime
      if (i == 14) utime = std::stod(field);
      if (i == 15) stime = std::stod(field);
    }
    const double secs = (utime + stime) / double(tick);
    (e.path().filename() == self ? mainSeconds : otherSeconds) += secs;
  }
}

struct Figures {
  double rotateCpuMs = 0, updateCpuMs = 0, mainMs = 0, otherMs = 0;
  double rotateFps = 0, updateFps = 0, snapshotMs = 0, pickMs = 0, firstFrameMs = 0;
};

void drain() {
  QCoreApplication::processEvents();
}

void mouse(ForceNetworkView& view, QEvent::Type type, const QPoint& p, Qt::MouseButtons held) {
  QMouseEvent e(type, QPointF(p), view.mapToGlobal(QPointF(p)),
                type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, held, Qt::NoModifier);
  QApplication::sendEvent(&view, &e);
}

Figures measure(ForceNetworkView& view, const std::shared_ptr<const Snapshot>& snap, int frames) {
  Figures f;
  view.setSnapshot(nullptr);
  view.repaint();
  QElapsedTimer t;
  t.start();
  view.setSnapshot(snap);
  view.resetCamera();
  view.repaint();  // synchronous: paintGL renders, Qt composes and swaps
  drain();
  f.firstFrameMs = double(t.nsecsElapsed()) * 1e-6;

  // Warm up (shaders, buffers), then drag: every mouse move renders one frame.
  const QPoint start(640, 400);
  mouse(view, QEvent::MouseButtonPress, start, Qt::LeftButton);
  for (int i = 1; i <= 3; ++i) {
    mouse(view, QEvent::MouseMove, start + QPoint(2 * i, 0), Qt::LeftButton);
    view.repaint();
  }
  // Best of three runs: on a shared machine the slow runs measure the neighbours' load, not the view.
  for (int run = 0; run < 3; ++run) {
    t.restart();
    const double cpu0 = cpuSeconds();
    double main0 = 0, other0 = 0, main1 = 0, other1 = 0;
    threadCpu(main0, other0);
    for (int i = 0; i < frames; ++i) {
      mouse(view, QEvent::MouseMove, start + QPoint(6 + 4 * (i % 60), (i / 60) * 2), Qt::LeftButton);
      view.repaint();
    }
    const double fps = frames / (double(t.nsecsElapsed()) * 1e-9);
    const double cpuMs = (cpuSeconds() - cpu0) * 1e3 / frames;
    threadCpu(main1, other1);
    if (fps > f.rotateFps) f.rotateFps = fps;
    if (run == 0 || cpuMs < f.rotateCpuMs) {
      f.rotateCpuMs = cpuMs;
      f.mainMs = (main1 - main0) * 1e3 / frames;
      f.otherMs = (other1 - other0) * 1e3 / frames;
    }
  }
  mouse(view, QEvent::MouseButtonRelease, start + QPoint(6, 0), Qt::NoButton);
  drain();

  // Live updates: a new snapshot (the same data: the cost does not depend on the values) + render.
  const int updates = std::max(3, frames / 3);
  t.restart();
  const double cpu1 = cpuSeconds();
  for (int i = 0; i < updates; ++i) {
    view.setSnapshot(snap);
    view.repaint();
  }
  f.updateFps = updates / (double(t.nsecsElapsed()) * 1e-9);
  f.updateCpuMs = (cpuSeconds() - cpu1) * 1e3 / updates;
  t.restart();
  for (int i = 0; i < updates; ++i) view.setSnapshot(snap);
  f.snapshotMs = double(t.nsecsElapsed()) * 1e-6 / updates;
  view.repaint();
  t.restart();
  const int picks = 20;
  for (int i = 0; i < picks; ++i) (void)view.pickAt(QPoint(600 + i, 380 + i));
  f.pickMs = double(t.nsecsElapsed()) * 1e-6 / picks;
  return f;
}

// The letter's sample (L = 10 diameters, keep = 0.8) relaxed with the engine at p R / Kn = 1e-4, and
// the headless figures of it.
void writeFigures(const std::string& dir) {
  SampleSpec spec;
  spec.lx = spec.ly = spec.lz = 10;
  spec.keep = 0.8;
  spec.seed = 1;
  const Sample sample = buildHcpSample(spec);
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  Simulation sim(sample, cfg, spec.seed);
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = sim.relax();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("figures: relaxed %zu spheres in %.1f s (%s), %lld contacts + %lld with walls\n",
              sample.positions.size(), secs, runStatusName(r.status),
              static_cast<long long>(r.final.contacts), static_cast<long long>(r.final.wallContacts));
  const auto snap = sim.snapshot();
  struct Fig {
    const char* name;
    ViewOptions o;
  };
  std::vector<Fig> figs(5);
  figs[0].name = "network_all";
  figs[1].name = "network_above_mean";
  figs[1].o.chainThreshold = 1.0;
  figs[2].name = "network_clip_y";
  figs[2].o.clipAxis = ClipAxis::Y;
  figs[2].o.clipFraction = 0.5;
  figs[2].o.clipKeepBelow = false;
  figs[3].name = "spheres_energy";
  figs[3].o.showChains = false;
  figs[3].o.sphereScale = 1.0;
  figs[3].o.sphereColoring = SphereColoring::Energy;
  figs[4].name = "chains_only";
  figs[4].o.showSpheres = false;
  for (const auto& f : figs) {
    const std::string path = dir + "/" + f.name + ".png";
    renderForceNetworkPng(*snap, path, 1600, 1000, f.o);
    std::printf("figures: wrote %s\n", path.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool smoke = false;
  int frames = 40;
  std::string figures, only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke") {
      smoke = true;
    } else if (a == "--frames" && i + 1 < argc) {
      frames = std::max(3, std::atoi(argv[++i]));
    } else if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--figures" && i + 1 < argc) {
      figures = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bench_view3d [--smoke] [--frames N] [--only TEXT] [--figures DIR]\n");
      return 2;
    }
  }
  if (!reexecUnderXvfbIfNeeded(argc, argv)) {
    std::fprintf(stderr, "bench_view3d: no X display and no working xvfb-run; the view needs one\n");
    return 1;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ForceNetworkView::prepareApplication();
  QApplication app(argc, argv);
  try {
    if (!figures.empty()) writeFigures(figures);

    ForceNetworkView view;
    view.resize(1280, 800);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) {
      std::fprintf(stderr, "bench_view3d: the window was never exposed\n");
      return 1;
    }
    struct Scene {
      const char* name;
      double L;
      std::int64_t target;
      bool chains;
      double threshold;  // chains above threshold * <F> only (0: all)
    };
    std::vector<Scene> scenes;
    if (smoke) {
      scenes = {{"1e3 spheres + chains", 12, 1000, true, 0}};
      frames = 5;
    } else {
      scenes = {{"1e4 spheres + chains", 21, 10000, true, 0},
                {"1e5 spheres, no chains", 45, 100000, false, 0},
                {"1e5 spheres + chains", 45, 100000, true, 0},
                {"1e5 + chains F > <F>", 45, 100000, true, 1.0}};
    }
    std::printf("bench_view3d: ForceNetworkView %dx%d, %s, %d frames a figure\n", view.width(), view.height(),
                std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "?", frames);
    std::printf("%-24s %8s %8s %10s %8s %8s %8s %10s %10s %8s %11s %8s %8s\n", "scene", "spheres", "chains",
                "rotate f/s", "cpu ms", "main ms", "rast ms", "idle f/s", "update f/s", "cpu ms",
                "snapshot ms", "first ms", "pick ms");
    for (const auto& s : scenes) {
      if (!only.empty() && std::string(s.name).find(only) == std::string::npos) continue;
      const auto snap = view3d_test::latticeSnapshot(s.L, 1.0, 11, s.target);
      ViewOptions o;
      o.showChains = s.chains;
      o.chainThreshold = s.threshold;
      view.setOptions(o);
      const Figures f = measure(view, snap, frames);
      // Frames/s on an otherwise idle machine with two cores: the main thread's work in series with
      // the rasterisers' work spread over the two cores (an estimate from the measured CPU times).
      const double idleFps = 1000.0 / (f.mainMs + 0.5 * f.otherMs);
      std::printf("%-24s %8zu %8lld %10.1f %8.0f %8.0f %8.0f %10.1f %10.1f %8.0f %11.1f %8.0f %8.2f\n",
                  s.name, snap->positions.size(), static_cast<long long>(view.drawnChainCount()), f.rotateFps,
                  f.rotateCpuMs, f.mainMs, f.otherMs, idleFps, f.updateFps, f.updateCpuMs, f.snapshotMs,
                  f.firstFrameMs, f.pickMs);
      if (!figures.empty()) {
        const std::string png = figures + "/bench_" + std::to_string(snap->positions.size()) +
                                (s.chains ? "_chains" : "") + (s.threshold > 0 ? "_strong" : "") + ".png";
        view.saveImage(QString::fromStdString(png), 1280, 800);
        std::printf("figures: wrote %s (the view as benchmarked)\n", png.c_str());
      }
      if (view.drawnSphereCount() != static_cast<std::int64_t>(snap->positions.size())) {
        std::fprintf(stderr, "bench_view3d: drew %lld of %zu spheres\n",
                     static_cast<long long>(view.drawnSphereCount()), snap->positions.size());
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_view3d: %s\n", e.what());
    return 1;
  }
  return 0;
}
