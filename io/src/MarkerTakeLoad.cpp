// A C3D file as a marker take's motion (MarkerTakeLoad.h).

#include "MarkerTakeLoad.h"

#include <memory>
#include <stdexcept>

#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/io/C3d.h"

namespace stepgraph::io::detail {

Motion loadMarkerMotion(const std::filesystem::path& path, const LoadOptions& options) {
  C3dReadOptions read;
  read.unitScaleM = options.unitScaleM;
  read.readAnalog = false;  // the analysis reads markers and events only
  // Shared with the motion (MarkerSource::take): the studio draws every marker of it.
  const auto take = std::make_shared<const MarkerTake>(readC3d(path, read));
  MarkerMotionOptions opts;
  opts.names = options.markers;
  opts.up = options.up;
  Motion motion;
  try {
    motion = markerMotion(take, opts);
  } catch (const MarkerSetError& e) {
    throw ParseError(path.string(), 0, e.what());
  } catch (const std::invalid_argument& e) {
    throw ParseError(path.string(), 0, e.what());
  }
  motion.source().path = path.string();
  if (options.frameTimeS > 0.0) motion.setFrameTimeS(options.frameTimeS);
  if (options.skipFrames < 0) {
    throw ParseError(
        path.string(), 0,
        "cannot skip a negative number of frames (" + std::to_string(options.skipFrames) + ")");
  }
  if (options.skipFrames > 0) {
    if (options.skipFrames >= motion.frameCount()) {
      throw ParseError(path.string(), 0,
                       "cannot skip " + std::to_string(options.skipFrames) + " frames of a " +
                           std::to_string(motion.frameCount()) +
                           "-frame marker take (expected fewer skipped frames than frames)");
    }
    skipLeadingFrames(motion, options.skipFrames);
  }
  return motion;
}

}  // namespace stepgraph::io::detail
