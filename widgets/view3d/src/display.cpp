#include "elaston/view3d/display.h"

#include <X11/Xlib.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace elaston::view3d {

namespace {
constexpr const char* kReexecFlag = "ELASTON_VIEW3D_UNDER_XVFB";
}

bool displayAvailable(std::string* reason) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    if (reason) *reason = "DISPLAY is not set";
    return false;
  }
  // VTK would abort on an unreachable server; find out first with a connection of our own. That
  // connection stays open for the life of the process: an X server (Xvfb as xvfb-run starts it)
  // resets when its last client disconnects, and a VTK window opened during the reset fails with
  // "bad X server connection". Keeping one client connected means no reset under our feet.
  static std::mutex mutex;
  static std::string keptName;
  static Display* kept = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (kept && keptName == name) return true;
  Display* dpy = XOpenDisplay(name);
  if (!dpy) {
    if (reason) *reason = std::string("cannot connect to the X server at DISPLAY=") + name;
    return false;
  }
  if (kept) XCloseDisplay(kept);
  kept = dpy;
  keptName = name;
  return true;
}

void requireDisplay(const std::string& what) {
  std::string why;
  if (!displayAvailable(&why))
    throw std::runtime_error(what + ": no X display for 3D rendering (" + why +
                             "); VTK needs an X server even off screen: run under xvfb-run -a -s \"-screen 0 "
                             "1280x1024x24\", or skip the 3D images");
}

bool reexecUnderXvfbIfNeeded(int argc, char** argv) {
  if (displayAvailable()) return true;
  if (std::getenv(kReexecFlag)) return false;  // already re-executed once: do not loop
  ::setenv(kReexecFlag, "1", 1);
  std::vector<char*> args;
  std::string a0 = "xvfb-run", a1 = "-a", a2 = "-s", a3 = "-screen 0 1280x1024x24 -noreset";
  args.push_back(a0.data());
  args.push_back(a1.data());
  args.push_back(a2.data());
  args.push_back(a3.data());
  // The program itself by its real path (argv[0] may be relative to a folder xvfb-run does not share).
  std::string self(4096, '\0');
  const ssize_t len = ::readlink("/proc/self/exe", self.data(), self.size() - 1);
  self.resize(len > 0 ? static_cast<std::size_t>(len) : 0);
  args.push_back(len > 0 ? self.data() : argv[0]);
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execvp("xvfb-run", args.data());
  return false;  // xvfb-run is not on the PATH
}

}  // namespace elaston::view3d
