#pragma once
// Which real step clips make a synthesised step: every candidate of the step's pool is ranked by
// how well it is what the step is, then the best single clip or enclosing pair is chosen.
//
// Hard rules (a straight request): a clip must be of the step's foot, of its rest kind (a step
// to rest is a real step to rest, a step from rest a real start), travel within
// maxTravelVsFacingDeg of where its pelvis faces (never backward or sideways) and turn by at most
// maxTurnDeg. Where no candidate passes them, the least bad ones are used and the ranking says
// so.
//
// Costs, in m/s of speed mismatch they are worth (lower is better):
//   speed       |v_clip - v_wanted| (a pair meets v_wanted by its weight, so it pays the spread
//               between its clips instead);
//   action      0 for the step's own action, relatedActionCost for a related one (jog for a run
//               step and back: the analysis counts them as one gait);
//   phase       |the clip's change of speed over its take's neighbouring steps - the profile's
//               change at this step| x phaseWeight: an accelerating step for an acceleration, a
//               steady one for a steady stretch; a bonus for the step of the same transition at
//               the same aligned step (what the captures did there);
//   gait        notGaitStepCost for a hop or a two-footed landing (the feet would not alternate);
//   flight      flightCost for a flight whose root falls outside flightGravity[Min,Max]Mps2;
//   continuity  a bonus for the clip that follows the previous step's clip in its own take
//               (the seam is then the take's own frame), and seamContactCost when the contacts
//               at the seam disagree (a flight ends the previous step, double support starts this);
//   reach       a single clip the bounded time and stride scales cannot bring to v_wanted pays
//               the gap again, plus unreachableCost.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisClipSelection.h"

namespace stepgraph {

struct RankingOptions {
  double maxTravelVsFacingDeg = 25.0;
  double maxTurnDeg = 10.0;
  double relatedActionCost = 0.3;
  double phaseWeight = 0.5;
  double sameTransitionBonus = 0.15;
  double continuityBonus = 0.25;
  double notGaitStepCost = 1.0;
  double flightGravityMinMps2 = 8.0, flightGravityMaxMps2 = 12.0;
  double flightCost = 1.5;
  double spreadWeight = 0.25;       ///< per m/s between a pair's clips
  double flightMismatchCost = 0.5;  ///< a pair of which one clip flies and the other not
  /// The contacts at the seam disagree: the previous step's clip ends with its stance foot up
  /// (a flight) and this one starts with it down (double support), or the other way round.
  double seamContactCost = 0.6;
  /// Per leg length of difference between where the previous clip's feet are at its end and
  /// this clip's at its start (relative to the pelvis): the pose the seam must repair.
  double seamPoseWeight = 3.0;
  double unreachableCost = 1.0;
  /// How far a single clip's speed can be moved: the bounded contact time scale (on its contact
  /// share only) and stride scale (SynthesisOptions); beyond, the clip cannot reach the wanted
  /// speed.
  double timeScaleMin = 0.9, timeScaleMax = 1.1, strideScaleMin = 0.85, strideScaleMax = 1.15;
  int listed = 6;  ///< candidates kept in the ranking for the report
};

/// What the ranking needs to know about the step it fills.
struct RankingStep {
  std::string action;
  Foot foot = Foot::Left;
  double wantedMps = 0.0;
  double wantedChangeMps = 0.0;                    ///< the profile's change of speed per step here
  std::string transitionOrigin, transitionTarget;  ///< the measured transition behind the graph
  int measuredAlignedStep = 0;                     ///< this step in that transition
  std::vector<int> previousClips;                  ///< the clips the previous step was blended from
  /// Whether the previous step's main clip ends with its stance foot down (the foot that this
  /// step's clip has as its trailing foot); absent for the first step.
  std::optional<bool> previousStanceDownAtEnd;
  /// The previous step's main clip's feet at its end (ClipTraits::feet[1]); absent for the first.
  std::optional<std::array<std::array<double, 2>, 2>> previousFeetAtEnd;
};

struct RankedClip {
  int clip = -1;  ///< index into LookupTable::clips
  TakeRef take;   ///< the clip, for the report
  int startFrame = 0, endFrame = 0;
  std::string action;
  double speedMps = 0.0;
  double costMps = 0.0;
  double speedCost = 0.0, actionCost = 0.0, phaseCost = 0.0, gaitCost = 0.0, flightCost = 0.0,
         seamCost = 0.0, bonus = 0.0;  ///< the parts of costMps (bonus is subtracted)
  std::string rule;  ///< the hard rule it breaks ("turns 24 deg"), empty when it passes them
};

struct StepRanking {
  std::vector<RankedClip> best;  ///< the best candidates (RankingOptions::listed), best first
  int candidates = 0;            ///< clips in the pool that passed the filter
  int brokeRules = 0;            ///< of those, how many broke a hard rule
  bool rulesRelaxed = false;     ///< no candidate passed the hard rules
  std::string chosen;            ///< "blend of 2 (w 0.62)", "single clip"
  double choiceCostMps = 0.0;
  /// The speed the choice can reach (a pair: the wanted speed; a single clip: its speed moved by
  /// the bounded scales), and whether that is the wanted speed.
  double reachMps = 0.0;
  bool reaches = true;
};

struct RankedChoice {
  ClipChoice choice;
  StepRanking ranking;
};

/// Per clip: the clip before and after it in its own take copy (-1 when none), for the phase
/// cost and the continuity bonus.
struct ClipNeighbours {
  std::vector<int> previous, next;
};
ClipNeighbours clipNeighbours(const std::vector<StepClip>& clips);

/// The traits of clip `index` (stored, or measured on its take); throws what the provider throws.
using TraitsOf = std::function<const ClipTraits&(int index)>;

/// Ranks `pool` (indices into `clips`) for `step` and chooses. nullopt when no clip of the pool
/// passes `accept`. `speedFactor` (optional): what retargeting to the output skeleton multiplies
/// a clip's speed by.
std::optional<RankedChoice> rankClips(const std::vector<StepClip>& clips,
                                      const ClipNeighbours& neighbours,
                                      const std::vector<int>& pool, const RankingStep& step,
                                      const TraitsOf& traits, const ClipFilter& accept,
                                      const RankingOptions& options = {},
                                      const std::function<double(int)>& speedFactor = {});

/// Whether two actions are one gait for clip choice (run and jog).
bool relatedActions(const std::string& a, const std::string& b);

}  // namespace stepgraph
