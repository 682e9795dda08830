#pragma once
// Joining synthesised steps into one motion. Every seam falls on a foot-contact frame (the
// strike that ends one step and starts the next); each step is placed where the previous one
// ends (its root on the ground plane, the support level reached, for stairs) and facing where it
// faces: every step's own ground frame has its mean facing forward, so a straight request stays
// straight.
//
// Seams are inertialized (Bollo, "Inertialization: High-Performance Animation Transitions in
// Gears of War", GDC 2016; Holden's write-ups of inertialization and dead blending): at a seam
// the output switches to the new step at once, and the difference between the ending step,
// continued with its own real frames, and the new one, in position and in velocity, for every
// joint's rotation and for the root's (and any moving joint's) translation, is carried into the
// new step as an offset that decays as a critically damped spring. The output is then as
// continuous as the steps themselves in pose and in velocity, and the offset vanishes within a
// few half-lives, instead of the two steps being cross-faded (which doubled the velocity
// change into the blend window). A hold at rest is a step of its own: a still pose, switched to
// and from the same way.

#include <vector>

#include "stepgraph/analytics/BlendStep.h"

namespace stepgraph {

struct StitchOptions {
  /// Half-life of the seam offset's decay, seconds. 0.1 s: a walk's double support and a run's
  /// stance are about that long, so the offset is mostly gone (to 6 % after four half-lives)
  /// within the first half of the step it enters, and its acceleration stays below the
  /// motion's own (a 2 cm offset peaks near 4 m/s^2).
  double halflifeS = 0.1;
};

/// Frames of real motion each segment needs either side of its strikes for the seams'
/// velocities (BlendOptions::pre / post).
constexpr int kSeamExtensionFrames = 2;

/// Throws std::invalid_argument naming an option out of its range.
void validateStitchOptions(const StitchOptions& options);

struct StitchedMotion {
  Motion motion;
  /// The same steps placed the same way, without the seams' offsets: where each step's own clips
  /// put the body (the foot lock plants a landing foot where its step's clip lands it).
  Motion plain;
  std::vector<int> stepStartFrames;  ///< per step, plus the final frame (size steps + 1)
  std::vector<int> seamFrames;       ///< contact frames where steps meet (size steps - 1)
  int leadHoldFrames = 0, tailHoldFrames = 0;
  std::vector<unsigned char> leftContact, rightContact;
  std::vector<double> supportLevelM;  ///< per frame: the support level of the step's strike
  /// Per frame: the lowest ground a foot may stand on, the minimum of the support levels of the
  /// previous, this and the next step (on stairs the trailing foot is still on the tread
  /// below, and descending the swing foot reaches down to the next one).
  std::vector<double> groundLevelM;
};

/// `segments` must share the skeleton and have at least kSeamExtensionFrames either side.
/// `leadHoldFrames` (`tailHoldFrames`): standing still before the first step (after the last),
/// the first (last) pose held with both feet planted. `pelvis`: pelvisChain of the skeleton.
StitchedMotion stitchSteps(const std::vector<StepSegment>& segments, const std::vector<int>& pelvis,
                           const StitchOptions& options = {}, int leadHoldFrames = 0,
                           int tailHoldFrames = 0);

/// The critically damped decay of an offset over `dtS` (Holden's decay_spring_damper_exact):
/// x and v are replaced by their values dtS later.
void decayOffset(double& x, double& v, double halflifeS, double dtS);

}  // namespace stepgraph
