// Headless 3D figures: the force network of a snapshot into a PNG, through an off-screen VTK window
// (no widget, no QApplication). Needs an X server (Xvfb will do): see display.h.
#pragma once

#include <string>

#include "elaston/simulation.h"
#include "elaston/view3d/view_options.h"

namespace elaston::view3d {

/// Renders the scene the view would show (same options, the default camera of options.azimuth and
/// options.elevation) at width x height pixels and writes it to `path` atomically (a temporary name in
/// the same folder, then rename: an older file of that name stays intact on failure). Throws
/// std::runtime_error naming the path on failure, and before touching VTK when there is no display
/// (requireDisplay), or when width or height is outside [16, 16384].
void renderForceNetworkPng(const Snapshot& snapshot, const std::string& path, int width, int height,
                           const ViewOptions& options = {});

}  // namespace elaston::view3d
