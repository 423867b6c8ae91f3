// The chains of the scene: camera-facing ribbons, hairlines for those thinner than 1.5 pixels, placed
// again whenever the view changes, in fixed-slot polydata (ChainLayer).
#include <vtkCamera.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkTypeInt32Array.h>

#include <cmath>

#include "scene_impl.h"

namespace elaston::view3d::detail {

namespace {
// Two unit vectors perpendicular to the unit vector t and to each other.
void perpendiculars(const Vec3& t, Vec3& e1, Vec3& e2) {
  const Vec3 helper = std::abs(t.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1 = cross(t, helper);
  e1 *= 1.0 / norm(e1);
  e2 = cross(t, e1);
}
}  // namespace

ChainLayer::ChainLayer(int perSlot) : pointsPerSlot(perSlot) {
  posArr->SetNumberOfComponents(3);
  rgbaArr->SetNumberOfComponents(4);
  rgbaArr->SetName("colors");
  pos.reserve(3);
  rgba.reserve(4);
  points->SetData(posArr);
  poly->SetPoints(points);
  if (perSlot == 4)
    poly->SetPolys(cells);
  else
    poly->SetLines(cells);
  poly->GetPointData()->SetScalars(rgbaArr);
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  mapper->ScalarVisibilityOn();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false);
  actor->ForceOpaqueOn();  // the ribbons' alpha is no opacity (see kRibbonShade); lines have 255
}

void ChainLayer::reserve(std::size_t n) {
  if (n <= capacity && !(capacity > 1024 && n < capacity / 4)) return;
  capacity = n + n / 4 + 16;
  const auto per = static_cast<std::size_t>(pointsPerSlot);
  const std::size_t cellsPerSlot = per == 4 ? 2 : 1, idsPerCell = per == 4 ? 3 : 2;
  // 32-bit indices: half the memory of vtkIdType, and 4 points a slot stays far below 2^31.
  auto offsets = Ptr<vtkTypeInt32Array>::New();
  auto conn = Ptr<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(cellsPerSlot * capacity + 1));
  conn->SetNumberOfValues(static_cast<vtkIdType>(cellsPerSlot * idsPerCell * capacity));
  std::int32_t* off = offsets->GetPointer(0);
  std::int32_t* cn = conn->GetPointer(0);
  // Ribbon points: 0 1 across the first end, 2 3 across the second; line points: 0 1.
  constexpr std::array<int, 6> kRibbon{0, 1, 3, 0, 3, 2};
  for (std::size_t c = 0; c < capacity; ++c) {
    const auto base = static_cast<std::int32_t>(per * c);
    if (per == 4) {
      for (int k : kRibbon) *cn++ = base + k;
    } else {
      *cn++ = base;
      *cn++ = base + 1;
    }
  }
  for (std::size_t t = 0; t <= cellsPerSlot * capacity; ++t)
    off[t] = static_cast<std::int32_t>(idsPerCell * t);
  cells->SetData(offsets, conn);
  cells->Modified();
  pos.resize(3 * per * capacity);
  rgba.resize(4 * per * capacity);
}

void ChainLayer::finish(const Vec3& park) {
  const auto per = static_cast<std::size_t>(pointsPerSlot);
  for (std::size_t v = per * count; v < per * capacity; ++v) {
    pos[3 * v] = static_cast<float>(park.x);
    pos[3 * v + 1] = static_cast<float>(park.y);
    pos[3 * v + 2] = static_cast<float>(park.z);
  }
  std::fill(rgba.begin() + static_cast<std::ptrdiff_t>(4 * per * count), rgba.end(),
            static_cast<unsigned char>(0));
  posArr->SetArray(pos.data(), static_cast<vtkIdType>(pos.size()), 1);
  rgbaArr->SetArray(rgba.data(), static_cast<vtkIdType>(rgba.size()), 1);
  posArr->Modified();
  rgbaArr->Modified();
  points->Modified();
  poly->Modified();
  actor->SetVisibility(count > 0);
}

void Scene::Impl::fillChains() {
  const std::size_t n = (snapshot && options.showChains) ? net.chains.size() : 0;
  chainCount = n;
  chainColor.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    chainColor[k] = mapColor(snapshot->elastons[static_cast<std::size_t>(net.chains[k].elaston)].energy,
                             net.chainColorMax);
  placeChains();
}

// The ribbons face the camera: each is widened across its axis and the line of sight, so a chain has
// its full width from every direction with two triangles. On llvmpipe a frame costs more with the
// number of thin primitives than with their area (a second pair of triangles per chain for shading
// cost 40% more a frame); chains thinner than 1.5 pixels at the current view are drawn as one-pixel
// lines instead, a third cheaper than a ribbon of the same width and as visible (measured: 1e5
// spheres, 4.7e5 chains, 480 -> 315 ms of CPU a frame with all chains as lines). The chains are placed
// again whenever the camera or the viewport changes (a renderer StartEvent): a pass over the chains
// and a vertex buffer upload, no index buffer rebuild (ChainLayer). Every chain is at least a
// hairline: weak chains stay visible.
void Scene::Impl::placeChains() {
  const std::size_t n = chainCount;
  vtkCamera* cam = renderer->GetActiveCamera();
  const double* cp = cam->GetPosition();
  const double* fp = cam->GetFocalPoint();
  const Vec3 eye{cp[0], cp[1], cp[2]};
  Vec3 look{fp[0] - cp[0], fp[1] - cp[1], fp[2] - cp[2]};
  look *= 1.0 / std::max(norm(look), 1e-300);
  const bool parallel = cam->GetParallelProjection() != 0;
  const int* size = renderer->GetSize();
  const double heightPx = size[1] > 0 ? size[1] : 0.0;
  // World size of one pixel: at distance d from the eye (perspective) or everywhere (parallel).
  const double pxSlope =
      heightPx > 0 ? 2.0 * std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0) / heightPx : 0.0;
  const double pxParallel = heightPx > 0 ? 2.0 * cam->GetParallelScale() / heightPx : 0.0;
  auto pixel = [&](const Vec3& at) {
    return parallel ? pxParallel : pxSlope * std::abs(dot(at - eye, look));
  };

  // Which chains are hairlines at this view (before the viewport has a size: none).
  std::size_t nLines = 0;
  thinScratch.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& c = net.chains[k];
    const double px = pixel((c.p0 + c.p1) * 0.5);
    thinScratch[k] = px > 0 && c.width < 1.5 * px;
    nLines += thinScratch[k];
  }
  ribbons.reserve(n - nLines);
  hairlines.reserve(nLines);
  ribbons.count = hairlines.count = 0;

  for (std::size_t k = 0; k < n; ++k) {
    const auto& c = net.chains[k];
    // From sphere surface to sphere surface: the part inside a sphere is hidden by it anyway (and the
    // impostors' flat depth would let it show through), and shorter chains are cheaper to fill.
    const Vec3 axis = c.p1 - c.p0;
    const double axisLen = norm(axis);
    Vec3 q0 = c.p0, q1 = c.p1;
    if (axisLen > c.r0 + c.r1) {
      q0 += axis * (c.r0 / axisLen);
      q1 -= axis * (c.r1 / axisLen);
    }
    const Rgb8 col = chainColor[k];
    if (thinScratch[k]) {
      float* p = hairlines.pos.data() + 6 * hairlines.count;
      unsigned char* q = hairlines.rgba.data() + 8 * hairlines.count;
      for (const Vec3& v : {q0, q1}) {
        *p++ = static_cast<float>(v.x);
        *p++ = static_cast<float>(v.y);
        *p++ = static_cast<float>(v.z);
        *q++ = col.r;
        *q++ = col.g;
        *q++ = col.b;
        *q++ = 255;
      }
      ++hairlines.count;
      continue;
    }
    const Vec3 mid = (q0 + q1) * 0.5;
    const Vec3 sight = parallel ? look : mid - eye;
    Vec3 side = cross(axis, sight);
    double len = norm(side);
    if (!(len > 1e-12 * norm(sight) * axisLen)) {  // seen end on (or a zero-length chain)
      Vec3 e2;
      perpendiculars(sight * (1.0 / std::max(norm(sight), 1e-300)), side, e2);
      len = 1;
    }
    side *= 0.5 * c.width / len;
    float* p = ribbons.pos.data() + 12 * ribbons.count;
    unsigned char* q = ribbons.rgba.data() + 16 * ribbons.count;
    int v = 0;
    for (const Vec3& w : {q0 - side, q0 + side, q1 - side, q1 + side}) {
      *p++ = static_cast<float>(w.x);
      *p++ = static_cast<float>(w.y);
      *p++ = static_cast<float>(w.z);
      *q++ = col.r;
      *q++ = col.g;
      *q++ = col.b;
      *q++ = (v++ % 2) ? 255 : 0;  // across the ribbon, for the shading
    }
    ++ribbons.count;
  }
  // Unused slots: degenerate at the box centre (inside every bound the camera uses).
  const Vec3 centre = (net.box.lo + net.box.hi) * 0.5;
  ribbons.finish(centre);
  hairlines.finish(centre);
  placedFor = viewSignature();
}

std::array<double, 13> Scene::Impl::viewSignature() const {
  vtkCamera* cam = renderer->GetActiveCamera();
  const double* cp = cam->GetPosition();
  const double* fp = cam->GetFocalPoint();
  const int* size = renderer->GetSize();
  return {cp[0],
          cp[1],
          cp[2],
          fp[0],
          fp[1],
          fp[2],
          cam->GetViewAngle(),
          cam->GetParallelScale(),
          static_cast<double>(cam->GetParallelProjection()),
          static_cast<double>(size[0]),
          static_cast<double>(size[1]),
          static_cast<double>(chainCount),
          0.0};
}

}  // namespace elaston::view3d::detail
