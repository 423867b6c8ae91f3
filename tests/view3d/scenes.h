// Test scenes for the 3D view: a thinned HCP sample from the engine's builder with synthetic elastons
// between touching lattice neighbours and against the walls. Deterministic (fixed seeds), so every
// count and energy a test expects can be computed from the snapshot itself.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "elaston/sample.h"
#include "elaston/simulation.h"

namespace view3d_test {

// A hash in [0, 1): stable "random" numbers without a generator's state.
inline double unitHash(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * (1.0 / 9007199254740992.0);
}

/// Lattice sample (edge L diameters, each site kept with probability keep) and one elaston per
/// touching pair: overlap delta = 1e-3 d * f with f exponential of mean 1, modulated along z so that
/// there is structure to see; F = kn delta, E = kn delta^2 / 2. Spheres whose surface lies within
/// 0.02 d of a face of the box get a wall elaston (branch from the contact point on the wall).
inline std::shared_ptr<elaston::Snapshot> latticeSnapshot(double L, double keep, std::uint64_t seed,
                                                          std::int64_t target = 0) {
  using namespace elaston;
  SampleSpec spec;
  spec.lx = spec.ly = spec.lz = L;
  spec.keep = keep;
  spec.targetCount = target;
  spec.seed = seed;
  spec.jitter = 0;
  const Sample s = buildHcpSample(spec);
  auto snap = std::make_shared<Snapshot>();
  snap->positions = s.positions;
  snap->radii = s.radii;
  snap->observables.box = s.box;
  snap->observables.spheres = static_cast<std::int64_t>(s.positions.size());
  const double kn = 1e4, d = spec.diameter;

  // Neighbours through a cell grid of edge 1.1 d.
  const double cell = 1.1 * d;
  auto key = [&](const Vec3& p, int dx, int dy, int dz) {
    const auto ix = static_cast<std::int64_t>(std::floor((p.x - s.box.lo.x) / cell)) + dx;
    const auto iy = static_cast<std::int64_t>(std::floor((p.y - s.box.lo.y) / cell)) + dy;
    const auto iz = static_cast<std::int64_t>(std::floor((p.z - s.box.lo.z) / cell)) + dz;
    return (ix * 4096 + iy) * 4096 + iz;
  };
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> grid;
  for (std::size_t i = 0; i < s.positions.size(); ++i)
    grid[key(s.positions[i], 0, 0, 0)].push_back(static_cast<std::int32_t>(i));
  auto overlapFor = [&](std::uint64_t h, const Vec3& at) {
    const double f = -std::log(1.0 - unitHash(h));
    const double mod = 1.0 + 0.6 * std::cos(2.0 * M_PI * (at.z - s.box.lo.z) / (0.5 * L * d));
    return 1e-3 * d * f * mod;
  };
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const Vec3& pi = s.positions[i];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(pi, dx, dy, dz));
          if (it == grid.end()) continue;
          for (auto j : it->second) {
            if (static_cast<std::size_t>(j) <= i) continue;
            const Vec3 br = pi - s.positions[static_cast<std::size_t>(j)];
            const double r = norm(br);
            if (r > 1.02 * (s.radii[i] + s.radii[static_cast<std::size_t>(j)])) continue;
            Elaston e;
            e.a = static_cast<std::int64_t>(i);
            e.b = j;
            e.overlap = overlapFor(seed * 1000003ull + i * 7919ull + static_cast<std::uint64_t>(j), pi);
            e.normalForce = kn * e.overlap;
            e.energy = 0.5 * kn * e.overlap * e.overlap;
            e.normal = br * (1.0 / r);
            e.branch = br;
            snap->elastons.push_back(e);
          }
        }
    for (int w = 0; w < 6; ++w) {
      const int axis = wallAxis(w);
      const bool high = wallIsHigh(w);
      const double plane = high ? s.box.hi[axis] : s.box.lo[axis];
      const double gap = high ? plane - (pi[axis] + s.radii[i]) : (pi[axis] - s.radii[i]) - plane;
      if (gap > 0.02 * d) continue;
      Vec3 contact = pi;
      contact[axis] = plane;
      Elaston e;
      e.a = static_cast<std::int64_t>(i);
      e.b = wallElastonId(w);
      e.overlap = overlapFor(seed * 7777ull + i * 31ull + static_cast<std::uint64_t>(w), pi);
      e.normalForce = kn * e.overlap;
      e.energy = 0.5 * kn * e.overlap * e.overlap;
      e.branch = pi - contact;
      e.normal = e.branch * (1.0 / norm(e.branch));
      snap->elastons.push_back(e);
    }
  }
  double sumF = 0;
  for (const auto& e : snap->elastons) sumF += std::abs(e.normalForce);
  snap->observables.meanContactForce = snap->elastons.empty() ? 0 : sumF / double(snap->elastons.size());
  return snap;
}

}  // namespace view3d_test
