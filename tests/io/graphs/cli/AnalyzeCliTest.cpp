// `stepgraph analyze` end to end: the shared real takes (../shared/mocap), the four outputs and
// their headers, exit codes, bad takes.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "TestData.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/GaitCsv.h"
#include "stepgraph/io/LookupTableJson.h"

namespace stepgraph::io {
namespace {

namespace fs = std::filesystem;
using test::readText;

struct CliRun {
  int exitCode = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the real executable; stdout and stderr go to files (stderr is not a terminal, so no
// progress bar).
CliRun stepgraph(const std::string& args, const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = std::string("'") + STEPGRAPH_CLI_PATH + "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readText(out);
  r.err = readText(err);
  return r;
}

fs::path sharedManifest() {
  return test::mocapDir() / "MANIFEST.tsv";
}

std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

TEST(AnalyzeCli, SharedTakesGiveTheFourOutputs) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path manifest = sharedManifest();
  const fs::path dir = test::tempDir();
  const CliRun r =
      stepgraph("analyze '" + manifest.string() + "' --out '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "progress bar drawn on a non-terminal";
  EXPECT_NE(r.out.find("measured graphs"), std::string::npos) << r.out;
  for (const char* f : {"lookup.json", "steps.csv", "graphs.csv", "gait.csv", "report.md"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / f)) << f;
  }
  EXPECT_EQ(firstLine(readText(dir / "out" / "gait.csv")), gaitCsvHeader());
  EXPECT_EQ(firstLine(readText(dir / "out" / "steps.csv")),
            "take,participant,origin,target,step,aligned_step,kept,foot,start_frame,end_frame,"
            "start_s,end_s,speed_mps,class,capture,mirrored,rest,edited");
  EXPECT_EQ(firstLine(readText(dir / "out" / "graphs.csv")),
            "origin,target,aligned_step,mean_mps,min_mps,max_mps,std_mps,count,derived,takes");
  const LookupTable table = readLookupTable(dir / "out" / "lookup.json");
  EXPECT_FALSE(table.graphs.empty());
  EXPECT_NE(table.findGraph("walk", "run"), nullptr);  // 127_04 is in the samples
  EXPECT_FALSE(table.clips.empty());
  const std::string steps = readText(dir / "out" / "steps.csv");
  EXPECT_NE(steps.find("#mirror,"), std::string::npos);  // mirrored by default
  const std::string report = readText(dir / "out" / "report.md");
  EXPECT_NE(report.find("# stepgraph analysis report"), std::string::npos);
  EXPECT_NE(report.find("### walk > run"), std::string::npos);
}

TEST(AnalyzeCli, JsonSummaryAndNoMirror) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path manifest = sharedManifest();
  const fs::path dir = test::tempDir();
  const CliRun r = stepgraph("analyze '" + manifest.string() + "' --out '" + dir.string() +
                                 "/o' --json --no-mirror --no-resample",
                             dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("transitions_analysed").get<int>(), 0);
  EXPECT_FALSE(j.at("graphs").empty());
  EXPECT_EQ(j.at("outputs").size(), 6u);
  for (const auto& name : j.at("outputs"))
    EXPECT_TRUE(fs::exists(dir / "o" / name.get<std::string>()));
  EXPECT_EQ(readText(dir / "o" / "steps.csv").find("#mirror"), std::string::npos);
  const LookupTable table = readLookupTable(dir / "o" / "lookup.json");
  EXPECT_EQ(table.provenance.parameters.at("analysis.mirror"), "false");
  EXPECT_EQ(table.provenance.parameters.at("analysis.resample"), "false");
}

TEST(AnalyzeCli, BadTakeIsReportedAndSkipped) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  {
    std::ofstream m(dir / "MANIFEST.tsv");
    m << "file\tactions\tparticipant\n"
      << (test::mocapDir() / "cmu_asfamc/127/127_04.amc").string() << "\tstand>walk>run\tp127\n"
      << "broken.bvh\twalk>run\tp1\n"
      << "bad_row.bvh\twalk>>run\tp1\n";
    std::ofstream b(dir / "broken.bvh");
    b << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n";
  }
  // The shared take by its absolute path: allowed by the flag.
  const CliRun r =
      stepgraph("analyze --allow-outside-manifest '" + (dir / "MANIFEST.tsv").string() +
                    "' --out '" + (dir / "out").string() + "'",
                dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("broken.bvh:4:"), std::string::npos) << r.err;  // the reader's line
  EXPECT_NE(r.err.find("MANIFEST.tsv:4: "), std::string::npos) << r.err;
  const std::string report = readText(dir / "out" / "report.md");
  EXPECT_NE(report.find("## Load failures"), std::string::npos);
  EXPECT_NE(report.find("broken.bvh"), std::string::npos);
  EXPECT_NE(readLookupTable(dir / "out" / "lookup.json").findGraph("walk", "run"), nullptr);
}

TEST(AnalyzeCli, ExitCodes) {
  const fs::path dir = test::tempDir();
  // No transition at all: 1.
  if (!test::mocapDir().empty()) {
    std::ofstream m(dir / "single.tsv");
    m << "file\tactions\n" << (test::mocapDir() / "cmu_bvh/02/02_01.bvh").string() << "\twalk\n";
    m.close();
    const CliRun r =
        stepgraph("analyze --allow-outside-manifest '" + (dir / "single.tsv").string() +
                      "' --out '" + (dir / "o1").string() + "'",
                  dir);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("no transition was analysed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o1" / "steps.csv"));  // a failed run writes nothing
  } else if (test::dataRequired()) {
    ADD_FAILURE() << test::missingDataMessage();  // CI must not test less
  }
  // Missing input: 1, with the path named.
  CliRun r = stepgraph(
      "analyze '" + (dir / "nope.tsv").string() + "' --out '" + dir.string() + "/o2'", dir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("nope.tsv"), std::string::npos) << r.err;
  // Usage errors: 2.
  EXPECT_EQ(stepgraph("analyze", dir).exitCode, 2);
  EXPECT_EQ(stepgraph("analyze '" + (dir / "x.tsv").string() + "'", dir).exitCode, 2);  // no --out
  EXPECT_EQ(stepgraph("analyze a.tsv --out o --bogus", dir).exitCode, 2);
  {
    std::ofstream c(dir / "bad.json");
    c << "{\"contact\": {\"on_sped_mps\": 0.5}}";
  }
  r = stepgraph("analyze a.tsv --out o --config '" + (dir / "bad.json").string() + "'", dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("contact.on_sped_mps"), std::string::npos) << r.err;
}

// resources/config/default.json documents every key. Its structure must match what the build
// prints (no key missing, none unknown) and the method's own sections must hold the defaults;
// the step detector's values are tuned by their owner and only need to parse (the file says
// --print-config prints the current ones).
TEST(AnalyzeCli, PrintConfigMatchesTheBundledDefaults) {
  const fs::path dir = test::tempDir();
  const CliRun r = stepgraph("analyze --print-config", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  const nlohmann::json bundled = nlohmann::json::parse(
      readText(test::sourceDir() / "resources" / "config" / "default.json"), nullptr, true, true);
  const char* hint =
      "resources/config/default.json is out of date: regenerate it with "
      "`stepgraph analyze --print-config > resources/config/default.json`";
  ASSERT_TRUE(bundled.is_object());
  for (const auto& section : printed.items()) {
    ASSERT_TRUE(bundled.contains(section.key())) << section.key() << ": " << hint;
    if (!section.value().is_object()) continue;
    for (const auto& key : section.value().items()) {
      EXPECT_TRUE(bundled[section.key()].contains(key.key()))
          << section.key() << "." << key.key() << " missing: " << hint;
    }
    for (const auto& key : bundled[section.key()].items()) {
      EXPECT_TRUE(section.value().contains(key.key()))
          << section.key() << "." << key.key() << " unknown: " << hint;
    }
  }
  for (const char* own : {"analysis", "table_i", "phases", "takes"}) {
    EXPECT_EQ(printed[own], bundled[own]) << own << ": " << hint;
  }
  // The file is a valid config: analysing with it changes nothing but the step values.
  const CliRun again =
      stepgraph("analyze --print-config --config '" +
                    (test::sourceDir() / "resources/config/default.json").string() + "'",
                dir);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["table_i"], printed["table_i"]);
}

}  // namespace
}  // namespace stepgraph::io
