#pragma once
// The quality of a written motion (analytics/MotionQuality.h) and its acceptance checks, as the
// command line prints them (`stepgraph synth`, `stepgraph measure`).

#include <ostream>

#include "stepgraph/analytics/MotionQuality.h"

namespace stepgraph::cli {

/// `source` names what was measured ("walk_run.bvh as written").
void printQualitySummary(const MotionQuality& quality, const QualityExpectations& expectations,
                         const std::string& source, std::ostream& out);

}  // namespace stepgraph::cli
