#pragma once
// The gait of an analysis: per take its summary and plausibility flags, and per participant
// their takes of one action pooled, as gait.csv and the report's "Gait" section show them.
// Mirrored copies are left out (they repeat their take with the sides swapped), and so are the
// takes the annotations exclude and those that could not be analysed.

#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/GaitNorms.h"
#include "stepgraph/analytics/GaitSummary.h"

namespace stepgraph {

struct GaitTakeReport {
  const TakeAnalysis* take = nullptr;  ///< into the AnalysisResult
  std::string participant;
  /// The take's labels joined by '>' ("walk", "stand>walk").
  std::string action;
  /// A take of one action with gait norms (walk, run, jog): checked, and pooled per
  /// participant.
  bool steady = false;
  GaitSummary summary;
  std::vector<GaitFlag> flags;
  /// A flag its speed does not explain: a take to check (the others are plausible as slow or
  /// brisk walks).
  bool needsCheck() const {
    for (const GaitFlag& f : flags) {
      if (!f.explainedBySpeed) return true;
    }
    return false;
  }
};

/// One participant's steady takes of one action, pooled.
struct GaitParticipantReport {
  std::string participant;
  std::string action;
  std::vector<std::string> takes;  ///< take ids, in analysis order
  int flaggedTakes = 0;            ///< takes with a flag
  int takesToCheck = 0;            ///< takes with a flag their speed does not explain
  GaitSummary summary;
};

struct GaitOverview {
  std::vector<GaitTakeReport> takes;                ///< in analysis order
  std::vector<GaitParticipantReport> participants;  ///< by participant, then action
};

/// The overview of `result` (its takes must outlive it).
GaitOverview gaitOverview(const AnalysisResult& result);

}  // namespace stepgraph
