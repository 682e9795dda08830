#include "stepgraph/analytics/SynthesisClipSelection.h"

#include <cmath>

namespace stepgraph {

double blendWeight(double wantMps, double viMps, double vjMps) {
  const double span = viMps - vjMps;
  if (std::abs(span) < 1e-12) return 1.0;
  return (wantMps - vjMps) / span;
}

bool usableClip(const StepClip& clip) {
  return clip.endFrame > clip.startFrame && std::isfinite(clip.speedMps) && clip.speedMps >= 0.0;
}

}  // namespace stepgraph
