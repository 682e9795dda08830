#pragma once
// Resampling a motion to a target frame rate (the paper works at 60 fps):
// slerp for rotations, linear interpolation for translations.

#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Rotation.h"

namespace stepgraph {

/// Returns the motion sampled every targetFrameTimeS seconds over its own duration.
Motion resample(const Motion& motion, double targetFrameTimeS);

/// How sampleFrame blends rotations between the two frames around the time.
enum class RotationBlend {
  Slerp,  ///< exact slerp (resampling: what the paper's pipeline and the tests assume)
  Fast,   ///< interpolateRotation: nlerp below 3.6 degrees, within 2e-6 rad (synthesis)
};

/// Pose at an arbitrary time (seconds from frame 0, clamped to the motion), written into
/// frame `outFrame` of `out` (same joint layout). Used by resampling and by the synthesis time
/// warps.
void sampleFrame(const Motion& motion, double timeS, Motion& out, int outFrame,
                 RotationBlend blend = RotationBlend::Slerp);

}  // namespace stepgraph
