// The command line's front end: unknown commands named with the nearest known one, the
// British and American spellings accepted, output formats the writer does not produce refused,
// and the summary's counts as the report gives them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "CliRunner.h"
#include "TestData.h"

namespace stepgraph::test {
namespace {

namespace fs = std::filesystem;

TEST(FrontEnd, UnknownCommandIsNamedWithTheNearestOne) {
  CliResult r = runCli({"anlyze", "x"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("unknown command 'anlyze'; did you mean 'analyze'?"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("commands: inspect, analyze, synth, measure, render, evaluate"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos) << r.err;

  // Nothing near: the commands are listed, no guess is made.
  r = runCli({"foo"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("unknown command 'foo' (commands:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;

  // A prefix is the command it starts.
  r = runCli({"eval"});
  EXPECT_NE(r.err.find("did you mean 'evaluate'?"), std::string::npos) << r.err;
}

#ifdef STEPGRAPH_HAVE_RENDERER
TEST(FrontEnd, UnknownRenderFormIsNamedToo) {
  const CliResult r = runCli({"render", "bar", "--table", "t"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("stepgraph render: unknown command 'bar'; did you mean 'bars'?"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("commands: bars, bands, skeleton"), std::string::npos) << r.err;
}
#endif

TEST(FrontEnd, BritishAndAmericanSpellingsAreAliases) {
  CliResult r = runCli({"analyse", "--help"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("Usage: stepgraph analyze"), std::string::npos) << r.out;
  for (const char* spelling : {"synthesize", "synthesise"}) {
    r = runCli({spelling, "--help"});
    EXPECT_EQ(r.exitCode, 0) << spelling << r.err;
    EXPECT_NE(r.out.find("Usage: stepgraph synth"), std::string::npos) << spelling << r.out;
  }
  // An alias runs the command itself: the same usage error as `analyze` without input.
  EXPECT_EQ(runCli({"analyse", "--out", "o"}).exitCode, runCli({"analyze", "--out", "o"}).exitCode);
}

TEST(FrontEnd, SynthRefusesAnOutputItDoesNotWrite) {
  const fs::path dir = tempDir();
  const fs::path fbx = dir / "s.fbx";
  // The format is checked with the arguments, before the table is read.
  const CliResult r = runCli({"synth", "--table", dir.string(), "--from", "walk", "--to", "run",
                              "--v-from", "1.2", "--v-to", "3.5", "--out", fbx.string()});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("synth writes BVH only (supported: .bvh)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(fbx));
}

TEST(FrontEnd, AnalyzeCountsCapturesAsTheReportDoes) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = tempDir();
  const CliResult r =
      runCli({"analyze", (mocapDir() / "MANIFEST.tsv").string(), "--out", (dir / "o").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The report's "takes analysed" row counts captures, not captures plus mirrored copies.
  std::ifstream in(dir / "o" / "report.md");
  std::string line, reportCount;
  while (std::getline(in, line)) {
    if (line.rfind("| takes analysed | ", 0) == 0) {
      reportCount = line.substr(19, line.find(" |", 19) - 19);
    }
  }
  ASSERT_FALSE(reportCount.empty());
  EXPECT_NE(r.out.find("analysed " + reportCount + " takes and their " + reportCount +
                       " mirrored copies"),
            std::string::npos)
      << r.out << " (report: " << reportCount << ")";
}

}  // namespace
}  // namespace stepgraph::test
