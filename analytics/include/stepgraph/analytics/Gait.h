#pragma once
// Spatiotemporal gait parameters per step and per stride: what a gait lab's first page shows
// (docs/gait.md gives every definition with its source).
//
// The input is representation-agnostic: per foot its contacts as frame intervals and a track of
// its contact point (a skeleton's ankle-toe midpoint, a marker take's heel-toe midpoint), a
// root track (and, where a marker take has one, a pelvis centre), the up axis and the frame
// time. Skeleton takes are adapted by GaitSkeleton.h; marker takes will feed the same input.
//
// A step runs from a strike of its stance foot (the one planted at its start) to the strike of
// its leading foot (the one that swings through and lands at its end), as the step detector
// cuts them (StepDetection.h); the step is attributed to the leading foot, as gait labs do ("a
// left step ends with the left foot's initial contact"). Each step closes the leading foot's
// gait cycle (its stride): from that foot's previous strike to this one.
//
// Positions: each contact has one position, the per-axis median of the contact point over the
// contact's frames: the foot planted flat, whatever the strike's timing (the detector may find
// a strike a frame or two late) and however the heel rolls at its ends.
//
// Walking direction: the leading foot's own stride, from its previous contact to this one (the
// line of progression of two consecutive footprints of one foot, against which the other
// foot's footprint is measured). It follows a curved path step by step and carries no drift
// from the lab's axes. Without a previous contact (the take's first steps) the stance foot's
// next stride, then the root's displacement over the step, stand in.
//
// Times are frame counts times the frame time: a contact of frames [first, last] is a stance of
// last - first + 1 frames (from the strike to the first frame off the floor).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

/// Frames [first, last] inclusive.
struct GaitFrameRange {
  int first = 0;
  int last = 0;
};

/// One step to measure: its boundaries as the step detector (or an equivalent) cut them.
struct GaitStepSpan {
  int index = 0;       ///< the step's index in its take (Step::index)
  int startFrame = 0;  ///< strike of `foot` (the onset of motion for a step from rest)
  int endFrame = 0;    ///< strike of `endFoot` (the arrival at rest for a step to rest); exclusive
  Foot foot = Foot::Left;      ///< the stance foot: strikes at startFrame
  Foot endFoot = Foot::Right;  ///< the leading foot: strikes at endFrame (== foot for a hop)
  bool fromRest = false;
  bool toRest = false;
  bool bilateralStart = false;  ///< a two-footed strike at startFrame
  bool bilateralEnd = false;    ///< ... at endFrame
};

struct GaitInput {
  double frameTimeS = 0.0;
  int frameCount = 0;
  Axis upAxis = Axis::Y;
  /// Per foot, its contacts in time order, not overlapping, within [0, frameCount).
  std::vector<ContactInterval> leftContacts, rightContacts;
  /// Per foot and frame, the world position of the point the foot is planted on (metres).
  std::vector<Eigen::Vector3d> leftFootM, rightFootM;
  /// Per frame, the body's root (a skeleton's root joint, a marker take's pelvis or
  /// centre of mass estimate): the step speed follows it.
  std::vector<Eigen::Vector3d> rootM;
  /// Per frame, the pelvis centre where the take gives one (markers); empty otherwise.
  std::vector<Eigen::Vector3d> pelvisM;
  /// Frames where a foot touched the floor without a contact (the detector's brushes): no
  /// support, but no flight either (as Step::flightS counts it).
  std::vector<GaitFrameRange> brushes;
  /// Frames where the contacts are not known (marker gaps, glitched frames): a step whose
  /// stride touches one is partial.
  std::vector<GaitFrameRange> gaps;
  /// The steps to measure (strikeToStrikeSteps() derives them from the contacts alone).
  std::vector<GaitStepSpan> steps;
  /// Leg length (greater trochanter, or hip joint centre, to the floor), metres; 0 = unknown.
  double legLengthM = 0.0;

  const std::vector<ContactInterval>& contacts(Foot foot) const {
    return foot == Foot::Left ? leftContacts : rightContacts;
  }
  const std::vector<Eigen::Vector3d>& footM(Foot foot) const {
    return foot == Foot::Left ? leftFootM : rightFootM;
  }
};

/// Why a step is left out of the means (bit flags; 0 = a complete step).
enum GaitPartial : unsigned {
  kGaitComplete = 0,
  /// A step from or to rest: gait initiation or termination, not steady gait.
  kGaitRest = 1u << 0,
  /// The take's first frame cuts the leading foot's previous contact (or there is none): the
  /// stride has no strike to start from.
  kGaitTakeStart = 1u << 1,
  /// The take's last frame cuts the end contact before the foot settled (within
  /// kGaitSettleS of the strike), or there is no contact at the end strike.
  kGaitTakeEnd = 1u << 2,
  /// The stride touches frames whose contacts are unknown (GaitInput::gaps).
  kGaitGap = 1u << 3,
  /// Not an alternating step: a hop, a two-footed strike, or a stride in which the other foot
  /// struck more or less than once.
  kGaitNotAlternating = 1u << 4,
  /// No walking direction: the feet and the root did not progress (stepping in place).
  kGaitNoProgression = 1u << 5,
};

/// A contact cut by the take's last frame within this time of its strike may still be
/// landing: its position is not trusted (the detector's shortest kept contact, 0.05 s).
inline constexpr double kGaitSettleS = 0.05;
/// Shortest stride, or root displacement, that defines a walking direction.
inline constexpr double kGaitMinProgressionM = 0.01;

/// The names of the partial reasons set in `partial`, joined by '+' ("take_start+rest");
/// empty for a complete step.
std::string gaitPartialText(unsigned partial);

inline constexpr double kGaitNaN = std::numeric_limits<double>::quiet_NaN();

/// One step's measures. A value that cannot be computed is NaN.
struct GaitStep {
  int index = 0;  ///< Step::index
  int startFrame = 0, endFrame = 0;
  double startS = 0.0, endS = 0.0;
  Foot foot = Foot::Left;          ///< stance foot (strikes at the start)
  Foot leadingFoot = Foot::Right;  ///< strikes at the end; the step is this foot's
  unsigned partial = kGaitComplete;
  bool complete() const { return partial == kGaitComplete; }

  // The step: stance foot's strike -> leading foot's strike.
  double stepTimeS = kGaitNaN;
  double cadenceStepsPerMin = kGaitNaN;  ///< 60 / stepTimeS
  double stepLengthM =
      kGaitNaN;  ///< leading foot's contact ahead of the stance foot's, along the walk
  /// Stance foot's contact from the leading foot's line of progression, positive when the
  /// feet are on their own sides (left foot left of the line), negative when they cross.
  double stepWidthM = kGaitNaN;
  double speedMps = kGaitNaN;        ///< root path length in the ground plane / step time
  double pelvisSpeedMps = kGaitNaN;  ///< the same for the pelvis centre (NaN without one)
  double flightS = kGaitNaN;         ///< time in the step with neither foot in contact nor touching

  // The leading foot's gait cycle (stride): its previous strike -> this strike.
  double strideTimeS = kGaitNaN;
  double strideLengthM = kGaitNaN;   ///< distance between the leading foot's two contacts
  double stanceS = kGaitNaN;         ///< the leading foot's previous contact: strike to toe-off
  double swingS = kGaitNaN;          ///< toe-off to this strike
  double doubleSupportS = kGaitNaN;  ///< both feet in contact within the cycle (initial + terminal)
  double stancePct = kGaitNaN;       ///< stanceS, swingS, doubleSupportS as % of the stride time
  double swingPct = kGaitNaN;
  double doubleSupportPct = kGaitNaN;
};

/// A take's gait: one GaitStep per input step, in order.
struct TakeGait {
  double frameTimeS = 0.0;
  double legLengthM = 0.0;  ///< 0 = unknown
  std::vector<GaitStep> steps;
  bool empty() const { return steps.empty(); }
};

/// Checks the input (sizes, frame time, intervals and steps in range and in order); throws
/// std::invalid_argument naming the first inconsistency.
void validateGaitInput(const GaitInput& input);

/// Every step's measures. Throws std::invalid_argument for inconsistent input.
TakeGait computeGait(const GaitInput& input);

/// Steps from the contacts alone, for inputs no step detector cut (marker takes): strike to
/// strike, strikes being the first frames of contacts not cut by the take's start, those of
/// both feet within `minSeparationS` merged into a two-footed strike.
std::vector<GaitStepSpan> strikeToStrikeSteps(const GaitInput& input, double minSeparationS = 0.15);

}  // namespace stepgraph
