// The command line's front end: unknown commands named with the nearest known one, the
// British and American spellings accepted, output formats the writer does not produce refused,
// and the summary's counts as the report gives them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "CliRun.h"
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

// Issue 23: bare `stepgraph` answered "A subcommand is required" and listed nothing.
TEST(FrontEnd, BareCommandListsTheCommands) {
  CliResult r = runCli({});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos) << r.err;
  for (const char* command :
       {"inspect", "analyze", "synth", "measure", "render", "evaluate", "annotate"}) {
    EXPECT_NE(r.err.find(std::string("\n  ") + command + " "), std::string::npos)
        << command << " is not listed:\n"
        << r.err;
  }
  EXPECT_NE(r.err.find("Synthesise a transition"), std::string::npos) << r.err;  // what it does
  // A command of commands does the same.
  r = runCli({"annotate"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("\n  check "), std::string::npos) << r.err;
  // --help is still help.
  r = runCli({"--help"});
  EXPECT_EQ(r.exitCode, 0);
}

// Issue 23: `--otu` was "not expected" (or, with a required option missing, never named).
TEST(FrontEnd, UnknownOptionGetsTheNearestOne) {
  CliResult r = runCli({"synth", "--otu", "x.bvh"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("stepgraph synth: unknown option '--otu'; did you mean '--out'?"),
            std::string::npos)
      << r.err;
  r = runCli({"analyze", "x", "--treads", "2"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("did you mean '--threads'?"), std::string::npos) << r.err;
  // A limit flag falls through from the top level: it is near for every command.
  r = runCli({"inspect", "x.bvh", "--limt", "frames=5"});
  EXPECT_NE(r.err.find("did you mean '--limit'?"), std::string::npos) << r.err;
  // Nothing near: CLI11's own message, no guess.
  r = runCli({"synth", "--zzzzzzzz"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
}

// The synthesis flags come from the option table: its ranges are what they refuse.
TEST(FrontEnd, SynthFlagsAreTheTablesRows) {
  const CliResult help = runCli({"synth", "--help"});
  ASSERT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--seam-halflife FLOAT:in [0.001, 1]"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("LO in (0, 1], HI in [1, 4] (default 0.9:1.1)"), std::string::npos)
      << help.out;
  const fs::path dir =
      fs::temp_directory_path() / ("stepgraph-synthflags-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::string> base = {"synth",
                                         "--table",
                                         dir.string(),
                                         "--from",
                                         "walk",
                                         "--to",
                                         "run",
                                         "--v-from",
                                         "1",
                                         "--v-to",
                                         "2",
                                         "--out",
                                         (dir / "o.bvh").string()};
  auto with = [&base](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
  };
  CliResult r = with({"--time-scale", "0.5:5"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("synthesis.time_scale_max: expected a number in [1, 4], got '5'"),
            std::string::npos)
      << r.err;
  r = with({"--seam-halflife", "0"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("expected a number in [0.001, 1], got '0'"), std::string::npos) << r.err;
  r = with({"--profile", "cubic"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("one of: endpoint, literal, linear"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

#ifdef STEPGRAPH_HAVE_RENDERER
TEST(FrontEnd, UnknownRenderFormIsNamedToo) {
  const CliResult r = runCli({"render", "bar", "--table", "t"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("stepgraph render: unknown command 'bar'; did you mean 'bars'?"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("commands: bars, bands, grid, skeleton"), std::string::npos) << r.err;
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

// --help states every numeric range as people write it: "> 0", "in [1, 40]", ">= 0", never the
// 300 digits std::to_string gives 1e300 nor six decimals of zeros.
TEST(FrontEnd, HelpStatesRangesAsPeopleReadThem) {
  std::vector<std::vector<std::string>> commands = {
      {"analyze"}, {"synth"}, {"evaluate"}, {"inspect"}, {"annotate", "check"}};
#ifdef STEPGRAPH_HAVE_RENDERER
  for (const char* form : {"bars", "bands", "skeleton"}) commands.push_back({"render", form});
#endif
  const std::regex longNumber("[0-9]{7,}|\\.000000");
  for (std::vector<std::string> args : commands) {
    args.push_back("--help");
    const CliResult r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << args.front() << ": " << r.err;
    std::smatch m;
    EXPECT_FALSE(std::regex_search(r.out, m, longNumber))
        << args.front() << " --help prints '" << m.str() << "':\n"
        << r.out;
  }
  const CliResult inspect = runCli({"inspect", "--help"});
  EXPECT_NE(inspect.out.find("FINITE > 0"), std::string::npos) << inspect.out;  // --frame-time
  EXPECT_NE(inspect.out.find(">= 0"), std::string::npos) << inspect.out;        // --frame
  // The checks still refuse what the help says they refuse.
  const CliResult negative = runCli({"inspect", "x.bvh", "--frame", "-1"});
  EXPECT_EQ(negative.exitCode, 2);
  EXPECT_NE(negative.err.find("expected a whole number >= 0"), std::string::npos) << negative.err;
  const CliResult zero = runCli({"inspect", "x.bvh", "--frame-time", "0"});
  EXPECT_EQ(zero.exitCode, 2);
  EXPECT_NE(zero.err.find("expected a number > 0"), std::string::npos) << zero.err;
}

// Every command that analyses reads --config, the same way (frontend/AnalysisFlags.h): a config
// with an unknown key is a usage error naming the command, the file and the key, before any
// take is read.
TEST(FrontEnd, EveryCommandThatAnalysesTakesConfig) {
  const fs::path dir =
      fs::temp_directory_path() / ("stepgraph-config-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path config = dir / "typo.json";
  std::ofstream(config) << "{\"contact\": {\"on_sped_mps\": 0.3}}\n";
  std::ofstream(dir / "x.bvh") << "";  // render skeleton checks that its files exist
  const std::string c = config.string(), data = dir.string();
  std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"analyze", {"analyze", data, "--out", (dir / "out").string(), "--config", c}},
      {"evaluate", {"evaluate", data, "--out", (dir / "e.md").string(), "--config", c}},
      {"annotate", {"annotate", "check", (dir / "a.json").string(), data, "--config", c}},
      {"inspect", {"inspect", (dir / "x.bvh").string(), "--contacts", "--config", c}},
  };
#ifdef STEPGRAPH_HAVE_RENDERER
  commands.push_back({"render skeleton",
                      {"render", "skeleton", (dir / "x.bvh").string(), "--out",
                       (dir / "x.png").string(), "--config", c}});
#endif
  for (const auto& [name, args] : commands) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find("stepgraph " + name + ": config: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("on_sped_mps"), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find("typo.json"), std::string::npos) << name << ": " << r.err;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stepgraph::test
