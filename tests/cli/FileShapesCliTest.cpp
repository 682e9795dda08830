// What users read about files from other tools, end to end (the real binary on constructed
// files, tests/support/WildBvh): the up axis found or given (--up, the manifest's up column),
// the height along it, extra frame rows as a warning with counts, the root speed without the
// jump out of a T-pose frame.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "CliRun.h"
#include "TestData.h"
#include "WildBvh.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph {
namespace {

using nlohmann::json;
using test::BvhShape;
using test::runCli;

std::string writeShape(const std::filesystem::path& dir, const std::string& name,
                       const BvhShape& shape) {
  const std::filesystem::path path = dir / name;
  io::writeFileAtomic(path, test::wildBvh(shape));
  return path.string();
}

TEST(FileShapesCli, InspectReportsTheDetectedUpAxisAndTheHeightAlongIt) {
  const auto dir = test::tempDir();
  BvhShape zUp;
  zUp.up = "+Z";
  const std::string file = writeShape(dir, "blender.bvh", zUp);
  const auto r = runCli({"inspect", "--json", "--frame", "10", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json o = json::parse(r.out)[0];
  EXPECT_EQ(o["up_axis"], "+Z");
  EXPECT_EQ(o["up_choice"], "detected");
  EXPECT_EQ(o["units_guess"], "cm");
  EXPECT_NEAR(o["height_m"].get<double>(), test::kWildHeightM, 0.05);
  // Positions in the file's own axes (metres): the head 1.6-1.8 m up along +Z.
  const Eigen::Vector3d head = test::wildJointPositionFile(zUp, "Head", 10) / 100.0;
  const json& p = o["positions"]["10"]["Head"];
  EXPECT_NEAR(p[0].get<double>(), head.x(), 1e-6);
  EXPECT_NEAR(p[1].get<double>(), head.y(), 1e-6);
  EXPECT_NEAR(p[2].get<double>(), head.z(), 1e-6);
  // The ground speed is the walker's, the up axis removed.
  EXPECT_NEAR(o["root_speed_mps"]["mean"].get<double>(), zUp.speedMps, 0.01);
  const auto human = runCli({"inspect", file});
  EXPECT_NE(human.out.find("up +Z (detected)"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("the file is +Z up (detected: the body extends along +Z"),
            std::string::npos)
      << human.out;
}

TEST(FileShapesCli, UnitScaleMeasuresAlongTheUpAxisAndUpCanBeGiven) {
  const auto dir = test::tempDir();
  BvhShape makehuman;  // Z-up decimetres
  makehuman.up = "+Z";
  makehuman.unitsPerMetre = 10.0;
  const std::string file = writeShape(dir, "makehuman.bvh", makehuman);
  const auto r = runCli({"inspect", "--json", "--unit-scale", "0.1", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NEAR(json::parse(r.out)[0]["height_m"].get<double>(), test::kWildHeightM, 0.05);
  // --up: as given, with a warning where the data disagrees.
  const auto given = runCli({"inspect", "--json", "--up", "z", file});
  ASSERT_EQ(given.exitCode, 0) << given.err;
  EXPECT_EQ(json::parse(given.out)[0]["up_choice"], "given");
  const auto wrong = runCli({"inspect", "--json", "--up", "y", file});
  ASSERT_EQ(wrong.exitCode, 0) << wrong.err;
  const json w = json::parse(wrong.out)[0];
  EXPECT_EQ(w["up_axis"], "+Y");
  EXPECT_NE(w["warnings"].dump().find("up axis +Y as given, but the data looks +Z up"),
            std::string::npos)
      << w["warnings"];
  const auto bad = runCli({"inspect", "--up", "w", file});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("expected x, y, z, -x, -y, -z or auto"), std::string::npos) << bad.err;
}

TEST(FileShapesCli, ExtraRowsAreAWarningWithTheirCount) {
  const auto dir = test::tempDir();
  BvhShape shape;
  shape.extraFrameRows = 1;
  const std::string file = writeShape(dir, "one-more.bvh", shape);
  const auto r = runCli({"inspect", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("the MOTION block has 1 line more (line 182, 30 values; a frame has 30)"),
            std::string::npos)
      << r.out;
}

TEST(FileShapesCli, TheRootSpeedLeavesOutTheJumpOutOfATPoseFrame) {
  const auto dir = test::tempDir();
  BvhShape shape;
  shape.tposeFirstFrame = true;  // the root jumps 3 m out of it (Perception Neuron, CMU)
  const std::string file = writeShape(dir, "tpose.bvh", shape);
  const auto r = runCli({"inspect", "--json", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json speed = json::parse(r.out)[0]["root_speed_mps"];
  EXPECT_EQ(speed["from_file_frame"], 1);
  EXPECT_LT(speed["max"].get<double>(), 1.5 * shape.speedMps);
  EXPECT_NEAR(speed["mean"].get<double>(), shape.speedMps, 0.02);
  const auto human = runCli({"inspect", file});
  EXPECT_NE(human.out.find("from file frame 1, the frames before look anomalous"),
            std::string::npos)
      << human.out;
}

TEST(FileShapesCli, AnalyzeRefusesAnUpAxisItCannotRead) {
  const auto dir = test::tempDir();
  BvhShape shape;
  shape.up = "+Z";
  writeShape(dir, "walk.bvh", shape);
  io::writeFileAtomic(dir / "MANIFEST.tsv", "file\tactions\tup\nwalk.bvh\twalk>run\tsideways\n");
  const auto bad =
      runCli({"analyze", (dir / "MANIFEST.tsv").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("MANIFEST.tsv:2: column up: 'sideways' is not an axis (expected x, y, z, "
                         "-x, -y, -z, or auto)"),
            std::string::npos)
      << bad.err;
  const auto option = runCli(
      {"analyze", "--up", "q", (dir / "MANIFEST.tsv").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(option.exitCode, 2);
  EXPECT_NE(option.err.find("--up"), std::string::npos) << option.err;
}

}  // namespace
}  // namespace stepgraph
