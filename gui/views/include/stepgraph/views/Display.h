#pragma once
// Debian's VTK renders only through GLX and segfaults in Render() without an X display, so
// every rendering entry point checks first.

#include <stdexcept>
#include <string>

namespace stepgraph::views {

/// True when an X display is reachable. Fills `why` with a user-facing message otherwise.
bool displayAvailable(std::string* why = nullptr);

/// Thrown by every rendering entry point when no display is reachable. what() names the
/// operation and suggests xvfb-run; the CLI maps it to exit code 2.
class DisplayUnavailableError : public std::runtime_error {
 public:
  explicit DisplayUnavailableError(const std::string& message) : std::runtime_error(message) {}
};

/// Throws DisplayUnavailableError ("cannot <operation>: <why>") when displayAvailable() fails.
/// Cheap after the first success (the probe connection is kept).
void requireDisplay(const std::string& operation);

}  // namespace stepgraph::views
