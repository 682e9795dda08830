#pragma once
// Resampling a motion to a target frame rate (the paper works at 60 fps):
// slerp for rotations, linear interpolation for translations.

#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

/// Returns the motion sampled every targetFrameTimeS seconds over its own duration.
Motion resample(const Motion& motion, double targetFrameTimeS);

/// Pose at an arbitrary time (seconds from frame 0), written into `out` (a one-frame Motion
/// index `outFrame`). Used by resampling and by the synthesis time warps.
void sampleFrame(const Motion& motion, double timeS, Motion& out, int outFrame);

}  // namespace stepgraph
