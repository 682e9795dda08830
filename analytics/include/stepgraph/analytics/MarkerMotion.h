#pragma once
// A marker take as a motion the analysis can measure: the step detector, the graphs and the
// gait parameters work on a Motion, so the markers that stand for the body's root and feet
// (MarkerSets.h) become the joints of a small *marker skeleton*:
//
//   Pelvis (root: the pelvis centre) -> LeftHeel -> LeftToe, and -> RightHeel -> RightToe,
//
// every joint translated per frame and never rotated, so that forward kinematics gives back the
// markers' positions exactly. The contact detector finds the heel joints by name and uses them
// as the heel itself (FootJoints::leftHeel, Contacts.h), not a heel point derived behind an
// ankle. The skeleton is no body: a marker take gives no synthesis clips.
//
// Before that, the take is made continuous and turned into the model's axes:
//   * the frames before every role marker first holds and after the last are cropped (a lab's
//     markers appear a few frames in and vanish before the end);
//   * inside, each marker's gaps (invalid samples) are bridged by linear interpolation; a gap
//     longer than MarkerSetNames::maxGapS is bridged too but reported (MarkerSource::gaps):
//     its frames' contacts are not known;
//   * the vertical axis comes from the data (detectUpAxis on the pelvis and the heels: most labs
//     are Z-up, BTS is Y-up), or is given, and the motion is turned +Y up (UpAxis.h).
// Positions are metres (the reader converted the file's unit).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/MarkerSets.h"
#include "stepgraph/analytics/MarkerTake.h"
#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

/// Frames [first, last] inclusive, counted in the take's stored frames (0 = its first).
struct MarkerFrameRange {
  int first = 0;
  int last = 0;
};

/// What a marker take brings beside its motion (MotionSource::markers).
struct MarkerSource {
  std::string preset;     ///< ResolvedMarkerSet::preset
  std::string roles;      ///< ResolvedMarkerSet::describe
  int c3dFirstFrame = 1;  ///< the file's number of its first stored frame (MarkerTake)
  /// The lab's events. TakeEvent::fileFrame stays in the file's numbering; storedFrame() gives
  /// the index among the stored frames, the numbering MotionSource::fileFrameOffset counts in.
  std::vector<TakeEvent> events;
  int storedFrame(const TakeEvent& e) const { return e.fileFrame - c3dFirstFrame; }
  /// Gaps longer than maxGapS in any role's markers (stored frames), after cropping.
  std::vector<MarkerFrameRange> gaps;
  int bridgedGaps = 0;  ///< gaps up to maxGapS, interpolated
  /// The participant the file names (one subject prefix or SUBJECTS entry); empty when it
  /// names none or several.
  std::string subject;
  /// The take as read (every marker, metres, the file's axes, every stored frame) and the
  /// markers its roles use: what a view draws beside the marker skeleton (MarkerCloud.h).
  /// Shared, never copied: the motion's copies (resampled, mirrored) point at one take.
  std::shared_ptr<const MarkerTake> take;
  ResolvedMarkerSet set;
};

struct MarkerMotionOptions {
  MarkerSetNames names;
  std::optional<UpDirection> up;  ///< the file's up axis; absent: from the data
};

/// The marker skeleton's joints.
inline constexpr const char* kMarkerPelvisJoint = "Pelvis";
inline constexpr const char* kMarkerLeftHeelJoint = "LeftHeel";
inline constexpr const char* kMarkerLeftToeJoint = "LeftToe";
inline constexpr const char* kMarkerRightHeelJoint = "RightHeel";
inline constexpr const char* kMarkerRightToeJoint = "RightToe";

/// The marker take as a motion (format "markers" unless the take's source names one; source()
/// .markers set). Throws MarkerSetError (no set fits: the labels found are listed) and
/// std::invalid_argument (a role never visible, fewer than 2 frames where every role is).
Motion markerMotion(const MarkerTake& take, const MarkerMotionOptions& options = {});
/// The same, keeping `take` itself in MarkerSource::take rather than a copy of it.
Motion markerMotion(std::shared_ptr<const MarkerTake> take,
                    const MarkerMotionOptions& options = {});

}  // namespace stepgraph
