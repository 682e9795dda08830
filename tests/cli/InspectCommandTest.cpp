// `stepgraph inspect` end to end: the real binary on shared real takes and constructed files.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "CliRun.h"
#include "TestData.h"
#include "stepgraph/analytics/Units.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph {
namespace {

using nlohmann::json;
using test::runCli;

std::string sample(const std::string& relative) {
  return (test::mocapDir() / relative).string();
}

// The n-th frame line of a BVH file, split into numbers (read independently of the reader).
std::vector<double> bvhFrameValues(const std::string& path, int frame) {
  const std::string text = io::readFileText(path);
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.rfind("Frame Time:", 0) != 0) {
  }
  for (int f = 0; f <= frame; ++f) std::getline(in, line);
  std::istringstream values(line);
  std::vector<double> out;
  double v = 0;
  while (values >> v) out.push_back(v);
  return out;
}

TEST(InspectCommand, JsonReportOfABvhSample) {
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string file = sample("cmu_bvh/09/09_01.bvh");
  const auto r = runCli({"inspect", "--json", "--frame", "0", "--frame", "12", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json all = json::parse(r.out);
  ASSERT_TRUE(all.is_array());
  ASSERT_EQ(all.size(), 1u);
  const json& o = all[0];
  for (const char* key :
       {"file", "format", "frames", "frame_time_s", "duration_s", "unit_scale_m", "units_guess",
        "up_axis", "height_m", "joints", "root_speed_mps", "warnings", "positions"}) {
    EXPECT_TRUE(o.contains(key)) << key;
  }
  EXPECT_EQ(o["file"], file);
  EXPECT_EQ(o["format"], "bvh");
  EXPECT_EQ(o["frames"], 149);
  EXPECT_NEAR(o["frame_time_s"].get<double>(), 0.0083333, 1e-12);
  EXPECT_NEAR(o["duration_s"].get<double>(), 148 * 0.0083333, 1e-9);
  EXPECT_EQ(o["units_guess"], "cmu");
  EXPECT_NEAR(o["unit_scale_m"].get<double>(), kCmuUnitM, 1e-15);
  EXPECT_EQ(o["up_axis"], "+Y");
  EXPECT_GT(o["height_m"].get<double>(), 1.3);
  EXPECT_LT(o["height_m"].get<double>(), 2.0);
  // Joints, end sites included, with parent names and channels.
  ASSERT_EQ(o["joints"].size(), 38u);
  EXPECT_EQ(o["joints"][0]["name"], "Hips");
  EXPECT_TRUE(o["joints"][0]["parent"].is_null());
  EXPECT_EQ(o["joints"][0]["channels"].size(), 6u);
  EXPECT_EQ(o["joints"][6]["name"], "LeftToeBase_End");
  EXPECT_EQ(o["joints"][6]["parent"], "LeftToeBase");
  EXPECT_TRUE(o["joints"][6]["channels"].empty());
  // A run: 3.5 m/s on average (the manifest's rough figure is 3.58).
  EXPECT_NEAR(o["root_speed_mps"]["mean"].get<double>(), 3.58, 0.1);
  EXPECT_GE(o["root_speed_mps"]["max"].get<double>(), o["root_speed_mps"]["mean"].get<double>());
  // The synthetic T-pose is reported with the skip suggestion.
  bool tpose = false;
  for (const auto& w : o["warnings"])
    tpose = tpose || w.get<std::string>().find("T-pose") != std::string::npos;
  EXPECT_TRUE(tpose);
  // Positions keyed by file frame, in metres: the root is the frame line's first 3 values.
  ASSERT_TRUE(o["positions"].contains("12"));
  ASSERT_TRUE(o["positions"].contains("0"));
  const auto values = bvhFrameValues(file, 12);
  ASSERT_GE(values.size(), 3u);
  const auto& hips = o["positions"]["12"]["Hips"];
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(hips[a].get<double>(), values[a] * kCmuUnitM, 1e-12);
  EXPECT_EQ(o["positions"]["12"].size(), 38u);
}

TEST(InspectCommand, SkipFramesKeepsFileFrameNumbers) {
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string file = sample("cmu_bvh/09/09_01.bvh");
  const auto full = runCli({"inspect", "--json", "--frame", "5", file});
  const auto skipped = runCli({"inspect", "--json", "--skip-frames", "1", "--frame", "5", file});
  ASSERT_EQ(full.exitCode, 0) << full.err;
  ASSERT_EQ(skipped.exitCode, 0) << skipped.err;
  const json a = json::parse(full.out)[0], b = json::parse(skipped.out)[0];
  EXPECT_EQ(b["frames"], 148);
  EXPECT_EQ(b["file_frames"], 149);
  EXPECT_EQ(b["first_file_frame"], 1);
  EXPECT_EQ(a["positions"]["5"], b["positions"]["5"]);
  // Skipped frames cannot be shown: a usage error.
  const auto gone = runCli({"inspect", "--json", "--skip-frames", "1", "--frame", "0", file});
  EXPECT_EQ(gone.exitCode, 2);
  EXPECT_NE(gone.err.find("--frame 0: " + file + " frames before 1 are skipped (--skip-frames 1)"),
            std::string::npos)
      << gone.err;
}

TEST(InspectCommand, AmcFindsItsSkeletonAndOptionsOverride) {
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string amc = sample("cmu_asfamc/09/09_01.amc");
  const auto r = runCli({"inspect", "--json", "--frame-time", "0.01", "--unit-scale", "0.05", amc});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json o = json::parse(r.out)[0];
  EXPECT_EQ(o["format"], "asf/amc");
  EXPECT_EQ(o["frames"], 148);
  EXPECT_DOUBLE_EQ(o["frame_time_s"].get<double>(), 0.01);
  EXPECT_EQ(o["units_guess"], "override");
  EXPECT_DOUBLE_EQ(o["unit_scale_m"].get<double>(), 0.05);

  // --skeleton: an AMC in a folder without its .asf.
  const auto dir = test::tempDir();
  io::writeFileAtomic(dir / "take.amc", io::readFileText(amc));
  const auto missing = runCli({"inspect", (dir / "take.amc").string()});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("no .asf skeleton"), std::string::npos) << missing.err;
  const auto found = runCli({"inspect", "--json", "--skeleton", sample("cmu_asfamc/09/09.asf"),
                             (dir / "take.amc").string()});
  ASSERT_EQ(found.exitCode, 0) << found.err;
  EXPECT_EQ(json::parse(found.out)[0]["frames"], 148);
}

TEST(InspectCommand, AFailingFileIsReportedAndTheOthersStillAre) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto dir = test::tempDir();
  io::writeFileAtomic(dir / "bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n");
  const std::string good = sample("cmu_asfamc/09/09_01.amc");
  const auto r = runCli({"inspect", "--json", (dir / "bad.bvh").string(), good});
  EXPECT_EQ(r.exitCode, 1);
  const json all = json::parse(r.out);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0]["ok"], false);
  EXPECT_NE(all[0]["error"].get<std::string>().find((dir / "bad.bvh").string() + ":4: "),
            std::string::npos)
      << all[0]["error"];
  EXPECT_EQ(all[1]["ok"], true);
  EXPECT_EQ(all[1]["frames"], 148);
  EXPECT_NE(r.err.find("bad.bvh:4: unexpected end of file"), std::string::npos) << r.err;

  // Human-readable output reports both too.
  const auto human = runCli({"inspect", (dir / "bad.bvh").string(), good});
  EXPECT_EQ(human.exitCode, 1);
  EXPECT_NE(human.out.find("format      asf/amc"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("error"), std::string::npos);
}

TEST(InspectCommand, HumanReadableByDefault) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto r = runCli({"inspect", "--frame", "3", sample("cmu_bvh/09/09_01.bvh")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* text :
       {"format      bvh", "frames      149", "units       cmu", "root speed  mean",
        "positions at file frame 3 (m)", "LeftToeBase_End"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
  json parsed;
  EXPECT_THROW(parsed = json::parse(r.out), json::parse_error);
}

TEST(InspectCommand, FrameOutOfRangeIsAUsageErrorWithoutTheReport) {
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string file = sample("cmu_bvh/09/09_01.bvh");
  const std::string other = sample("cmu_asfamc/09/09_01.amc");
  const auto r = runCli({"inspect", "--json", "--frame", "149", file});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--frame 149: " + file +
                       " has file frames 0..148 (149 frames): expected a frame in that range"),
            std::string::npos)
      << r.err;
  const json o = json::parse(r.out)[0];
  EXPECT_EQ(o["ok"], false);
  EXPECT_FALSE(o.contains("frames"));  // not the whole analysis
  EXPECT_FALSE(o.contains("positions"));
  // Human-readable: the error alone for that file, the other file in full.
  const auto human = runCli({"inspect", "--frame", "148", other, file});
  EXPECT_EQ(human.exitCode, 2);
  EXPECT_NE(human.out.find("error       --frame 148: " + other + " has file frames 0..147"),
            std::string::npos)
      << human.out;
  EXPECT_NE(human.out.find("positions at file frame 148"), std::string::npos) << human.out;
  EXPECT_EQ(human.out.find("format      asf/amc"), std::string::npos) << human.out;
}

TEST(InspectCommand, UsageErrorsExitWithTwo) {
  STEPGRAPH_REQUIRE_MOCAP();
  EXPECT_EQ(runCli({"inspect"}).exitCode, 2);
  EXPECT_EQ(runCli({"inspect", "--frame", "-1", sample("cmu_bvh/09/09_01.bvh")}).exitCode, 2);
  EXPECT_EQ(runCli({"inspect", "--frame", "x", sample("cmu_bvh/09/09_01.bvh")}).exitCode, 2);
  EXPECT_EQ(runCli({"inspect", "--unit-scale", "0", sample("cmu_bvh/09/09_01.bvh")}).exitCode, 2);
  EXPECT_EQ(runCli({"inspect", "--frame-time", "-0.1", sample("cmu_bvh/09/09_01.bvh")}).exitCode,
            2);
  EXPECT_EQ(runCli({"inspect", "--no-such-option", sample("cmu_bvh/09/09_01.bvh")}).exitCode, 2);
  EXPECT_EQ(runCli({"inspect", "--help"}).exitCode, 0);
}

TEST(InspectCommand, EveryRealTakeInspects) {
  STEPGRAPH_REQUIRE_MOCAP();
  std::vector<std::string> args = {"inspect", "--json"};
  const auto takes = test::manifestTakes();
  for (const auto& t : takes) args.push_back((test::mocapDir() / t.file).string());
  const auto r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json all = json::parse(r.out);
  ASSERT_EQ(all.size(), takes.size());
  for (size_t i = 0; i < takes.size(); ++i) {
    EXPECT_EQ(all[i]["frames"], takes[i].frames) << takes[i].file;
    EXPECT_GT(all[i]["height_m"].get<double>(), 1.0) << takes[i].file;
  }
}

}  // namespace
}  // namespace stepgraph
