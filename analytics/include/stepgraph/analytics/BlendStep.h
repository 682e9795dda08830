#pragma once
// One synthesised step from one or two real step clips. The clips are time-warped to a common
// duration contact to contact, phase by phase: a clip with a flight (neither foot down) is
// aligned on it, so that the flights of the clips fall together and keep their real duration
// (the weighted mean of theirs); the bounded time scale applies to the contact phases only, and
// a clip without a flight is warped evenly. Each clip is moved into the step's own ground frame
// (pelvis at the horizontal origin at the strike, its mean facing over the step forward, heights
// over the support under the striking foot), joint rotations are slerped with the weights, and
// finally the horizontal root motion is scaled (within the stride bounds) towards the wanted
// velocity. Frames before the strike and after the next one come from the clips' own takes, so
// the seams carry real velocities.

#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

struct BlendInput {
  const ClipSource* source = nullptr;
  const StepClip* clip = nullptr;
  double weight = 1.0;  ///< weights of all inputs sum to 1
  /// Retargeting to the output skeleton: root displacement and height are multiplied by this
  /// (output leg length / source leg length). 1 for the output skeleton's own takes.
  double retargetScale = 1.0;
};

struct StepSegment {
  Motion motion;   ///< frames [0, pre + frames + post]: local ground frame of the step
  int pre = 0;     ///< frames before the strike (u < 0)
  int frames = 0;  ///< strike to next strike: segment frames pre .. pre + frames
  int post = 0;    ///< frames after the next strike (u > 1)
  std::vector<unsigned char> leftContact, rightContact;  ///< per segment frame
  double riseM = 0.0;        ///< support level change over the step (stairs)
  double sourceMps = 0.0;    ///< horizontal root speed after blending, before speed scaling
  double speedScale = 1.0;   ///< stride scale applied to the horizontal root motion
  double achievedMps = 0.0;  ///< after scaling
  double flightS = 0.0;      ///< the aligned flight's duration (0: the clips do not fly)
  /// How far the next step is placed turned from this one (radians, + left): 0 for a straight
  /// request; a clip that turns because the transition does (a turn on a stair landing) keeps it.
  double turnRad = 0.0;
  int frame(int local) const { return pre + local; }
};

/// Phases of a clip in its take's frames: contact from the strike to the flight's first frame,
/// the flight, contact again to the next strike (often empty). A clip without a flight has
/// flightStart == flightEnd == endFrame.
struct ClipPhases {
  double start = 0.0, flightStart = 0.0, flightEnd = 0.0, end = 0.0;
  bool flies() const { return flightEnd > flightStart; }
};
/// The longest stretch inside the clip with neither foot in contact (at least two frames).
ClipPhases clipPhases(const ClipSource& source, const StepClip& clip);

struct BlendOptions {
  double frameTimeS = 1.0 / 60.0;  ///< output frame time
  /// Playback rate of the contact phases (> 1: shorter). A flight always plays at its own rate.
  double timeScale = 1.0;
  double wantedMps = 0.0;  ///< < 0: no speed scaling
  /// Bounds of the stride scale that moves the step towards wantedMps.
  double strideScaleMin = 0.85, strideScaleMax = 1.15;
  int pre = 0, post = 0;  ///< extension frames (real motion) either side, for the seams
};

/// The step's duration before it is built: per phase the weighted mean of the clips', the
/// contact phases divided by `timeScale`. `contactS` + `flightS` = the whole step.
struct StepTiming {
  double contactS = 0.0, flightS = 0.0;
};
StepTiming stepTiming(const std::vector<BlendInput>& inputs, double timeScale);

/// `skeleton`: the output skeleton; every input motion must have the same joint layout
/// (skeletonSignature). `pelvis`: the chain to the trajectory joint (pelvisChain).
/// Throws std::invalid_argument on inconsistent input (no inputs, joint-count mismatch).
StepSegment blendStep(const std::vector<BlendInput>& inputs, const Skeleton& skeleton,
                      const std::vector<int>& pelvis, Axis upAxis, const BlendOptions& options);

/// Mean horizontal speed of the pelvis over segment frames [first, last] (path length / time).
double horizontalSpeedMps(const Motion& motion, const std::vector<int>& pelvis, int first, int last,
                          const GroundAxes& axes);

}  // namespace stepgraph
