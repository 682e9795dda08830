// The commands on hostile input and hostile output paths, end to end (docs/reliability.md):
// JSON that stays valid whatever the files hold, limits raised by --limit, NaN options refused,
// outputs that would destroy an input refused, a full disk during analyze that leaves the
// previous output set as it was, config typos, symlink cycles and Latin-1 file names.

#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>

#include "CliRun.h"
#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;

fs::path hostile(const std::string& relative) {
  return test::sourceDir() / "tests" / "data" / "hostile" / relative;
}

fs::path fixtureBvh() {
  return test::sourceDir() / "tests" / "data" / "bvh" / "mixed_orders.bvh";
}

TEST(Reliability, InspectJsonStaysValidOnAnyBytes) {
  // These aborted `inspect --json` (exit 134, nlohmann type_error 316).
  const auto r =
      runCli({"inspect", "--json", hostile("bvh/invalid-utf8.bvh").string(),
              hostile("bvh/random-bytes.bvh").string(), hostile("bvh/utf16le.bvh").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  const json all = json::parse(r.out);  // throws on invalid UTF-8 or invalid JSON
  ASSERT_EQ(all.size(), 3u) << "one bad file never loses the rest";
  for (const auto& o : all) {
    EXPECT_FALSE(o["ok"].get<bool>());
    EXPECT_NE(o["error"].get<std::string>().find(o["file"].get<std::string>()), std::string::npos);
  }
  EXPECT_NE(all[0]["error"].get<std::string>().find("\\xff"), std::string::npos);
}

TEST(Reliability, Latin1JointNamesReadAndPrintAsReplacementCharacters) {
  const auto r = runCli({"inspect", "--json", hostile("bvh/latin1-joint-names.bvh").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json all = json::parse(r.out);
  EXPECT_EQ(all[0]["joints"][0]["name"],
            "H\xEF\xBF\xBD"
            "fte");
}

TEST(Reliability, LimitsAreRaisedByTheLimitFlag) {
  const std::string file = fixtureBvh().string();  // 3 frames
  auto r = runCli({"inspect", "--limit", "frames=2", file});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--limit frames="), std::string::npos) << r.err;
  r = runCli({"inspect", file, "--limit", "frames=3"});  // after the subcommand too
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runCli({"inspect", "--limit", "nosuch=3", file});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("unknown limit 'nosuch'"), std::string::npos) << r.err;
  r = runCli({"--list-limits"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, limitsMarkdown());
}

TEST(Reliability, NanIsNotANumberForAnyOption) {
  const std::string file = fixtureBvh().string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"inspect", "--unit-scale", "nan", file},
        {"inspect", "--frame-time", "nan", file},
        {"inspect", "--frame-time", "inf", file},
        {"inspect", "--unit-scale", "1e300", file}}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << args[2] << " " << args[3] << ": " << r.err;
  }
}

TEST(Reliability, OutputsThatWouldReplaceAnInputAreRefused) {
  const fs::path dir = test::tempDir();
  fs::create_directories(dir / "tables");
  const fs::path table = dir / "tables" / "lookup.json";  // its take: ../bvh/...
  fs::copy_file(hostile("tables/valid.json"), table);
  fs::create_directories(dir / "bvh");
  fs::copy_file(hostile("bvh/latin1-joint-names.bvh"), dir / "bvh" / "latin1-joint-names.bvh");
  const std::string before = io::readFileText(table);
  const std::vector<std::string> request{"synth", "--table", table.string(), "--from", "walk",
                                         "--to",  "run",     "--v-from",     "1.2",    "--v-to",
                                         "3"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = request;
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
  };
  // --out over the table: not a .bvh, a usage error before anything is read.
  auto r = with({"--out", table.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("synth writes BVH only"), std::string::npos) << r.err;
  // --report over the table: a JSON name, refused as the input it is.
  r = with({"--out", (dir / "x.bvh").string(), "--report", table.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  r = with({"--out", (dir / "x.bvh").string(), "--report", (dir / "x.bvh").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--report"), std::string::npos) << r.err;
  // A take of the table, through a symbolic link.
  fs::create_symlink(dir / "bvh" / "latin1-joint-names.bvh", dir / "alias.bvh");
  r = with({"--out", (dir / "alias.bvh").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  EXPECT_EQ(io::readFileText(table), before);
  EXPECT_FALSE(fs::exists(dir / "x.bvh"));

  // evaluate --out MANIFEST.tsv.
  const std::string manifest = "file\tactions\n" + fixtureBvh().string() + "\twalk>run\n";
  io::writeFileAtomic(dir / "MANIFEST.tsv", manifest);
  r = runCli({"evaluate", "--allow-outside-manifest", (dir / "MANIFEST.tsv").string(), "--out",
              (dir / "MANIFEST.tsv").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  EXPECT_EQ(io::readFileText(dir / "MANIFEST.tsv"), manifest);
}

TEST(Reliability, AConfigTakeTheDatasetDoesNotHaveIsATypo) {
  const fs::path dir = test::tempDir();
  io::writeFileAtomic(dir / "MANIFEST.tsv",
                      "file\tactions\n" + fixtureBvh().string() + "\twalk>run\n");
  io::writeFileAtomic(dir / "config.json",
                      "{\"takes\": {\"mixed_order.bvh\": {\"min_flight_s\": 0.05}}}");
  const auto r =
      runCli({"analyze", "--allow-outside-manifest", (dir / "MANIFEST.tsv").string(), "--config",
              (dir / "config.json").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "config.json").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("takes.mixed_order.bvh: no take with this id"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Reliability, FolderModeFollowsNoSymlinkCycleAndSkipsLatin1Names) {
  const fs::path dir = test::tempDir();
  fs::create_directories(dir / "data" / "a");
  fs::copy_file(fixtureBvh(), dir / "data" / "take.bvh");
  fs::create_symlink("..", dir / "data" / "a" / "up");        // took the take 41 times
  fs::create_symlink("take.bvh", dir / "data" / "same.bvh");  // one file, two names
  fs::copy_file(fixtureBvh(), dir / "data" / "caf\xE9.bvh");  // wrote no output at all
  const auto r =
      runCli({"analyze", "--json", (dir / "data").string(), "--out", (dir / "out").string()});
  const json j = json::parse(r.out);
  EXPECT_EQ(j["takes_loaded"], 1) << r.out;
  ASSERT_EQ(j["load_failures"].size(), 1u) << r.out;
  EXPECT_NE(j["load_failures"][0].get<std::string>().find("not valid UTF-8"), std::string::npos);
  // The run went to its end (the Latin-1 name once stopped it); the fixture measures no
  // transition, so nothing is written, and the summary says so.
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no transition was analysed"), std::string::npos) << r.err;
  EXPECT_TRUE(j["outputs"].empty()) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "lookup.json"));
}

TEST(Reliability, AFullDiskDuringAnalyzeLeavesThePreviousSetUnchanged) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const fs::path out = dir / "out";
  const std::string manifest = (test::mocapDir() / "MANIFEST.tsv").string();
  auto first = runCli({"analyze", manifest, "--out", out.string()});
  ASSERT_EQ(first.exitCode, 0) << first.err;
  // The set's files as readers see them (out/NAME, links through the current set).
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename().string()[0] == '.') continue;
    before[e.path().filename().string()] = io::readFileText(e.path());
  }
  ASSERT_EQ(before.size(), 7u)
      << "lookup.json, steps.csv, graphs.csv, gait.csv, report.md, clips.bin, outputs.json";
  ASSERT_EQ(before.count("clips.bin"), 1u);
  // The second run may write 64 KiB per file (lookup.json needs 550 KiB): write() fails with
  // EFBIG, as it would with ENOSPC on a full disk. SIGXFSZ ignored, so the process sees the
  // error instead of being killed. --no-mirror changes every output, so a mix would show.
  const std::string command = "ulimit -f 64; trap '' XFSZ; exec " +
                              test::shellQuote(test::cliPath()) + " analyze --no-mirror " +
                              test::shellQuote(manifest) + " --out " +
                              test::shellQuote(out.string());
  const test::CliResult ran = test::runShell(command);
  const std::string& output = ran.out;
  EXPECT_EQ(ran.exitCode, 1) << output;
  EXPECT_NE(output.find("cannot write the outputs"), std::string::npos) << output;
  std::map<std::string, std::string> after;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
        << "a temporary file is left behind: " << e.path();
  }
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename().string()[0] == '.') continue;
    after[e.path().filename().string()] = io::readFileText(e.path());
  }
  EXPECT_EQ(after.size(), before.size());
  for (const auto& [name, content] : before) {
    EXPECT_TRUE(after[name] == content) << name << " changed";
  }
  // And synth still reads the previous, complete set.
  const auto synth =
      runCli({"synth", "--table", out.string(), "--from", "walk", "--to", "run", "--v-from", "1.3",
              "--v-to", "3.8", "--out", (dir / "walk_run.bvh").string(), "-q"});
  EXPECT_EQ(synth.exitCode, 0) << synth.err;
  // The clip database is one of synth's inputs too: its report may not replace it.
  const auto overDatabase =
      runCli({"synth", "--table", out.string(), "--from", "walk", "--to", "run", "--v-from", "1.3",
              "--v-to", "3.8", "--out", (dir / "again.bvh").string(), "--report",
              (out / "clips.bin").string()});
  EXPECT_EQ(overDatabase.exitCode, 1) << overDatabase.err;
  EXPECT_NE(overDatabase.err.find("is the input"), std::string::npos) << overDatabase.err;
  EXPECT_TRUE(io::readFileText(out / "clips.bin") == before["clips.bin"]);
  EXPECT_FALSE(fs::exists(dir / "again.bvh"));
}

}  // namespace
}  // namespace stepgraph
