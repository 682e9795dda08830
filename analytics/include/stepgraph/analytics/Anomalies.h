#pragma once
// Load-time anomaly detection: synthetic T-pose first frames (CMU BVH conversions) and root
// teleports (e.g. the root at the origin in cmu_bvh/07/07_12.bvh frame 1).

#include <vector>

#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

/// Detects anomalies on a motion in metres; frame numbers are file frames (adds the
/// motion's fileFrameOffset). Does not modify the motion.
std::vector<Anomaly> detectAnomalies(const Motion& motion);

/// How many leading frames the detected anomalies suggest skipping (0 when none).
int suggestedSkipFrames(const std::vector<Anomaly>& anomalies);

}  // namespace stepgraph
