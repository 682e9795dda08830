#include "stepgraph/views/Display.h"

#include <X11/Xlib.h>

#include <cstdlib>
#include <mutex>

namespace stepgraph::views {

namespace {
// The probe connection stays open for the life of the process. Closing it and letting VTK open
// its own connection right after makes Xvfb drop the new connection now and then (measured:
// about one run in four aborted in vtkXOpenGLRenderWindow::CreateAWindow with "bad X server
// connection"); a connection that stays open costs nothing.
std::mutex probeMutex;
Display* probe = nullptr;
std::string probeName;
}  // namespace

bool displayAvailable(std::string* why) {
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0') {
    if (why) {
      *why =
          "no X display: DISPLAY is not set. VTK needs one to render; run headless with\n"
          "  xvfb-run -a -s \"-screen 0 1280x1024x24\" <command>";
    }
    return false;
  }
  std::lock_guard<std::mutex> lock(probeMutex);
  if (probe != nullptr && probeName == name) return true;
  Display* display = XOpenDisplay(name);
  if (display == nullptr) {
    if (why) {
      *why = std::string("cannot open X display '") + name +
             "'. Run headless with\n  xvfb-run -a -s \"-screen 0 1280x1024x24\" <command>";
    }
    return false;
  }
  if (probe != nullptr) XCloseDisplay(probe);  // DISPLAY changed: keep the new one instead
  probe = display;
  probeName = name;
  return true;
}

void requireDisplay(const std::string& operation) {
  std::string why;
  if (!displayAvailable(&why)) throw DisplayUnavailableError("cannot " + operation + ": " + why);
}

}  // namespace stepgraph::views
