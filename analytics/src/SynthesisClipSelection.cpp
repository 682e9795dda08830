#include "stepgraph/analytics/SynthesisClipSelection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stepgraph {

double blendWeight(double wantMps, double viMps, double vjMps) {
  const double span = viMps - vjMps;
  if (std::abs(span) < 1e-12) return 1.0;
  return (wantMps - vjMps) / span;
}

bool usableClip(const StepClip& clip) {
  return clip.endFrame > clip.startFrame && std::isfinite(clip.speedMps) && clip.speedMps >= 0.0;
}

std::optional<ClipChoice> selectClips(const std::vector<StepClip>& clips, const std::string& action,
                                      Foot foot, double wantedMps,
                                      const ClipSelectionOptions& options) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int below = -1, above = -1, nearest = -1;
  double belowMps = -kInf, aboveMps = kInf, nearestDistance = kInf;
  for (size_t c = 0; c < clips.size(); ++c) {
    const StepClip& clip = clips[c];
    if (clip.action != action || clip.foot != foot || !usableClip(clip)) continue;
    if (options.accept && !options.accept(clip)) continue;
    const int index = static_cast<int>(c);
    const double v = clip.speedMps;
    // Ties keep the first clip in table order, so a selection is reproducible.
    if (v <= wantedMps && v > belowMps) {
      belowMps = v;
      below = index;
    }
    if (v >= wantedMps && v < aboveMps) {
      aboveMps = v;
      above = index;
    }
    const double distance = std::abs(v - wantedMps);
    if (distance < nearestDistance) {
      nearestDistance = distance;
      nearest = index;
    }
  }
  if (nearest < 0) return std::nullopt;

  ClipChoice choice;
  if (below >= 0 && above >= 0) {
    choice.enclosed = true;
    if (below == above || std::abs(aboveMps - belowMps) < 1e-12) {
      choice.primary = below;
      return choice;
    }
    // Clip i is the nearer one, so w >= 0.5 and the primary dominates the blend.
    const bool aboveNearer = (aboveMps - wantedMps) < (wantedMps - belowMps);
    choice.primary = aboveNearer ? above : below;
    choice.secondary = aboveNearer ? below : above;
    const double vi = clips[static_cast<size_t>(choice.primary)].speedMps;
    const double vj = clips[static_cast<size_t>(choice.secondary)].speedMps;
    choice.weight = blendWeight(wantedMps, vi, vj);
    return choice;
  }
  choice.primary = nearest;
  const double v = clips[static_cast<size_t>(nearest)].speedMps;
  const double maxScale = std::max(1.0, options.maxTimeScale);
  choice.timeScale = v > 1e-6 ? std::clamp(wantedMps / v, 1.0 / maxScale, maxScale) : 1.0;
  return choice;
}

}  // namespace stepgraph
