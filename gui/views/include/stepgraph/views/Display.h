#pragma once
// Debian's VTK renders only through GLX and segfaults in Render() without an X display, so
// every rendering entry point checks first.

#include <string>

namespace stepgraph::views {

/// True when an X display is reachable. Fills `why` with a user-facing message otherwise.
bool displayAvailable(std::string* why = nullptr);

}  // namespace stepgraph::views
