#pragma once
// The paper's alignment and trimming (steps 3 and 4 of the method).
//
// For each take of a transition, the key step is the step inside the transition's window where
// the root velocity reaches the characteristic extreme of Table I. Steps are re-indexed
// relative to it (key = 0); the index in the take is kept as well (the paper's Fig. 2 draws
// both). The kept window is [-round(mean before), +round(mean after)] where "before"/"after"
// count a take's window steps before/after its key; steps outside it are marked dropped and
// kept in the output. Rounding is half away from zero (2.5 -> 3, 1.5 -> 2), see docs/method.md.

#include <string>
#include <vector>

#include "stepgraph/analytics/Steps.h"
#include "stepgraph/analytics/TransitionGraph.h"

namespace stepgraph {

/// One take's share of a transition: the steps of the take inside the transition's window, in
/// time order. Step::index is the step's index in the take.
struct TransitionTake {
  /// The take or its mirrored copy. The capture (one performance, counted once by the
  /// statistics) is take.id, shared by both copies.
  TakeRef take;
  std::string participant;
  std::vector<Step> windowSteps;
};

/// Position (into `steps`) of the step with the extreme speedMps; ties go to the earliest
/// step. -1 when `steps` is empty.
int findKeyStep(const std::vector<Step>& steps, KeyExtreme extreme);

/// A key step at the take's first or last step may be where the capture volume, not the
/// performer, ended the transition (a runner still accelerating as they leave the volume). It
/// is the transition's extreme only if the take's speed has levelled off there: the step next
/// to it (inside the take) within kEdgeKeyLevelMps. A key that is the step to or from rest is
/// the performer's own end, whatever its neighbour.
constexpr double kEdgeKeyLevelMps = 0.1;
struct EdgeKey {
  bool atEdge = false;     ///< the key is the take's first or last step (and not a rest step)
  bool levelled = true;    ///< ... and its neighbour is within kEdgeKeyLevelMps
  double changeMps = 0.0;  ///< key speed minus its neighbour's (at an edge)
  bool suspect() const { return atEdge && !levelled; }
};
/// `takeSteps`: every step of the take; `keyStep`: the key's index into them.
EdgeKey edgeKeyOf(const std::vector<Step>& takeSteps, int keyStep);

/// Aligns one take: alignedIndex = stepIndex - key stepIndex; every step kept (no trimming yet).
/// Throws std::invalid_argument on an empty window.
TakeAlignment alignTake(const TransitionTake& take, KeyExtreme extreme);

/// The kept window computed from the takes' own before/after counts.
struct TrimWindow {
  int stepsBefore = 0;
  int stepsAfter = 0;
  double meanBefore = 0.0;  ///< unrounded means, for the report
  double meanAfter = 0.0;
};

/// Rounds half away from zero (the rule used for the mean window), exposed for tests/docs.
int roundHalfAwayFromZero(double value);

/// Mean before/after counts across captures (a take and its mirrored copy averaged first, so
/// each capture counts once), rounded.
TrimWindow meanTrimWindow(const std::vector<TakeAlignment>& takes);

/// Marks steps outside [-stepsBefore, stepsAfter] as dropped.
void applyTrim(std::vector<TakeAlignment>& takes, const TrimWindow& window);

/// Steps 3-5 for one measured transition: align every take, trim to the mean window, and
/// summarise per aligned step (Graph.h). Takes with an empty window are skipped. Throws
/// std::invalid_argument when no take has a step.
TransitionGraph alignTransition(const std::string& origin, const std::string& target,
                                KeyExtreme extreme, const std::vector<TransitionTake>& takes);

}  // namespace stepgraph
