// Sharded analysis in the pipeline (pipeline/Shard.h): the shard spec, three shards of the shared
// corpus written and merged back into the analysis a one-process run gives (steps identical,
// graph statistics within 1e-9), and the merge's refusals on constructed shard folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/GaitCsv.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/pipeline/Shard.h"

namespace {

namespace fs = std::filesystem;
using namespace stepgraph;
using pipeline::ShardSpec;

TEST(ShardSpec, ParsesZeroBasedIndexOfCount) {
  const ShardSpec s = pipeline::parseShardSpec("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_TRUE(s.holds(5));
  EXPECT_FALSE(s.holds(6));
  EXPECT_EQ(pipeline::parseShardSpec("0/1").count, 1);
  for (const char* bad : {"3/3", "-1/3", "1/0", "0/-2", "1", "/3", "1/", "a/3", "1/3x", " 1/3",
                          "1/3/3", "99999999999/3", ""}) {
    EXPECT_THROW(pipeline::parseShardSpec(bad), std::invalid_argument) << bad;
  }
  try {
    pipeline::parseShardSpec("3/3");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0 <= I < N"), std::string::npos) << e.what();
  }
}

void expectSameAnalysis(const pipeline::DatasetAnalysis& a, const pipeline::DatasetAnalysis& b) {
  ASSERT_EQ(a.result.takes.size(), b.result.takes.size());
  for (size_t i = 0; i < a.result.takes.size(); ++i) {
    const TakeAnalysis& x = a.result.takes[i];
    const TakeAnalysis& y = b.result.takes[i];
    ASSERT_EQ(x.take, y.take) << i;
    ASSERT_EQ(x.steps.steps.size(), y.steps.steps.size()) << x.take;
    for (size_t s = 0; s < x.steps.steps.size(); ++s) {
      const Step& p = x.steps.steps[s];
      const Step& q = y.steps.steps[s];
      EXPECT_EQ(p.startFrame, q.startFrame) << x.take << " step " << s;
      EXPECT_EQ(p.endFrame, q.endFrame) << x.take << " step " << s;
      EXPECT_EQ(p.foot, q.foot) << x.take << " step " << s;
      EXPECT_EQ(p.speedMps, q.speedMps) << x.take << " step " << s;
      EXPECT_EQ(p.actionClass, q.actionClass) << x.take << " step " << s;
    }
    EXPECT_EQ(x.steps.contacts.left, y.steps.contacts.left) << x.take;
    EXPECT_EQ(x.steps.contacts.right, y.steps.contacts.right) << x.take;
  }
  const LookupTable& ta = a.result.table;
  const LookupTable& tb = b.result.table;
  ASSERT_EQ(ta.graphs.size(), tb.graphs.size());
  int points = 0;
  for (const auto& [pair, g] : ta.graphs) {
    ASSERT_TRUE(tb.graphs.count(pair)) << pair.first << ">" << pair.second;
    const TransitionGraph& h = tb.graphs.at(pair);
    ASSERT_EQ(g.points.size(), h.points.size());
    EXPECT_EQ(g.takes.size(), h.takes.size());
    for (size_t k = 0; k < g.points.size(); ++k, ++points) {
      EXPECT_NEAR(g.points[k].meanMps, h.points[k].meanMps, 1e-9);
      EXPECT_NEAR(g.points[k].minMps, h.points[k].minMps, 1e-9);
      EXPECT_NEAR(g.points[k].maxMps, h.points[k].maxMps, 1e-9);
      EXPECT_NEAR(g.points[k].stdMps, h.points[k].stdMps, 1e-9);
      EXPECT_EQ(g.points[k].count, h.points[k].count);
    }
  }
  EXPECT_GT(points, 50);
  EXPECT_EQ(ta.clips.size(), tb.clips.size());
  EXPECT_EQ(a.clips.preferences.size(), b.clips.preferences.size());
  EXPECT_EQ(io::stepsCsv(a.result), io::stepsCsv(b.result));
  EXPECT_EQ(io::graphsCsv(ta), io::graphsCsv(tb));
  EXPECT_EQ(a.loadedTakes, b.loadedTakes);
}

TEST(ShardRealData, ThreeShardsMergeIntoTheOneProcessAnalysis) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path manifest = test::mocapDir() / "MANIFEST.tsv";
  AnalysisOptions options;
  options.createdUtc = "2026-01-01T00:00:00Z";
  const pipeline::DatasetAnalysis whole = pipeline::analyzeDataset(manifest, options);
  const fs::path dir = test::tempDir();
  std::vector<fs::path> folders;
  const pipeline::ShardRun how{manifest.string(), "", {}, std::nullopt};
  for (int i = 2; i >= 0; --i) {
    const pipeline::ShardAnalysis shard =
        pipeline::analyzeShard(manifest, {i, 3}, options, how, {});
    EXPECT_EQ(shard.manifest.takes.size(), i == 0 ? 33u : 32u);
    EXPECT_EQ(shard.takes.records.size(), shard.manifest.takes.size());
    folders.push_back(dir / ("shard-" + std::to_string(i)));
    pipeline::writeShard(folders.back(), shard);
  }
  const pipeline::MergedShards merged = pipeline::mergeShards(folders);
  expectSameAnalysis(whole, merged.run);
  EXPECT_EQ(merged.shards.size(), 3u);
  EXPECT_EQ(merged.context.input, manifest.string());
}

// A dataset whose takes do not exist: every take fails to load, quickly, and every shard still
// writes its folder.
fs::path missingTakes(const fs::path& dir, int rows) {
  fs::create_directories(dir);
  std::string text = "file\tactions\n# a comment line\n";
  for (int i = 0; i < rows; ++i) text += "t" + std::to_string(i) + ".bvh\twalk>run\n";
  text += "bad row without actions\n";
  test::writeText(dir / "MANIFEST.tsv", text);
  return dir / "MANIFEST.tsv";
}

std::string mergeError(const std::vector<fs::path>& folders) {
  try {
    pipeline::mergeShards(folders);
  } catch (const pipeline::ShardError& e) {
    return e.what();
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "(merged)";
}

TEST(ShardMerge, ConstructedShardsMergeInPlanOrderOrAreRefusedByName) {
  const fs::path dir = test::tempDir();
  const fs::path manifest = missingTakes(dir / "data", 7);
  const AnalysisOptions options;
  const pipeline::ShardRun how{manifest.string(), "", {}, std::nullopt};
  auto shard = [&](int index, int count, const std::string& name,
                   const AnalysisOptions& o = AnalysisOptions{}) {
    const fs::path out = dir / name;
    pipeline::writeShard(out, pipeline::analyzeShard(manifest, {index, count}, o, how, {}));
    return out;
  };
  const fs::path a = shard(0, 3, "a"), b = shard(1, 3, "b"), c = shard(2, 3, "c");

  // The failures as one process reports them: the malformed row, then the takes in plan order.
  const pipeline::DatasetAnalysis whole = pipeline::analyzeDataset(manifest, options);
  const pipeline::MergedShards merged = pipeline::mergeShards({c, a, b});
  ASSERT_EQ(merged.run.load.failures.size(), whole.load.failures.size());
  ASSERT_EQ(whole.load.failures.size(), 8u);
  for (size_t i = 0; i < whole.load.failures.size(); ++i)
    EXPECT_EQ(merged.run.load.failures[i].text(), whole.load.failures[i].text()) << i;
  EXPECT_EQ(merged.context.failures.size(), 8u);
  EXPECT_EQ(merged.run.load.ignoredRows, whole.load.ignoredRows);

  auto expectError = [&](const std::vector<fs::path>& folders, const std::string& says) {
    const std::string e = mergeError(folders);
    EXPECT_NE(e.find(says), std::string::npos) << e;
  };
  expectError({}, "no shard folder given");
  expectError({a, c}, "shard 1/3 missing");
  expectError({a}, "shards 1/3, 2/3 missing");
  expectError({a, b, b, c}, b.string() + " and " + b.string() + " are both shard 1/3");
  expectError({a, b, c, dir / "data"}, (dir / "data").string() + ": not a shard folder");
  expectError({a, b, shard(2, 4, "d")}, "shards of different runs do not merge");
  AnalysisOptions other;
  other.steps.contact.onHeightM = 0.07;
  expectError({a, b, shard(2, 3, "e", other)}, "run with another analysis config");
  // A shard's files swapped for another shard's: the takes do not match what it lists.
  const fs::path f = shard(2, 3, "f");
  fs::copy_file(b / "takes.bin", dir / "b-takes.bin");
  fs::remove(f / "takes.bin");
  fs::copy_file(dir / "b-takes.bin", f / "takes.bin");
  expectError({a, b, f}, (f / "takes.bin").string() + ": holds other takes than shard.json lists");
  // A shard whose manifest lists a take that is not its own.
  const fs::path g = shard(2, 3, "g");
  std::string text = test::readText(g / "shard.json");
  const size_t takes = text.find("\"takes\": [");
  ASSERT_NE(takes, std::string::npos) << text;
  text.insert(takes + 10, "\n  1,");
  fs::remove(g / "shard.json");
  test::writeText(g / "shard.json", text);
  expectError({a, b, g}, "take 1 is in both");
  // And a shard run on another dataset.
  const fs::path otherManifest = missingTakes(dir / "other", 8);
  const fs::path h = dir / "h";
  pipeline::writeShard(h,
                       pipeline::analyzeShard(otherManifest, {2, 3}, options,
                                              {otherManifest.string(), "", {}, std::nullopt}, {}));
  expectError({a, b, h}, "of another dataset");
}

}  // namespace
