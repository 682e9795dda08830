#include "stepgraph/analytics/SynthesisClipSelection.h"

#include <algorithm>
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

namespace {

std::optional<ClipChoice> selectAccepted(const std::vector<StepClip>& clips,
                                         const std::vector<int>& pool, double wantedMps,
                                         const ClipSelectionOptions& options,
                                         const ClipFilter& accept) {
  // Candidates below and above the wanted velocity, nearest first. The filter (which may load
  // a take to check it) is only asked about candidates in that order, until one passes.
  std::vector<int> below, above;
  for (int c : pool) {
    (clips[static_cast<size_t>(c)].speedMps <= wantedMps ? below : above).push_back(c);
  }
  auto speed = [&clips](int c) { return clips[static_cast<size_t>(c)].speedMps; };
  // Stable sorts: ties keep table order, so a selection is reproducible.
  std::stable_sort(below.begin(), below.end(), [&](int a, int b) { return speed(a) > speed(b); });
  std::stable_sort(above.begin(), above.end(), [&](int a, int b) { return speed(a) < speed(b); });
  auto firstAccepted = [&](const std::vector<int>& list) {
    for (int c : list) {
      if (!accept || accept(clips[static_cast<size_t>(c)])) return c;
    }
    return -1;
  };
  const int lo = firstAccepted(below);
  const int hi = firstAccepted(above);
  if (lo < 0 && hi < 0) return std::nullopt;

  ClipChoice choice;
  if (lo >= 0 && hi >= 0) {
    choice.enclosed = true;
    if (std::abs(speed(hi) - speed(lo)) < 1e-12) {
      choice.primary = lo;
      return choice;
    }
    // Clip i is the nearer one, so w >= 0.5 and the primary dominates the blend.
    const bool aboveNearer = (speed(hi) - wantedMps) < (wantedMps - speed(lo));
    choice.primary = aboveNearer ? hi : lo;
    choice.secondary = aboveNearer ? lo : hi;
    choice.weight = blendWeight(wantedMps, speed(choice.primary), speed(choice.secondary));
    return choice;
  }
  choice.primary = lo >= 0 ? lo : hi;
  const double v = speed(choice.primary);
  const double maxScale = std::max(1.0, options.maxTimeScale);
  choice.timeScale = v > 1e-6 ? std::clamp(wantedMps / v, 1.0 / maxScale, maxScale) : 1.0;
  return choice;
}

}  // namespace

std::optional<ClipChoice> selectClipsFromPool(const std::vector<StepClip>& clips,
                                              const std::vector<int>& pool, double wantedMps,
                                              const ClipSelectionOptions& options) {
  if (options.prefer) {
    const ClipFilter both = [&options](const StepClip& clip) {
      return (!options.accept || options.accept(clip)) && options.prefer(clip);
    };
    if (auto choice = selectAccepted(clips, pool, wantedMps, options, both)) return choice;
  }
  return selectAccepted(clips, pool, wantedMps, options, options.accept);
}

std::optional<ClipChoice> selectClips(const std::vector<StepClip>& clips, const std::string& action,
                                      Foot foot, double wantedMps,
                                      const ClipSelectionOptions& options) {
  std::vector<int> pool;
  for (size_t c = 0; c < clips.size(); ++c) {
    const StepClip& clip = clips[c];
    if (clip.action == action && clip.foot == foot && usableClip(clip)) {
      pool.push_back(static_cast<int>(c));
    }
  }
  return selectClipsFromPool(clips, pool, wantedMps, options);
}

}  // namespace stepgraph
