#pragma once
// Steps from foot contacts: a step runs from one foot strike (the first frame of a contact) to
// the next strike, normally of the other foot. Hops (the same foot strikes twice) are steps
// too, and strikes closer than minStrikeSeparationS are one strike (of both feet: a two-footed
// landing), so no step is shorter than that. A contact already running at frame 0 is not a
// strike: the take cut into it.
//
// Rest (RestConfig): both feet planted and still, and the root not travelling. A take that
// starts at rest gets a step *from* rest, from the last frame of rest (the onset of motion,
// before the swing foot lifts: the body leans forward first) to the first strike; one that
// ends at rest gets a step *to* rest, from the last strike to the first frame of rest; a rest
// between two strikes (a stop in run > stop > run) splits that step into a step to rest and a
// step from rest. Rest steps are classified stand.
//
// Per step (struct Step): the paper's velocity is the mean horizontal root speed over the step
// (path length of the root in the ground plane / duration). The "root" is the first joint of
// the hierarchy that moves (joint 0, or its child when joint 0 is a static container as
// Bandai's joint_Root). Horizontal = the two axes other than Motion::upAxis().

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Classification.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/MarkerSets.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

/// Rest detection. Rest is read from the feet and from the root's travel, not from a root
/// speed threshold: a standing body sways, and before the first step it already leans forward
/// at up to 1 m/s with both feet planted (CMU 127_03), which is gait initiation, not rest.
struct RestConfig {
  /// Both feet's stillest point slower than this (a quiet stance moves its feet by marker
  /// noise, 0.00-0.05 m/s in the corpus; a heel peeling off before the lift-off, 0.3 m/s).
  double footSpeedMps = 0.25;
  /// The root's horizontal displacement across a centred window of windowS, at most
  /// maxTravelM: 5 cm in 0.25 s (a mean under 0.2 m/s). Sway goes back and forth and stays
  /// inside it; a body still decelerating into a stop, or leaning into a start, leaves it.
  double windowS = 0.25;
  double maxTravelM = 0.05;
  /// The shortest rest. Double support in walking lasts 0.1-0.2 s and the root travels 15 cm
  /// or more meanwhile, so it never qualifies; a person standing still for 0.15 s does (the
  /// takes that end in a stop often end 0.2 s after it: CMU 16_08, 127_05).
  double minS = 0.15;
};

struct StepConfig {
  ContactConfig contact;
  RestConfig rest;
  ClassificationConfig classes;
  FootJointNames feet;  ///< empty names = find by name (Contacts.h)
  /// The markers of a marker take's root and feet (MarkerSets.h); read when the take is loaded,
  /// so only the config's global values apply (not a take's overrides).
  MarkerSetNames markers;
  /// Strikes closer than this are one strike: of the two feet, a two-footed landing (or the
  /// two-footed plant of a quick stop); of one foot, a contact that flickered. The shortest
  /// human step lasts about 0.2 s (sprinting at 4.5-5 steps/s); 0.15 s leaves a margin and is
  /// then the shortest step the detector can produce.
  double minStrikeSeparationS = 0.15;
  /// A step has a flight phase when neither foot is in contact for at least this long: one
  /// frame at 30 fps, two at 60 fps, so a single-frame gap at a strike is not a flight.
  double minFlightS = 0.03;
};

/// A stretch of rest: frames [first, last] inclusive.
struct RestInterval {
  int first = 0;
  int last = 0;
};

/// A stretch of frames with neither foot in contact (at least StepConfig::minFlightS long),
/// inside or outside steps: a jump from standing has its flight before the first strike.
struct FlightPhase {
  int first = 0;  ///< inclusive
  int last = 0;   ///< inclusive
  double durationS = 0.0;
};

struct TakeSteps {
  FootContacts contacts;
  std::vector<Step> steps;
  /// Locomotion steps per second: steps that are not `stand`, divided by their summed
  /// duration (1 / mean step duration). 0 when there are none.
  double cadenceStepsPerS = 0.0;
  std::vector<FlightPhase> flights;  ///< every flight phase of the take, in order
  std::vector<RestInterval> rests;   ///< every rest of the take, in order
  int rootJoint = 0;                 ///< joint whose horizontal motion gives the step velocity
  std::vector<std::string> warnings;
};

/// Throws std::invalid_argument: a value outside the option table's range, or inconsistent.
void validateStepConfig(const StepConfig& config);

/// Contacts, steps, per-step measures and classes of a motion in metres (any up axis;
/// all bundled data is Y-up). Throws FootJointError when the feet cannot be found.
TakeSteps detectSteps(const Motion& motion, const StepConfig& config = {});
/// Same, with positions already computed (computeAllPositions(motion)).
TakeSteps detectSteps(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                      const StepConfig& config);
/// The second half of detectSteps: steps, rests, flights and cadence from contacts already
/// detected on this motion (and possibly edited: ContactEdits.h).
TakeSteps stepsFromContacts(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                            FootContacts contacts, const StepConfig& config);

// Named parameters for config files, per-take overrides and provenance. Keys are
// "contact.on_speed_mps", "classes.run_min_speed_mps", "min_flight_s", "feet.left_ankle",
// "contact.joints", ... (stepConfigKeys() lists them all).

/// Every key with its current value as text (numbers with full precision).
std::vector<std::pair<std::string, std::string>> stepConfigValues(const StepConfig& config);
/// All keys, in a stable order.
std::vector<std::string> stepConfigKeys();
/// Sets one value; throws std::invalid_argument naming the key (unknown key: with the list of
/// known keys; bad value: with what was expected).
void setStepConfigValue(StepConfig& config, std::string_view key, std::string_view value);

}  // namespace stepgraph
