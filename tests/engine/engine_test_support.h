#pragma once
// Shared helpers for the engine tests: samples, finiteness checks, pair distances, hashes, sums.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "elaston/observables.h"
#include "elaston/params.h"
#include "elaston/sample.h"
#include "elaston/simulation.h"
#include "elaston/types.h"

namespace elaston::test {

/// A thinned HCP cube of side L (diameters), unit diameter, with the builder's default jitter unless
/// another one is given (0: the ideal lattice).
inline Sample hcpCube(double L, double keep, std::uint64_t seed, double jitter = SampleSpec{}.jitter) {
  SampleSpec spec;
  spec.lx = spec.ly = spec.lz = L;
  spec.keep = keep;
  spec.seed = seed;
  spec.jitter = jitter;
  return buildHcpSample(spec);
}

/// Mass of a sphere of radius r and density rho.
inline double sphereMass(double r, double rho = 1.0) {
  return rho * 4.0 / 3.0 * M_PI * r * r * r;
}

/// The documented automatic time step (params.h): dtFactor sqrt(m_min / k_max) (sqrt(1 + zeta^2) - zeta),
/// zeta = gn / (2 sqrt(m_eff k_max)) the dashpot's damping ratio for two of the lightest spheres, capped
/// by the dashpots' step limit m_min / (8 g).
inline double automaticDt(const SimulationConfig& c, double minMass) {
  double k = std::max(c.material.kn, c.material.wallKn);
  if (c.material.mu > 0 && 3.5 * c.material.ktOverKn * c.material.kn > k * (1 + 1e-9))
    k = 3.5 * c.material.ktOverKn * c.material.kn;  // the tangential spring on solid spheres' sliding
  double gn = c.material.gn;
  if (c.material.restitution > 0) {
    const double le = std::log(c.material.restitution);
    gn = 2 * std::sqrt(0.5 * minMass * c.material.kn) * (-le) / std::sqrt(M_PI * M_PI + le * le);
  }
  const double zeta = gn / (2 * std::sqrt(0.5 * minMass * k));
  const double spring = c.integration.dtFactor * std::sqrt(minMass / k) * (std::sqrt(1 + zeta * zeta) - zeta);
  // ... and at most the dashpots' limit m_min / (8 g) (g = gn, plus gt when friction is on).
  const double g = gn + (c.material.mu > 0 ? c.material.gtOverGn * gn : 0.0);
  return g > 0 ? std::min(spring, minMass / (8 * g)) : spring;
}

/// FNV-1a over the bit patterns of doubles, byte order fixed (least significant byte first), so that
/// the value does not depend on the platform's endianness.
inline std::uint64_t fnvDoubles(const std::vector<double>& v, std::uint64_t h = 1469598103934665603ull) {
  for (double d : v) {
    const auto bits = std::bit_cast<std::uint64_t>(d);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return h;
}
inline std::uint64_t fnvInts(const std::vector<std::int64_t>& v, std::uint64_t h = 1469598103934665603ull) {
  for (std::int64_t x : v) {
    const auto bits = static_cast<std::uint64_t>(x);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return h;
}

/// Smallest value of |x_i - x_j| - (r_i + r_j) over all pairs (negative: overlap), by a cell grid.
/// Also counts, for each sphere, the neighbours with |gap| <= touchTol (touching).
struct PairScan {
  double minGap = INFINITY;
  std::vector<int> touching;
};
inline PairScan scanPairs(const std::vector<Vec3>& x, const std::vector<double>& r, double touchTol = 1e-9) {
  PairScan out;
  out.touching.assign(x.size(), 0);
  if (x.empty()) return out;
  double rMax = *std::max_element(r.begin(), r.end());
  const double cell = 2 * rMax + 2 * touchTol + 1e-12;
  Vec3 lo = x[0];
  for (const auto& p : x)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]);
  auto key = [&](int i, int j, int k) { return (static_cast<std::int64_t>(i) * 1000003 + j) * 1000003 + k; };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  std::vector<std::array<int, 3>> c(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) {
    for (int a = 0; a < 3; ++a) c[n][a] = static_cast<int>(std::floor((x[n][a] - lo[a]) / cell));
    grid[key(c[n][0], c[n][1], c[n][2])].push_back(static_cast<int>(n));
  }
  for (std::size_t n = 0; n < x.size(); ++n)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(c[n][0] + dx, c[n][1] + dy, c[n][2] + dz));
          if (it == grid.end()) continue;
          for (int m : it->second) {
            if (m <= static_cast<int>(n)) continue;
            const double gap = norm(x[n] - x[m]) - (r[n] + r[m]);
            out.minGap = std::min(out.minGap, gap);
            if (std::abs(gap) <= touchTol) ++out.touching[n], ++out.touching[static_cast<std::size_t>(m)];
          }
        }
  return out;
}

inline bool finite(double x) {
  return std::isfinite(x);
}

/// Every number in the observables is finite, except the two ratios that are documented to be
/// +inf when their denominator vanishes (which must then not be NaN).
inline ::testing::AssertionResult observablesSane(const Observables& o) {
  auto bad = [](const char* what, double v) {
    return ::testing::AssertionFailure() << what << " = " << v << " is not finite";
  };
  const EnergyLedger& e = o.energy;
  const std::pair<const char*, double> fields[] = {
      {"time", o.time},
      {"dt", o.dt},
      {"energy.kineticSpheres", e.kineticSpheres},
      {"energy.kineticWalls", e.kineticWalls},
      {"energy.elasticNormal", e.elasticNormal},
      {"energy.elasticTangential", e.elasticTangential},
      {"energy.wallWork", e.wallWork},
      {"energy.gravityWork", e.gravityWork},
      {"energy.injected", e.injected},
      {"energy.dashpot", e.dashpot},
      {"energy.friction", e.friction},
      {"energy.wallDamping", e.wallDamping},
      {"energy.viscous", e.viscous},
      {"energy.local", e.local},
      {"energy.fire", e.fire},
      {"meanStress", o.meanStress},
      {"volume", o.volume},
      {"packingFraction", o.packingFraction},
      {"coordination", o.coordination},
      {"coordinationNonRattler", o.coordinationNonRattler},
      {"wallStressError", o.wallStressError},
      {"meanContactForce", o.meanContactForce},
      {"relativeImbalance", e.relativeImbalance()},
  };
  for (const auto& [name, v] : fields)
    if (!finite(v)) return bad(name, v);
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q)
      if (!finite(o.stress[p][q])) return bad("stress", o.stress[p][q]);
  for (int w = 0; w < 6; ++w)
    if (!finite(o.wallStress[w])) return bad("wallStress", o.wallStress[w]);
  for (int a = 0; a < 3; ++a) {
    if (!finite(o.box.lo[a]) || !finite(o.box.hi[a])) return bad("box", o.box.lo[a]);
    if (!finite(o.appliedStress[a])) return bad("appliedStress", o.appliedStress[a]);
  }
  if (std::isnan(o.unbalancedForce)) return bad("unbalancedForce", o.unbalancedForce);
  if (std::isnan(o.kineticRatio)) return bad("kineticRatio", o.kineticRatio);
  return ::testing::AssertionSuccess();
}

/// Every position, velocity and wall coordinate of the state is finite.
inline ::testing::AssertionResult stateFinite(const State& s) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const Vec3& x = s.x[i];
    const Vec3& v = s.v[i];
    if (!finite(x.x + x.y + x.z + v.x + v.y + v.z))
      return ::testing::AssertionFailure() << "sphere " << s.id[i] << " is not finite";
  }
  for (int w = 0; w < 6; ++w)
    if (!finite(s.walls.position[w]) || !finite(s.walls.velocity[w]))
      return ::testing::AssertionFailure() << "wall " << w << " is not finite";
  return ::testing::AssertionSuccess();
}

/// Total momentum and angular momentum (about the origin) of the spheres, and the scales to compare
/// their errors with (sum m |v| and sum m |x| |v|).
struct Momenta {
  Vec3 p, l;
  double pScale = 0, lScale = 0;
};
inline Momenta momenta(const State& s) {
  Momenta m;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double mass = 1.0 / s.invMass[i];
    m.p += s.v[i] * mass;
    m.l += cross(s.x[i], s.v[i]) * mass;
    m.pScale += mass * norm(s.v[i]);
    m.lScale += mass * norm(s.x[i]) * norm(s.v[i]);
  }
  return m;
}

/// Least-squares slope of y against x.
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
  const double mx = sx / n, my = sy / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

/// Prints a measured figure so that the numbers show in the test log (and in the XML as a property).
inline void report(const std::string& key, double value) {
  std::printf("[ measure  ] %s = %.6g\n", key.c_str(), value);
  ::testing::Test::RecordProperty(key, std::to_string(value));
}

}  // namespace elaston::test
