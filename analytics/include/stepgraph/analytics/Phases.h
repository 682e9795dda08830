#pragma once
// Phase segmentation: a labelled take (e.g. stand>walk>run, run>stop>run) is cut into its
// phases at the step boundaries that agree best with the per-step classes.
//
// Rules:
//  - Phases keep their order and are contiguous: phase p covers steps [firstStep, lastStep]
//    (inclusive; empty when firstStep > lastStep), every step lies in exactly one phase.
//  - Each label has an expected class: stand -> stand, stop -> stand (a stop is the
//    decelerating, then standing, end of a motion), hop -> jump, other labels by name
//    (walk, jog, run, jump, stairs_up, stairs_down). A label that is none of these has no
//    expected class: every step agrees with it equally (and a warning says so).
//  - A step costs labelClassCost(label, class) in a phase: 0 when its class is the expected
//    one, less for near misses (jog in a run phase, walk in a stop phase) than for far ones
//    (run in a stand phase). A small tie-break term (at most speedTieBreak) pulls each step
//    towards the phase whose typical speed is nearest its own, so an ambiguous boundary lands
//    where the speed crosses between the phases.
//  - Dynamic programming finds the segmentation of minimum total cost; among segmentations
//    of equal cost, each later phase starts as early as it can (deterministic).
//  - A phase is either empty or holds at least one step of its own action (labelMember): a
//    phase the take does not contain stays empty instead of swallowing its neighbours' steps
//    (a run > stop > run take that ends before running again has no second run phase; a stand
//    > walk take that never stood still has no stand phase).
//  - Rest steps (Step::fromRest, toRest) at the take's ends belong to no phase unless the first
//    (last) label is a rest label (stand, stop): a stair climb that starts from standing
//    starts its stairs_up phase at its first climbing strike.
//  - Disagreements: each step whose class is not its phase's expected class, with the cost.
//    "major" when the cost is at least majorCost (a far miss such as run in a walk phase).

#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

struct PhaseSpan {
  std::string action;  ///< the label as given ("walk", "stop", "hop", ...)
  int firstStep = 0;
  int lastStep = -1;  ///< inclusive; firstStep > lastStep for an empty phase
  bool empty() const { return firstStep > lastStep; }
  int stepCount() const { return empty() ? 0 : lastStep - firstStep + 1; }
};

/// A step whose class differs from the expected class of its phase's label.
struct PhaseDisagreement {
  int step = 0;                                 ///< index into the steps
  int phase = 0;                                ///< index into the phases
  std::string label;                            ///< the phase's label
  ActionClass expected = ActionClass::Unknown;  ///< the label's class
  ActionClass observed = ActionClass::Unknown;  ///< the step's class
  double cost = 0.0;                            ///< labelClassCost(label, observed)
  bool major = false;                           ///< cost >= PhaseConfig::majorCost
  std::string message;                          ///< one line for reports
};

struct PhaseConfig {
  /// Largest tie-break cost per step (kept below the smallest class cost, 0.2).
  double speedTieBreak = 0.1;
  /// Speed difference (m/s) at which the tie-break term saturates.
  double speedTieBreakScaleMps = 3.0;
  /// Disagreements costing at least this are major.
  double majorCost = 0.5;
};

struct PhaseSegmentation {
  std::vector<PhaseSpan> phases;  ///< one per label, in order
  std::vector<PhaseDisagreement> disagreements;
  double cost = 0.0;  ///< total class cost (without the tie-break term)
  std::vector<std::string> warnings;
};

/// The class a phase label expects (stop -> Stand, hop -> Jump); Unknown for other labels.
ActionClass labelExpectedClass(const std::string& label);
/// Cost of a step of class `observed` in a phase labelled `label` (0 = agrees, 1 = far off).
double labelClassCost(const std::string& label, ActionClass observed);
/// Whether a step of class `observed` is a step of the label's action: its expected class, or
/// jog for run and run for jog; every class for a label without an expected class.
bool labelMember(const std::string& label, ActionClass observed);
/// Splits "stand>walk>run" into its labels (trimmed; empty parts dropped).
std::vector<std::string> splitPhaseLabels(std::string_view actions);

PhaseSegmentation segmentPhasesDetailed(const std::vector<Step>& steps,
                                        const std::vector<std::string>& labels,
                                        const PhaseConfig& config = {});
/// The phases alone (CONTRACTS.md).
std::vector<PhaseSpan> segmentPhases(const std::vector<Step>& steps,
                                     const std::vector<std::string>& labels);

}  // namespace stepgraph
