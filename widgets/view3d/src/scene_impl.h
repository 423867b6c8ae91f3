// The scene's drawing state: VTK's actors and the buffers handed to them without copies (spheres, chain
// ribbons and hairlines, walls, the colour bar). Private to the scene (scene.cpp: set-up, spheres, walls
// and bar; scene_chains.cpp: the chains; scene_camera.cpp: camera and picking).
#pragma once

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkOutlineSource.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "scene.h"

namespace elaston::view3d::detail {

template <class T>
using Ptr = vtkSmartPointer<T>;

/// Colours of the energy scale: entries of the lookup table and of the geometry's colour table.
constexpr int kTable = 256;

struct Rgb8 {
  unsigned char r, g, b;
};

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

  explicit ChainLayer(int perSlot);
  /// Room for n slots: grows by a quarter beyond the need, shrinks when less than a quarter is used.
  void reserve(std::size_t n);
  /// Fills the unused slots with degenerate cells at `park` and hands the buffers to VTK.
  void finish(const Vec3& park);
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

}  // namespace elaston::view3d::detail
