#include "LoadCommon.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/Units.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/Memory.h"

namespace stepgraph::io::detail {

UnitChoice chooseUnit(double heightUnits, const LoadOptions& options, double preferredScaleM,
                      const std::string& preferredName) {
  UnitChoice choice;
  if (options.unitScaleM > 0.0) {
    choice.unitScaleM = options.unitScaleM;
    choice.name = "override";
    const double heightM = heightUnits * options.unitScaleM;
    if (heightUnits > 0.0 && (heightM < 0.5 || heightM > 3.0)) {
      choice.warning = "unit override " + generalText(options.unitScaleM) +
                       " m per unit makes the skeleton " + generalText(heightM) +
                       " m tall (expected a human height, 0.5-3 m)";
    }
    return choice;
  }
  // A human is 0.5-3 m tall (children and raised arms included); outside that band the file's
  // own unit declaration is not trusted over the height guess.
  if (preferredScaleM > 0.0) {
    const double heightM = heightUnits * preferredScaleM;
    if (heightM >= 0.5 && heightM <= 3.0) {
      choice.unitScaleM = preferredScaleM;
      choice.name = preferredName;
      return choice;
    }
  }
  const UnitGuess guess = guessUnit(heightUnits);
  choice.unitScaleM = guess.unitScaleM;
  choice.name = guess.name;
  if (!(heightUnits > 0.0)) {
    choice.warning =
        "skeleton has no height along the up axis; assuming metres (override with "
        "--unit-scale)";
  } else if (guess.heightM < 0.5 || guess.heightM > 3.0) {
    choice.warning = "skeleton height " + generalText(heightUnits) +
                     " file units fits no known unit well; guessed " + guess.name + " (" +
                     generalText(guess.heightM) + " m tall); override with --unit-scale";
  }
  if (preferredScaleM > 0.0) {
    const std::string note = "the file's declared unit (" + generalText(preferredScaleM) +
                             " m) gives an implausible height; using the height guess " +
                             guess.name;
    choice.warning = choice.warning.empty() ? note : note + "; " + choice.warning;
  }
  return choice;
}

double poseHeight(const Motion& motion, int frame, Axis axis) {
  if (frame < 0 || frame >= motion.frameCount() || motion.jointCount() == 0) return 0.0;
  const Pose pose = computePose(motion, frame);
  const int up = static_cast<int>(axis);
  double lo = std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::lowest();
  for (const Eigen::Vector3d& p : pose.positionsM) {
    lo = std::min(lo, p[up]);
    hi = std::max(hi, p[up]);
  }
  return std::isfinite(hi - lo) ? hi - lo : 0.0;
}

AxesAndUnit chooseAxesAndUnit(const Motion& fileUnits, const LoadOptions& options,
                              double preferredScaleM, const std::string& preferredName) {
  AxesAndUnit out;
  const UpAxisEstimate detected = detectUpAxis(upAxisTracks(fileUnits));
  if (options.up) {
    out.up = *options.up;
    out.upChoice = "given";
    if (detected.sure && detected.up != out.up) {
      out.warnings.push_back("up axis " + upDirectionName(out.up) +
                             " as given, but the data looks " + upDirectionName(detected.up) +
                             " up (" + detected.reason + ")");
    }
  } else if (detected.sure) {
    out.up = detected.up;
    out.upChoice = "detected";
    if (out.up != UpDirection{}) {
      out.notes.push_back("the file is " + upDirectionName(out.up) +
                          " up (detected: " + detected.reason +
                          "); read turned to +Y up, written back in its own "
                          "axes");
    }
  } else {
    out.upChoice = "assumed";
    out.warnings.push_back("cannot tell the up axis from the data (" + detected.reason +
                           "); assuming +Y: give --up (or the manifest's up column) if it is "
                           "another");
  }
  const Axis axis = out.up.axis;
  const double heightUnits = std::max(restHeightUnits(fileUnits.skeleton(), static_cast<int>(axis)),
                                      poseHeight(fileUnits, 0, axis));
  out.unit = chooseUnit(heightUnits, options, preferredScaleM, preferredName);
  if (!out.unit.warning.empty()) out.warnings.push_back(out.unit.warning);
  return out;
}

void applyAxesAndUnit(Motion& motion, const AxesAndUnit& choice, bool scale) {
  const double s = choice.unit.unitScaleM;
  if (scale && s != 1.0) {
    Skeleton& skeleton = motion.skeleton();
    for (int j = 0; j < skeleton.jointCount(); ++j) skeleton.joint(j).restOffsetM *= s;
    motion.scaleTranslations(s);
  }
  turnToModelAxes(motion, choice.up);
  MotionSource& source = motion.source();
  source.unitScaleM = s;
  source.unitsGuess = choice.unit.name;
  source.upChoice = choice.upChoice;
  source.warnings.insert(source.warnings.end(), choice.warnings.begin(), choice.warnings.end());
  source.notes.insert(source.notes.end(), choice.notes.begin(), choice.notes.end());
}

void checkMotionSize(const std::string& file, int line, long long frames, long long joints,
                     size_t inputBytes) {
  const std::string_view exceeded =
      exceededMotionLimit(static_cast<double>(frames), static_cast<double>(joints));
  if (!exceeded.empty()) {
    throw ParseError(file, line,
                     "a motion of " +
                         motionSizeText(static_cast<double>(frames), static_cast<double>(joints)) +
                         " is too large " + limitHint(exceeded));
  }
  const double needed = motionBytes(static_cast<double>(frames), static_cast<double>(joints));
  // The run as a whole must have room for it too (memory_bytes, Memory.h).
  try {
    checkMemory(
        static_cast<std::uint64_t>(needed),
        "reading " + std::to_string(frames) + " frames of " + std::to_string(joints) + " joints");
  } catch (const LimitError& e) {
    throw ParseError(file, line, e.what());
  }
  const double allowed = 64.0 * static_cast<double>(inputBytes) + 64.0 * 1024 * 1024;
  if (needed > allowed) {
    throw ParseError(file, line,
                     std::to_string(frames) + " frames of " + std::to_string(joints) +
                         " joints would need " + generalText(needed / (1024.0 * 1024.0)) +
                         " MiB for " + generalText(static_cast<double>(inputBytes) / 1024.0) +
                         " KiB of text: expected a motion whose size fits its file (are most "
                         "joints without channels?)");
  }
}

void checkLineLengths(std::string_view text, const std::string& file, int firstLine) {
  const std::uint64_t cap = limits().lineBytes;
  if (text.size() <= cap) return;
  const char* const begin = text.data();
  const char* const end = begin + text.size();
  const char* p = begin;
  while (p < end) {
    const void* hit = std::memchr(p, '\n', static_cast<size_t>(end - p));
    const char* eol = hit ? static_cast<const char*>(hit) : end;
    if (static_cast<std::uint64_t>(eol - p) > cap) {
      // Bare '\r' also ends lines (old Mac files): only a segment without one is too long.
      const char* start = p;
      for (const char* q = p; q <= eol; ++q) {
        if (q == eol || *q == '\r') {
          if (static_cast<std::uint64_t>(q - start) > cap) {
            int line = firstLine;
            for (const char* k = begin; k < start; ++k) {
              if (*k == '\n' || (*k == '\r' && (k + 1 == end || k[1] != '\n'))) ++line;
            }
            throw ParseError(
                file, line,
                "line of " + std::to_string(q - start) + " bytes " + limitHint("line_bytes"));
          }
          start = q + 1;
        }
      }
    }
    p = eol + 1;
  }
}

void checkSkeletonSize(const std::string& file, int line, long long joints, long long depth) {
  if (joints > limits().joints) {
    throw ParseError(file, line,
                     "skeleton of more than " + std::to_string(limits().joints) + " joints " +
                         limitHint("joints"));
  }
  if (depth > limits().depth) {
    throw ParseError(
        file, line, "joint nested " + std::to_string(depth) + " levels deep " + limitHint("depth"));
  }
}

void checkLoadOptions(const LoadOptions& options, const std::string& file) {
  if (!(options.unitScaleM >= 0.0 && options.unitScaleM <= kMaxUnitScaleM)) {
    throw ParseError(
        file, 0,
        "unit scale override " + generalText(options.unitScaleM) +
            ": expected metres per file unit, a number > 0 and <= " + generalText(kMaxUnitScaleM));
  }
  if (!(std::isfinite(options.frameTimeS) && options.frameTimeS >= 0.0)) {
    throw ParseError(file, 0,
                     "frame time override " + generalText(options.frameTimeS) +
                         ": expected seconds per frame, a finite number > 0");
  }
  if (options.frameTimeS > 0.0) {
    checkFrameTime(file, 0, options.frameTimeS,
                   "frame time override " + generalText(options.frameTimeS) + " s");
  }
}

void checkFrameTime(const std::string& file, int line, double frameTimeS, const std::string& what) {
  const Limits& l = limits();
  if (!(frameTimeS >= l.minFrameTimeS)) {  // NaN included
    throw ParseError(file, line,
                     what + ": expected a frame time of at least " + generalText(l.minFrameTimeS) +
                         " s " + limitHint("min_frame_time_s"));
  }
  if (frameTimeS > l.maxFrameTimeS) {
    throw ParseError(file, line,
                     what + ": expected a frame time of at most " + generalText(l.maxFrameTimeS) +
                         " s " + limitHint("max_frame_time_s"));
  }
}

std::vector<std::string> anomalyWarnings(const MotionSource& source) {
  std::vector<std::string> out;
  for (const Anomaly& a : source.anomalies) {
    if (!anomalyDropped(a, source.fileFrameOffset)) out.push_back(a.message);
  }
  const int suggested = suggestedSkipFrames(source.anomalies);
  if (suggested > source.fileFrameOffset) {
    out.push_back("the first " + std::to_string(suggested) +
                  (suggested == 1 ? " frame looks" : " frames look") +
                  " anomalous: consider --skip-frames " + std::to_string(suggested));
  }
  return out;
}

void noteDroppedFrames(MotionSource& source, int previousFirstFileFrame, const std::string& how) {
  const int first = source.fileFrameOffset;
  if (first <= previousFirstFileFrame) return;
  // The warnings written for the old first frame go; those for the new one come.
  MotionSource before = source;
  before.fileFrameOffset = previousFirstFileFrame;
  for (const std::string& w : anomalyWarnings(before)) {
    const auto it = std::find(source.warnings.begin(), source.warnings.end(), w);
    if (it != source.warnings.end()) source.warnings.erase(it);
  }
  for (std::string& w : anomalyWarnings(source)) source.warnings.push_back(std::move(w));

  std::string handled;
  for (const Anomaly& a : source.anomalies) {
    if (anomalyDropped(a, first) && !anomalyDropped(a, previousFirstFileFrame))
      handled += (handled.empty() ? "" : "; ") + anomalySummary(a);
  }
  if (handled.empty()) return;  // nothing was wrong with those frames: no news
  const std::string frames = first - previousFirstFileFrame == 1
                                 ? "file frame " + std::to_string(previousFirstFileFrame)
                                 : "file frames " + std::to_string(previousFirstFileFrame) + "-" +
                                       std::to_string(first - 1);
  source.notes.push_back(frames + " skipped" + (how.empty() ? "" : " " + how) + ": " + handled);
}

void finishLoad(Motion& motion, const LoadOptions& options, const std::string& file) {
  MotionSource& source = motion.source();
  source.fileFrameCount = motion.frameCount();
  source.fileFrameOffset = 0;
  source.anomalies = detectAnomalies(motion);
  for (std::string& w : anomalyWarnings(source)) source.warnings.push_back(std::move(w));
  if (options.skipFrames < 0) {
    throw ParseError(
        file, 0,
        "cannot skip a negative number of frames (" + std::to_string(options.skipFrames) + ")");
  }
  if (options.skipFrames > 0) {
    if (options.skipFrames >= motion.frameCount()) {
      throw ParseError(file, 0,
                       "cannot skip " + std::to_string(options.skipFrames) + " frames of a " +
                           std::to_string(motion.frameCount()) +
                           "-frame file (expected fewer skipped frames than frames)");
    }
    skipLeadingFrames(motion, options.skipFrames);
  }
}

}  // namespace stepgraph::io::detail

namespace stepgraph::io {

void skipLeadingFrames(Motion& motion, int count, const std::string& how) {
  const int before = motion.source().fileFrameOffset;
  motion.dropLeadingFrames(count);
  detail::noteDroppedFrames(motion.source(), before, how);
}

}  // namespace stepgraph::io
