// The desktop workbench: `elaston` with no arguments (or `elaston gui [options]`) when a display is there.
#pragma once

#include <string>
#include <vector>

namespace elaston::window {

/// Sets up the OpenGL surface format VTK needs (view3d's helper), creates the QApplication and the main
/// window, and runs the event loop. `args` are the arguments after "gui": a state file to open, and
/// --preset NAME (the start-up sample: that preset's first sweep sample; default "paper"). Returns the
/// exit status (1 with a message on stderr for a bad argument).
int runWorkbench(int argc, char** argv, const std::vector<std::string>& args);

/// The usage text of `elaston gui`.
std::string workbenchUsage();

}  // namespace elaston::window
