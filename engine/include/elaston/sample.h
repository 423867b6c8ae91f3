// Sample builder: a hexagonal close packing filling a box, randomly thinned.
#pragma once

#include <cstdint>
#include <vector>

#include "elaston/types.h"

namespace elaston {

enum class Polydispersity { None, Uniform, Lognormal };

struct SampleSpec {
  /// Box edge lengths in sphere diameters. The lattice has floor(Lx) sites along x,
  /// floor(Ly / (sqrt(3) R)) rows and floor(Lz / (sqrt(8/3) R)) layers (the MechSys generator's rule,
  /// which gives 150, 1320, 6460, 16744, 36720 sites for cubes of 5, 10, 17, 23, 30).
  double lx = 10, ly = 10, lz = 10;
  double diameter = 1.0;
  /// Each site is kept with probability `keep` in (0, 1] ...
  double keep = 1.0;
  /// ... unless targetCount >= 1: then exactly that many sites, chosen uniformly without replacement.
  std::int64_t targetCount = 0;
  std::uint64_t seed = 1;
  /// Optional size spread. Uniform: R = R0 (1 + w (2u - 1)), w in [0, 1). Lognormal: ln(R/R0) normal
  /// with standard deviation w (clipped at 3 w), w in [0, 1]. With a spread, lattice positions are
  /// scaled by R_max / R0 so that no two spheres overlap at the start.
  Polydispersity poly = Polydispersity::None;
  double polyWidth = 0.0;
  /// Each sphere is displaced uniformly within a ball of radius jitter * diameter, and the lattice
  /// spacing is stretched by (1 + 2 jitter) so that nothing overlaps, [0, 0.1]. The ideal lattice is
  /// symmetric: at low pressure (p R / kn <~ 1e-5) its vacancies leave balanced but unstable
  /// configurations that a relaxation can stop on (measured: at L = 5, p R / kn = 5e-7 and 5e-6, a
  /// run "converged" on the lattice and then collapsed by 2-3% in packing fraction when continued).
  /// A displacement of 1e-3 d breaks that symmetry and changes nothing else measurable.
  double jitter = 1e-3;

  /// Throws InvalidParameter naming the bad field and its accepted range.
  void validate() const;
};

struct Sample {
  std::vector<Vec3> positions;
  std::vector<double> radii;
  /// The bounding box of all lattice sites (kept or not) with their radii: where the walls start.
  Box box;
  std::int64_t sites = 0;  ///< lattice sites before thinning
  int nx = 0, ny = 0, nz = 0;
};

/// Lattice site counts for a spec (no thinning): nx, ny, nz.
void hcpDimensions(const SampleSpec& spec, int& nx, int& ny, int& nz);

/// Builds the sample. Same spec -> same sample, bit for bit, on every compiler and platform.
Sample buildHcpSample(const SampleSpec& spec);

}  // namespace elaston
