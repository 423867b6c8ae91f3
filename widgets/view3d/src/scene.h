// The VTK scene of the force network: one renderer with the sphere impostors, the chain ribbons, the
// walls and the scalar bar, refilled in place from each snapshot. Private to the library; VTK types
// are only forward-declared here so that the widget's file stays light.
#pragma once

#include <memory>
#include <vector>

#include "elaston/view3d/force_network.h"

class vtkRenderer;
class vtkCamera;

namespace elaston::view3d::detail {

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  vtkRenderer* renderer() const;

  void setSnapshot(std::shared_ptr<const Snapshot> snapshot);
  const std::shared_ptr<const Snapshot>& snapshot() const;
  void setOptions(const ViewOptions& options);
  const ViewOptions& options() const;
  const ForceNetwork& network() const;

  /// Default view: options' azimuth and elevation about the box centre, the whole box in view.
  /// The default view (options' azimuth and elevation) with the box's corners filling the view of that
  /// aspect (width / height; 0: the renderer's own, 1 before it has a window).
  void resetCamera(double aspect = 0);
  /// How many times its present distance (a parallel projection: scale) the camera must stand from its
  /// focal point, orientation kept, for the box to fill a view of this aspect with a thin border.
  double fitDistance(double aspect) const;
  void copyCameraFrom(vtkCamera* camera);
  /// Moves the camera along its view direction to factor times its distance from the focal point (a
  /// parallel projection: its scale), keeping the orientation.
  void scaleCameraDistance(double factor);

  /// Display coordinates: pixels of the render window, origin at the bottom left.
  PickResult pick(double x, double y) const;
  bool project(const Vec3& world, double& x, double& y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

/// Renders the scene in a new off-screen render window (the renderer must not belong to another
/// window) and returns RGB bytes, rows from the top. Requires a display (requireDisplay).
std::vector<unsigned char> renderOffscreen(Scene& scene, int width, int height);

/// Writes RGB bytes (rows from the top) to a PNG atomically; throws std::runtime_error naming the path.
void writePngAtomically(const std::string& path, const std::vector<unsigned char>& rgb, int width,
                        int height);

/// Throws std::runtime_error when the size is outside [16, 16384].
void checkImageSize(const char* what, int width, int height);

}  // namespace elaston::view3d::detail
