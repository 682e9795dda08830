#pragma once
// --screenshot: load the session, wait for the analysis (and a synthesis when asked), apply the
// selections, render every view, grab the main window and write it as PNG. Used for the user
// guide's pictures and the screenshot regression test.

#include "StudioArgs.h"

namespace stepgraph::studio {

class MainWindow;

/// Returns the process exit code: 0 written, 1 session/selection/write failure.
int runScreenshot(MainWindow& window, const StudioArgs& args);

}  // namespace stepgraph::studio
