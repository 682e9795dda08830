// One take from its source: the motion file read with the manifest row's overrides, leading
// anomaly frames skipped when no skip is given, the frame range cropped.
#include "stepgraph/io/TakeLoad.h"

#include <algorithm>

#include "LoadCommon.h"
#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/ProtectedInputs.h"

namespace stepgraph::io {

namespace fs = std::filesystem;

TakeInput loadTake(TakeSource source, const fs::path& baseDir, const MarkerSetNames& markers) {
  fs::path path = source.path;
  if (path.is_relative() && !baseDir.empty()) path = baseDir / path;
  path = path.lexically_normal();
  const bool autoSkip = !source.skipFrames.has_value();
  TakeInput in;
  LoadOptions opts;
  opts.frameTimeS = source.frameTimeS.value_or(0.0);
  opts.unitScaleM = source.unitScaleM.value_or(0.0);
  opts.skipFrames = source.skipFrames.value_or(0);
  opts.up = source.up;
  opts.markers = markers;
  Motion motion = loadMotion(path, opts);
  if (const auto& m = motion.source().markers; m && !m->subject.empty()) {
    const std::string folder = path.parent_path().filename().string();
    if (source.participant.empty() || source.participant == folder) {
      in.notes.push_back("participant '" + m->subject + "' from the file's subject");
      source.participant = m->subject;
    }
  }
  source.up = motion.source().fileUp;  // the one used (detected when absent), for the record
  source.fileIds = takeFileIds(path);
  const std::string name = path.string();
  if (autoSkip) {
    const int skip = suggestedSkipFrames(motion.source().anomalies);
    if (skip > 0) {
      if (skip >= motion.frameCount()) {
        throw ParseError(name, 0,
                         "every frame is an anomaly (suggested skip " + std::to_string(skip) +
                             " of " + std::to_string(motion.frameCount()) + " frames)");
      }
      skipLeadingFrames(motion, skip, "automatically (no skip_frames given)");
    }
    source.skipFrames = skip;
  }
  if (source.firstFrame || source.lastFrame) {
    const int offset = motion.source().fileFrameOffset;
    const int lastFile = offset + motion.frameCount() - 1;
    const int first = std::max(source.firstFrame.value_or(offset), offset);
    const int last = std::min(source.lastFrame.value_or(lastFile), lastFile);
    // Messages keep the manifest's spelling of an absent bound (-1).
    const std::string firstText = std::to_string(source.firstFrame.value_or(-1));
    const std::string lastText = std::to_string(source.lastFrame.value_or(-1));
    if (first > last) {
      throw ParseError(name, 0,
                       "frame range " + firstText + ".." + lastText +
                           " keeps no frame (file frames " + std::to_string(offset) + ".." +
                           std::to_string(lastFile) + " after skipping)");
    }
    if (source.firstFrame && *source.firstFrame < offset) {
      in.notes.push_back("first_frame " + firstText +
                         " lies in the skipped frames: starting at file frame " +
                         std::to_string(offset));
    }
    motion.cropFrames(first - offset, last - offset);
    motion.source().fileFrameOffset = first;
    detail::noteDroppedFrames(motion.source(), offset, "by first_frame " + firstText);
  }
  // What loading did to the file (skipped frames, and why) comes before what the manifest
  // row's range did.
  in.notes.insert(in.notes.begin(), motion.source().notes.begin(), motion.source().notes.end());
  in.source = std::move(source);
  in.motion = std::move(motion);
  return in;
}

fs::path resolveTakePath(const fs::path& tablePath, const TakeSource& source) {
  const fs::path p = source.path;
  if (p.is_absolute()) return p;
  return (tablePath.parent_path() / p).lexically_normal();
}

}  // namespace stepgraph::io
