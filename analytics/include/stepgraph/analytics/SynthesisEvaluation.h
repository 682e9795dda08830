#pragma once
// Leave-one-out evaluation of the synthesis against real transitions (issue 4): for every real
// take that contributes to a measured transition graph, build the table without it (and its
// mirrored copy), synthesise the same transition with the take's own first and last step
// velocities, and compare the per-step velocity profile with the take's (RMSE, m/s), for each
// profile (endpoint, literal, linear), together with the motion's quality metrics.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Synthesis.h"

namespace stepgraph {

struct ProfileScore {
  ProfileKind kind = ProfileKind::Endpoint;
  bool planned = false;           ///< a profile could be computed (else `error` says why)
  std::vector<double> wantedMps;  ///< per compared step (same order as FoldResult::alignedSteps)
  double rmseMps = 0.0;           ///< profile vs the real take over the compared steps
  double firstErrorMps = 0.0, lastErrorMps = 0.0;  ///< at the first and last compared step
  int syntheticSteps = 0;  ///< steps the synthesis chose (nearest neighbour)
  /// The profile's shape alone: computed on the take's own kept aligned steps that the graph
  /// without it covers, from the take's own, unclamped, first and last velocity there. No
  /// bounds and no nearest-neighbour step count come between the profile and the take, so
  /// this isolates what the mean graph's shape predicts (NAN when fewer than 3 steps are
  /// covered: with one or two, endpoint and linear both meet every step by construction).
  double shapeRmseMps = NAN;
  int shapeSteps = 0;
  // Motion (when synthesised):
  bool synthesised = false;
  double achievedRmseMps = 0.0;       ///< achieved (motion) vs the real take, compared steps
  double velocityErrorRmseMps = 0.0;  ///< achieved vs wanted, all steps
  double skatingMeanCm = 0.0, skatingMaxCm = 0.0;
  double skatingBeforeIkMeanCm = 0.0;
  double seamJumpRadPs = 0.0, interiorJumpRadPs = 0.0;
  double penetrationMaxCm = 0.0;
  double milliseconds = 0.0;  ///< synthesis wall time
  std::string error;
  std::vector<std::string> warnings;
};

struct FoldResult {
  std::string take, participant, origin, target;
  bool graphAvailable = false;    ///< the table without the take still has the pair
  bool derivedGraph = false;      ///< ... but only as a derived (inverted) graph
  int takesInGraph = 0;           ///< recorded takes (with mirrors) left in the graph
  std::vector<int> alignedSteps;  ///< compared aligned steps (in the real take and the synthesis)
  std::vector<double> realMps;    ///< the real take's velocity on those steps
  int realSteps = 0;              ///< kept steps of the real take
  double vFromMps = 0.0, vToMps = 0.0;  ///< the real take's first and last kept step velocity
  bool clamped = false;                 ///< they lay outside the table's bounds without the take
  std::vector<ProfileScore> scores;     ///< one per profile, in EvaluationOptions::profiles order
  std::string note;
};

struct EvaluationOptions {
  AnalysisOptions analysis;
  std::vector<ProfileKind> profiles{ProfileKind::Endpoint, ProfileKind::Literal,
                                    ProfileKind::Linear};
  bool synthesiseMotion = true;
  SynthesisOptions synthesis;
  /// Called after each held-out take (done, total).
  std::function<void(int, int)> progress;
};

struct EvaluationResult {
  std::vector<FoldResult> folds;
  int analysedTakes = 0;
  std::vector<std::string> warnings;
};

/// `clips` must serve every take of `takes` (e.g. io::DatasetClipProvider over the same takes).
EvaluationResult evaluateLeaveOneOut(const std::vector<TakeInput>& takes, ClipProvider& clips,
                                     const EvaluationOptions& options = {});

/// Pooled RMSE over the folds' compared steps (all folds, or those of one transition).
struct PooledScore {
  double rmseMps = 0.0;
  int steps = 0, folds = 0;
  int wins = 0;  ///< folds where this profile's RMSE is the lowest of all profiles
};
/// `shape`: pool ProfileScore::shapeRmseMps (over the folds that have it) instead.
PooledScore poolShapeScores(const std::vector<FoldResult>& folds, size_t profileIndex,
                            const std::string& origin = {}, const std::string& target = {});
PooledScore poolScores(const std::vector<FoldResult>& folds, size_t profileIndex,
                       const std::string& origin = {}, const std::string& target = {});

}  // namespace stepgraph
