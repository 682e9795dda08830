// The analysis config file: sections, overrides, Table I cells, errors naming the key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestData.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/SynthesisEvaluation.h"
#include "stepgraph/io/AnalysisConfig.h"

namespace stepgraph::io {
namespace {

TEST(AnalysisConfig, OverridesWhatItNamesAndKeepsTheRest) {
  const AnalysisOptions defaults;
  const AnalysisOptions o = analysisConfigFromJson(R"({
    "schema": "stepgraph.config/1",
    // comments are allowed
    "contact": {"on_height_m": 0.07, "off_height_m": 0.12, "joints": "ankle_and_toe"},
    "classes": {"run_min_speed_mps": 3.2},
    "steps": {"min_flight_s": 0.04},
    "feet": {"left_ankle": "Foot_L"},
    "analysis": {"mirror": false, "inverse_mode": "reverse_rekey", "bounds_lower_percentile": 10,
                 "target_frame_time_s": 0.008333333333333333, "threads": 1},
    "table_i": {"walk>run": "min*", "jump>run": {"extreme": "max", "derived": false},
                "run>hop": "min"},
    "takes": {"cmu_asfamc/14/14_21.amc": {"contact.on_height_m": 0.08}}
  })",
                                                   "c.json");
  EXPECT_DOUBLE_EQ(o.steps.contact.onHeightM, 0.07);
  EXPECT_DOUBLE_EQ(o.steps.contact.offHeightM, 0.12);
  EXPECT_EQ(o.steps.contact.joints, ContactJoints::AnkleAndToe);
  EXPECT_DOUBLE_EQ(o.steps.contact.onSpeedMps, defaults.steps.contact.onSpeedMps);
  EXPECT_DOUBLE_EQ(o.steps.classes.runMinSpeedMps, 3.2);
  EXPECT_DOUBLE_EQ(o.steps.minFlightS, 0.04);
  EXPECT_EQ(o.steps.feet.leftAnkle, "Foot_L");
  EXPECT_EQ(o.steps.feet.rightAnkle, "");
  EXPECT_FALSE(o.mirror);
  EXPECT_TRUE(o.resample);
  EXPECT_EQ(o.inverseMode, InverseMode::ReverseAndRekey);
  EXPECT_DOUBLE_EQ(o.bounds.lowerPercentile, 10.0);
  EXPECT_DOUBLE_EQ(o.bounds.upperPercentile, 95.0);
  EXPECT_DOUBLE_EQ(o.targetFrameTimeS, 1.0 / 120.0);
  EXPECT_EQ(o.threads, 1);
  EXPECT_EQ(o.tableI.lookup("walk", "run")->extreme, KeyExtreme::Min);
  EXPECT_TRUE(o.tableI.lookup("walk", "run")->derived);
  EXPECT_EQ(o.tableI.lookup("jump", "run")->extreme, KeyExtreme::Max);
  EXPECT_FALSE(o.tableI.lookup("jump", "run")->derived);
  EXPECT_TRUE(o.tableI.lookup("run", "hop"));
  EXPECT_EQ(o.tableI.lookup("run", "stop")->extreme, KeyExtreme::Min);  // untouched default
  ASSERT_EQ(o.takeOverrides.at("cmu_asfamc/14/14_21.amc").size(), 1u);
  EXPECT_EQ(o.takeOverrides.at("cmu_asfamc/14/14_21.amc")[0].first, "contact.on_height_m");
}

TEST(AnalysisConfig, SpellingOutTheDefaultsKeepsEachCommandsEdgeKeyRule) {
  // default.json once said edge_keys "keep", so `evaluate --config default.json` silently
  // stopped checking edge keys; "auto" leaves each command its own default.
  const auto path = test::sourceDir() / "resources" / "config" / "default.json";
  const AnalysisOptions spelled = readAnalysisConfig(path);
  EXPECT_EQ(spelled.edgeKeys, EdgeKeyRule::ByCommand);
  EvaluationOptions evaluation;
  evaluation.analysis = spelled;
  EXPECT_EQ(resolvedForEvaluation(evaluation).analysis.edgeKeys, EdgeKeyRule::Check);
  const AnalysisOptions kept = analysisConfigFromJson(
      R"({"schema": "stepgraph.config/1", "analysis": {"edge_keys": "keep"}})", "edge.json");
  evaluation.analysis = kept;
  EXPECT_EQ(resolvedForEvaluation(evaluation).analysis.edgeKeys, EdgeKeyRule::Keep);
  const AnalysisOptions checked = analysisConfigFromJson(
      R"({"schema": "stepgraph.config/1", "analysis": {"edge_keys": "check"}})", "edge.json");
  EXPECT_EQ(checked.edgeKeys, EdgeKeyRule::Check);
  EXPECT_THROW(
      analysisConfigFromJson(
          R"({"schema": "stepgraph.config/1", "analysis": {"edge_keys": "always"}})", "edge.json"),
      ParseError);
}

TEST(AnalysisConfig, RoundTripsThroughItsOwnOutput) {
  AnalysisOptions o;
  o.mirror = false;
  o.steps.contact.onHeightM = 0.071;
  o.tableI.set({"walk", "run", KeyExtreme::Min, true});
  o.takeOverrides["a.bvh"] = {{"contact.on_height_m", "0.08"}};
  const AnalysisOptions back = analysisConfigFromJson(analysisConfigToJson(o), "rt.json");
  EXPECT_EQ(optionsToParameters(back), optionsToParameters(o));
}

void expectError(const std::string& text, const std::string& needle, int line = 0) {
  try {
    analysisConfigFromJson(text, "cfg.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "cfg.json");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(AnalysisConfig, ErrorsNameTheKeyAndWhatWasExpected) {
  expectError(R"({"contact": {"on_sped_mps": 0.5}})", "contact.on_sped_mps");
  expectError(R"({"contact": {"on_speed_mps": "fast"}})", "contact.on_speed_mps");
  expectError(R"({"contact": {"on_height_m": 0.2, "off_height_m": 0.1}})",
              "inconsistent thresholds");
  expectError(R"({"contacts": {}})", "contacts: unknown section");
  expectError(R"({"analysis": {"mirror": "yes"}})", "analysis.mirror: expected true or false");
  expectError(R"({"analysis": {"inverse_mode": "flip"}})", "analysis.inverse_mode");
  expectError(R"({"analysis": {"bounds_upper_percentile": 120}})", "expected a number in [0, 100]");
  expectError(R"({"table_i": {"walk-run": "max"}})",
              "table_i.walk-run: expected a key \"origin>target\"");
  expectError(R"({"table_i": {"walk>run": "biggest"}})", "expected \"max\" or \"min\"");
  expectError(R"({"takes": {"a.bvh": {"contact.nope": 1}}})", "takes.a.bvh.contact.nope");
  expectError(R"({"schema": "stepgraph.config/9"})", "schema: expected \"stepgraph.config/1\"");
  expectError("{\n  \"contact\": {\n    \"on_speed_mps\": 0.5,,\n  }\n}", "not valid JSON", 3);
  expectError("[]", "expected a JSON object");
  // A number no double holds: nlohmann's out_of_range, a ParseError here too (never a crash).
  expectError("{\n  \"contact\": {\"on_speed_mps\": 1e99999}\n}",
              "expected numbers within +-1.8e308", 2);
}

TEST(AnalysisConfig, BundledDefaultFileParses) {
  const auto path = test::sourceDir() / "resources" / "config" / "default.json";
  const AnalysisOptions o = readAnalysisConfig(path);
  EXPECT_EQ(o.tableI.size(), 56u);
}

TEST(AnalysisConfig, BundledDefaultFileIsTheBuiltInDefaults) {
  // resources/config/default.json documents the defaults; drifting from the code would make
  // "start from the bundled file" silently change the analysis.
  const auto path = test::sourceDir() / "resources" / "config" / "default.json";
  const AnalysisOptions defaults;
  EXPECT_EQ(optionsToParameters(readAnalysisConfig(path)), optionsToParameters(defaults));
}

// A value for every option that differs from its default, so a round trip that drops or
// mangles any one option changes the parameters.
AnalysisOptions everyOptionChanged() {
  AnalysisOptions o;
  for (const OptionSpec& spec : analysisOptionSpecs()) {
    const std::string before = analysisOptionValue(o, spec);
    std::string value;
    switch (spec.type) {
      case OptionType::Boolean:
        value = before == "true" ? "false" : "true";
        break;
      case OptionType::Choice:
        value = spec.choices.back() == before ? spec.choices.front() : spec.choices.back();
        break;
      case OptionType::Text:
        value = "Joint_" + spec.key;
        break;
      case OptionType::Integer:
        value = before == "3" ? "2" : "3";
        break;
      case OptionType::Number: {
        // Inside the range, away from the default; thresholds keep off >= on by scaling all.
        const double d = std::stod(before);
        const double changed = d == 0.0 ? 0.01 : d * 1.1;
        value = std::to_string(std::min(changed, spec.max - 1e-9));
        break;
      }
    }
    setAnalysisOption(o, spec.key, value);
    EXPECT_NE(analysisOptionValue(o, spec), before) << spec.key;
  }
  o.tableI.set({"walk", "run", KeyExtreme::Min, true});
  o.takeOverrides["cmu.v1/01_01.amc"] = {{"contact.on_height_m", "0.08"}};
  return o;
}

TEST(AnalysisConfig, EveryOptionRoundTripsThroughFileAndProvenance) {
  const AnalysisOptions o = everyOptionChanged();
  const auto parameters = optionsToParameters(o);
  const AnalysisOptions fromFile = analysisConfigFromJson(analysisConfigToJson(o), "rt.json");
  EXPECT_EQ(optionsToParameters(fromFile), parameters);
  const AnalysisOptions fromProvenance = optionsFromParameters(parameters, {"cmu.v1/01_01.amc"});
  EXPECT_EQ(optionsToParameters(fromProvenance), parameters);
  EXPECT_EQ(fromProvenance.takeOverrides.count("cmu.v1/01_01.amc"), 1u);
}

TEST(AnalysisConfig, DocsReferenceIsGeneratedFromTheTable) {
  std::ifstream in(test::sourceDir() / "docs" / "config.md");
  ASSERT_TRUE(in) << "docs/config.md missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin =
      "<!-- generated by `stepgraph analyze --list-options`: do not edit by hand -->\n";
  const std::string end = "<!-- end of generated reference -->";
  const auto from = doc.find(begin);
  const auto to = doc.find(end);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), optionsReferenceMarkdown())
      << "regenerate docs/config.md's reference: stepgraph analyze --list-options";
}

}  // namespace
}  // namespace stepgraph::io
