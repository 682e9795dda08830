#pragma once
// The paper's transition graph: takes of one (origin, target) transition aligned on their key
// step (Table I: the step of maximum or minimum root velocity), trimmed to the mean window, and
// summarised per aligned step.

#include <string>
#include <vector>

#include "stepgraph/analytics/Steps.h"
#include "stepgraph/analytics/TakeRef.h"

namespace stepgraph {

enum class KeyExtreme : unsigned char { Max, Min };
inline const char* keyExtremeName(KeyExtreme e) {
  return e == KeyExtreme::Max ? "max" : "min";
}

/// One step of one take, as the alignment sees it (drawn in the paper's Fig. 2).
struct AlignedStep {
  int stepIndex = 0;     ///< index in the take (before alignment)
  int alignedIndex = 0;  ///< relative to the key step (key = 0)
  bool kept = true;      ///< inside the trimmed window
  double speedMps = 0.0;
  double durationS = 0.0;
  double startS = 0.0;
  int startFrame = 0;  ///< analysis frames of the take's prepared motion
  int endFrame = 0;
  Foot foot = Foot::Left;
  bool fromRest = false;  ///< Step::fromRest
  bool toRest = false;    ///< Step::toRest
};

/// How one take of a transition aligns.
struct TakeAlignment {
  /// The take or its mirrored copy. take.id is the capture, shared by both copies:
  /// statistics count captures (a mirror adds clips, not evidence).
  TakeRef take;
  std::string participant;
  int keyStepIndex = 0;  ///< index in the take of the key step
  double keySpeedMps = 0.0;
  int windowFirstStep = 0;  ///< the transition's window in the take (step indices, inclusive)
  int windowLastStep = 0;
  std::vector<AlignedStep> steps;  ///< the steps inside the transition's window, in time order
};

/// Statistics of one aligned step across takes (the paper's Fig. 3). Mean, spread and count
/// are per capture (a take and its mirrored copy are one capture, averaged first); the band
/// (min, max) spans every clip, mirrors included.
struct GraphPoint {
  int alignedStep = 0;
  double meanMps = 0.0, minMps = 0.0, maxMps = 0.0, stdMps = 0.0;
  int count = 0;  ///< captures that reach this step
  int takes = 0;  ///< takes (clips) that reach it, mirrored copies included
  double meanDurationS = 0.0;
};

struct TransitionGraph {
  std::string origin, target;
  KeyExtreme extreme = KeyExtreme::Max;
  bool derived = false;          ///< built by inverting a measured graph (Table I's asterisks)
  std::string derivedFrom;       ///< "origin>target" of the measured graph, when derived
  int stepsBefore = 0;           ///< kept steps before the key (mean over takes, rounded)
  int stepsAfter = 0;            ///< kept steps after the key
  double meanStepsBefore = 0.0;  ///< the unrounded means behind stepsBefore/stepsAfter
  double meanStepsAfter = 0.0;
  std::vector<GraphPoint> points;    ///< ordered by alignedStep, -stepsBefore..stepsAfter
  std::vector<TakeAlignment> takes;  ///< empty for derived graphs
};

/// Index of `take` in graph.takes, or -1.
inline int findTake(const TransitionGraph& graph, const TakeRef& take) {
  for (size_t i = 0; i < graph.takes.size(); ++i) {
    if (graph.takes[i].take == take) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace stepgraph
