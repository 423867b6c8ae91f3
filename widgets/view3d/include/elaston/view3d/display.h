// VTK renders only with an X server (with no DISPLAY, or an unreachable one, it aborts the process:
// "bad X server connection"), even off screen. These checks run first, so that a headless run can
// skip its 3D images with a clear message instead of crashing.
#pragma once

#include <string>

namespace elaston::view3d {

/// True when DISPLAY is set and an X connection to it opens. Otherwise false, with the reason. The
/// connection is kept open (one per process) so that the server does not reset between VTK windows.
bool displayAvailable(std::string* reason = nullptr);

/// Throws std::runtime_error("<what>: no X display for 3D rendering (...); run under xvfb-run ...")
/// when displayAvailable() is false.
void requireDisplay(const std::string& what);

/// For programs that must render (tests, benchmarks): when there is no display and xvfb-run is on the
/// PATH, re-executes the program under `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"` (once: an
/// environment flag stops a loop). Returns only when no re-execution happened: true if a display is
/// available.
bool reexecUnderXvfbIfNeeded(int argc, char** argv);

}  // namespace elaston::view3d
