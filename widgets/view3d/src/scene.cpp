#include "scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkOutlineSource.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace elaston::view3d::detail {

namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

constexpr int kTable = 256;
constexpr std::array<double, 3> kPlainSphere{0.70, 0.74, 0.80};
constexpr std::array<double, 3> kBackgroundBottom{0.055, 0.060, 0.080};
constexpr std::array<double, 3> kBackgroundTop{0.20, 0.22, 0.27};
constexpr std::array<double, 3> kText{0.93, 0.94, 0.96};

// Sphere impostors: the point Gaussian mapper draws one camera-facing triangle per point, and this
// fragment code turns it into a shaded sphere (a disc of radius 1 in offset units, a normal from the
// offset, one head light from the upper left, a small highlight). The depth stays that of the centre
// plane, which is fine for spheres drawn smaller than their contacts.
constexpr const char* kSphereSplat =
    "//VTK::Color::Impl\n"
    "  float d2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "  if (d2 > 1.0) { discard; }\n"
    "  vec3 nrm = vec3(offsetVCVSOutput.xy, sqrt(1.0 - d2));\n"
    "  vec3 lgt = normalize(vec3(-0.35, 0.45, 1.0));\n"
    "  float dif = max(dot(nrm, lgt), 0.0);\n"
    // The highlight h^32 by squaring: pow() is an exp and a log per fragment on llvmpipe.
    "  float spc = max(dot(nrm, normalize(lgt + vec3(0.0, 0.0, 1.0))), 0.0);\n"
    "  spc *= spc; spc *= spc; spc *= spc; spc *= spc; spc *= spc;\n"
    "  diffuseColor = diffuseColor * (0.22 + 0.78 * dif) + vec3(0.30 * spc);\n"
    "  ambientColor = vec3(0.0);\n";

// Chain ribbons: vertex alpha = position across (0..1); a cylinder's shade from it, opacity 1.
constexpr const char* kRibbonShade =
    "//VTK::Color::Impl\n"
    "  float across = 2.0 * vertexColorVSOutput.a - 1.0;\n"
    "  float shade = 0.40 + 0.60 * sqrt(max(0.0, 1.0 - across * across));\n"
    "  ambientColor *= shade;\n"
    "  diffuseColor *= shade;\n"
    "  opacity = 1.0;\n";

struct Rgb8 {
  unsigned char r, g, b;
};

Rgb8 toRgb8(const std::array<double, 3>& c) {
  auto q = [](double x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  return {q(c[0]), q(c[1]), q(c[2])};
}

// Two unit vectors perpendicular to the unit vector t and to each other.
void perpendiculars(const Vec3& t, Vec3& e1, Vec3& e2) {
  const Vec3 helper = std::abs(t.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1 = cross(t, helper);
  e1 *= 1.0 / norm(e1);
  e2 = cross(t, e1);
}

// The walls' back faces are drawn opaque in a colour mixed towards the background: nothing lies behind
// them but the background, so this looks like a translucent wall and avoids a blended pass over much
// of the screen (13 ms of a 1280 x 800 frame on llvmpipe). The front faces are culled.
std::array<double, 3> wallColor(double opacity) {
  constexpr std::array<double, 3> wall{0.55, 0.66, 0.85};
  const double a = std::clamp(opacity, 0.0, 1.0);
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = (1 - a) * 0.5 * (kBackgroundBottom[k] + kBackgroundTop[k]) + a * wall[k];
  return c;
}

void fillLookupTable(vtkLookupTable* lut) {
  lut->SetNumberOfTableValues(kTable);
  for (int i = 0; i < kTable; ++i) {
    const auto c = energyColor(static_cast<double>(i) / (kTable - 1));
    lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
}

}  // namespace

// A polydata of fixed-size slots, one chain a slot: ribbons (4 points, 2 triangles) or hairlines (2
// points, 1 line). The cells depend only on the capacity (slots beyond the count are degenerate at
// one point), so when only positions and colours change VTK re-uploads the vertex buffer and keeps
// its index buffer. Positions and colours live in our buffers, handed to VTK without copies.
struct ChainLayer {
  int pointsPerSlot = 4;  // 4: ribbon, 2: line
  std::size_t capacity = 0, count = 0;
  std::vector<float> pos;
  std::vector<unsigned char> rgba;
  Ptr<vtkFloatArray> posArr = Ptr<vtkFloatArray>::New();
  Ptr<vtkUnsignedCharArray> rgbaArr = Ptr<vtkUnsignedCharArray>::New();
  Ptr<vtkPoints> points = Ptr<vtkPoints>::New();
  Ptr<vtkCellArray> cells = Ptr<vtkCellArray>::New();
  Ptr<vtkPolyData> poly = Ptr<vtkPolyData>::New();
  Ptr<vtkPolyDataMapper> mapper = Ptr<vtkPolyDataMapper>::New();
  Ptr<vtkActor> actor = Ptr<vtkActor>::New();

  explicit ChainLayer(int perSlot) : pointsPerSlot(perSlot) {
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

  // Room for n slots: grows by a quarter beyond the need, shrinks when less than a quarter is used.
  void reserve(std::size_t n) {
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

  // Fills the unused slots with degenerate cells at `park` and hands the buffers to VTK.
  void finish(const Vec3& park) {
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
};

struct Scene::Impl {
  ViewOptions options;
  std::shared_ptr<const Snapshot> snapshot;
  ForceNetwork net;
  bool cameraSet = false;

  Ptr<vtkRenderer> renderer = Ptr<vtkRenderer>::New();

  // Spheres: points, drawn radii and colours in our own buffers, handed to VTK without copies.
  std::vector<float> spherePos, sphereRad;
  std::vector<unsigned char> sphereRgb;
  Ptr<vtkFloatArray> spherePosArr = Ptr<vtkFloatArray>::New();
  Ptr<vtkFloatArray> sphereRadArr = Ptr<vtkFloatArray>::New();
  Ptr<vtkUnsignedCharArray> sphereRgbArr = Ptr<vtkUnsignedCharArray>::New();
  Ptr<vtkPoints> spherePoints = Ptr<vtkPoints>::New();
  Ptr<vtkPolyData> spherePoly = Ptr<vtkPolyData>::New();
  Ptr<vtkPointGaussianMapper> sphereMapper = Ptr<vtkPointGaussianMapper>::New();
  Ptr<vtkActor> sphereActor = Ptr<vtkActor>::New();

  // Chains: camera-facing shaded ribbons, and one-pixel lines for those thinner than 1.5 pixels at the
  // current view (see placeChains).
  std::size_t chainCount = 0;
  std::vector<Rgb8> chainColor;            // per drawn chain
  std::vector<unsigned char> thinScratch;  // per drawn chain: a hairline at this view
  ChainLayer ribbons{4}, hairlines{2};
  std::array<double, 13> placedFor{};
  int barFontSize = 0;

  Ptr<vtkCubeSource> wallSource = Ptr<vtkCubeSource>::New();
  Ptr<vtkPolyDataMapper> wallMapper = Ptr<vtkPolyDataMapper>::New();
  Ptr<vtkActor> wallActor = Ptr<vtkActor>::New();
  Ptr<vtkOutlineSource> edgeSource = Ptr<vtkOutlineSource>::New();
  Ptr<vtkPolyDataMapper> edgeMapper = Ptr<vtkPolyDataMapper>::New();
  Ptr<vtkActor> edgeActor = Ptr<vtkActor>::New();

  Ptr<vtkLookupTable> chainLut = Ptr<vtkLookupTable>::New();
  Ptr<vtkLookupTable> sphereLut = Ptr<vtkLookupTable>::New();
  Ptr<vtkScalarBarActor> scalarBar = Ptr<vtkScalarBarActor>::New();
  Ptr<vtkDoubleArray> tickValues = Ptr<vtkDoubleArray>::New();
  std::array<Rgb8, kTable> table{};

  Impl();
  ~Impl() { renderer->RemoveObserver(startObserver); }
  unsigned long startObserver = 0;
  void refill();
  void fillSpheres();
  void fillChains();
  void placeChains();
  std::array<double, 13> viewSignature() const;
  void onRenderStart(vtkObject*, unsigned long, void*);
  void updateWalls();
  void updateScalarBar();
  Rgb8 mapColor(double value, double top) const {
    const double t = top > 0 ? value / top : 0.0;
    const int i = std::clamp(static_cast<int>(t * (kTable - 1) + 0.5), 0, kTable - 1);
    return table[static_cast<std::size_t>(i)];
  }
};

Scene::Impl::Impl() {
  for (int i = 0; i < kTable; ++i)
    table[static_cast<std::size_t>(i)] = toRgb8(energyColor(i / double(kTable - 1)));
  fillLookupTable(chainLut);
  fillLookupTable(sphereLut);

  renderer->GradientBackgroundOn();
  renderer->SetBackground(kBackgroundBottom.data());
  renderer->SetBackground2(kBackgroundTop.data());
  renderer->SetUseDepthPeeling(false);

  spherePosArr->SetNumberOfComponents(3);
  sphereRadArr->SetNumberOfComponents(1);
  sphereRadArr->SetName("radius");
  sphereRgbArr->SetNumberOfComponents(3);
  sphereRgbArr->SetName("colors");
  spherePos.reserve(3);
  sphereRad.reserve(1);
  sphereRgb.reserve(3);
  spherePoints->SetData(spherePosArr);
  spherePoly->SetPoints(spherePoints);
  spherePoly->GetPointData()->AddArray(sphereRadArr);
  spherePoly->GetPointData()->SetScalars(sphereRgbArr);
  sphereMapper->SetInputData(spherePoly);
  sphereMapper->SetScaleArray("radius");
  sphereMapper->SetScaleFactor(1.0);
  sphereMapper->SetEmissive(0);
  sphereMapper->SetSplatShaderCode(kSphereSplat);
  sphereMapper->SetTriangleScale(1.0);
  sphereMapper->SetColorModeToDirectScalars();
  sphereMapper->SetScalarModeToUsePointData();
  sphereMapper->ScalarVisibilityOn();
  sphereActor->SetMapper(sphereMapper);

  // Ribbons shaded like a lit cylinder: the alpha of the vertex colour carries the position across the
  // ribbon (0 on one edge, 1 on the other), and the fragment code darkens towards the edges. An
  // arithmetic shade, not a texture: a texture lookup per fragment cost 20% of a frame on llvmpipe.
  ribbons.actor->GetShaderProperty()->AddFragmentShaderReplacement("//VTK::Color::Impl", true, kRibbonShade,
                                                                   false);
  ribbons.actor->GetProperty()->BackfaceCullingOff();
  hairlines.actor->GetProperty()->SetLineWidth(1);

  wallMapper->SetInputConnection(wallSource->GetOutputPort());
  wallMapper->ScalarVisibilityOff();
  wallActor->SetMapper(wallMapper);
  wallActor->GetProperty()->FrontfaceCullingOn();
  wallActor->GetProperty()->SetAmbient(0.25);
  wallActor->GetProperty()->SetDiffuse(0.75);
  wallActor->GetProperty()->SetSpecular(0.0);
  edgeMapper->SetInputConnection(edgeSource->GetOutputPort());
  edgeActor->SetMapper(edgeMapper);
  edgeActor->GetProperty()->SetColor(0.62, 0.68, 0.78);
  edgeActor->GetProperty()->SetLighting(false);

  scalarBar->SetLookupTable(chainLut);
  scalarBar->SetTitle("elaston energy");
  scalarBar->SetNumberOfLabels(5);
  scalarBar->SetLabelFormat("%.3g");
  scalarBar->SetOrientationToVertical();
  scalarBar->SetTextPositionToSucceedScalarBar();
  scalarBar->SetBarRatio(0.22);
  scalarBar->UnconstrainedFontSizeOn();  // sizes set from the image height at each render
  scalarBar->DrawAboveRangeSwatchOff();
  scalarBar->DrawBelowRangeSwatchOff();
  const auto region = scalarBarRegion();
  scalarBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  scalarBar->GetPositionCoordinate()->SetValue(region[0], region[1]);
  scalarBar->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  scalarBar->GetPosition2Coordinate()->SetValue(region[2] - region[0], region[3] - region[1]);
  for (auto* tp : {scalarBar->GetTitleTextProperty(), scalarBar->GetLabelTextProperty()}) {
    tp->SetColor(kText.data());
    tp->SetFontFamilyToArial();
    tp->ShadowOff();
    tp->ItalicOff();
  }
  scalarBar->GetTitleTextProperty()->BoldOn();
  scalarBar->GetLabelTextProperty()->BoldOff();
  // The scene can pass behind the bar (the box's edges did, through the tick labels): the labels get a
  // backing of the background's colour so they stay readable whatever the camera shows behind them.
  scalarBar->GetLabelTextProperty()->SetBackgroundColor(kBackgroundBottom.data());
  scalarBar->GetLabelTextProperty()->SetBackgroundOpacity(0.85);

  renderer->AddActor(wallActor);
  renderer->AddActor(edgeActor);
  renderer->AddActor(ribbons.actor);
  renderer->AddActor(hairlines.actor);
  renderer->AddActor(sphereActor);
  renderer->AddViewProp(scalarBar);
  startObserver = renderer->AddObserver(vtkCommand::StartEvent, this, &Impl::onRenderStart);
  refill();
}

void Scene::Impl::refill() {
  if (snapshot) {
    buildForceNetwork(*snapshot, options, net);
  } else {
    net = ForceNetwork{};
  }
  fillSpheres();
  fillChains();
  updateWalls();
  updateScalarBar();
}

void Scene::Impl::fillSpheres() {
  const auto& o = options;
  const std::size_t n = (snapshot && o.showSpheres) ? net.spheres.size() : 0;
  spherePos.resize(3 * n);
  sphereRad.resize(n);
  sphereRgb.resize(3 * n);
  const Rgb8 plain = toRgb8(kPlainSphere);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(net.spheres[k]);
    const Vec3& p = snapshot->positions[i];
    spherePos[3 * k] = static_cast<float>(p.x);
    spherePos[3 * k + 1] = static_cast<float>(p.y);
    spherePos[3 * k + 2] = static_cast<float>(p.z);
    sphereRad[k] =
        static_cast<float>(o.sphereScale * (i < snapshot->radii.size() ? snapshot->radii[i] : 0.0));
    const Rgb8 c = o.sphereColoring == SphereColoring::Energy
                       ? mapColor(net.sphereEnergy[i], net.sphereColorMax)
                       : plain;
    sphereRgb[3 * k] = c.r;
    sphereRgb[3 * k + 1] = c.g;
    sphereRgb[3 * k + 2] = c.b;
  }
  const auto count = static_cast<vtkIdType>(n);
  spherePosArr->SetArray(spherePos.data(), 3 * count, 1);
  sphereRadArr->SetArray(sphereRad.data(), count, 1);
  sphereRgbArr->SetArray(sphereRgb.data(), 3 * count, 1);
  spherePosArr->Modified();
  sphereRadArr->Modified();
  sphereRgbArr->Modified();
  spherePoints->Modified();
  spherePoly->Modified();
  sphereActor->SetVisibility(n > 0);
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

void Scene::Impl::onRenderStart(vtkObject*, unsigned long, void*) {
  if (chainCount > 0 && viewSignature() != placedFor) placeChains();
  // Text in proportion to the image height, so a large PNG has the same layout as the screen.
  // In a narrow view the width limits it too, or the title and labels run off the right edge.
  const int h = renderer->GetSize()[1], w = renderer->GetSize()[0];
  const int labels = std::clamp(std::min(h / 40, w / 34), 9, 400);
  if (labels != barFontSize) {
    barFontSize = labels;
    scalarBar->GetLabelTextProperty()->SetFontSize(labels);
    scalarBar->GetTitleTextProperty()->SetFontSize(labels);
    scalarBar->SetTextPad(std::max(2, labels / 4));
    scalarBar->SetVerticalTitleSeparation(std::max(2, labels / 2));
  }
}

void Scene::Impl::updateWalls() {
  const bool on = snapshot && options.showWalls && net.box.volume() > 0;
  if (on) {
    const auto& b = net.box;
    wallSource->SetBounds(b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z);
    edgeSource->SetBounds(b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z);
    wallActor->GetProperty()->SetColor(wallColor(options.wallOpacity).data());
  }
  wallActor->SetVisibility(on && options.wallOpacity > 0);
  edgeActor->SetVisibility(on);
}

// The bar's labels in scaled units with the power of ten in the title ("elaston energy (×1e-3)"):
// energies are small numbers (p R / Kn ~ 1e-4 gives ~3e-4) and five labels of "0.000578" would not fit
// beside the bar. The lookup tables serve only the bar; the geometry is coloured by mapColor().
void Scene::Impl::updateScalarBar() {
  const bool chains = snapshot && options.showChains && !net.chains.empty();
  const bool spheres = snapshot && options.showSpheres && options.sphereColoring == SphereColoring::Energy &&
                       !net.spheres.empty();
  const double top = chains ? net.chainColorMax : net.sphereColorMax;
  const int exponent = top > 0 ? static_cast<int>(std::floor(std::log10(top))) : 0;
  const bool scaled = exponent <= -2 || exponent >= 3;
  const double unit = scaled ? std::pow(10.0, exponent) : 1.0;
  // Two lines: one is wider than the bar and runs off a narrow view.
  std::string title = chains ? "elaston\nenergy" : "elaston energy\nper sphere";
  // ASCII exponent: VTK's embedded font has the superscript digits but not the superscript minus.
  if (scaled) title += "\n(\u00d71e" + std::to_string(exponent) + ")";
  vtkLookupTable* lut = chains ? chainLut : sphereLut;
  lut->SetTableRange(0.0, top / unit);
  scalarBar->SetLookupTable(lut);
  tickValues->Reset();
  for (double t : scalarBarTicks(top / unit)) tickValues->InsertNextValue(t);
  scalarBar->SetCustomLabels(tickValues);
  scalarBar->UseCustomLabelsOn();
  scalarBar->SetTitle(title.c_str());
  scalarBar->SetVisibility(options.showScalarBar && (chains || spheres));
}

Scene::Scene() : d_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;

vtkRenderer* Scene::renderer() const {
  return d_->renderer;
}

void Scene::setSnapshot(std::shared_ptr<const Snapshot> snapshot) {
  d_->snapshot = std::move(snapshot);
  d_->refill();
  if (d_->snapshot && !d_->cameraSet) resetCamera();
}

const std::shared_ptr<const Snapshot>& Scene::snapshot() const {
  return d_->snapshot;
}

void Scene::setOptions(const ViewOptions& options) {
  d_->options = options;
  d_->refill();
}

const ViewOptions& Scene::options() const {
  return d_->options;
}

const ForceNetwork& Scene::network() const {
  return d_->net;
}

namespace {
// The colour bar's share of the view's half-width (scalarBarRegion() starts at 0.87 of the width).
constexpr double kBarShare = 0.14;
}  // namespace

void Scene::resetCamera(double aspect) {
  const Box& b = d_->net.box;
  const bool haveBox = b.volume() > 0;
  const Vec3 centre = haveBox ? (b.lo + b.hi) * 0.5 : Vec3{0, 0, 0};
  const double az = d_->options.azimuth * M_PI / 180.0, el = d_->options.elevation * M_PI / 180.0;
  const Vec3 dir{std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  cam->SetFocalPoint(centre.x, centre.y, centre.z);
  cam->SetPosition(centre.x + dir.x, centre.y + dir.y, centre.z + dir.z);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
  // The box in the part of the view left of the colour bar: the projection's centre moves left by half
  // the bar's share, and fitDistance() uses the width that is left.
  cam->SetWindowCenter(kBarShare, 0.0);  // (VTK's sign: a positive centre moves the picture left)
  if (haveBox) {
    if (!(aspect > 0)) {
      const int* size = d_->renderer->GetSize();  // 0 x 0 before the renderer has a window
      aspect = size[0] > 0 && size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 1.0;
    }
    // The box's eight corners fill the view (ResetCamera framed the bounding sphere, and the fixed zoom
    // that made up for it cut the lower corner off in landscape images).
    scaleCameraDistance(fitDistance(aspect));
  }
  d_->renderer->ResetCameraClippingRange();
  d_->cameraSet = haveBox;
}

double Scene::fitDistance(double aspect) const {
  constexpr double kMargin = 0.92;  // of the half-width / half-height: a thin border round the box
  // With the projection's centre moved left (resetCamera), the half-width the box may use.
  const double halfWidth =
      1.0 - std::min(0.5, std::abs(d_->renderer->GetActiveCamera()->GetWindowCenter()[0]));
  const Box& b = d_->net.box;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  double fp[3], pos[3], up[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  cam->GetViewUp(up);
  const Vec3 focal{fp[0], fp[1], fp[2]};
  auto unit = [](Vec3 a) { return a * (1.0 / std::max(norm(a), 1e-300)); };
  const Vec3 v = unit(focal - Vec3{pos[0], pos[1], pos[2]});  // from the camera to the focal point
  const Vec3 r = unit(cross(v, Vec3{up[0], up[1], up[2]}));
  const Vec3 u = cross(r, v);
  const bool parallel = cam->GetParallelProjection() != 0;
  const double t = std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0);  // the view angle is vertical
  double need = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 d =
        Vec3{(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z} - focal;
    const double x = std::abs(dot(d, r)) / (aspect * halfWidth), y = std::abs(dot(d, u)), depth = dot(d, v);
    // Parallel: the half-height that holds the corner; perspective: the distance from the focal point at
    // which the corner sits at kMargin of the half-height (or half-width) of the view.
    need = std::max(need, parallel ? std::max(x, y) / kMargin : std::max(x, y) / (kMargin * t) - depth);
  }
  const double now = parallel ? cam->GetParallelScale() : cam->GetDistance();
  return now > 0 && need > 0 ? need / now : 1.0;
}

void Scene::copyCameraFrom(vtkCamera* camera) {
  d_->renderer->GetActiveCamera()->DeepCopy(camera);
  d_->cameraSet = true;
}

void Scene::scaleCameraDistance(double factor) {
  if (!(factor > 0) || factor == 1.0) return;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  if (cam->GetParallelProjection())
    cam->SetParallelScale(cam->GetParallelScale() * factor);
  else
    cam->Dolly(1.0 / factor);  // Dolly(k) divides the distance to the focal point by k
  d_->renderer->ResetCameraClippingRange();
}

PickResult Scene::pick(double x, double y) const {
  if (!d_->snapshot) return {};
  vtkRenderer* ren = d_->renderer;
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return {};
  ren->ResetCameraClippingRange();
  std::array<double, 4> nearP{}, farP{};
  ren->SetDisplayPoint(x, y, 0.0);
  ren->DisplayToWorld();
  ren->GetWorldPoint(nearP.data());
  ren->SetDisplayPoint(x, y, 1.0);
  ren->DisplayToWorld();
  ren->GetWorldPoint(farP.data());
  if (nearP[3] == 0 || farP[3] == 0) return {};
  const Vec3 pn{nearP[0] / nearP[3], nearP[1] / nearP[3], nearP[2] / nearP[3]};
  const Vec3 pf{farP[0] / farP[3], farP[1] / farP[3], farP[2] / farP[3]};
  Vec3 dir = pf - pn;
  const double len = norm(dir);
  if (!(len > 0)) return {};
  dir *= 1.0 / len;
  vtkCamera* cam = ren->GetActiveCamera();
  PickRay ray;
  ray.direction = dir;
  if (cam->GetParallelProjection()) {
    ray.origin = pn;
    ray.worldPerPixel0 = 2.0 * cam->GetParallelScale() / size[1];
  } else {
    const double* cp = cam->GetPosition();
    ray.origin = {cp[0], cp[1], cp[2]};
    ray.worldPerPixelSlope = 2.0 * std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0) / size[1];
  }
  return pickForceNetwork(*d_->snapshot, d_->net, d_->options, ray);
}

bool Scene::project(const Vec3& w, double& x, double& y) const {
  vtkRenderer* ren = d_->renderer;
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return false;
  ren->SetWorldPoint(w.x, w.y, w.z, 1.0);
  ren->WorldToDisplay();
  const double* dp = ren->GetDisplayPoint();
  x = dp[0];
  y = dp[1];
  return true;
}

}  // namespace elaston::view3d::detail
