#pragma once
// Steps from foot contacts: a step runs from one foot strike (the first frame of a contact) to
// the next strike, normally of the other foot. Hops (the same foot strikes twice) are steps
// too, and strikes of both feet within minStrikeSeparationS are one two-footed strike (a jump
// landing). A contact already running at frame 0 is not a strike: the take cut into it.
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
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

struct StepConfig {
  ContactConfig contact;
  ClassificationConfig classes;
  FootJointNames feet;  ///< empty names = find by name (Contacts.h)
  /// Strikes of the two feet closer than this are one two-footed strike. Even a sprint's
  /// steps last over 0.2 s, while the feet of a two-footed landing touch down within ~0.05 s.
  double minStrikeSeparationS = 0.1;
  /// A step has a flight phase when neither foot is in contact for at least this long: one
  /// frame at 30 fps, two at 60 fps, so a single-frame gap at a strike is not a flight.
  double minFlightS = 0.03;
  /// A take that starts standing gets a first step from rest: from the frame the first
  /// swinging foot lifts off to its strike. Standing means both feet planted and the root
  /// (horizontally) under 0.25 m/s on average for at least this long before the lift-off; 0
  /// turns it off.
  /// Without it a stand > walk take's first measured step is already a walking one (strike to
  /// strike), and its graph never starts from rest.
  double minStandBeforeFirstStepS = 0.5;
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
  int rootJoint = 0;                 ///< joint whose horizontal motion gives the step velocity
  std::vector<std::string> warnings;
};

/// Throws std::invalid_argument naming the first inconsistent value.
void validateStepConfig(const StepConfig& config);

/// Contacts, steps, per-step measures and classes of a motion in metres (any up axis;
/// all bundled data is Y-up). Throws FootJointError when the feet cannot be found.
TakeSteps detectSteps(const Motion& motion, const StepConfig& config = {});
/// Same, with positions already computed (computeAllPositions(motion)).
TakeSteps detectSteps(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                      const StepConfig& config);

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
