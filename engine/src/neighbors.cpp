#include "neighbors.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace elaston::detail {

int CellGrid::index(const Vec3& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const int k = static_cast<int>(std::floor((p[a] - origin[a]) / cell));
    c[a] = std::clamp(k, 0, n[a] - 1);  // spheres slightly outside the walls go to the edge cells
  }
  return (c[2] * n[1] + c[1]) * n[0] + c[0];
}

static CellGrid makeGrid(const std::vector<Vec3>& x, double cell) {
  Vec3 lo = x[0], hi = x[0];
  for (const auto& p : x)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  CellGrid g;
  g.origin = lo;
  g.cell = cell;
  for (int a = 0; a < 3; ++a) {
    // Bound the grid so that a blown-up sphere far away cannot ask for billions of cells.
    const double cells = std::floor((hi[a] - lo[a]) / cell) + 1;
    g.n[a] = static_cast<int>(std::clamp(cells, 1.0, 4096.0));
  }
  while (static_cast<double>(g.n[0]) * g.n[1] * g.n[2] > 8.0 * static_cast<double>(x.size()) + 64) {
    g.cell *= 1.26;
    for (int a = 0; a < 3; ++a)
      g.n[a] = static_cast<int>(std::clamp(std::floor((hi[a] - lo[a]) / g.cell) + 1, 1.0, 4096.0));
  }
  return g;
}

std::vector<std::int32_t> cellOrder(const std::vector<Vec3>& x, double cell) {
  std::vector<std::int32_t> perm(x.size());
  std::iota(perm.begin(), perm.end(), 0);
  if (x.empty()) return perm;
  const CellGrid g = makeGrid(x, cell);
  std::vector<int> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) key[i] = g.index(x[i]);
  std::stable_sort(perm.begin(), perm.end(), [&](std::int32_t a, std::int32_t b) { return key[a] < key[b]; });
  return perm;
}

void buildNeighborList(State& s, double skin, bool withWalls) {
  const auto N = static_cast<std::int32_t>(s.x.size());
  NeighborList& L = s.list;
  const bool friction = s.config.material.mu > 0;

  double rMax = 0;
  for (double r : s.radius) rMax = std::max(rMax, r);
  const CellGrid g = makeGrid(s.x, 2 * rMax + skin);
  const int nCells = g.n[0] * g.n[1] * g.n[2];

  // Counting sort of spheres into cells.
  std::vector<std::int32_t> cellStart(nCells + 1, 0), cellOf(N), sorted(N);
  for (std::int32_t i = 0; i < N; ++i) {
    cellOf[i] = g.index(s.x[i]);
    ++cellStart[cellOf[i] + 1];
  }
  for (int c = 0; c < nCells; ++c) cellStart[c + 1] += cellStart[c];
  {
    std::vector<std::int32_t> fill(cellStart.begin(), cellStart.end() - 1);
    for (std::int32_t i = 0; i < N; ++i) sorted[fill[cellOf[i]]++] = i;
  }

  std::vector<std::int32_t> newI, newJ, newStart(N + 1, 0);
  newI.reserve(L.pi.size() + N);
  newJ.reserve(L.pi.size() + N);
  for (std::int32_t i = 0; i < N; ++i) {
    newStart[i] = static_cast<std::int32_t>(newI.size());
    const int c = cellOf[i];
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    const Vec3 xi = s.x[i];
    const double ri = s.radius[i] + skin;
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= g.n[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= g.n[1]) continue;
        // The three cells of a row are contiguous in the sorted array: walk them as one run.
        const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, g.n[0] - 1);
        const int rowBase = (z * g.n[1] + y) * g.n[0];
        for (std::int32_t k = cellStart[rowBase + x0]; k < cellStart[rowBase + x1 + 1]; ++k) {
          const std::int32_t j = sorted[k];
          if (j <= i) continue;
          const double cut = ri + s.radius[j];
          if (norm2(s.x[j] - xi) < cut * cut) {
            newI.push_back(i);
            newJ.push_back(j);
          }
        }
      }
    }
    // Sort the neighbours of i by index: the list then does not depend on the cell layout's row order,
    // and the j accesses walk memory forwards.
    std::sort(newJ.begin() + newStart[i], newJ.end());
  }
  newStart[N] = static_cast<std::int32_t>(newI.size());

  if (friction) {
    // Carry each contact's tangential spring over to the new list (pairs are matched by (i, j)).
    std::vector<Vec3> newHistory(newI.size(), Vec3{});
    if (!L.start.empty() && s.history.size() == L.pj.size()) {
      for (std::int32_t i = 0; i < N; ++i) {
        std::int32_t o = L.start[i];
        const std::int32_t oe = L.start[i + 1];
        for (std::int32_t k = newStart[i]; k < newStart[i + 1]; ++k) {
          while (o < oe && L.pj[o] < newJ[k]) ++o;  // both sorted by j
          if (o < oe && L.pj[o] == newJ[k]) newHistory[k] = s.history[o];
        }
      }
    }
    s.history = std::move(newHistory);
  }
  L.pi = std::move(newI);
  L.pj = std::move(newJ);
  L.start = std::move(newStart);

  for (int w = 0; w < 6; ++w) {
    L.wall[w].clear();
    if (!withWalls) continue;
    const int a = wallAxis(w);
    const double X = s.walls.position[w];
    for (std::int32_t i = 0; i < N; ++i) {
      const double dist = wallIsHigh(w) ? X - s.x[i][a] : s.x[i][a] - X;
      if (dist < s.radius[i] + skin) L.wall[w].push_back(i);
    }
  }
  L.xRef = s.x;
  L.wallRef = s.walls.position;
  ++L.builds;
}

}  // namespace elaston::detail
