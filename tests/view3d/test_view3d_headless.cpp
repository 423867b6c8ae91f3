// renderForceNetworkPng: the headless figure of the batch pipeline (off-screen VTK, no widget), its
// atomic write, and its refusal to touch VTK when there is no X server (VTK would abort the process).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>

#include <QImage>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "elaston/view3d/display.h"
#include "elaston/view3d/render_png.h"
#include "image_checks.h"
#include "scenes.h"

namespace fs = std::filesystem;
using namespace elaston::view3d;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("elaston-view3d-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t filesIn(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// Runs in a death-test child: exit code 0 only if the call threw a runtime_error naming the reason.
[[noreturn]] void renderExpectingDisplayError(const char* display, const char* mustContain) {
  if (display)
    ::setenv("DISPLAY", display, 1);
  else
    ::unsetenv("DISPLAY");
  const auto snap = view3d_test::latticeSnapshot(4, 0.8, 1);
  const auto out =
      fs::temp_directory_path() / ("elaston-view3d-nodisplay-" + std::to_string(::getpid()) + ".png");
  try {
    renderForceNetworkPng(*snap, out.string(), 320, 240);
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    const bool good = msg.find(mustContain) != std::string::npos &&
                      msg.find("xvfb-run") != std::string::npos &&
                      msg.find(out.string()) != std::string::npos && !fs::exists(out);
    std::_Exit(good ? 0 : 3);
  }
  std::_Exit(4);  // it rendered (or VTK aborted before reaching here: a signal, not exit code 0)
}

}  // namespace

TEST(View3dHeadless, WritesNonBlankPngOfRequestedSize) {
  const auto dir = freshDir("headless");
  const auto snap = view3d_test::latticeSnapshot(6, 0.8, 3);
  const auto path = dir / "network.png";
  renderForceNetworkPng(*snap, path.string(), 900, 640);
  ASSERT_TRUE(fs::exists(path));
  QImage img(QString::fromStdString(path.string()));
  ASSERT_FALSE(img.isNull());
  EXPECT_EQ(img.width(), 900);
  EXPECT_EQ(img.height(), 640);
  view3d_test::keepImage(img, "headless_network");
  const auto s = view3d_test::imageStats(img);
  EXPECT_GT(s.distinctColors, 300);
  EXPECT_GT(s.saturated, 0.02);      // coloured chains
  EXPECT_GT(s.nonBackground, 0.05);  // spheres, chains, walls
  // The colour bar: the map's colours inside its region.
  for (double t : {0.1, 0.5, 0.9})
    EXPECT_GT(view3d_test::countNear(img, energyColor(t), scalarBarRegion()), 30) << t;
  EXPECT_EQ(filesIn(dir), 1u);  // no temporary left behind
}

// The default camera frames the whole box whatever the image's shape: its corners used to be cut off in
// landscape (the study's force_network.png at 1000 x 720 lost the lower corner), and a fixed zoom made
// up for framing the bounding sphere.
TEST(View3dHeadless, TheDefaultViewFramesTheWholeBoxInEveryShape) {
  const auto dir = freshDir("framing");
  const auto snap = view3d_test::latticeSnapshot(6, 0.8, 3);
  for (auto [w, h] : {std::pair{1000, 720}, std::pair{720, 1000}, std::pair{800, 800}}) {
    const auto path = dir / ("network_" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    renderForceNetworkPng(*snap, path.string(), w, h);
    QImage img(QString::fromStdString(path.string()));
    ASSERT_FALSE(img.isNull());
    view3d_test::keepImage(img, ("headless_framing_" + std::to_string(w) + "x" + std::to_string(h)).c_str());
    const QRectF e = view3d_test::brightExtent(img);
    std::printf("[ framing ] %d x %d: x %.3f-%.3f, y %.3f-%.3f\n", w, h, e.left() / w, e.right() / w,
                e.top() / h, e.bottom() / h);
    // Inside, with a border: nothing touches the image's edges (left, top, bottom; the colour bar is right).
    EXPECT_GT(e.left() / w, 0.02) << w << " x " << h;
    EXPECT_GT(e.top() / h, 0.02) << w << " x " << h;
    EXPECT_LT(e.bottom() / h, 0.98) << w << " x " << h;
    // And filling it: the limiting side is mostly used.
    EXPECT_GT(std::max(e.width() / (0.85 * w), e.height() / h), 0.75) << w << " x " << h;
  }
}

TEST(View3dHeadless, OptionsChangeTheImage) {
  const auto dir = freshDir("options");
  const auto snap = view3d_test::latticeSnapshot(6, 0.8, 3);
  ViewOptions all;
  ViewOptions strong;
  strong.chainThreshold = 2.0;
  renderForceNetworkPng(*snap, (dir / "all.png").string(), 400, 300, all);
  renderForceNetworkPng(*snap, (dir / "strong.png").string(), 400, 300, strong);
  const QImage ia(QString::fromStdString((dir / "all.png").string()));
  const QImage ib(QString::fromStdString((dir / "strong.png").string()));
  view3d_test::keepImage(ib, "headless_strong_chains");
  const auto a = view3d_test::imageStats(ia);
  const auto b = view3d_test::imageStats(ib);
  // Fewer chains: fewer chain-coloured pixels.
  EXPECT_LT(b.saturated, 0.8 * a.saturated);
  EXPECT_GT(b.saturated, 0.0);
}

TEST(View3dHeadless, ReplacesAnOlderFileAtomically) {
  const auto dir = freshDir("replace");
  const auto path = dir / "fig.png";
  { std::ofstream(path) << "old"; }
  const auto snap = view3d_test::latticeSnapshot(4, 0.8, 2);
  renderForceNetworkPng(*snap, path.string(), 200, 150);
  QImage img(QString::fromStdString(path.string()));
  EXPECT_EQ(img.size(), QSize(200, 150));
  EXPECT_EQ(filesIn(dir), 1u);
}

TEST(View3dHeadless, FailuresNameThePathAndKeepTheOldFile) {
  const auto dir = freshDir("fail");
  const auto snap = view3d_test::latticeSnapshot(4, 0.8, 2);
  // A folder that does not exist.
  const auto missing = dir / "no-such-folder" / "fig.png";
  try {
    renderForceNetworkPng(*snap, missing.string(), 200, 150);
    FAIL() << "no error for a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  // The target is a non-empty folder: the rename fails, and nothing of ours is left behind.
  const auto blocked = dir / "blocked.png";
  fs::create_directories(blocked / "keep");
  EXPECT_THROW(renderForceNetworkPng(*snap, blocked.string(), 200, 150), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(blocked / "keep"));
  EXPECT_EQ(filesIn(dir), 1u);
  // Sizes out of range.
  EXPECT_THROW(renderForceNetworkPng(*snap, (dir / "a.png").string(), 0, 100), std::runtime_error);
  EXPECT_THROW(renderForceNetworkPng(*snap, (dir / "a.png").string(), 100, 100000), std::runtime_error);
}

TEST(View3dHeadless, DisplayCheckReportsTheReason) {
  const char* old = std::getenv("DISPLAY");
  const std::string saved = old ? old : "";
  std::string why;
  ::unsetenv("DISPLAY");
  EXPECT_FALSE(displayAvailable(&why));
  EXPECT_NE(why.find("DISPLAY is not set"), std::string::npos) << why;
  EXPECT_THROW(requireDisplay("figure"), std::runtime_error);
  ::setenv("DISPLAY", ":54321", 1);  // no server there
  EXPECT_FALSE(displayAvailable(&why));
  EXPECT_NE(why.find(":54321"), std::string::npos) << why;
  if (old) ::setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_TRUE(displayAvailable(&why)) << why;  // this process runs with a display (main() sees to it)
}

// The real function with no display, in a child process: if the check failed, VTK would abort the
// child (a signal) instead of the clean exit the test expects.
TEST(View3dHeadlessDeathTest, ThrowsWithoutDisplay) {
  EXPECT_EXIT(renderExpectingDisplayError(nullptr, "DISPLAY is not set"), testing::ExitedWithCode(0), "");
}

TEST(View3dHeadlessDeathTest, ThrowsWithUnreachableDisplay) {
  EXPECT_EXIT(renderExpectingDisplayError(":54321", "cannot connect"), testing::ExitedWithCode(0), "");
}
