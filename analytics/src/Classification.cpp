// Per-step action classification; the rules are documented in Classification.h.

#include "stepgraph/analytics/Classification.h"

#include "stepgraph/analytics/AnalysisOptionTable.h"

#include <stdexcept>
#include <string>

namespace stepgraph {

void validateClassificationConfig(const ClassificationConfig& c) {
  // The ranges are the option table's; what relates two options is checked here.
  StepConfig probe;
  probe.classes = c;
  checkStepConfigRanges(probe, "classes.");
  if (!(c.jogMinSpeedMps >= c.standMaxSpeedMps))
    throw std::invalid_argument("classes.jog_min_speed_mps must be >= classes.stand_max_speed_mps");
  if (!(c.walkMaxSpeedMps >= c.jogMinSpeedMps))
    throw std::invalid_argument("classes.walk_max_speed_mps must be >= classes.jog_min_speed_mps");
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
