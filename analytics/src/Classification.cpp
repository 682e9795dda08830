// Per-step action classification; the rules are documented in Classification.h.

#include "stepgraph/analytics/Classification.h"

#include <stdexcept>
#include <string>

namespace stepgraph {

void validateClassificationConfig(const ClassificationConfig& c) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("classification config: ") + what);
  };
  require(c.standMaxSpeedMps >= 0.0, "stand_max_speed_mps must be >= 0");
  require(c.jogMinSpeedMps >= c.standMaxSpeedMps,
          "jog_min_speed_mps must be >= stand_max_speed_mps");
  require(c.walkMaxSpeedMps >= c.jogMinSpeedMps, "walk_max_speed_mps must be >= jog_min_speed_mps");
  require(c.runMinSpeedMps > 0.0, "run_min_speed_mps must be > 0");
  require(c.jumpMinFlightS > 0.0, "jump_min_flight_s must be > 0");
  require(c.jumpMinApexRiseM > 0.0, "jump_min_apex_rise_m must be > 0");
  require(c.stairMinRiseM > 0.0, "stair_min_rise_m must be > 0");
  require(c.stairMinRootRiseM >= 0.0, "stair_min_root_rise_m must be >= 0");
}

ActionClass classifyStep(const Step& step, const ClassificationConfig& c) {
  if (step.supportRiseM >= c.stairMinRiseM && step.stairRootRiseM >= c.stairMinRootRiseM) {
    return ActionClass::StairsUp;
  }
  if (step.supportRiseM <= -c.stairMinRiseM && step.stairRootRiseM <= -c.stairMinRootRiseM) {
    return ActionClass::StairsDown;
  }
  if (step.flight) {
    const bool hop = step.endFoot == step.foot;
    // Two-footed from landing to landing (bunny hops); the step out of a two-footed landing
    // into an ordinary strike is the first stride of the run-out, not a jump.
    const bool twoFooted = step.bilateralStrike && step.bilateralEnd;
    if (step.flightS >= c.jumpMinFlightS || step.rootApexRiseM >= c.jumpMinApexRiseM || hop ||
        twoFooted) {
      return ActionClass::Jump;
    }
  }
  if (!step.flight && step.speedMps < c.standMaxSpeedMps) return ActionClass::Stand;
  const bool noDoubleSupport = step.doubleSupportRatio <= 0.0;
  if (step.flight || (noDoubleSupport && step.speedMps >= c.jogMinSpeedMps) ||
      step.speedMps >= c.walkMaxSpeedMps) {
    return step.speedMps >= c.runMinSpeedMps ? ActionClass::Run : ActionClass::Jog;
  }
  return ActionClass::Walk;
}

void classifySteps(std::vector<Step>& steps, const ClassificationConfig& config) {
  validateClassificationConfig(config);
  for (Step& s : steps) s.actionClass = classifyStep(s, config);
}

}  // namespace stepgraph
