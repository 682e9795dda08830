#pragma once
// How many steps a synthesised transition has: the paper's nearest neighbour. Among the
// recorded takes of the transition, the one whose target-side velocity (its last kept step) is
// nearest the requested target velocity decides; its kept steps give both the count and the
// aligned-step window [first, last] of the graph to follow.

#include <optional>
#include <string>

#include "stepgraph/analytics/LookupTable.h"

namespace stepgraph {

struct StepWindow {
  int firstAligned = 0;  ///< aligned index of the first synthesised step (key step = 0)
  int lastAligned = 0;   ///< inclusive
  std::optional<TakeRef> nearestTake;  ///< absent when no take decided (whole graph used)
  double nearestTargetMps = 0.0;       ///< that take's target-side velocity
  bool fromTakes = false;              ///< false: the graph had no usable takes (whole window)
  int count() const { return lastAligned - firstAligned + 1; }
};

/// For a derived graph (inverted from a measured one), the measured graph's takes are read
/// backwards: their first kept step is the target side and aligned indices change sign.
/// The window is always intersected with the graph's own points; a take with fewer than two
/// kept steps inside it is not a candidate.
StepWindow chooseStepWindow(const LookupTable& table, const TransitionGraph& graph, double vToMps);

}  // namespace stepgraph
