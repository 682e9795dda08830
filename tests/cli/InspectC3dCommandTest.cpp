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
  EXPECT_NE(r.out.find("marker set  Qualisys: pelvis L_IAS+R_IAS+L_IPS+R_IPS, left heel L_FCC"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("up +Z (detected)"), std::string::npos) << r.out;
  // A frame outside the take: an error.
  r = runCli({"inspect", "--frame", "704", qualisys});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("frame 704 does not exist: expected a C3D frame number 705..1044"),
            std::string::npos)
      << r.err;
  // The analysis' views of the marker take: contacts, the lab's events against them, the gait.
  r = runCli({"inspect", "--contacts", "--events", "--gait", qualisys});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("lab events  against the detector (at 60.0 fps; file 200.0 Hz)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("strikes     median |offset|"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 of 4 matched"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gait        "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("norms       walk"), std::string::npos) << r.out;
  // Force plates only: refused, and the other files of the batch still reported.
  r = runCli({"inspect", (dir / "ezc3d/Kistler.c3d").string(), qualisys});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("Kistler.c3d: holds no 3D points"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("file frames 705..1044"), std::string::npos);
}

TEST(InspectC3dCommand, EventsAsJsonPerEventAndSummarised) {
  STEPGRAPH_REQUIRE_C3D();
  const std::string file = (test::c3dDir() / "omcs/exampleOverground.c3d").string();
  const auto r = runCli({"inspect", "--json", "--events", "--no-resample", file});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json e = json::parse(r.out).at(0).at("lab_events");
  EXPECT_DOUBLE_EQ(e["analysis_fps"].get<double>(), 100.0);
  ASSERT_EQ(e["events"].size(), 5u);
  EXPECT_EQ(e["events"][0]["label"], "Foot Strike");
  EXPECT_EQ(e["events"][0]["foot"], "right");
  EXPECT_EQ(e["events"][0]["file_frame"], 120);
  EXPECT_TRUE(e["events"][0]["matched"].get<bool>());
  // Offsets in ms and in the file's frames (100 Hz): the same number of tenths.
  const double ms = e["events"][0]["offset_ms"].get<double>();
  EXPECT_NEAR(e["events"][0]["offset_frames"].get<double>(), ms / 10.0, 1e-9);
  EXPECT_EQ(e["strikes"]["events"], 3);
  EXPECT_EQ(e["strikes"]["matched"], 3);
  EXPECT_LE(e["strikes"]["max_abs_ms"].get<double>(), 40.0);
  EXPECT_EQ(e["foot_offs"]["matched"], 2);
  // A skeleton take has no lab events: an error for that view alone.
  STEPGRAPH_REQUIRE_MOCAP();
  const auto bvh = runCli(
      {"inspect", "--events", "--gait", (test::mocapDir() / "cmu_bvh/07/07_01.bvh").string()});
  EXPECT_EQ(bvh.exitCode, 1);
  EXPECT_NE(bvh.err.find("lab_events: a skeleton take holds no lab events"), std::string::npos)
      << bvh.err;
  EXPECT_NE(bvh.out.find("gait        "), std::string::npos) << bvh.out;
}

TEST(InspectC3dCommand, AnalyzeMeasuresMarkerTakesWithoutSynthesisClips) {
  STEPGRAPH_REQUIRE_C3D();
  STEPGRAPH_REQUIRE_MOCAP();
  const auto tmp = test::tempDir();
  {
    std::ofstream m(tmp / "MANIFEST.tsv");
    m << "file\tactions\n"
      << (test::mocapDir() / "cmu_asfamc/16/16_08.amc").string() << "\trun>stop\n"
      << (test::c3dDir() / "omcs/exampleOverground.c3d").string() << "\twalk\n"
      << (test::c3dDir() / "cmu/07/07_01.c3d").string() << "\twalk\n";
  }
  // The rows name files outside the manifest's folder: refused as any row (docs/reliability.md)
  // unless allowed.
  auto r = runCli({"analyze", (tmp / "MANIFEST.tsv").string(), "--out", (tmp / "out").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("07_01.c3d' is outside the manifest's folder"), std::string::npos) << r.err;
  r = runCli({"analyze", "--allow-outside-manifest", (tmp / "MANIFEST.tsv").string(), "--out",
              (tmp / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string report = test::readText(tmp / "out" / "report.md");
  EXPECT_NE(report.find("| marker takes (C3D: in the graphs, no synthesis clips) | 2 |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("## Lab events against detection"), std::string::npos);
  EXPECT_NE(report.find("exampleOverground.c3d | Plug-in Gait | 5 |"), std::string::npos) << report;
  EXPECT_NE(report.find("07_01.c3d | CMU | 0 |"), std::string::npos) << report;
  // The participants the files name.
  const std::string gait = test::readText(tmp / "out" / "gait.csv");
  EXPECT_NE(gait.find("BObv"), std::string::npos);
  EXPECT_NE(gait.find("liu"), std::string::npos);
  // No clip of a marker take in the table.
  const json lookup = json::parse(test::readText(tmp / "out" / "lookup.json"));
  ASSERT_FALSE(lookup["clips"].empty());
  for (const json& c : lookup["clips"]) {
    const std::string take = c["take"].get<std::string>();
    EXPECT_EQ(take.find(".c3d"), std::string::npos) << take;
  }
}

}  // namespace
}  // namespace stepgraph
