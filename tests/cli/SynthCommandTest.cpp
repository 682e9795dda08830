// `stepgraph synth` exit codes and outputs, on a table analysed from the shared real takes
// (../shared/mocap holds the 127_04 walk-to-run): 0 success (BVH and report written, the BVH
// loads back with `stepgraph inspect`), 1 validation errors (out-of-range velocity, unknown
// pair, bad table), 2 usage errors.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRun.h"
#include "TestData.h"
#include "stepgraph/io/AtomicFile.h"

namespace {

namespace fs = std::filesystem;

// The CLI, run through the shell with stderr folded into the output (tests/support/CliRun.h).
fs::path cliPath() {
  return stepgraph::test::cliPath();
}

stepgraph::test::CliResult run(const std::string& args) {
  return stepgraph::test::runShell(stepgraph::test::shellQuote(cliPath().string()) + " " + args);
}

class SynthCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(cliPath()) || stepgraph::test::mocapDir().empty()) return;
    dir_ = std::make_unique<fs::path>(fs::temp_directory_path() /
                                      ("stepgraph-synthcli-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const stepgraph::test::CliResult analysed =
        run("analyze \"" + (stepgraph::test::mocapDir() / "MANIFEST.tsv").string() + "\" --out \"" +
            (*dir_ / "table").string() + "\"");
    tableOk_ = analysed.exitCode == 0;
    if (!tableOk_) std::fprintf(stderr, "analyze failed:\n%s\n", analysed.out.c_str());
  }
  static void TearDownTestSuite() {
    if (dir_) fs::remove_all(*dir_);
    dir_.reset();
  }
  void SetUp() override {
    STEPGRAPH_REQUIRE_MOCAP();
    ASSERT_TRUE(fs::exists(cliPath()))
        << "stepgraph CLI not found at " << cliPath() << " (set STEPGRAPH_CLI)";
    ASSERT_TRUE(tableOk_) << "could not analyse ../shared/mocap";
  }
  static std::string table() {
    return "--table \"" + (*dir_ / "table" / "lookup.json").string() + "\"";
  }
  static fs::path out(const std::string& name) { return *dir_ / name; }

  static std::unique_ptr<fs::path> dir_;
  static bool tableOk_;
};

std::unique_ptr<fs::path> SynthCommand::dir_;
bool SynthCommand::tableOk_ = false;

TEST_F(SynthCommand, SuccessWritesABvhThatInspectLoads) {
  const fs::path bvh = out("walk_run.bvh");
  const fs::path report = out("walk_run.json");
  const stepgraph::test::CliResult r =
      run("synth " + table() + " --from walk --to run --v-from 1.2 --v-to 3.8 --out \"" +
          bvh.string() + "\" --report \"" + report.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  ASSERT_TRUE(fs::exists(bvh));
  ASSERT_TRUE(fs::exists(report));
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["schema"], "stepgraph.synthesis/1");
  EXPECT_DOUBLE_EQ(json["steps"].front()["wanted_mps"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(json["steps"].back()["wanted_mps"].get<double>(), 3.8);
  const stepgraph::test::CliResult inspect = run("inspect \"" + bvh.string() + "\"");
  EXPECT_EQ(inspect.exitCode, 0) << inspect.out;
  EXPECT_NE(inspect.out.find(std::to_string(json["frames"].get<int>())), std::string::npos)
      << inspect.out;
}

// The report's quality is the written file's, read back: `stepgraph measure` on the same file
// and report finds the same, and the summary prints the checks.
TEST_F(SynthCommand, TheReportsQualityIsMeasuredOnTheWrittenFile) {
  const fs::path bvh = out("walk_stop.bvh");
  const fs::path report = out("walk_stop.json");
  const stepgraph::test::CliResult r =
      run("synth " + table() + " --from walk --to stop --v-from 1.2 --v-to 0 --out \"" +
          bvh.string() + "\" --report \"" + report.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("quality of " + bvh.string() + " (read back"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("met      end"), std::string::npos) << r.out;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  const auto& q = json["quality"];
  EXPECT_EQ(q["measured_on"], "the BVH as written: " + bvh.string());
  EXPECT_TRUE(q["end"]["both_feet_down"].get<bool>());
  EXPECT_LT(q["end"]["max_speed_mps"].get<double>(), 0.1);
  const stepgraph::test::CliResult measured =
      run("measure \"" + bvh.string() + "\" --synthesis-report \"" + report.string() + "\" " +
          table() + " --json \"" + out("walk_stop.quality.json").string() + "\"");
  ASSERT_EQ(measured.exitCode, 0) << measured.out;
  std::ifstream again(out("walk_stop.quality.json"));
  const auto second = nlohmann::json::parse(again);
  EXPECT_DOUBLE_EQ(second["heading_drift_deg"].get<double>(), q["heading_drift_deg"].get<double>());
  EXPECT_DOUBLE_EQ(second["max_seam_acceleration_ratio"].get<double>(),
                   q["max_seam_acceleration_ratio"].get<double>());
  EXPECT_EQ(second["foot_lock"]["missed_frames"], q["foot_lock"]["missed_frames"]);
  // The measurement never replaces its input.
  const stepgraph::test::CliResult clobber =
      run("measure \"" + bvh.string() + "\" --json \"" + bvh.string() + "\"");
  EXPECT_EQ(clobber.exitCode, 1) << clobber.out;
  EXPECT_TRUE(fs::exists(bvh));
}

// The analyze output folder stands for its lookup.json, as in `stepgraph render`.
TEST_F(SynthCommand, TableMayBeTheAnalyzeFolder) {
  const auto frames = [](const fs::path& report) {
    std::ifstream in(report);
    return nlohmann::json::parse(in)["frames"].get<int>();
  };
  const std::string request = " --from walk --to run --v-from 1.2 --v-to 3.8 -q --out \"";
  const stepgraph::test::CliResult byFile =
      run("synth " + table() + request + out("file.bvh").string() + "\" --report \"" +
          out("file.json").string() + "\"");
  ASSERT_EQ(byFile.exitCode, 0) << byFile.out;
  const stepgraph::test::CliResult byFolder =
      run("synth --table \"" + (*dir_ / "table").string() + "\"" + request +
          out("folder.bvh").string() + "\" --report \"" + out("folder.json").string() + "\"");
  ASSERT_EQ(byFolder.exitCode, 0) << byFolder.out;
  EXPECT_EQ(frames(out("folder.json")), frames(out("file.json")));

  const fs::path empty = out("empty_folder");
  fs::create_directories(empty);
  const stepgraph::test::CliResult missing =
      run("synth --table \"" + empty.string() + "\"" + request + out("x.bvh").string() + "\"");
  EXPECT_EQ(missing.exitCode, 1) << missing.out;
  EXPECT_NE(missing.out.find("has no lookup.json"), std::string::npos) << missing.out;
}

TEST_F(SynthCommand, ProfilesAreSelectable) {
  for (const char* profile : {"endpoint", "literal", "linear"}) {
    const stepgraph::test::CliResult r =
        run("synth " + table() + " --from walk --to run --v-from 1.2 --v-to 3.8 --out \"" +
            out(std::string(profile) + ".bvh").string() + "\" --profile " + profile + " -q");
    EXPECT_EQ(r.exitCode, 0) << profile << ": " << r.out;
  }
}

TEST_F(SynthCommand, OutOfRangeIsAValidationError) {
  const stepgraph::test::CliResult r =
      run("synth " + table() + " --from walk --to run --v-from 6.0 --v-to 3.8 --out \"" +
          out("x.bvh").string() + "\"");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("outside the 'walk' range ["), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out("x.bvh")));
}

TEST_F(SynthCommand, ClampTurnsTheErrorIntoAWarning) {
  const stepgraph::test::CliResult r =
      run("synth " + table() + " --from walk --to run --v-from 6.0 --v-to 3.8 --out \"" +
          out("clamped.bvh").string() + "\" --clamp");
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("warning: --v-from 6.000 m/s is outside"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("clamped to"), std::string::npos) << r.out;
}

TEST_F(SynthCommand, UnknownPairListsThePairs) {
  const stepgraph::test::CliResult r =
      run("synth " + table() + " --from walk --to jump --v-from 1.2 --v-to 2.0 --out \"" +
          out("y.bvh").string() + "\"");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("walk>run"), std::string::npos) << r.out;
}

TEST_F(SynthCommand, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("synth " + table() + " --from walk --to run --v-from 1.2 --out z.bvh").exitCode, 2);
  EXPECT_EQ(run("synth " + table() +
                " --from walk --to run --v-from 1.2 --v-to 3.8 --out z.bvh "
                "--profile ramp")
                .exitCode,
            2);
  EXPECT_EQ(run("synth --table /nonexistent/lookup.json --from walk --to run --v-from 1 --v-to 3 "
                "--out z.bvh")
                .exitCode,
            2);
  EXPECT_EQ(run("synth " + table() + " --from walk --to run --v-from fast --v-to 3.8 --out z.bvh")
                .exitCode,
            2);
}

TEST_F(SynthCommand, CorruptTableIsADataError) {
  const fs::path bad = out("bad.json");
  std::ofstream(bad) << "{\"schema\": \"stepgraph.lookup/1\", \"graphs\": [";
  const stepgraph::test::CliResult r = run("synth --table \"" + bad.string() +
                                           "\" --from walk --to run --v-from 1.2 "
                                           "--v-to 3.8 --out \"" +
                                           out("w.bvh").string() + "\"");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find(bad.string()), std::string::npos) << r.out;
}

// Synthesis reads the clip database beside the table, never the captures: a copy of some real
// takes is analysed, the copy is moved away, and synth still writes the same motion. Without
// its clips.bin, or with a stale one, the table is refused with how to rebuild it.
TEST_F(SynthCommand, ReadsTheClipDatabaseNotTheTakes) {
  const fs::path data = out("data");
  fs::create_directories(data);
  const fs::path mocap = stepgraph::test::mocapDir();
  std::ofstream manifest(data / "MANIFEST.tsv");
  manifest << "file\tactions\tparticipant\n";
  for (const char* take : {"127_04.amc", "127_03.amc", "127_07.amc"}) {
    fs::copy_file(mocap / "cmu_asfamc" / "127" / take, data / take);
    manifest << take << "\t" << (std::string(take) == "127_04.amc" ? "stand>walk>run" : "walk")
             << "\tcmu127\n";
  }
  fs::copy_file(mocap / "cmu_asfamc" / "127" / "127.asf", data / "127.asf");
  manifest.close();
  const fs::path analysed = out("analysed");
  const stepgraph::test::CliResult a = run("analyze \"" + (data / "MANIFEST.tsv").string() +
                                           "\" --out \"" + analysed.string() + "\"");
  ASSERT_EQ(a.exitCode, 0) << a.out;
  ASSERT_TRUE(fs::exists(analysed / "clips.bin"));
  const std::string request = " --from walk --to run --v-from 1.3 --v-to 3.8 --clamp -q";
  const stepgraph::test::CliResult before =
      run("synth --table \"" + analysed.string() + "\"" + request + " --out \"" +
          out("before.bvh").string() + "\"");
  ASSERT_EQ(before.exitCode, 0) << before.out;

  fs::rename(data, out("data-moved-away"));
  const stepgraph::test::CliResult after =
      run("synth --table \"" + analysed.string() + "\"" + request + " --out \"" +
          out("after.bvh").string() + "\"");
  ASSERT_EQ(after.exitCode, 0) << after.out;
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(out("after.bvh")), bytes(out("before.bvh")));

  // The set's own clips.bin (analysed/clips.bin is a link through the current set).
  const fs::path set = stepgraph::io::outputSetFolderOf(analysed / "lookup.json");
  fs::rename(set / "clips.bin", set / "clips.bin.old");
  const stepgraph::test::CliResult missing =
      run("synth --table \"" + analysed.string() + "\"" + request + " --out \"" +
          out("missing.bvh").string() + "\"");
  EXPECT_EQ(missing.exitCode, 1) << missing.out;
  EXPECT_NE(missing.out.find("clips.bin is missing"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("stepgraph analyze"), std::string::npos) << missing.out;
  EXPECT_FALSE(fs::exists(out("missing.bvh")));

  // Another analysis' database in its place is stale.
  fs::copy_file(*dir_ / "table" / "clips.bin", set / "clips.bin");
  const stepgraph::test::CliResult stale =
      run("synth --table \"" + analysed.string() + "\"" + request + " --out \"" +
          out("stale.bvh").string() + "\"");
  EXPECT_EQ(stale.exitCode, 1) << stale.out;
  EXPECT_NE(stale.out.find("stale"), std::string::npos) << stale.out;
}

}  // namespace

// synth reads its table's set (lookup.json, outputs.json, clips.bin) and nothing of the data:
// with the data's folders unreadable it synthesises as before. Once it listed the data folders
// (to find each AMC's ASF for the outputs' protection) and read them for nothing. Under root,
// which reads any folder, synth runs as nobody (setpriv) so that the permissions hold.
TEST(SynthData, RunsWithTheDataFoldersUnreadable) {
  STEPGRAPH_REQUIRE_MOCAP();
  ASSERT_TRUE(fs::exists(cliPath())) << cliPath();
  const fs::path dir =
      fs::temp_directory_path() / ("stepgraph-synth-nodata-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "data/127");
  for (const char* f : {"127.asf", "127_04.amc"})
    fs::copy_file(stepgraph::test::mocapDir() / "cmu_asfamc/127" / f, dir / "data/127" / f);
  std::ofstream(dir / "data/MANIFEST.tsv") << "file\tactions\n127/127_04.amc\tstand>walk>run\n";
  const stepgraph::test::CliResult analysed =
      run("analyze \"" + (dir / "data/MANIFEST.tsv").string() + "\" --out \"" +
          (dir / "table").string() + "\"");
  ASSERT_EQ(analysed.exitCode, 0) << analysed.out;
  // Everything the synthesis may touch is open to all; the data is open to nobody.
  fs::permissions(dir, fs::perms::all);
  for (const auto& e : fs::recursive_directory_iterator(dir / "table"))
    if (!e.is_symlink()) fs::permissions(e.path(), fs::perms::all);
  fs::permissions(dir / "table", fs::perms::all);
  fs::permissions(dir / "data/127", fs::perms::none);
  fs::permissions(dir / "data", fs::perms::none);
  const std::string as =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  const fs::path bvh = dir / "walk_run.bvh";
  const std::string command =
      as + "\"" + cliPath().string() + "\" synth --table \"" + (dir / "table").string() +
      "\" --from walk --to run --v-from 1.2 --v-to 3.5 --clamp --out \"" + bvh.string() + "\"";
  const stepgraph::test::CliResult ran = stepgraph::test::runShell(command);
  const std::string& output = ran.out;
  fs::permissions(dir / "data", fs::perms::owner_all);
  fs::permissions(dir / "data/127", fs::perms::owner_all);
  EXPECT_EQ(ran.exitCode, 0) << command << "\n" << output;
  EXPECT_TRUE(fs::exists(bvh)) << output;
  // The data really was closed to it: the same user cannot list the folder.
  fs::permissions(dir / "data", fs::perms::none);
  const int listed =
      std::system((as + "ls \"" + (dir / "data").string() + "\" >/dev/null 2>&1").c_str());
  fs::permissions(dir / "data", fs::perms::owner_all);
  EXPECT_NE(listed, 0) << "the data folder was readable: the test proves nothing";
  fs::remove_all(dir);
}
