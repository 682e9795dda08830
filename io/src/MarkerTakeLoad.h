#pragma once
// A C3D file as a marker take's motion (MarkerMotion.h): io reads the file, analytics makes the
// marker skeleton. loadMotion dispatches .c3d here.

#include <filesystem>

#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io::detail {

/// Reads `path` (readC3d with options.unitScaleM) and builds its marker skeleton with
/// options.markers and options.up; options.frameTimeS overrides the file's rate and
/// options.skipFrames drops leading frames. Throws ParseError naming the file (no marker set
/// fits: the message lists the labels found).
Motion loadMarkerMotion(const std::filesystem::path& path, const LoadOptions& options);

}  // namespace stepgraph::io::detail
