// The drawable network (what the view draws and what a click hits), checked without a display: chain
// selection by threshold, wall contacts, clipping, per-sphere energies, colour ranges and ray picking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "elaston/view3d/force_network.h"
#include "scenes.h"

using namespace elaston;
using namespace elaston::view3d;

namespace {

// Two touching spheres on the x axis and a wall contact of the first one with the x- wall.
Snapshot pairSnapshot() {
  Snapshot s;
  s.positions = {{0.5, 0.5, 0.5}, {1.49, 0.5, 0.5}};
  s.radii = {0.5, 0.5};
  s.observables.box = {{0, 0, 0}, {2, 1, 1}};
  Elaston c;
  c.a = 1;
  c.b = 0;
  c.overlap = 0.01;
  c.normalForce = 100;
  c.energy = 0.5;
  c.normal = {1, 0, 0};
  c.branch = s.positions[1] - s.positions[0];
  Elaston w;
  w.a = 0;
  w.b = kWallXLo;
  w.overlap = 0.002;
  w.normalForce = 20;
  w.energy = 0.02;
  w.normal = {1, 0, 0};
  w.branch = {0.5, 0, 0};  // from the contact point (0, 0.5, 0.5) to the centre
  s.elastons = {c, w};
  return s;
}

}  // namespace

TEST(View3dNetwork, EveryContactIsDrawnByDefaultAndWallContactsEndOnTheWall) {
  const Snapshot s = pairSnapshot();
  ForceNetwork net;
  buildForceNetwork(s, ViewOptions{}, net);
  ASSERT_EQ(net.chains.size(), 2u);
  EXPECT_EQ(net.spheres.size(), 2u);
  EXPECT_DOUBLE_EQ(net.meanForce, 60.0);
  EXPECT_DOUBLE_EQ(net.meanRadius, 0.5);
  const auto& wall = net.chains[1];
  EXPECT_EQ(wall.elaston, 1);
  EXPECT_DOUBLE_EQ(wall.p0.x, 0.5);
  EXPECT_DOUBLE_EQ(wall.p1.x, 0.0);  // the contact point on the x- wall
  EXPECT_DOUBLE_EQ(wall.p1.y, 0.5);
  // Width proportional to the force: chainWidth <R> at the mean force.
  const ViewOptions o;
  EXPECT_NEAR(net.chains[0].width, o.chainWidth * 0.5 * 100.0 / 60.0, 1e-12);
  EXPECT_NEAR(net.chains[0].width / net.chains[1].width, 5.0, 1e-12);
  // Summed energies per sphere: each contact counts for both of its spheres (walls for the sphere).
  EXPECT_DOUBLE_EQ(net.sphereEnergy[0], 0.52);
  EXPECT_DOUBLE_EQ(net.sphereEnergy[1], 0.5);

  ViewOptions noWalls;
  noWalls.showWallContacts = false;
  buildForceNetwork(s, noWalls, net);
  ASSERT_EQ(net.chains.size(), 1u);
  EXPECT_EQ(net.chains[0].elaston, 0);
}

TEST(View3dNetwork, ThresholdKeepsOnlyChainsAboveKTimesTheMeanForce) {
  const auto snap = view3d_test::latticeSnapshot(6, 0.8, 5);
  const auto& el = snap->elastons;
  double sumF = 0;
  for (const auto& e : el) sumF += std::abs(e.normalForce);
  const double mean = sumF / double(el.size());
  ForceNetwork net;
  ViewOptions o;
  buildForceNetwork(*snap, o, net);
  EXPECT_EQ(net.chains.size(), el.size());
  for (double k : {0.5, 1.0, 2.0, 4.0}) {
    o.chainThreshold = k;
    buildForceNetwork(*snap, o, net);
    const auto expected =
        std::count_if(el.begin(), el.end(), [&](const Elaston& e) { return e.normalForce > k * mean; });
    EXPECT_EQ(static_cast<long>(net.chains.size()), expected) << "k = " << k;
    for (const auto& c : net.chains) EXPECT_GT(el[static_cast<std::size_t>(c.elaston)].normalForce, k * mean);
  }
  EXPECT_GT(net.chains.size(), 0u);              // k = 4 still keeps the tail
  EXPECT_LT(net.chains.size(), el.size() / 10);  // and drops the bulk
}

TEST(View3dNetwork, ClippingKeepsOneSideAndTheChainsBetweenSurvivors) {
  const auto snap = view3d_test::latticeSnapshot(6, 0.8, 5);
  const Box& box = snap->observables.box;
  ViewOptions o;
  o.clipAxis = ClipAxis::Y;
  o.clipFraction = 0.4;
  const double plane = box.lo.y + 0.4 * (box.hi.y - box.lo.y);
  ForceNetwork net;
  buildForceNetwork(*snap, o, net);
  const auto below = std::count_if(snap->positions.begin(), snap->positions.end(),
                                   [&](const Vec3& p) { return p.y <= plane; });
  EXPECT_EQ(static_cast<long>(net.spheres.size()), below);
  for (auto id : net.spheres) EXPECT_LE(snap->positions[static_cast<std::size_t>(id)].y, plane);
  std::size_t expectedChains = 0;
  for (const auto& e : snap->elastons) {
    const bool a = snap->positions[static_cast<std::size_t>(e.a)].y <= plane;
    const bool b = e.b < 0 || snap->positions[static_cast<std::size_t>(e.b)].y <= plane;
    expectedChains += a && b;
  }
  EXPECT_EQ(net.chains.size(), expectedChains);
  o.clipKeepBelow = false;
  buildForceNetwork(*snap, o, net);
  for (auto id : net.spheres) EXPECT_GE(snap->positions[static_cast<std::size_t>(id)].y, plane);
}

TEST(View3dNetwork, ColourRangeIsAQuantileOrTheFixedMaximum) {
  const auto snap = view3d_test::latticeSnapshot(6, 0.8, 5);
  std::vector<double> e;
  for (const auto& x : snap->elastons) e.push_back(x.energy);
  std::sort(e.begin(), e.end());
  ForceNetwork net;
  ViewOptions o;
  buildForceNetwork(*snap, o, net);
  const double q98 = e[static_cast<std::size_t>(std::llround(0.98 * double(e.size() - 1)))];
  EXPECT_DOUBLE_EQ(net.chainColorMax, q98);
  EXPECT_LT(net.chainColorMax, e.back());
  o.colorQuantile = 1.0;
  buildForceNetwork(*snap, o, net);
  EXPECT_DOUBLE_EQ(net.chainColorMax, e.back());
  // The threshold and the clipping plane leave the range alone (colours keep their meaning).
  o.chainThreshold = 2.0;
  o.clipAxis = ClipAxis::Z;
  buildForceNetwork(*snap, o, net);
  EXPECT_DOUBLE_EQ(net.chainColorMax, e.back());
  o.colorRangeMax = 0.123;
  buildForceNetwork(*snap, o, net);
  EXPECT_DOUBLE_EQ(net.chainColorMax, 0.123);
  EXPECT_GT(net.sphereColorMax, net.chainColorMax);  // sums over ~10 contacts
  std::vector<double> scratch;
  EXPECT_DOUBLE_EQ(quantile({}, 0.5, scratch), 0.0);
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5, scratch), 2.0);
}

TEST(View3dNetwork, BadIdsAreIgnored) {
  Snapshot s = pairSnapshot();
  Elaston bad = s.elastons[0];
  bad.a = 7;  // no such sphere
  s.elastons.push_back(bad);
  bad.a = 0;
  bad.b = -9;  // no such wall
  s.elastons.push_back(bad);
  ForceNetwork net;
  buildForceNetwork(s, ViewOptions{}, net);
  EXPECT_EQ(net.chains.size(), 2u);
}

TEST(View3dNetwork, RayPicksTheNearestSphereOrChain) {
  const Snapshot s = pairSnapshot();
  ViewOptions o;
  o.sphereScale = 0.3;  // spheres drawn at radius 0.15
  o.chainWidth = 0.3;   // chain widths 0.25 (F = 100) and 0.05 (the wall contact)
  ForceNetwork net;
  buildForceNetwork(s, o, net);
  PickRay ray;
  ray.direction = {0, 0, -1};
  ray.worldPerPixel0 = 0.001;  // parallel projection, 3 px = 0.003
  // Straight down onto sphere 1.
  ray.origin = {1.49, 0.5, 5};
  PickResult hit = pickForceNetwork(s, net, o, ray);
  ASSERT_EQ(hit.kind, PickResult::Kind::Sphere);
  EXPECT_EQ(hit.sphereId, 1);
  EXPECT_DOUBLE_EQ(hit.sphereEnergy, 0.5);
  EXPECT_NEAR(hit.point.z, 0.5 + 0.15, 1e-12);
  EXPECT_NEAR(hit.distance, 5 - 0.65, 1e-12);
  // Between the spheres: the chain (its half width is 0.3 * 0.5 * 100 / 60 / 2 = 0.125).
  ray.origin = {1.0, 0.6, 5};
  hit = pickForceNetwork(s, net, o, ray);
  ASSERT_EQ(hit.kind, PickResult::Kind::Chain);
  EXPECT_EQ(hit.elastonIndex, 0);
  EXPECT_EQ(hit.contact.a, 1);
  EXPECT_EQ(hit.contact.b, 0);
  EXPECT_DOUBLE_EQ(hit.contact.normalForce, 100);
  EXPECT_DOUBLE_EQ(hit.contact.overlap, 0.01);
  EXPECT_DOUBLE_EQ(hit.contact.energy, 0.5);
  // Beyond the half width and the pixel tolerance: nothing.
  ray.origin = {1.0, 0.5 + 0.13, 5};
  EXPECT_EQ(pickForceNetwork(s, net, o, ray).kind, PickResult::Kind::None);
  // The thin wall contact (half width 0.025) is still hit within 3 pixels of its axis...
  ray.origin = {0.25, 0.5 + 0.027, 5};
  ray.worldPerPixel0 = 0.01;
  hit = pickForceNetwork(s, net, o, ray);
  ASSERT_EQ(hit.kind, PickResult::Kind::Chain);
  EXPECT_EQ(hit.contact.b, kWallXLo);
  // ... but not when chains are hidden.
  o.showChains = false;
  EXPECT_EQ(pickForceNetwork(s, net, o, ray).kind, PickResult::Kind::None);
  // A ray along x from the left hits sphere 0 first (nearest), not sphere 1 or the chain.
  o.showChains = true;
  ray.origin = {-5, 0.5, 0.5};
  ray.direction = {1, 0, 0};
  hit = pickForceNetwork(s, net, o, ray);
  ASSERT_EQ(hit.kind, PickResult::Kind::Sphere);
  EXPECT_EQ(hit.sphereId, 0);
}

TEST(View3dNetwork, EnergyColourMapRunsDarkToLight) {
  auto lum = [](const std::array<double, 3>& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
  double last = -1;
  for (int i = 0; i <= 20; ++i) {
    const double l = lum(energyColor(i / 20.0));
    EXPECT_GT(l, last) << i;  // monotone lightness: a scientist can read the order without the bar
    last = l;
  }
  EXPECT_EQ(energyColor(-1), energyColor(0));
  EXPECT_EQ(energyColor(7), energyColor(1));
  EXPECT_EQ(energyColor(std::nan("")), energyColor(0));
}

TEST(View3dNetwork, ScalarBarTicksAreRoundValuesFromZeroUpToTheTop) {
  EXPECT_EQ(scalarBarTicks(8.02), (std::vector<double>{0, 2, 4, 6, 8}));
  EXPECT_EQ(scalarBarTicks(1.0), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
  EXPECT_EQ(scalarBarTicks(0.0), (std::vector<double>{0}));
  EXPECT_EQ(scalarBarTicks(std::nan("")), (std::vector<double>{0}));
  EXPECT_EQ(scalarBarTicks(-3), (std::vector<double>{0}));
  for (double top : {1e-7, 3.3e-4, 0.0123, 0.99, 1.01, 2.5, 7.3, 9.99, 10.0, 47.0, 1234.5, 8.7e6}) {
    const auto t = scalarBarTicks(top);
    ASSERT_GE(t.size(), 4u) << top;
    ASSERT_LE(t.size(), 6u) << top;
    EXPECT_EQ(t.front(), 0.0);
    EXPECT_LE(t.back(), top * (1 + 1e-9)) << top;
    const double step = t[1];
    // A round step: 1, 2, 2.5 or 5 times a power of ten.
    const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 2.5) < 1e-9 ||
                std::abs(m - 5) < 1e-9)
        << top << ": step " << step;
    for (std::size_t k = 1; k < t.size(); ++k) EXPECT_NEAR(t[k] - t[k - 1], step, 1e-9 * step) << top;
    EXPECT_GT(t.back() + step, top * (1 - 1e-9)) << top << ": the ticks stop short of the top";
  }
}
