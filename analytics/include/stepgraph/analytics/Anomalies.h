#pragma once
// Load-time anomaly detection: synthetic T-pose first frames (CMU BVH conversions) and root
// teleports (e.g. the root at the origin in cmu_bvh/07/07_12.bvh frame 1).

#include <string>
#include <vector>

#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

/// Detects anomalies on a motion in metres; frame numbers are file frames (adds the
/// motion's fileFrameOffset). Does not modify the motion.
std::vector<Anomaly> detectAnomalies(const Motion& motion);

/// How many leading frames the detected anomalies suggest skipping (0 when none).
int suggestedSkipFrames(const std::vector<Anomaly>& anomalies);

/// Whether an anomaly is gone once the frames before `firstFileFrame` are dropped: a T-pose
/// frame when it is dropped itself, a teleport into frame f when frame f-1 is.
inline bool anomalyDropped(const Anomaly& a, int firstFileFrame) {
  return a.kind == Anomaly::Kind::TPoseFrame ? a.frame < firstFileFrame : a.frame <= firstFileFrame;
}

/// What the anomaly was, without the advice its message gives ("synthetic T-pose at frame 0",
/// "root teleport from frame 1 to 2"): for reporting one that was handled.
std::string anomalySummary(const Anomaly& anomaly);

}  // namespace stepgraph
