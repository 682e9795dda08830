// A marker take as a marker skeleton's motion (MarkerMotion.h).

#include "stepgraph/analytics/MarkerMotion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stepgraph/analytics/UpAxis.h"

namespace stepgraph {

namespace {

struct Track {
  std::vector<Eigen::Vector3d> position;
  std::vector<unsigned char> valid;
};

// Per frame, the mean of `points` where all of them are valid (a mean over a changing subset
// would jump as markers drop out).
Track roleTrack(const MarkerTake& take, const std::vector<int>& points) {
  const int frames = take.frameCount();
  Track t{std::vector<Eigen::Vector3d>(static_cast<size_t>(frames), Eigen::Vector3d::Zero()),
          std::vector<unsigned char>(static_cast<size_t>(frames), 1)};
  for (int f = 0; f < frames; ++f) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const int p : points) {
      if (!take.valid(f, p)) {
        t.valid[static_cast<size_t>(f)] = 0;
        break;
      }
      sum += take.position(f, p);
    }
    if (t.valid[static_cast<size_t>(f)]) {
      t.position[static_cast<size_t>(f)] = sum / static_cast<double>(points.size());
    }
  }
  return t;
}

// Bridges the invalid runs inside [first, last] linearly; runs longer than maxFrames are
// reported in `gaps` (frames counted from 0 of the take).
void bridge(Track& t, int first, int last, int maxFrames, std::vector<MarkerFrameRange>& gaps,
            int& bridged) {
  int f = first;
  while (f <= last) {
    if (t.valid[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    const int a = f - 1;  // valid: first and last are valid frames
    int b = f;
    while (!t.valid[static_cast<size_t>(b)]) ++b;
    const Eigen::Vector3d& pa = t.position[static_cast<size_t>(a)];
    const Eigen::Vector3d& pb = t.position[static_cast<size_t>(b)];
    for (int g = f; g < b; ++g) {
      const double w = static_cast<double>(g - a) / static_cast<double>(b - a);
      t.position[static_cast<size_t>(g)] = (1.0 - w) * pa + w * pb;
      t.valid[static_cast<size_t>(g)] = 1;
    }
    if (b - f > maxFrames) {
      gaps.push_back({f, b - 1});
    } else {
      ++bridged;
    }
    f = b;
  }
}

// Joins overlapping or touching ranges.
std::vector<MarkerFrameRange> merged(std::vector<MarkerFrameRange> ranges) {
  std::sort(ranges.begin(), ranges.end(),
            [](const MarkerFrameRange& a, const MarkerFrameRange& b) { return a.first < b.first; });
  std::vector<MarkerFrameRange> out;
  for (const MarkerFrameRange& r : ranges) {
    if (!out.empty() && r.first <= out.back().last + 1) {
      out.back().last = std::max(out.back().last, r.last);
    } else {
      out.push_back(r);
    }
  }
  return out;
}

std::string takeName(const MarkerTake& take) {
  return take.source.path.empty() ? std::string("marker take") : take.source.path;
}

}  // namespace

Motion markerMotion(const MarkerTake& take, const MarkerMotionOptions& options) {
  return markerMotion(std::make_shared<const MarkerTake>(take), options);
}

Motion markerMotion(std::shared_ptr<const MarkerTake> shared, const MarkerMotionOptions& options) {
  if (!shared) throw std::invalid_argument("marker motion: no marker take");
  const MarkerTake& take = *shared;
  const ResolvedMarkerSet set = resolveMarkerSet(take, options.names);
  const std::vector<int>* roles[] = {&set.pelvis, &set.leftHeel, &set.leftToe, &set.rightHeel,
                                     &set.rightToe};
  const char* roleNames[] = {"pelvis", "left heel", "left toe", "right heel", "right toe"};
  std::vector<Track> tracks;
  int first = 0, last = take.frameCount() - 1;
  for (size_t r = 0; r < 5; ++r) {
    tracks.push_back(roleTrack(take, *roles[r]));
    const auto& v = tracks.back().valid;
    const auto a = std::find(v.begin(), v.end(), 1);
    if (a == v.end()) {
      throw std::invalid_argument(takeName(take) + ": the " + roleNames[r] + " markers (" +
                                  set.describe(take) + ") are never all visible");
    }
    const auto b = std::find(v.rbegin(), v.rend(), 1);
    first = std::max(first, static_cast<int>(a - v.begin()));
    last = std::min(last, static_cast<int>(v.rend() - b) - 1);
  }
  if (last - first + 1 < 2) {
    throw std::invalid_argument(takeName(take) +
                                ": fewer than 2 frames where the pelvis and both feet's markers "
                                "are all visible (" +
                                set.describe(take) + ")");
  }
  auto source = std::make_shared<MarkerSource>();
  source->preset = set.preset;
  source->roles = set.describe(take);
  source->c3dFirstFrame = take.firstFileFrame();
  source->events = take.events;
  if (take.subjects.size() == 1) source->subject = take.subjects.front();
  source->take = shared;
  source->set = set;
  const double dt = take.frameTimeS();
  const int maxGapFrames =
      dt > 0.0 ? static_cast<int>(std::floor(options.names.maxGapS / dt + 1e-9)) : 0;
  std::vector<MarkerFrameRange> gaps;
  for (Track& t : tracks) bridge(t, first, last, maxGapFrames, gaps, source->bridgedGaps);
  source->gaps = merged(std::move(gaps));

  // The marker skeleton, in the file's axes first: the up axis is judged on them.
  Skeleton skeleton;
  auto joint = [](const char* name, int parent) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    return j;
  };
  skeleton.addJoint(joint(kMarkerPelvisJoint, -1));
  const int leftHeel = skeleton.addJoint(joint(kMarkerLeftHeelJoint, 0));
  skeleton.addJoint(joint(kMarkerLeftToeJoint, leftHeel));
  const int rightHeel = skeleton.addJoint(joint(kMarkerRightHeelJoint, 0));
  skeleton.addJoint(joint(kMarkerRightToeJoint, rightHeel));
  const int frames = last - first + 1;
  Motion motion(std::move(skeleton), dt, frames);
  const int parentTrack[] = {-1, 0, 1, 0, 3};  // joint j's parent's track
  UpAxisTracks up;
  for (int f = 0; f < frames; ++f) {
    const auto at = static_cast<size_t>(first + f);
    for (int j = 0; j < 5; ++j) {
      const Eigen::Vector3d& p = tracks[static_cast<size_t>(j)].position[at];
      motion.setLocalTranslationM(
          f, j,
          parentTrack[j] < 0
              ? p
              : Eigen::Vector3d(p - tracks[static_cast<size_t>(parentTrack[j])].position[at]));
      motion.setLocalRotation(f, j, Eigen::Quaterniond::Identity());
    }
    up.root.push_back(tracks[0].position[at]);
    up.leftFoot.push_back(tracks[1].position[at]);
    up.rightFoot.push_back(tracks[3].position[at]);
  }
  MotionSource& ms = motion.source();
  ms.path = take.source.path;
  ms.format = take.source.format.empty() ? std::string("markers") : take.source.format;
  ms.unitScaleM = take.source.unitScaleM;
  ms.unitsGuess = take.source.unitsChoice == "override" ? "override" : take.source.unitsText;
  ms.fileFrameOffset = first;
  ms.fileFrameCount = take.frameCount();
  ms.warnings = take.source.warnings;
  ms.notes = take.source.notes;
  ms.notes.push_back("marker set " + set.preset + " (" + set.describe(take) + ")");
  if (first > 0 || last < take.frameCount() - 1) {
    ms.notes.push_back("stored frames " + std::to_string(first) + ".." + std::to_string(last) +
                       " of 0.." + std::to_string(take.frameCount() - 1) +
                       " kept: the pelvis and foot markers are all visible from the first to "
                       "the last");
  }
  if (source->bridgedGaps > 0) {
    ms.notes.push_back(std::to_string(source->bridgedGaps) + " marker gap(s) of at most " +
                       std::to_string(maxGapFrames) + " frames bridged by interpolation");
  }
  for (const MarkerFrameRange& g : source->gaps) {
    ms.warnings.push_back("marker gap over stored frames " + std::to_string(g.first) + ".." +
                          std::to_string(g.last) +
                          " (longer than markers.max_gap_s): bridged, "
                          "its contacts are not known");
  }
  const UpAxisEstimate detected = detectUpAxis(up);
  UpDirection fileUp;
  if (options.up) {
    fileUp = *options.up;
    ms.upChoice = "given";
    if (detected.sure && detected.up != fileUp) {
      ms.warnings.push_back("up axis " + upDirectionName(fileUp) +
                            " as given, but the data looks " + upDirectionName(detected.up) +
                            " up (" + detected.reason + ")");
    }
  } else if (detected.sure) {
    fileUp = detected.up;
    ms.upChoice = "detected";
    ms.notes.push_back("the markers are " + upDirectionName(fileUp) +
                       " up (detected: " + detected.reason + ")");
  } else {
    ms.upChoice = "assumed";
    ms.warnings.push_back("cannot tell the up axis from the markers (" + detected.reason +
                          "); assuming +Y: give --up if it is another");
  }
  ms.markers = std::move(source);
  turnToModelAxes(motion, fileUp);
  return motion;
}

}  // namespace stepgraph
