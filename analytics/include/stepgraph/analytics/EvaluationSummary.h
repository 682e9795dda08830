#pragma once
// What the evaluation's report says beyond the pooled scores of SynthesisEvaluation.h, computed
// once here and written by io/EvaluationReport.h: the bend a graph adds against the bend a take
// has, the motion quality of the synthesised folds per transition and profile, and the facts
// about the folds that are not counted (docs/evaluation.md).

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/SynthesisEvaluation.h"

namespace stepgraph {

/// The transitions that have at least one fold, in name order.
std::vector<std::pair<std::string, std::string>> foldTransitions(const EvaluationResult& result);

/// The bends of the counted folds' interior steps, from the unclamped endpoints (shape alone):
/// the take's own (real minus its ramp) and the graph's (endpoint profile minus the ramp).
struct FoldBends {
  double take2 = 0.0, graph2 = 0.0, cross = 0.0;  ///< summed squares and cross products
  int steps = 0;
  int partial = 0;  ///< steps whose graph mean rests on only some of the graph's captures
  double takeRmsMps() const;
  double graphRmsMps() const;
  /// Whether the graph bends the way the take does: 1 same direction, 0 unrelated, -1 opposite.
  double cosine() const;
};
FoldBends foldBends(const std::vector<FoldResult>& folds, const FoldSelection& selection = {});

/// The motion quality of the synthesised folds of one transition (or all) and one profile.
struct MotionSummary {
  double achieved2 = 0.0;  ///< summed squared per-motion RMSEs, achieved vs real
  double skatingCm = 0.0, maxSkatingCm = 0.0, beforeIkCm = 0.0, seamRadPs = 0.0,
         interiorRadPs = 0.0, maxPenetrationCm = 0.0, milliseconds = 0.0;
  int motions = 0, achievedMotions = 0;
  /// Motions with a seam (two or more steps): a one-step motion's zero seam jump would flatter
  /// the seams' mean.
  int withSeams = 0;
  int roughSeams = 0;  ///< seam jump above the jump inside the clips
  void add(const MotionScore& score);
};

/// A synthesis that failed on a fold.
struct MotionFailure {
  std::string take, origin, target;
  ProfileKind profile = ProfileKind::Endpoint;
  std::string error;
};

struct MotionSummaries {
  std::map<std::pair<std::string, ProfileKind>, MotionSummary> byTransition;  ///< "o>t"
  std::map<ProfileKind, MotionSummary> all;
  std::vector<MotionFailure> failures;  ///< in fold order
  /// Endpoint motions whose request the synthesis' own validation clamped again.
  int labelClamped = 0;
};
MotionSummaries summariseMotion(const std::vector<FoldResult>& folds);

/// The folds that are not counted, and how the requests and the nearest neighbour fared.
struct FoldFacts {
  /// "o>t" -> held-out takes: no graph without the capture, or no interior step.
  std::map<std::string, std::vector<std::string>> noGraph, noInterior;
  int clampedFolds = 0, clampedCounted = 0;
  int nearestSame = 0, nearestFolds = 0;  ///< the nearest-neighbour window is the compared one
};
FoldFacts foldFacts(const std::vector<FoldResult>& folds);

}  // namespace stepgraph
