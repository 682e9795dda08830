// The option table (resources/options/options.json, generated into C++ at build time): its
// defaults are the structs' defaults, its ranges are what the setters and validators enforce,
// and the numbers it shows people are readable.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>

#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/OptionTable.h"
#include "stepgraph/analytics/SynthesisOptionTable.h"

namespace stepgraph {
namespace {

// Numbers compare by value (the table spells 1/30 in 17 digits, the struct holds the double).
void expectSameValue(const OptionSpec& spec, const std::string& actual) {
  if (spec.type == OptionType::Number || spec.type == OptionType::Integer) {
    EXPECT_EQ(std::strtod(actual.c_str(), nullptr), std::strtod(spec.defaultText.c_str(), nullptr))
        << spec.key << ": the struct's default " << actual << ", the table's " << spec.defaultText;
  } else {
    EXPECT_EQ(actual, spec.defaultText) << spec.key;
  }
}

TEST(OptionTable, EveryAnalysisDefaultIsTheStructsDefault) {
  const AnalysisOptions defaults;
  const std::vector<OptionSpec> rows = optionGroup("analysis");
  ASSERT_EQ(rows.size(), analysisOptionSpecs().size());
  for (const OptionSpec& spec : rows) {
    ASSERT_TRUE(spec.hasDefault) << spec.key;
    expectSameValue(spec, analysisOptionValue(defaults, spec));
  }
}

TEST(OptionTable, EverySynthesisDefaultIsTheStructsDefault) {
  const SynthesisSettings defaults;
  const std::vector<OptionSpec> rows = optionGroup("synthesis");
  ASSERT_GE(rows.size(), 8u);
  for (const OptionSpec& spec : rows) {
    ASSERT_TRUE(spec.hasDefault) << spec.key;
    expectSameValue(spec, synthesisOptionValue(defaults, spec.key));
  }
  // The ranking's own copy of the scale bounds follows the options' (SynthesisOptions).
  EXPECT_EQ(defaults.options.ranking.timeScaleMin, defaults.options.timeScaleMin);
  EXPECT_EQ(defaults.options.ranking.strideScaleMax, defaults.options.strideScaleMax);
}

TEST(OptionTable, KeysAndFlagsAreUniqueAndEveryGroupIsKnown) {
  std::set<std::string> keys;
  std::set<std::string> flags;
  for (const OptionSpec& spec : optionTable()) {
    EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
    EXPECT_TRUE(spec.group == "analysis" || spec.group == "synthesis" || spec.group == "view" ||
                spec.group == "limits")
        << spec.key << ": " << spec.group;
    if (!spec.flag.empty()) {
      EXPECT_TRUE(flags.insert(spec.flag).second) << spec.flag;
    }
    EXPECT_FALSE(spec.doc.empty()) << spec.key;
  }
  EXPECT_EQ(findOption("no.such_option"), nullptr);
  EXPECT_THROW(option("no.such_option"), std::logic_error);
}

TEST(OptionTable, SynthesisSettersEnforceTheTablesRanges) {
  SynthesisSettings s;
  setSynthesisOption(s, "synthesis.seam_halflife_s", "0.25");
  EXPECT_EQ(s.options.stitch.halflifeS, 0.25);
  setSynthesisOption(s, "synthesis.profile", "linear");
  EXPECT_EQ(s.request.profile, ProfileKind::Linear);
  setSynthesisOption(s, "synthesis.lock_feet", "false");
  EXPECT_FALSE(s.options.lockFeet);
  EXPECT_THROW(setSynthesisOption(s, "synthesis.seam_halflife_s", "2"), std::invalid_argument);
  EXPECT_THROW(setSynthesisOption(s, "synthesis.seam_halflife_s", "nan"), std::invalid_argument);
  EXPECT_THROW(setSynthesisOption(s, "synthesis.time_scale_min", "1.2"), std::invalid_argument);
  EXPECT_THROW(setSynthesisOption(s, "synthesis.profile", "cubic"), std::invalid_argument);
  EXPECT_THROW(setSynthesisOption(s, "analysis.mirror", "true"), std::invalid_argument);
  try {
    setSynthesisOption(s, "synthesis.stride_scale_max", "5");
    FAIL() << "5 is beyond the stride scale's range";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "synthesis.stride_scale_max: expected a number in [1, 4], got '5'");
  }
}

TEST(OptionTable, ValidatorsCheckTheTablesRangesOnValuesSetInCode) {
  SynthesisOptions o;
  EXPECT_NO_THROW(validateSynthesisOptions(o));
  o.timeScaleMax = 0.95;  // below 1: the upper bound must not slow a step down
  try {
    validateSynthesisOptions(o);
    FAIL() << "time_scale_max 0.95 is out of range";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "synthesis.time_scale_max must be in [1, 4], got 0.95");
  }
  o = SynthesisOptions{};
  o.ranking.maxTurnDeg = 200.0;
  EXPECT_THROW(validateSynthesisOptions(o), std::invalid_argument);
  o = SynthesisOptions{};
  o.stitch.halflifeS = 0.0;
  EXPECT_THROW(validateSynthesisOptions(o), std::invalid_argument);
}

TEST(OptionTable, NumbersForPeopleAreShortAndRangesReadable) {
  EXPECT_EQ(readableNumber(1.0 / 30.0), "0.0333333");
  EXPECT_EQ(readableNumber(0.6), "0.6");
  EXPECT_EQ(readableNumber(1e300), "1e+300");
  EXPECT_EQ(readableNumber(-1e12), "-1e+12");
  EXPECT_EQ(option("analysis.target_frame_time_s").rangeText(), "in [0.001, 1)");
  EXPECT_EQ(option("contact.on_speed_mps").rangeText(), "> 0");
  EXPECT_EQ(option("view.mirrors").rangeText(), "one of: merge, show, hide");
  for (const OptionSpec& spec : optionTable()) {
    EXPECT_LE(spec.rangeText().size(), 80u) << spec.key << ": " << spec.rangeText();
  }
}

TEST(OptionTable, ReferenceHasEveryGroup) {
  const std::string md = optionsReferenceMarkdown();
  for (const OptionSpec& spec : optionTable()) {
    EXPECT_NE(md.find("| `" + spec.key + "` |"), std::string::npos) << spec.key;
  }
  EXPECT_NE(md.find("`--seam-halflife`"), std::string::npos);
  EXPECT_NE(md.find("`--time-scale LO:HI`"), std::string::npos);
}

}  // namespace
}  // namespace stepgraph
