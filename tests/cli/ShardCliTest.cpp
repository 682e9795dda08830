// `analyze --shard I/N` and `merge` end to end (docs/sharding.md): the shared corpus analysed
// once as one process and once as three shards run side by side by xargs -P (as the guide's
// local example runs them), merged, and compared with the one-process output set file by file;
// and the errors a merge gives for folders that are not the shards of one run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "CliRun.h"
#include "TestData.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using stepgraph::test::cliPath;
using stepgraph::test::CliResult;
using stepgraph::test::mocapDir;
using stepgraph::test::readText;
using stepgraph::test::runCli;
using stepgraph::test::runShell;
using stepgraph::test::shellQuote;
using stepgraph::test::tempDir;
using stepgraph::test::writeText;

// Every number of `a` within 1e-9 of `b`'s, every other value equal, the run's creation time
// aside: the graph statistics (means, bands, std, counts), the bounds and the clip index.
void expectJsonClose(const json& a, const json& b, const std::string& where, int& numbers) {
  if (a.is_number() && b.is_number()) {
    ++numbers;
    EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-9) << where;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << where;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (it.key() == "created_utc") continue;
      ASSERT_TRUE(b.contains(it.key())) << where << "." << it.key();
      expectJsonClose(it.value(), b[it.key()], where + "." + it.key(), numbers);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (size_t i = 0; i < a.size(); ++i)
      expectJsonClose(a[i], b[i], where + "[" + std::to_string(i) + "]", numbers);
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// report.md without the lines that say when and how fast the run was.
std::string reportWithoutTimes(const std::string& report) {
  std::istringstream in(report);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("- software: ", 0) == 0 || line.rfind("- analysis time", 0) == 0 ||
        line.rfind("- load time", 0) == 0)
      continue;
    out += line + "\n";
  }
  return out;
}

class ShardCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = tempDir(); }
  fs::path dir_;
};

TEST_F(ShardCli, ThreeShardsRunInParallelMergeIntoTheOneProcessOutputSet) {
  STEPGRAPH_REQUIRE_MOCAP();
  // The same dataset argument for both runs (the report and the clip database name it), and
  // output folders at the same depth (lookup.json names the takes relative to its folder).
  const std::string manifest = (mocapDir() / "MANIFEST.tsv").string();
  const CliResult one = runCli({"analyze", manifest, "--out", (dir_ / "one").string()});
  ASSERT_EQ(one.exitCode, 0) << one.err;

  // Three independent processes at once, as a scheduler runs them.
  const CliResult shards =
      runShell("printf '0\\n1\\n2\\n' | xargs -P 3 -I{} " + shellQuote(cliPath()) + " analyze " +
               shellQuote(manifest) + " --shard {}/3 --out " +
               shellQuote((dir_ / "shard-").string()) + "{}");
  ASSERT_EQ(shards.exitCode, 0) << shards.out;
  int held = 0;
  for (int i = 0; i < 3; ++i) {
    const fs::path folder = dir_ / ("shard-" + std::to_string(i));
    const json m = json::parse(readText(folder / "shard.json"));
    EXPECT_EQ(m["shard"].get<int>(), i);
    EXPECT_EQ(m["of"].get<int>(), 3);
    EXPECT_EQ(m["planned_takes"].get<int>(), 97);
    for (const json& t : m["takes"]) EXPECT_EQ(t.get<int>() % 3, i);
    held += static_cast<int>(m["takes"].size());
    // A shard folder is an output set (written whole, switched at once).
    EXPECT_TRUE(fs::exists(folder / "outputs.json"));
    EXPECT_TRUE(fs::is_regular_file(folder / "takes.bin"));
    EXPECT_TRUE(fs::is_regular_file(folder / "clips.bin"));
  }
  EXPECT_EQ(held, 97);
  // docs/sharding.md's GNU parallel form, where parallel is installed: the same shards.
  if (runShell("command -v parallel").exitCode == 0) {
    const CliResult gnu = runShell("parallel -j 3 " + shellQuote(cliPath()) + " analyze " +
                                   shellQuote(manifest) + " --threads 1 --shard {}/3 --out " +
                                   shellQuote((dir_ / "gnu-").string()) + "{} ::: 0 1 2");
    ASSERT_EQ(gnu.exitCode, 0) << gnu.out;
    for (int i = 0; i < 3; ++i) {
      for (const char* name : {"takes.bin", "clips.bin"}) {
        const fs::path a = dir_ / ("shard-" + std::to_string(i)) / name;
        const fs::path b = dir_ / ("gnu-" + std::to_string(i)) / name;
        EXPECT_TRUE(readText(a) == readText(b)) << a << " and " << b << " differ";
      }
    }
  } else {
    std::cout << "[ note ] GNU parallel is not installed: its form of the shards not run\n";
  }

  // Given in another order than their numbers: the merge orders them itself.
  const CliResult merged =
      runCli({"merge", (dir_ / "shard-2").string(), (dir_ / "shard-0").string(),
              (dir_ / "shard-1").string(), "--out", (dir_ / "all").string()});
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  // The summary analyze prints, to the letter (its output folder aside).
  std::string summary = one.out;
  const std::string oneDir = (dir_ / "one").string(), allDir = (dir_ / "all").string();
  summary.replace(summary.find(oneDir), oneDir.size(), allDir);
  EXPECT_EQ(merged.out, summary);
  EXPECT_EQ(merged.err, one.err);

  // Steps, gait, graphs and the clip database: byte for byte.
  for (const char* name : {"steps.csv", "gait.csv", "graphs.csv", "clips.bin"}) {
    const std::string a = readText(dir_ / "one" / name), b = readText(dir_ / "all" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(a == b) << name << " differs (" << a.size() << " and " << b.size() << " bytes)";
  }
  // lookup.json: every number within 1e-9 (they are equal: the same doubles assembled in the
  // same order), everything else equal, the creation time aside.
  const json tableOne = json::parse(readText(dir_ / "one" / "lookup.json"));
  const json tableAll = json::parse(readText(dir_ / "all" / "lookup.json"));
  int numbers = 0;
  expectJsonClose(tableOne, tableAll, "lookup.json", numbers);
  EXPECT_GT(numbers, 10000);
  ASSERT_FALSE(tableAll["graphs"].empty());
  EXPECT_EQ(reportWithoutTimes(readText(dir_ / "one" / "report.md")),
            reportWithoutTimes(readText(dir_ / "all" / "report.md")));
  // The set's list: the same files, the same sizes and hashes where no time is written.
  const json listOne = json::parse(readText(dir_ / "one" / "outputs.json"));
  const json listAll = json::parse(readText(dir_ / "all" / "outputs.json"));
  ASSERT_EQ(listOne["files"].size(), listAll["files"].size());
  for (size_t i = 0; i < listOne["files"].size(); ++i) {
    const json& a = listOne["files"][i];
    const json& b = listAll["files"][i];
    EXPECT_EQ(a["name"], b["name"]);
    const std::string name = a["name"].get<std::string>();
    if (name != "lookup.json" && name != "report.md") {
      EXPECT_EQ(a, b) << name;
    }
  }

  // The merged table synthesises what the one-process table does.
  auto synth = [&](const std::string& table) {
    const fs::path bvh = dir_ / (table + ".bvh");
    const CliResult r =
        runCli({"synth", "--table", (dir_ / table).string(), "--from", "walk", "--to", "run",
                "--v-from", "1.3", "--v-to", "3.8", "--out", bvh.string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return readText(bvh);
  };
  const std::string fromOne = synth("one");
  EXPECT_FALSE(fromOne.empty());
  EXPECT_TRUE(fromOne == synth("all"));

  // A merge never writes over a shard it reads (its set would switch away from the shard).
  const CliResult onto =
      runCli({"merge", (dir_ / "shard-0").string(), (dir_ / "shard-1").string(),
              (dir_ / "shard-2").string(), "--out", (dir_ / "shard-0").string()});
  EXPECT_EQ(onto.exitCode, 1);
  EXPECT_NE(onto.err.find("refusing to overwrite an input"), std::string::npos) << onto.err;
  EXPECT_TRUE(fs::exists(dir_ / "shard-0" / "shard.json"));
}

// A manifest of `rows` takes whose files do not exist: every take fails to load, so shards are
// quick to make on constructed data, and each shard still writes its folder.
fs::path missingTakesManifest(const fs::path& dir, int rows, const std::string& name) {
  fs::create_directories(dir);
  std::string text = "file\tactions\tparticipant\n";
  for (int i = 0; i < rows; ++i) text += "take" + std::to_string(i) + ".bvh\twalk>run\tp\n";
  writeText(dir / name, text);
  return dir / name;
}

TEST_F(ShardCli, MergeRefusesFoldersThatAreNotTheShardsOfOneRun) {
  const std::string manifest = missingTakesManifest(dir_ / "data", 5, "MANIFEST.tsv").string();
  auto shard = [&](const std::string& spec, const std::string& out,
                   std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"analyze", manifest, "--shard",
                                  spec,      "--out",  (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // Each failed take is reported by the shard that ran it.
    EXPECT_NE(r.err.find("skipped: "), std::string::npos) << r.err;
    return (dir_ / out).string();
  };
  const std::string s0 = shard("0/2", "s0"), s1 = shard("1/2", "s1");
  auto merge = [&](std::vector<std::string> dirs) {
    std::vector<std::string> args{"merge"};
    args.insert(args.end(), dirs.begin(), dirs.end());
    args.push_back("--out");
    args.push_back((dir_ / "merged").string());
    return runCli(args);
  };
  auto expectRefused = [&](const CliResult& r, const std::string& says) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "merged"));
  };

  // Both shards: they merge (and, every take having failed, nothing is measured: analyze's
  // exit 1 and message, each failure reported once, in manifest order).
  const CliResult both = merge({s1, s0});
  EXPECT_EQ(both.exitCode, 1);
  EXPECT_NE(both.err.find("no transition was analysed"), std::string::npos) << both.err;
  const CliResult oneProcess = runCli({"analyze", manifest, "--out", (dir_ / "one").string()});
  EXPECT_EQ(oneProcess.exitCode, 1);
  // The same failures, once each, in manifest order, as analyze reports them.
  std::string asAnalyze = both.err;
  for (size_t at; (at = asAnalyze.find("stepgraph merge:")) != std::string::npos;)
    asAnalyze.replace(at, 16, "stepgraph analyze:");
  EXPECT_EQ(asAnalyze, oneProcess.err);

  expectRefused(merge({s0}), "shard 1/2 missing");
  expectRefused(merge({s0, s0, s1}), s0 + " and " + s0 + " are both shard 0/2");
  // Another shard count, another config, another corpus.
  expectRefused(merge({s0, shard("1/3", "third")}), "shards of different runs do not merge");
  expectRefused(merge({s0, shard("1/2", "nomirror", {"--no-mirror"})}),
                "run with another analysis config");
  const std::string other = missingTakesManifest(dir_ / "other", 6, "MANIFEST.tsv").string();
  const CliResult otherShard =
      runCli({"analyze", other, "--shard", "1/2", "--out", (dir_ / "othercorpus").string()});
  ASSERT_EQ(otherShard.exitCode, 0) << otherShard.err;
  expectRefused(merge({s0, (dir_ / "othercorpus").string()}), "of another dataset");
  // The corpus changed between the shards' runs: the manifest's bytes are in the fingerprint.
  writeText(manifest, readText(manifest) + "# a comment\n");
  expectRefused(merge({s0, shard("1/2", "later")}), "changed in between");
  // The annotations the shards applied, changed before the merge.
  const fs::path annotations = dir_ / "annotations.json";
  writeText(annotations, R"({"schema": "stepgraph.annotations/1", "takes": {}})");
  const std::string a0 = shard("0/2", "a0", {"--annotations", annotations.string()});
  const std::string a1 = shard("1/2", "a1", {"--annotations", annotations.string()});
  expectRefused(merge({a0, s1}), "run with other annotations");
  writeText(annotations, R"({"schema": "stepgraph.annotations/1", "takes": {}} )");
  expectRefused(merge({a0, a1}), "annotations " + annotations.string() + " changed since");
  // Not a shard folder at all, and a shard's records damaged.
  expectRefused(merge({s0, (dir_ / "data").string()}), "not a shard folder");
  const fs::path records = fs::read_symlink(fs::path(s1) / "takes.bin");
  const fs::path recordsFile = fs::path(s1) / records;
  std::string bytes = readText(recordsFile);
  ASSERT_GT(bytes.size(), 40u);
  bytes[30] = static_cast<char>(bytes[30] ^ 0x5a);
  fs::remove(recordsFile);
  writeText(recordsFile, bytes);
  expectRefused(merge({s0, s1}), "takes.bin: checksum mismatch");

  // Bad --shard values are usage errors that say what is expected.
  for (const char* bad : {"2/2", "-1/2", "1/0", "1", "a/2", "1/2/3", ""}) {
    const CliResult r =
        runCli({"analyze", manifest, "--shard", bad, "--out", (dir_ / "bad").string()});
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_NE(r.err.find("expected"), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << bad;
  }
}

}  // namespace
