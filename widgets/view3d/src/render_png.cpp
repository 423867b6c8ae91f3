#include "elaston/view3d/render_png.h"

#include <memory>

#include "elaston/view3d/display.h"
#include "scene.h"

namespace elaston::view3d {

void renderForceNetworkPng(const Snapshot& snapshot, const std::string& path, int width, int height,
                           const ViewOptions& options) {
  detail::checkImageSize(("renderForceNetworkPng('" + path + "')").c_str(), width, height);
  // Before any VTK window exists: VTK aborts the process when it cannot reach an X server.
  requireDisplay("renderForceNetworkPng('" + path + "')");
  detail::Scene scene;
  scene.setOptions(options);
  // The scene keeps a shared pointer; the caller's snapshot outlives this call, so no copy is needed.
  scene.setSnapshot(std::shared_ptr<const Snapshot>(&snapshot, [](const Snapshot*) {}));
  scene.resetCamera(static_cast<double>(width) / height);
  const auto rgb = detail::renderOffscreen(scene, width, height);
  detail::writePngAtomically(path, rgb, width, height);
}

}  // namespace elaston::view3d
