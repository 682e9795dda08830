#pragma once
// The synthesis plan: everything decided before any motion is touched. Validation, the step
// window (nearest neighbour), the velocity profile, and per step its action, foot and clips.
// The evaluation works on plans alone (profiles vs real takes); synthesize() turns a plan into
// motion.

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/SynthesisClipRanking.h"
#include "stepgraph/analytics/SynthesisClipSelection.h"
#include "stepgraph/analytics/SynthesisProfile.h"
#include "stepgraph/analytics/SynthesisRequest.h"
#include "stepgraph/analytics/SynthesisStepCount.h"

namespace stepgraph {

/// Whether a planned step leaves rest, comes to rest, or neither: it then takes clips of the
/// same kind only, so a synthesis from stand starts standing and one to stop ends standing.
enum class RestKind : unsigned char { None, From, To };
const char* restKindName(RestKind kind);  ///< "", "from", "to"
RestKind restKindOf(const StepClip& clip);

struct PlannedStep {
  int step = 0;                    ///< 0-based in the synthesised motion
  int alignedStep = 0;             ///< index in the graph (key step = 0)
  std::string action;              ///< the phase the step belongs to (clip pool)
  RestKind rest = RestKind::None;  ///< a step out of rest, into rest, or neither
  Foot foot = Foot::Left;
  double graphMeanMps = 0.0;  ///< v_mean(s)
  double wantedMps = 0.0;     ///< the profile's velocity
  double linearMps = 0.0;     ///< the ramp's velocity (baseline, for reports)
  ClipChoice clips;           ///< empty (primary -1) when clips were not selected
  StepRanking ranking;        ///< how the clips were chosen (empty when not selected)
};

struct SynthesisPlan {
  SynthesisRequest request;  ///< validated (velocities clamped when --clamp applied)
  const TransitionGraph* graph = nullptr;
  StepWindow window;
  ProfileAnchors anchors;  ///< where the requested velocities apply (rest before / after)
  VelocityProfile profile;
  std::vector<PlannedStep> steps;
  std::vector<std::string> warnings;
};

/// What planning looks clips up by, built once for a table (planIndex) and shared by the plans
/// of one synthesis: usable clips per (action, foot, rest kind), and each clip's neighbours in
/// its take.
struct PlanIndex {
  std::map<std::tuple<std::string, Foot, RestKind>, std::vector<int>> pools;
  ClipNeighbours neighbours;
};
PlanIndex planIndex(const LookupTable& table);

struct PlanOptions {
  /// The table's index (planIndex); absent: built for this plan.
  const PlanIndex* index = nullptr;
  bool selectClips = true;  ///< false: profile only (no clip index needed)
  RankingOptions ranking;
  ClipFilter accept;  ///< hard predicate (skeleton compatibility, leave-one-out); empty = all
  /// A clip's traits (ClipProvider::traits); empty: every clip has the default traits.
  std::function<const ClipTraits&(const StepClip&)> traits;
  /// What retargeting to the output skeleton multiplies a clip's speed by (the leg-length ratio);
  /// empty: 1.
  std::function<double(const StepClip&)> speedFactor;
  std::optional<Foot> firstFoot;  ///< default: the foot of the clip nearest the first velocity
};

/// The action a graph step belongs to: the majority action of the table's clips of this
/// transition at this aligned step (of the measured graph, read backwards, for a derived one);
/// without clips, the origin before the key step and the target from it on.
std::string stepAction(const LookupTable& table, const TransitionGraph& graph, int alignedStep);
/// The rest kind of a graph step: the majority of the same clips (for a derived graph read
/// backwards, a step from rest becomes one to rest and back); None without clips.
RestKind stepRest(const LookupTable& table, const TransitionGraph& graph, int alignedStep);

/// Throws SynthesisError (validation, or NoClips naming the action and foot).
SynthesisPlan planSynthesis(const LookupTable& table, const SynthesisRequest& request,
                            const PlanOptions& options = {});

}  // namespace stepgraph
