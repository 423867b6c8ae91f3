#include "elaston/sample.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "elaston/rng.h"
#include "validate.h"

namespace elaston {

using detail::Bound;
using detail::requireRange;

void SampleSpec::validate() const {
  requireRange("sample.diameter", diameter, 0, Bound::Open, INFINITY, Bound::Open);
  requireRange("sample.lx", lx, 1, Bound::Closed, 1e4, Bound::Closed);
  requireRange("sample.ly", ly, 1, Bound::Closed, 1e4, Bound::Closed);
  requireRange("sample.lz", lz, 1, Bound::Closed, 1e4, Bound::Closed);
  requireRange("sample.keep", keep, 0, Bound::Open, 1, Bound::Closed);
  requireRange("sample.targetCount", static_cast<double>(targetCount), 0, Bound::Closed, 1e9, Bound::Closed);
  requireRange("sample.jitter", jitter, 0, Bound::Closed, 0.1, Bound::Closed);
  if (poly == Polydispersity::Uniform)
    requireRange("sample.polyWidth", polyWidth, 0, Bound::Closed, 1, Bound::Open);
  else if (poly == Polydispersity::Lognormal)
    requireRange("sample.polyWidth", polyWidth, 0, Bound::Closed, 1, Bound::Closed);
}

void hcpDimensions(const SampleSpec& spec, int& nx, int& ny, int& nz) {
  // In units of the radius R = 1/2 diameter: x spacing 2R, rows sqrt(3) R, layers sqrt(8/3) R.
  // The small epsilon makes L = 10 give 10 sites and not 9 when L/(2R) rounds to 9.999999.
  const double eps = 1e-9;
  nx = static_cast<int>(std::floor(spec.lx + eps));
  ny = static_cast<int>(std::floor(spec.ly / (0.5 * std::sqrt(3.0)) + eps));
  nz = static_cast<int>(std::floor(spec.lz / (0.5 * std::sqrt(8.0 / 3.0)) + eps));
}

Sample buildHcpSample(const SampleSpec& spec) {
  spec.validate();
  Sample s;
  hcpDimensions(spec, s.nx, s.ny, s.nz);
  const std::int64_t sites = static_cast<std::int64_t>(s.nx) * s.ny * s.nz;
  s.sites = sites;
  if (sites < 1) throw InvalidParameter("sample: the box holds no lattice site; accepted: lx, ly, lz >= 1");
  if (spec.targetCount > sites)
    throw InvalidParameter("sample.targetCount = " + std::to_string(spec.targetCount) +
                           " is out of range: accepted [1, " + std::to_string(sites) +
                           "] (the lattice sites of this box)");

  const double R0 = 0.5 * spec.diameter;
  Rng rng(spec.seed);

  // Which sites are kept: a Bernoulli draw per site, in lattice order, or exactly targetCount sites
  // by a partial Fisher-Yates shuffle (then sorted back into lattice order).
  std::vector<std::int64_t> kept;
  if (spec.targetCount >= 1) {
    std::vector<std::int64_t> idx(sites);
    for (std::int64_t i = 0; i < sites; ++i) idx[i] = i;
    for (std::int64_t i = 0; i < spec.targetCount; ++i) {
      const auto j = i + static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(sites - i)));
      std::swap(idx[i], idx[j]);
    }
    kept.assign(idx.begin(), idx.begin() + spec.targetCount);
    std::sort(kept.begin(), kept.end());
  } else {
    kept.reserve(static_cast<std::size_t>(static_cast<double>(sites) * spec.keep) + 16);
    for (std::int64_t i = 0; i < sites; ++i)
      if (spec.keep >= 1.0 || rng.uniform() < spec.keep) kept.push_back(i);
  }
  if (kept.empty())
    throw InvalidParameter("sample: thinning left no sphere (keep = " + detail::fmt(spec.keep) +
                           "); raise keep or the box size");

  // Radii (drawn after thinning so that the kept set does not depend on the spread).
  std::vector<double> radii(kept.size(), R0);
  if (spec.poly == Polydispersity::Uniform) {
    for (auto& r : radii) r = R0 * (1.0 + spec.polyWidth * (2.0 * rng.uniform() - 1.0));
  } else if (spec.poly == Polydispersity::Lognormal) {
    for (auto& r : radii) {
      const double z = std::clamp(rng.normal(), -3.0, 3.0);
      r = R0 * std::exp(spec.polyWidth * z);
    }
  }
  const double rMax = *std::max_element(radii.begin(), radii.end());
  // Lattice spacing stretched so nothing overlaps, also after the jitter.
  const double scale = std::max(1.0, rMax / R0) * (1.0 + 2.0 * spec.jitter);

  // HCP (ABAB stacking): x = [2i + ((j + k) mod 2)] R, y = sqrt(3) [j + (k mod 2) / 3] R,
  // z = 2 sqrt(6) / 3 k R, shifted so that the sites start at R from the origin.
  const double R = R0 * scale;
  auto site = [&](std::int64_t n) {
    const int i = static_cast<int>(n % s.nx);
    const int j = static_cast<int>((n / s.nx) % s.ny);
    const int k = static_cast<int>(n / (static_cast<std::int64_t>(s.nx) * s.ny));
    return Vec3{R * (1.0 + 2.0 * i + ((j + k) % 2)), R * (1.0 + std::sqrt(3.0) * (j + (k % 2) / 3.0)),
                R * (1.0 + 2.0 * std::sqrt(6.0) / 3.0 * k)};
  };
  s.positions.reserve(kept.size());
  for (auto n : kept) s.positions.push_back(site(n));
  if (spec.jitter > 0) {
    const double jr = spec.jitter * spec.diameter;
    for (auto& p : s.positions) {
      Vec3 d;
      do {
        d = {2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
      } while (norm2(d) > 1.0);
      p += d * jr;
    }
  }
  s.radii = std::move(radii);

  // Walls start at the bounding box of all sites (kept or not), so that thinning does not move them.
  const double xmax = R * (1.0 + 2.0 * (s.nx - 1) + ((s.ny > 1 || s.nz > 1) ? 1.0 : 0.0)) + R;
  const double ymax = R * (1.0 + std::sqrt(3.0) * ((s.ny - 1) + (s.nz > 1 ? 1.0 / 3.0 : 0.0))) + R;
  const double zmax = R * (1.0 + 2.0 * std::sqrt(6.0) / 3.0 * (s.nz - 1)) + R;
  // The jitter may move a sphere by up to jitter * d beyond its site: the walls give it that room.
  const double room = spec.jitter * spec.diameter;
  s.box.lo = {-room, -room, -room};
  s.box.hi = {xmax + room, ymax + room, zmax + room};
  // A polydisperse sphere larger than R0 * scale cannot exist (scale >= rMax / R0), so all fit.
  return s;
}

}  // namespace elaston
