#pragma once
// Which real step clips make a synthesised step: among the clips of the step's action and foot,
// the two nearest whose velocities enclose the wanted one (blended with the corrected weight),
// else the single nearest one, time-scaled towards the wanted velocity.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"

namespace stepgraph {

/// The paper's interpolation weight, written correctly: the weight of clip i in
/// w * clip_i + (1 - w) * clip_j such that w * v_i + (1 - w) * v_j == v_want, i.e.
/// w = (v_want - v_j) / (v_i - v_j). 1 when v_i == v_j (the clips are interchangeable).
double blendWeight(double wantMps, double viMps, double vjMps);

struct ClipChoice {
  int primary = -1;     ///< index into LookupTable::clips: clip i
  int secondary = -1;   ///< clip j, -1 when a single clip is used
  double weight = 1.0;  ///< w on the primary; the secondary gets 1 - w
  /// Playback rate of a single clip (> 1 plays faster). 1 for a blend: there the root speed
  /// scaling alone closes the small remaining gap.
  double timeScale = 1.0;
  bool enclosed = false;  ///< the two clips' velocities enclose the wanted velocity
  bool single() const { return secondary < 0; }
};

using ClipFilter = std::function<bool(const StepClip&)>;

struct ClipSelectionOptions {
  /// A single clip is time-scaled by wanted / clip velocity, clamped to
  /// [1 / maxTimeScale, maxTimeScale]: faster playback beyond 1.5x stops looking like the same
  /// gait. The rest of the gap is closed by scaling the root's horizontal speed.
  double maxTimeScale = 1.5;
  ClipFilter accept;  ///< hard predicate (skeleton compatibility, leave-one-out); empty = all
  /// Soft predicate: clips passing it are chosen when any exist, the others only when none
  /// does (synthesis prefers real gait steps, whose next strike is by the other foot).
  ClipFilter prefer;
};

/// nullopt when no clip has this action and foot (and passes the filter).
std::optional<ClipChoice> selectClips(const std::vector<StepClip>& clips, const std::string& action,
                                      Foot foot, double wantedMps,
                                      const ClipSelectionOptions& options = {});

/// Same, over a pre-filtered pool: indices of usable clips of the wanted action and foot.
std::optional<ClipChoice> selectClipsFromPool(const std::vector<StepClip>& clips,
                                              const std::vector<int>& pool, double wantedMps,
                                              const ClipSelectionOptions& options = {});

/// True when the clip can be cut: a positive frame range and finite velocity.
bool usableClip(const StepClip& clip);

}  // namespace stepgraph
