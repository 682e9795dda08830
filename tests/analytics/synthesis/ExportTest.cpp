// The synthesised motion exports as BVH on the database skeleton and reads back with the same
// world positions; the JSON report carries the contract's keys, its quality section is the one
// measured, and what it says about where to look reads back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "SynthFixtures.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisSteps.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/SynthesisReport.h"

namespace stepgraph {
namespace {

SynthesisResult constructedWalkToRun() {
  MemoryClipProvider provider;
  const LookupTable table = test::constructedWalkRunTable(provider);
  SynthesisRequest r;
  r.origin = "walk";
  r.target = "run";
  r.vFromMps = 1.3;
  r.vToMps = 3.6;
  return synthesize(table, r, provider);
}

TEST(SynthesisExport, BvhRoundTripKeepsWorldPositions) {
  const SynthesisResult result = constructedWalkToRun();
  const auto dir = test::tempDir();
  const auto path = dir / "walk_run.bvh";
  io::writeBvh(result.motion, path);
  const Motion back = io::readBvh(path);
  ASSERT_EQ(back.frameCount(), result.motion.frameCount());
  ASSERT_EQ(back.jointCount(), result.motion.jointCount());
  EXPECT_NEAR(back.frameTimeS(), result.motion.frameTimeS(), 1e-9);
  for (int j = 0; j < back.jointCount(); ++j) {
    EXPECT_EQ(back.skeleton().joint(j).name, result.motion.skeleton().joint(j).name);
  }
  const auto a = computeAllPositions(result.motion);
  const auto b = computeAllPositions(back);
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  EXPECT_LT(worst, 1e-6) << "largest joint position difference after the round trip";
}

TEST(SynthesisExport, ReportHasTheContractKeys) {
  const SynthesisResult result = constructedWalkToRun();
  const auto json =
      nlohmann::json::parse(io::synthesisReportToJson(result, {"t/lookup.json", "o.bvh"}));
  EXPECT_EQ(json["schema"], "stepgraph.synthesis/1");
  EXPECT_EQ(json["origin"], "walk");
  EXPECT_EQ(json["target"], "run");
  EXPECT_EQ(json["profile"], "endpoint");
  EXPECT_DOUBLE_EQ(json["v_from_mps"].get<double>(), 1.3);
  EXPECT_DOUBLE_EQ(json["v_to_mps"].get<double>(), 3.6);
  EXPECT_TRUE(json["lambda"].is_number());
  EXPECT_NEAR(json["frame_time_s"].get<double>(), 1.0 / 60.0, 1e-12);
  ASSERT_EQ(json["steps"].size(), result.steps.size());
  for (size_t s = 0; s < result.steps.size(); ++s) {
    const auto& step = json["steps"][s];
    for (const char* key : {"step", "aligned_step", "action", "foot", "wanted_mps", "achieved_mps",
                            "linear_mps", "clips", "start_frame", "end_frame"}) {
      EXPECT_TRUE(step.contains(key)) << key;
    }
    EXPECT_EQ(step["start_frame"], result.steps[s].startFrame);
    double weights = 0.0;
    for (const auto& clip : step["clips"]) {
      for (const char* key : {"take", "mirrored", "start_frame", "end_frame", "weight"}) {
        EXPECT_TRUE(clip.contains(key)) << key;
      }
      weights += clip["weight"].get<double>();
    }
    EXPECT_NEAR(weights, 1.0, 1e-9);
  }
  EXPECT_EQ(json["seams"].get<std::vector<int>>(), result.seamFrames);
  const auto& m = json["metrics"];
  for (const char* key : {"skating_max_cm", "skating_before_ik_max_cm", "penetration_max_cm",
                          "contacts", "foot_lock"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  // The synthesis's own seam and velocity figures are gone: the report's quality is measured
  // on the file as written ("quality"), not asserted by the plan.
  for (const char* key : {"velocity_rmse_mps", "seam_angular_jump_radps"}) {
    EXPECT_FALSE(m.contains(key)) << key;
  }
  EXPECT_FALSE(json.contains("quality"));  // nothing measured was given
  for (const auto& step : json["steps"]) {
    EXPECT_TRUE(step["ranking"]["best"].is_array());
    EXPECT_GT(step["ranking"]["candidates"].get<int>(), 0);
  }
  EXPECT_EQ(json["motion_file"], "o.bvh");
}

TEST(SynthesisExport, TheQualitySectionIsTheMeasuredOneAndTheExpectationsReadBack) {
  const SynthesisResult result = constructedWalkToRun();
  const auto dir = test::tempDir();
  io::writeBvh(result.motion, dir / "o.bvh");
  io::SynthesisReportContext context("t/lookup.json", "o.bvh");
  context.expectations = synthesisExpectations(result);
  context.quality = measureMotionQuality(io::readBvh(dir / "o.bvh"), context.expectations);
  context.qualitySource = "the BVH as written: o.bvh";
  const std::string text = io::synthesisReportToJson(result, context);
  const auto json = nlohmann::json::parse(text);
  const auto& q = json["quality"];
  EXPECT_EQ(q["measured_on"], "the BVH as written: o.bvh");
  EXPECT_EQ(q["frames"], result.motion.frameCount());
  EXPECT_DOUBLE_EQ(q["heading_drift_deg"].get<double>(), context.quality->headingDriftDeg);
  ASSERT_EQ(q["seams"].size(), result.seamFrames.size());
  ASSERT_EQ(q["steps"].size(), result.steps.size());
  EXPECT_TRUE(q["checks"].is_array());
  EXPECT_TRUE(q["accepted"].is_boolean());
  // What the report says about where to look is what the result says; its numbers are not read.
  const QualityExpectations back = io::synthesisExpectationsFromJson(text, "report.json");
  EXPECT_EQ(back.seamFrames, context.expectations.seamFrames);
  ASSERT_EQ(back.steps.size(), context.expectations.steps.size());
  for (size_t s = 0; s < back.steps.size(); ++s) {
    EXPECT_EQ(back.steps[s].startFrame, context.expectations.steps[s].startFrame);
    EXPECT_EQ(back.steps[s].endFrame, context.expectations.steps[s].endFrame);
    EXPECT_DOUBLE_EQ(back.steps[s].wantedMps, context.expectations.steps[s].wantedMps);
  }
  EXPECT_EQ(back.plantedSpans.size(), context.expectations.plantedSpans.size());
  EXPECT_DOUBLE_EQ(*back.vFromMps, 1.3);
  EXPECT_DOUBLE_EQ(*back.vToMps, 3.6);
  EXPECT_FALSE(back.restAtStart);
  // Not a synthesis report: named, with what was expected.
  try {
    io::synthesisExpectationsFromJson("{\"schema\": \"other/1\"}", "x.json");
    FAIL() << "accepted another schema";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stepgraph.synthesis/1"), std::string::npos) << e.what();
  }
}

TEST(SynthesisExport, ReportIsWrittenAtomically) {
  const SynthesisResult result = constructedWalkToRun();
  const auto path = test::tempDir() / "sub" / "report.json";
  io::writeSynthesisReport(result, path);
  ASSERT_TRUE(std::filesystem::exists(path));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename(), "report.json") << "left a temporary file behind";
  }
}

}  // namespace
}  // namespace stepgraph
