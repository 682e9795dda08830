#include "stepgraph/views/Display.h"

#include <X11/Xlib.h>

#include <cstdlib>

namespace stepgraph::views {

bool displayAvailable(std::string* why) {
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0') {
    if (why) {
      *why = "no X display: DISPLAY is not set. VTK needs one to render; run headless with\n"
             "  xvfb-run -a -s \"-screen 0 1280x1024x24\" <command>";
    }
    return false;
  }
  Display* display = XOpenDisplay(name);
  if (display == nullptr) {
    if (why) {
      *why = std::string("cannot open X display '") + name +
             "'. Run headless with\n  xvfb-run -a -s \"-screen 0 1280x1024x24\" <command>";
    }
    return false;
  }
  XCloseDisplay(display);
  return true;
}

}  // namespace stepgraph::views
