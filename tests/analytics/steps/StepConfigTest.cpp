// Named step parameters, validation, and the action class names.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/analytics/Text.h"

namespace stepgraph {
namespace {

TEST(ActionClassNames, RoundTripAndSpellings) {
  for (const ActionClass a :
       {ActionClass::Stand, ActionClass::Walk, ActionClass::Jog, ActionClass::Run,
        ActionClass::Jump, ActionClass::StairsUp, ActionClass::StairsDown}) {
    EXPECT_EQ(actionClassFromName(actionClassName(a)), a) << actionClassName(a);
  }
  EXPECT_STREQ(actionClassName(ActionClass::StairsUp), "stairs_up");
  EXPECT_EQ(actionClassFromName("Stairs-Down"), ActionClass::StairsDown);
  EXPECT_EQ(actionClassFromName("stairs up"), ActionClass::StairsUp);
  EXPECT_EQ(actionClassFromName("RUN"), ActionClass::Run);
  // Manifest labels that are not classes.
  EXPECT_EQ(actionClassFromName("hop"), ActionClass::Unknown);
  EXPECT_EQ(actionClassFromName("stop"), ActionClass::Unknown);
  EXPECT_EQ(actionClassFromName(""), ActionClass::Unknown);
}

TEST(StepConfigParams, EveryKeyRoundTrips) {
  StepConfig config;
  const auto values = stepConfigValues(config);
  ASSERT_EQ(values.size(), stepConfigKeys().size());
  // Setting every key to its own printed value changes nothing.
  StepConfig copy;
  for (const auto& [key, value] : values) setStepConfigValue(copy, key, value);
  EXPECT_EQ(stepConfigValues(copy), values);
  setStepConfigValue(copy, "contact.on_speed_mps", "0.3");
  EXPECT_DOUBLE_EQ(copy.contact.onSpeedMps, 0.3);
  setStepConfigValue(copy, "contact.joints", "toe");
  EXPECT_EQ(copy.contact.joints, ContactJoints::ToeOnly);
  setStepConfigValue(copy, "feet.left_ankle", "LAnkle");
  EXPECT_EQ(copy.feet.leftAnkle, "LAnkle");
  setStepConfigValue(copy, "classes.run_min_speed_mps", "3.25");
  EXPECT_DOUBLE_EQ(copy.classes.runMinSpeedMps, 3.25);
}

TEST(StepConfigParams, BadKeysAndValuesAreNamed) {
  StepConfig config;
  try {
    setStepConfigValue(config, "contact.on_speed", "1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'contact.on_speed'"), std::string::npos) << what;
    EXPECT_NE(what.find("contact.on_speed_mps"), std::string::npos) << what;  // known keys
  }
  try {
    setStepConfigValue(config, "contact.on_speed_mps", "fast");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact.on_speed_mps: expected a number, got 'fast'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(setStepConfigValue(config, "contact.joints", "heel"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(config.contact.onSpeedMps, StepConfig{}.contact.onSpeedMps);
}

TEST(StepConfigParams, InconsistentThresholdsAreRejected) {
  StepConfig config;
  EXPECT_NO_THROW(validateStepConfig(config));
  config.contact.offSpeedMps = config.contact.onSpeedMps - 0.1;
  try {
    validateStepConfig(config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("off_speed_mps"), std::string::npos) << e.what();
  }
  config = StepConfig{};
  config.classes.jumpMinFlightS = 0.0;
  EXPECT_THROW(validateStepConfig(config), std::invalid_argument);
  config = StepConfig{};
  config.minFlightS = -1.0;
  EXPECT_THROW(validateStepConfig(config), std::invalid_argument);
}

// The ranges of values set in code are the option table's (the validate*Config functions hold
// no copy of them): a value outside one is refused naming its key and range, in every section.
TEST(StepConfigParams, RangesComeFromTheOptionTable) {
  auto message = [](const StepConfig& config) -> std::string {
    try {
      validateStepConfig(config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  StepConfig config;
  config.contact.onSpeedMps = 0.0;
  EXPECT_EQ(message(config), "contact.on_speed_mps must be > 0, got 0");
  config = StepConfig{};
  config.contact.floorQuantile = 0.6;
  EXPECT_EQ(message(config), "contact.floor_quantile must be in [0, 0.5], got 0.6");
  config = StepConfig{};
  config.contact.heelBackFraction = std::nan("");
  EXPECT_NE(message(config).find("contact.heel_back_fraction must be in [0, 2]"), std::string::npos)
      << message(config);
  config = StepConfig{};
  config.classes.stairMinRootRiseM = -0.01;
  EXPECT_EQ(message(config), "classes.stair_min_root_rise_m must be >= 0, got -0.01");
  config = StepConfig{};
  config.rest.windowS = 0.0;
  EXPECT_EQ(message(config), "rest.window_s must be > 0, got 0");
  config = StepConfig{};
  config.minStrikeSeparationS = -1.0;
  EXPECT_EQ(message(config), "steps.min_strike_separation_s must be >= 0, got -1");
  // An infinity is no threshold either (the config reader refuses it too).
  config = StepConfig{};
  config.contact.minGapS = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(config).find("contact.min_gap_s"), std::string::npos) << message(config);
  // What relates two options stays a check of its own.
  config = StepConfig{};
  config.classes.walkMaxSpeedMps = config.classes.jogMinSpeedMps - 0.1;
  EXPECT_EQ(message(config), "classes.walk_max_speed_mps must be >= classes.jog_min_speed_mps");
  // Every range the table states for a step-detector number is the one the check applies: the
  // value the table's own parser refuses just outside the bound is refused here too.
  for (const OptionSpec& spec : analysisOptionSpecs()) {
    if (spec.stepKey.empty() || spec.type != OptionType::Number || !(spec.min > -1e299)) continue;
    const double outside = spec.minOpen ? spec.min : spec.min - 0.5;
    StepConfig probe;
    EXPECT_THROW(setStepConfigValue(probe, spec.stepKey, shortestText(outside)),
                 std::invalid_argument)
        << spec.key;
  }
}

TEST(AnalysisOptionsCheck, RangesAndOrderOfTheAnalysisOptions) {
  AnalysisOptions options;
  EXPECT_NO_THROW(validateAnalysisOptions(options));
  options.bounds.upperPercentile = 101.0;
  EXPECT_THROW(validateAnalysisOptions(options), std::invalid_argument);
  options = AnalysisOptions{};
  options.bounds.lowerPercentile = 80.0;
  options.bounds.upperPercentile = 20.0;
  try {
    validateAnalysisOptions(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "analysis.bounds_upper_percentile must be >= analysis.bounds_lower_percentile");
  }
  options = AnalysisOptions{};
  options.phases.majorCost = -1.0;
  EXPECT_THROW(validateAnalysisOptions(options), std::invalid_argument);
  options = AnalysisOptions{};
  options.threads = 5000;
  try {
    validateAnalysisOptions(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "analysis.threads must be in [0, 1024], got 5000");
  }
}

TEST(Classification, RulesInOrder) {
  Step s;
  s.speedMps = 1.3;
  s.doubleSupportRatio = 0.2;
  s.endFoot = Foot::Right;
  EXPECT_EQ(classifyStep(s), ActionClass::Walk);
  s.speedMps = 0.2;
  EXPECT_EQ(classifyStep(s), ActionClass::Stand);
  s.speedMps = 2.7;  // no flight seen, but too fast to walk
  EXPECT_EQ(classifyStep(s), ActionClass::Jog);
  s.flight = true;
  s.flightS = 0.1;
  s.doubleSupportRatio = 0.0;
  s.speedMps = 3.5;
  EXPECT_EQ(classifyStep(s), ActionClass::Run);
  s.speedMps = 2.2;
  EXPECT_EQ(classifyStep(s), ActionClass::Jog);
  s.flightS = 0.35;  // too long a flight for running
  EXPECT_EQ(classifyStep(s), ActionClass::Jump);
  s.flightS = 0.1;
  s.rootApexRiseM = 0.2;
  EXPECT_EQ(classifyStep(s), ActionClass::Jump);
  s.rootApexRiseM = 0.05;
  s.endFoot = s.foot;  // a hop
  EXPECT_EQ(classifyStep(s), ActionClass::Jump);
  s.endFoot = Foot::Right;
  s.supportRiseM = 0.17;
  s.stairRootRiseM = 0.15;
  EXPECT_EQ(classifyStep(s), ActionClass::StairsUp);
  s.stairRootRiseM = 0.0;  // the support rose but the body did not follow: not a stair
  EXPECT_EQ(classifyStep(s), ActionClass::Jog);
  s.supportRiseM = -0.17;
  s.stairRootRiseM = -0.2;
  EXPECT_EQ(classifyStep(s), ActionClass::StairsDown);
}

}  // namespace
}  // namespace stepgraph
