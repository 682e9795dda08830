// `stepgraph inspect FILE.c3d` end to end on the shared lab files (../shared/c3d), and the clear
// refusal of a C3D file by the commands that need a skeleton.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRun.h"
#include "TestData.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph {
namespace {

using nlohmann::json;
using test::runCli;

// A little-endian IEEE float of the file, read here independently of the reader.
float floatAt(const std::string& bytes, size_t offset) {
  std::uint32_t bits = 0;
  for (int i = 3; i >= 0; --i) bits = (bits << 8) | static_cast<unsigned char>(bytes[offset + i]);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(InspectC3dCommand, JsonReportOfTheOmcsWalk) {
  STEPGRAPH_REQUIRE_C3D();
  const std::string file = (test::c3dDir() / "omcs/exampleOverground.c3d").string();
  const auto r = runCli({"inspect", "--json", "--frame", "120", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json o = json::parse(r.out).at(0);
  EXPECT_EQ(o["format"], "c3d");
  EXPECT_EQ(o["processor"], "Intel");
  EXPECT_EQ(o["storage"], "float");
  EXPECT_EQ(o["frames"], 459);
  EXPECT_EQ(o["first_file_frame"], 2);
  EXPECT_EQ(o["last_file_frame"], 460);
  EXPECT_DOUBLE_EQ(o["rate_hz"].get<double>(), 100.0);
  EXPECT_EQ(o["units"]["file"], "mm");
  EXPECT_DOUBLE_EQ(o["units"]["unit_scale_m"].get<double>(), 0.001);
  EXPECT_EQ(o["axes"], "file axes");
  EXPECT_EQ(o["subjects"], json::array({"BObv"}));
  EXPECT_EQ(o["point_count"], 85);
  EXPECT_EQ(o["point_kinds"]["marker"], 52);
  EXPECT_EQ(o["point_kinds"]["angle"], 12);
  ASSERT_EQ(o["events"].size(), 5u);
  EXPECT_EQ(o["events"][0]["label"], "Foot Strike");
  EXPECT_EQ(o["events"][0]["side"], "right");
  EXPECT_EQ(o["events"][0]["kind"], "foot_strike");
  EXPECT_EQ(o["events"][0]["file_frame"], 120);
  EXPECT_TRUE(o["events"][0]["in_take"].get<bool>());
  EXPECT_EQ(o["analog"]["channels"], 36);
  EXPECT_DOUBLE_EQ(o["analog"]["rate_hz"].get<double>(), 2400.0);
  EXPECT_TRUE(o["analog"]["read"].get<bool>());
  // The LHEE position at C3D frame 120, against the file's own bytes: the data starts at block
  // 45 (POINT:DATA_START), a frame is 85 points x 16 bytes + 864 analog floats, frame 120 is the
  // 119th after the first stored one (frame 2).
  int index = -1;
  for (size_t i = 0; i < o["points"].size(); ++i) {
    if (o["points"][i]["label"] == "LHEE") index = static_cast<int>(i);
  }
  ASSERT_GE(index, 0);
  const std::string bytes = io::readFileText(file);
  const size_t at = 44 * 512 + (120 - 2) * (85 * 16 + 864 * 4) + static_cast<size_t>(index) * 16;
  const json& p = o["positions"]["120"]["LHEE"];
  ASSERT_TRUE(p.is_array());
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(p[k].get<double>(), floatAt(bytes, at + 4 * static_cast<size_t>(k)) * 0.001);
  }
}

TEST(InspectC3dCommand, HumanReportAndRefusals) {
  STEPGRAPH_REQUIRE_C3D();
  const auto dir = test::c3dDir();
  const std::string qualisys = (dir / "ezc3d/Qualisys.c3d").string();
  auto r = runCli({"inspect", qualisys});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("format      c3d (Intel, float"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames      340 (file frames 705..1044"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("axes: file axes"), std::string::npos);
  EXPECT_NE(r.out.find("events      7"), std::string::npos);
  EXPECT_NE(r.out.find("L_FCC"), std::string::npos);
  // A frame outside the take, and --contacts (marker takes have no detector yet): errors.
  r = runCli({"inspect", "--frame", "704", qualisys});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("frame 704 does not exist: expected a C3D frame number 705..1044"),
            std::string::npos)
      << r.err;
  r = runCli({"inspect", "--contacts", qualisys});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("a C3D file holds markers"), std::string::npos) << r.err;
  // Force plates only: refused, and the other files of the batch still reported.
  r = runCli({"inspect", (dir / "ezc3d/Kistler.c3d").string(), qualisys});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("Kistler.c3d: holds no 3D points"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("file frames 705..1044"), std::string::npos);
}

TEST(InspectC3dCommand, AnalyzeRefusesACaptureWithoutASkeleton) {
  STEPGRAPH_REQUIRE_C3D();
  const auto tmp = test::tempDir();
  {
    std::ofstream m(tmp / "MANIFEST.tsv");
    m << "file\tactions\n" << (test::c3dDir() / "cmu/07/07_01.c3d").string() << "\twalk\n";
  }
  // The row names a file outside the manifest's folder: refused as any row (docs/reliability.md)
  // unless allowed, and then refused for what it holds.
  auto r = runCli({"analyze", (tmp / "MANIFEST.tsv").string(), "--out", (tmp / "out").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("07_01.c3d' is outside the manifest's folder"), std::string::npos) << r.err;
  r = runCli({"analyze", "--allow-outside-manifest", (tmp / "MANIFEST.tsv").string(), "--out",
              (tmp / "out").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("07_01.c3d: a C3D file holds marker trajectories, not a skeleton"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out")) << "a failed analyze writes nothing";
}

}  // namespace
}  // namespace stepgraph
