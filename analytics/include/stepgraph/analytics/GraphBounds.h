#pragma once
// Per-action velocity bounds [vmin, vmax] that guard the synthesis inputs. Robust: percentiles
// of the step speeds (linear interpolation between order statistics), so one mis-detected
// step does not widen the range. docs/method.md, "Velocity bounds".

#include <vector>

#include "stepgraph/analytics/LookupTable.h"

namespace stepgraph {

struct BoundsOptions {
  double lowerPercentile = 5.0;   ///< 0 = the minimum
  double upperPercentile = 95.0;  ///< 100 = the maximum
};

/// p-th percentile (0..100) by linear interpolation between closest ranks (Hyndman-Fan type
/// 7, what numpy and R use by default). 0 for an empty input.
double percentile(std::vector<double> values, double p);

VelocityBounds boundsFromSpeeds(const std::vector<double>& speedsMps, const BoundsOptions& options);

}  // namespace stepgraph
