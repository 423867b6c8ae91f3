#include "elaston/view3d/force_network.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace elaston::view3d {

namespace {

// Control points of the energy map (sRGB), evenly spaced in t: a perceptual ramp from dark violet
// through magenta and orange to pale yellow, close to matplotlib's "plasma" but ending lighter so that
// the strongest chains stand out on the dark background.
constexpr std::array<std::array<double, 3>, 9> kRamp{{
    {0.13, 0.09, 0.50},
    {0.32, 0.05, 0.62},
    {0.50, 0.07, 0.64},
    {0.66, 0.18, 0.56},
    {0.80, 0.30, 0.45},
    {0.91, 0.44, 0.33},
    {0.98, 0.60, 0.21},
    {0.99, 0.78, 0.17},
    {0.98, 0.96, 0.55},
}};

Box sphereExtent(const Snapshot& s) {
  Box b;
  if (s.positions.empty()) return b;
  const double inf = std::numeric_limits<double>::infinity();
  b.lo = {inf, inf, inf};
  b.hi = {-inf, -inf, -inf};
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const double r = i < s.radii.size() ? s.radii[i] : 0.0;
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], s.positions[i][a] - r);
      b.hi[a] = std::max(b.hi[a], s.positions[i][a] + r);
    }
  }
  return b;
}

bool sphereInRange(std::int64_t id, std::size_t n) {
  return id >= 0 && static_cast<std::uint64_t>(id) < n;
}

}  // namespace

std::array<double, 3> energyColor(double t) {
  if (!(t > 0)) return kRamp.front();  // also NaN
  if (t >= 1) return kRamp.back();
  const double x = t * static_cast<double>(kRamp.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = kRamp[i][k] + f * (kRamp[i + 1][k] - kRamp[i][k]);
  return c;
}

std::array<double, 4> scalarBarRegion() {
  return {0.87, 0.10, 0.985, 0.90};
}

std::vector<double> scalarBarTicks(double top) {
  if (!(top > 0) || !std::isfinite(top)) return {0.0};
  // The smallest round step that leaves at most five intervals below top.
  const double raw = top / 5;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * decade >= raw * (1 - 1e-12)) {
      step = m * decade;
      break;
    }
  std::vector<double> ticks;
  for (int k = 0; k <= 6 && k * step <= top * (1 + 1e-9); ++k) ticks.push_back(k * step);
  return ticks;
}

double quantile(const std::vector<double>& values, double q, std::vector<double>& scratch) {
  if (values.empty()) return 0;
  scratch.assign(values.begin(), values.end());
  q = std::clamp(q, 0.0, 1.0);
  const auto k = static_cast<std::size_t>(std::llround(q * static_cast<double>(scratch.size() - 1)));
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
  return scratch[k];
}

void buildForceNetwork(const Snapshot& snap, const ViewOptions& o, ForceNetwork& out) {
  const std::size_t n = snap.positions.size();
  out.spheres.clear();
  out.chains.clear();
  out.sphereEnergy.assign(n, 0.0);
  out.sphereVisible.assign(n, 1);

  double sumR = 0;
  for (std::size_t i = 0; i < n; ++i) sumR += i < snap.radii.size() ? snap.radii[i] : 0.0;
  out.meanRadius = n ? sumR / static_cast<double>(n) : 0.0;

  double sumF = 0;
  std::int64_t nF = 0;
  for (const auto& e : snap.elastons) {
    if (!sphereInRange(e.a, n) || (e.b >= 0 && !sphereInRange(e.b, n))) continue;
    out.sphereEnergy[static_cast<std::size_t>(e.a)] += e.energy;
    if (e.b >= 0) out.sphereEnergy[static_cast<std::size_t>(e.b)] += e.energy;
    sumF += std::abs(e.normalForce);
    ++nF;
  }
  out.meanForce = nF ? sumF / static_cast<double>(nF) : 0.0;

  out.box = snap.observables.box;
  if (!(out.box.volume() > 0)) out.box = sphereExtent(snap);

  if (o.clipAxis != ClipAxis::None) {
    const int axis = static_cast<int>(o.clipAxis) - 1;
    const double plane = out.box.lo[axis] + o.clipFraction * (out.box.hi[axis] - out.box.lo[axis]);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = snap.positions[i][axis];
      out.sphereVisible[i] = o.clipKeepBelow ? (x <= plane) : (x >= plane);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (out.sphereVisible[i]) out.spheres.push_back(static_cast<std::int32_t>(i));

  std::vector<double> values, scratch;
  if (o.showChains) {
    const double fMin = o.chainThreshold > 0 ? o.chainThreshold * out.meanForce : -1.0;
    const double widthPerForce = out.meanForce > 0 ? o.chainWidth * out.meanRadius / out.meanForce : 0.0;
    for (std::size_t k = 0; k < snap.elastons.size(); ++k) {
      const auto& e = snap.elastons[k];
      if (!sphereInRange(e.a, n)) continue;
      if (e.b < 0 && (!o.showWallContacts || e.b < -6)) continue;
      if (e.b >= 0 && !sphereInRange(e.b, n)) continue;
      if (o.chainThreshold > 0 && !(e.normalForce > fMin)) continue;
      const auto a = static_cast<std::size_t>(e.a);
      if (!out.sphereVisible[a] || (e.b >= 0 && !out.sphereVisible[static_cast<std::size_t>(e.b)])) continue;
      DrawnChain c;
      c.elaston = static_cast<std::int32_t>(k);
      c.p0 = snap.positions[a];
      c.p1 = e.b >= 0 ? snap.positions[static_cast<std::size_t>(e.b)] : c.p0 - e.branch;
      c.width = widthPerForce * std::max(e.normalForce, 0.0);
      if (o.showSpheres) {
        c.r0 = o.sphereScale * (a < snap.radii.size() ? snap.radii[a] : 0.0);
        const auto b = static_cast<std::size_t>(e.b);
        c.r1 = e.b >= 0 && b < snap.radii.size() ? o.sphereScale * snap.radii[b] : 0.0;
      }
      out.chains.push_back(c);
    }
  }
  // Colour ranges over every elaston and every sphere, not just the drawn ones: a chain keeps its
  // colour while the threshold or the clipping plane moves.
  if (o.colorRangeMax > 0) {
    out.chainColorMax = o.colorRangeMax;
  } else {
    values.reserve(snap.elastons.size());
    for (const auto& e : snap.elastons) values.push_back(e.energy);
    out.chainColorMax = quantile(values, o.colorQuantile, scratch);
  }
  out.sphereColorMax = quantile(out.sphereEnergy, o.colorQuantile, scratch);
  if (!(out.chainColorMax > 0)) out.chainColorMax = 1;
  if (!(out.sphereColorMax > 0)) out.sphereColorMax = 1;
}

PickResult pickForceNetwork(const Snapshot& snap, const ForceNetwork& net, const ViewOptions& o,
                            const PickRay& ray) {
  PickResult best;
  double bestT = std::numeric_limits<double>::infinity();
  const Vec3& org = ray.origin;
  const Vec3& u = ray.direction;

  if (o.showSpheres) {
    for (auto id : net.spheres) {
      const auto i = static_cast<std::size_t>(id);
      const double r = o.sphereScale * (i < snap.radii.size() ? snap.radii[i] : 0.0);
      const Vec3 oc = org - snap.positions[i];
      const double b = dot(oc, u);
      const double disc = b * b - (dot(oc, oc) - r * r);
      if (disc < 0) continue;
      const double s = std::sqrt(disc);
      double t = -b - s;
      if (t < 0) t = -b + s;  // the ray starts inside
      if (t < 0 || t >= bestT) continue;
      bestT = t;
      best = PickResult{};
      best.kind = PickResult::Kind::Sphere;
      best.sphereId = id;
      best.sphereEnergy = net.sphereEnergy[i];
    }
  }

  if (o.showChains) {
    for (const auto& c : net.chains) {
      // Closest approach of the ray org + t u (t >= 0) and the segment p0 + s v (s in [0, 1]).
      const Vec3 v = c.p1 - c.p0;
      const Vec3 w0 = org - c.p0;
      const double b = dot(u, v), cc = dot(v, v), d = dot(u, w0), e = dot(v, w0);
      const double denom = cc - b * b;
      double s = denom > 1e-12 * std::max(cc, 1e-300) ? (e - d * b) / denom : 0.0;
      s = std::clamp(s, 0.0, 1.0);
      double t = s * b - d;
      if (t < 0) {
        t = 0;
        s = cc > 0 ? std::clamp(e / cc, 0.0, 1.0) : 0.0;
      }
      if (t >= bestT) continue;
      const Vec3 gap = (org + u * t) - (c.p0 + v * s);
      const double tol =
          std::max(0.5 * c.width, ray.tolerancePixels * (ray.worldPerPixel0 + ray.worldPerPixelSlope * t));
      if (norm(gap) > tol) continue;
      bestT = t;
      best = PickResult{};
      best.kind = PickResult::Kind::Chain;
      best.elastonIndex = c.elaston;
      best.contact = snap.elastons[static_cast<std::size_t>(c.elaston)];
    }
  }
  if (best.kind != PickResult::Kind::None) {
    best.distance = bestT;
    best.point = org + u * bestT;
  }
  return best;
}

}  // namespace elaston::view3d
