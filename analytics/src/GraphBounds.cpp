#include "stepgraph/analytics/GraphBounds.h"

#include <algorithm>
#include <cmath>

namespace stepgraph {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  return values[lo] + frac * (values[hi] - values[lo]);
}

VelocityBounds boundsFromSpeeds(const std::vector<double>& speedsMps,
                                const BoundsOptions& options) {
  VelocityBounds b;
  b.stepCount = static_cast<int>(speedsMps.size());
  if (speedsMps.empty()) return b;
  b.minMps = percentile(speedsMps, options.lowerPercentile);
  b.maxMps = percentile(speedsMps, options.upperPercentile);
  return b;
}

}  // namespace stepgraph
