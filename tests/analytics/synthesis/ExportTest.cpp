// The synthesised motion exports as BVH on the database skeleton and reads back with the same
// world positions; the JSON report carries the contract's keys.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "SynthFixtures.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Synthesis.h"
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
  for (const char* key : {"velocity_rmse_mps", "skating_max_cm", "seam_angular_jump_radps",
                          "interior_angular_jump_radps", "penetration_max_cm", "contacts"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(json["motion_file"], "o.bvh");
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
