// The scene: its set-up (lights, shaders, lookup tables, the colour bar), refilled from each snapshot:
// the spheres, the walls and the colour bar here, the chains in scene_chains.cpp, the camera and picking
// in scene_camera.cpp.
#include <vtkCommand.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "scene_impl.h"

namespace elaston::view3d::detail {

namespace {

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

Rgb8 toRgb8(const std::array<double, 3>& c) {
  auto q = [](double x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  return {q(c[0]), q(c[1]), q(c[2])};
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

}  // namespace elaston::view3d::detail
