#pragma once
// Shared checks for the GUI tests.

#include <gtest/gtest.h>

#include <string>

#include "stepgraph/views/Display.h"

/// The GUI tests render; without a display they fail (not skip) with the recipe, since CI runs
/// them under xvfb-run and a silent skip would hide a broken setup.
#define STEPGRAPH_REQUIRE_DISPLAY()                                   \
  do {                                                                \
    std::string why_;                                                 \
    if (!::stepgraph::views::displayAvailable(&why_))                 \
      FAIL() << "this test renders and needs an X display: " << why_; \
  } while (0)
