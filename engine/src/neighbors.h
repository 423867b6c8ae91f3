// Linked cells + Verlet half lists with a skin. O(N) per build.
#pragma once

#include <vector>

#include "elaston/state.h"

namespace elaston::detail {

struct CellGrid {
  Vec3 origin;
  double cell = 1;
  int n[3] = {1, 1, 1};
  int index(const Vec3& p) const;
};

/// Builds s.list from the current positions (pairs i < j closer than Ri + Rj + skin; spheres within
/// Ri + skin of each wall plane when walls exist). Carries tangential history over to the new list.
void buildNeighborList(State& s, double skin, bool withWalls);

/// A permutation that orders spheres by cell (z, y, x) for cache locality.
std::vector<std::int32_t> cellOrder(const std::vector<Vec3>& x, double cell);

}  // namespace elaston::detail
