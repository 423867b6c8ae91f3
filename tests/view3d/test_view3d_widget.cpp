// ForceNetworkView on screen (Xvfb): the VTK embedding shows the scene, the colour bar is there,
// clicks pick what lies under them, the chain threshold and clipping change what is drawn, the mouse
// moves the camera, and images are saved at any size.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "elaston/view3d/force_network_view.h"
#include "image_checks.h"
#include "scenes.h"

namespace fs = std::filesystem;
using namespace elaston;
using namespace elaston::view3d;
using view3d_test::imageStats;

namespace {

// Direction from the box centre to the default camera (documented by ViewOptions: azimuth and
// elevation in degrees, z up).
Vec3 towardsCamera(const ViewOptions& o) {
  const double az = o.azimuth * M_PI / 180, el = o.elevation * M_PI / 180;
  return {std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
}

std::shared_ptr<Snapshot> pairSnapshot() {
  auto s = std::make_shared<Snapshot>();
  s->positions = {{0.5, 0.5, 0.5}, {1.49, 0.5, 0.5}};
  s->radii = {0.5, 0.5};
  s->observables.box = {{0, 0, 0}, {2, 1, 1}};
  Elaston c;
  c.a = 1;
  c.b = 0;
  c.overlap = 0.01;
  c.normalForce = 100;
  c.energy = 0.5;
  c.normal = {1, 0, 0};
  c.branch = s->positions[1] - s->positions[0];
  s->elastons = {c};
  return s;
}

class View3dWidget : public ::testing::Test {
 protected:
  void SetUp() override {
    snap = view3d_test::latticeSnapshot(5, 0.8, 7);
    view = std::make_unique<ForceNetworkView>();
    view->resize(800, 500);
    view->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
    view->setSnapshot(snap);
    settle();
  }
  void TearDown() override { view.reset(); }
  void settle() {
    for (int i = 0; i < 4; ++i) {
      QCoreApplication::processEvents();
      QTest::qWait(10);
    }
  }
  QImage shown() {
    settle();
    return view->grabFramebuffer();
  }
  std::shared_ptr<Snapshot> snap;
  std::unique_ptr<ForceNetworkView> view;
};

}  // namespace

TEST_F(View3dWidget, ShowsTheSnapshotNotJustTheBackground) {
  const QImage img = shown();
  view3d_test::keepImage(img, "widget_framebuffer");
  EXPECT_EQ(img.width(), static_cast<int>(800 * view->devicePixelRatioF()));
  const auto s = imageStats(img);
  EXPECT_GT(s.distinctColors, 300);
  EXPECT_GT(s.saturated, 0.02);
  EXPECT_GT(s.nonBackground, 0.05);
  // The same view with nothing to show is background only: the statistics above do discriminate.
  view->setSnapshot(nullptr);
  const auto empty = imageStats(shown());
  EXPECT_LT(empty.distinctColors, 60);
  EXPECT_EQ(empty.saturated, 0.0);
  EXPECT_EQ(empty.nonBackground, 0.0);
}

TEST_F(View3dWidget, ColourBarShowsTheColourMap) {
  ViewOptions o = view->options();
  const QImage withBar = shown();
  o.showScalarBar = false;
  view->setOptions(o);
  const QImage without = shown();
  for (double t : {0.05, 0.3, 0.5, 0.7, 0.95}) {
    const int on = view3d_test::countNear(withBar, energyColor(t), scalarBarRegion());
    const int off = view3d_test::countNear(without, energyColor(t), scalarBarRegion());
    EXPECT_GT(on, off + 40) << "t = " << t << ": " << on << " pixels with the bar, " << off << " without";
  }
  // Its labels and title: light text in the same region.
  const int textOn = view3d_test::countNear(withBar, {0.93, 0.94, 0.96}, scalarBarRegion(), 40);
  const int textOff = view3d_test::countNear(without, {0.93, 0.94, 0.96}, scalarBarRegion(), 40);
  EXPECT_GT(textOn, textOff + 50);
}

TEST_F(View3dWidget, ClickOnASpherePicksItsId) {
  // The sphere nearest the camera: nothing can lie in front of it.
  const Vec3 dir = towardsCamera(view->options());
  std::size_t front = 0;
  for (std::size_t i = 0; i < snap->positions.size(); ++i)
    if (dot(snap->positions[i], dir) > dot(snap->positions[front], dir)) front = i;
  double energy = 0;
  for (const auto& e : snap->elastons)
    if (e.a == static_cast<std::int64_t>(front) || e.b == static_cast<std::int64_t>(front))
      energy += e.energy;

  shown();
  const auto at = view->projectToWidget(snap->positions[front]);
  ASSERT_TRUE(at.has_value());
  const QPoint p = at->toPoint();
  ASSERT_TRUE(view->rect().contains(p));
  const PickResult hit = view->pickAt(p);
  ASSERT_EQ(hit.kind, PickResult::Kind::Sphere);
  EXPECT_EQ(hit.sphereId, static_cast<std::int64_t>(front));
  EXPECT_NEAR(hit.sphereEnergy, energy, 1e-12 * std::max(1.0, energy));

  QSignalSpy spy(view.get(), &ForceNetworkView::picked);
  QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, p);
  ASSERT_EQ(spy.count(), 1);
  const auto clicked = spy.at(0).at(0).value<PickResult>();
  EXPECT_EQ(clicked.kind, PickResult::Kind::Sphere);
  EXPECT_EQ(clicked.sphereId, static_cast<std::int64_t>(front));
  // A click on the empty corner emits nothing.
  QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(4, 4));
  EXPECT_EQ(spy.count(), 1);
}

TEST_F(View3dWidget, ClickOnAChainPicksTheContact) {
  const auto pair = pairSnapshot();
  view->setSnapshot(pair);
  view->resetCamera();
  shown();
  const Vec3 mid = (pair->positions[0] + pair->positions[1]) * 0.5;
  const auto at = view->projectToWidget(mid);
  ASSERT_TRUE(at.has_value());
  QSignalSpy spy(view.get(), &ForceNetworkView::picked);
  QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, at->toPoint());
  ASSERT_EQ(spy.count(), 1);
  const auto hit = spy.at(0).at(0).value<PickResult>();
  ASSERT_EQ(hit.kind, PickResult::Kind::Chain);
  EXPECT_EQ(hit.contact.a, 1);
  EXPECT_EQ(hit.contact.b, 0);
  EXPECT_DOUBLE_EQ(hit.contact.normalForce, 100);
  EXPECT_DOUBLE_EQ(hit.contact.overlap, 0.01);
  EXPECT_DOUBLE_EQ(hit.contact.energy, 0.5);
}

TEST_F(View3dWidget, ThresholdRemovesTheWeakChains) {
  double sumF = 0;
  for (const auto& e : snap->elastons) sumF += std::abs(e.normalForce);
  const double mean = sumF / double(snap->elastons.size());
  EXPECT_EQ(view->drawnChainCount(), static_cast<std::int64_t>(snap->elastons.size()));
  const auto before = imageStats(shown());

  view->setChainThreshold(1.5);
  std::int64_t strong = 0;
  for (const auto& e : snap->elastons) strong += e.normalForce > 1.5 * mean;
  EXPECT_EQ(view->drawnChainCount(), strong);
  EXPECT_LT(strong, static_cast<std::int64_t>(snap->elastons.size()) / 3);
  const QImage strongImg = shown();
  view3d_test::keepImage(strongImg, "widget_threshold_1.5");
  const auto after = imageStats(strongImg);
  EXPECT_LT(after.saturated, 0.8 * before.saturated);

  ViewOptions o = view->options();
  o.chainThreshold = 0;
  o.showWallContacts = false;
  view->setOptions(o);
  std::int64_t inner = 0;
  for (const auto& e : snap->elastons) inner += e.b >= 0;
  EXPECT_EQ(view->drawnChainCount(), inner);
  view->setChainsVisible(false);
  EXPECT_EQ(view->drawnChainCount(), 0);
}

TEST_F(View3dWidget, ClippingPlaneShowsTheInside) {
  const Box& box = snap->observables.box;
  view->setClipPlane(ClipAxis::X, 0.5);
  const double plane = 0.5 * (box.lo.x + box.hi.x);
  std::int64_t kept = 0;
  for (const auto& p : snap->positions) kept += p.x <= plane;
  EXPECT_EQ(view->drawnSphereCount(), kept);
  EXPECT_LT(kept, static_cast<std::int64_t>(snap->positions.size()));
  view->setClipPlane(ClipAxis::None, 0.5);
  EXPECT_EQ(view->drawnSphereCount(), static_cast<std::int64_t>(snap->positions.size()));
}

TEST_F(View3dWidget, DragRotatesTheCameraWithoutPicking) {
  shown();
  const Vec3 c = (snap->observables.box.lo + snap->observables.box.hi) * 0.5;
  const Vec3 corner = snap->observables.box.hi;
  const auto before = view->projectToWidget(corner);
  ASSERT_TRUE(before.has_value());
  QSignalSpy spy(view.get(), &ForceNetworkView::picked);
  const QPoint start(400, 250);
  QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, start);
  for (int i = 1; i <= 10; ++i) QTest::mouseMove(view.get(), start + QPoint(12 * i, 3 * i));
  QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(120, 30));
  settle();
  const auto after = view->projectToWidget(corner);
  ASSERT_TRUE(after.has_value());
  EXPECT_GT(QLineF(*before, *after).length(), 20.0);
  view3d_test::keepImage(shown(), "widget_rotated");
  EXPECT_EQ(spy.count(), 0);
  // The wheel zooms: the box corner moves away from the centre of the view.
  const auto centre = view->projectToWidget(c);
  ASSERT_TRUE(centre.has_value());
  const double r0 = QLineF(*centre, *after).length();
  QWheelEvent wheel(QPointF(400, 250), view->mapToGlobal(QPointF(400, 250)), QPoint(), QPoint(0, 120),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view.get(), &wheel);
  settle();
  const double r1 = QLineF(*view->projectToWidget(c), *view->projectToWidget(corner)).length();
  EXPECT_GT(r1, 1.05 * r0);
  // R resets the view.
  QTest::keyClick(view.get(), Qt::Key_R);
  EXPECT_LT(QLineF(*before, *view->projectToWidget(corner)).length(), 1.0);
}

TEST_F(View3dWidget, NewSnapshotsUpdateTheScene) {
  const QImage first = shown();
  const auto other = view3d_test::latticeSnapshot(5, 0.5, 8);
  view->setSnapshot(other);
  EXPECT_EQ(view->drawnSphereCount(), static_cast<std::int64_t>(other->positions.size()));
  EXPECT_EQ(view->drawnChainCount(), static_cast<std::int64_t>(other->elastons.size()));
  const QImage second = shown();
  ASSERT_EQ(first.size(), second.size());
  long differing = 0;
  for (int y = 0; y < first.height(); ++y)
    for (int x = 0; x < first.width(); ++x) differing += first.pixel(x, y) != second.pixel(x, y);
  EXPECT_GT(differing, first.width() * first.height() / 50);
}

TEST_F(View3dWidget, SavesPngsOfTheRequestedSize) {
  const fs::path dir = fs::temp_directory_path() / ("elaston-view3d-save-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "view.png";
  view->saveImage(QString::fromStdString(path.string()), 1000, 640);
  QImage img(QString::fromStdString(path.string()));
  ASSERT_FALSE(img.isNull());
  EXPECT_EQ(img.size(), QSize(1000, 640));
  view3d_test::keepImage(img, "widget_saved");
  const auto s = imageStats(img);
  EXPECT_GT(s.distinctColors, 300);
  EXPECT_GT(s.saturated, 0.02);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind

  const QImage odd = view->grabImage(333, 217);
  EXPECT_EQ(odd.size(), QSize(333, 217));
  EXPECT_GT(imageStats(odd).saturated, 0.02);
  EXPECT_THROW(view->saveImage(QString::fromStdString((dir / "x.png").string()), 8, 8), std::runtime_error);
  EXPECT_THROW(view->saveImage(QString::fromStdString((dir / "missing" / "x.png").string()), 100, 100),
               std::runtime_error);
  // The widget still renders after the off-screen windows came and went.
  EXPECT_GT(imageStats(shown()).saturated, 0.02);
  fs::remove_all(dir);
}

// A user exporting the view of a tall panel (the window's is ~360 x 650) at a landscape size for a paper
// gets the sample framed as on screen, not shrunk into the middle: the camera stood back to fit the
// widget's width, and the export used to keep that distance (sample 45-50% of the image's height).
TEST_F(View3dWidget, AnExportOfAnotherShapeFramesTheSampleAsTheScreenDoes) {
  const auto extent = view3d_test::brightExtent;
  view->resize(360, 650);
  view->resetCamera();
  settle();
  const QRectF screen = extent(shown());
  const double onScreen = screen.width() / view->width();  // the narrower side sets the fit
  const QImage img = view->grabImage(1200, 900);
  view3d_test::keepImage(img, "widget_export_landscape");
  const QRectF exported = extent(img);
  std::printf("[ framing ] on screen %.2f of the width; exported %.2f of the height, %.2f of the width\n",
              onScreen, exported.height() / img.height(), exported.width() / img.width());
  EXPECT_GT(onScreen, 0.7);
  // Landscape: the height is now the narrower side and gets about the screen's fill (the box's
  // projection differs a little between the two aspects).
  EXPECT_NEAR(exported.height() / img.height(), onScreen, 0.15);
  EXPECT_LT(exported.width() / img.width(), 0.85);  // and it stays inside the image
  // A portrait export of a portrait view is the screen's picture: the same fill.
  const QImage tall = view->grabImage(360, 650);
  EXPECT_NEAR(extent(tall).width() / tall.width(), onScreen, 0.05);
}
