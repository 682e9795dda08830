#pragma once
// The blend of two real step clips that enclose a wanted velocity, with the paper's weight
// written correctly; which clips are chosen is SynthesisClipRanking.h.

#include <functional>

#include "stepgraph/analytics/LookupTable.h"

namespace stepgraph {

/// The paper's interpolation weight, written correctly: the weight of clip i in
/// w * clip_i + (1 - w) * clip_j such that w * v_i + (1 - w) * v_j == v_want, i.e.
/// w = (v_want - v_j) / (v_i - v_j). 1 when v_i == v_j (the clips are interchangeable).
double blendWeight(double wantMps, double viMps, double vjMps);

struct ClipChoice {
  int primary = -1;       ///< index into LookupTable::clips: clip i
  int secondary = -1;     ///< clip j, -1 when a single clip is used
  double weight = 1.0;    ///< w on the primary; the secondary gets 1 - w
  bool enclosed = false;  ///< the two clips' velocities enclose the wanted velocity
  bool single() const { return secondary < 0; }
};

using ClipFilter = std::function<bool(const StepClip&)>;

/// True when the clip can be cut: a positive frame range and finite velocity.
bool usableClip(const StepClip& clip);

}  // namespace stepgraph
