// The protected inputs (pipeline/OutputSet.h): what each kind of input brings to the list no
// output may replace (a dataset's manifest, takes with their .asf and failed files; a table's
// clips.bin and takes; a session's inputs), and the one output-set writer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "TestData.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/OutputSet.h"
#include "stepgraph/pipeline/Session.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

bool holds(const ProtectedInputs& inputs, const fs::path& file) {
  std::error_code ec;
  return std::any_of(inputs.list().paths.begin(), inputs.list().paths.end(),
                     [&](const fs::path& p) {
                       return fs::weakly_canonical(p, ec) == fs::weakly_canonical(file, ec);
                     });
}

TEST(OutputSet, ADatasetProtectsItsManifestTakesSkeletonsAndFailures) {
  STEPGRAPH_REQUIRE_MOCAP();
  // The temporary manifests name takes of ../shared/mocap, outside their folder.
  io::FilePolicy outside;
  outside.readOutsideManifestFolder = true;
  const io::ScopedFilePolicy policy(outside);
  const fs::path dir = test::tempDir();
  const fs::path take = test::mocapDir() / "cmu_asfamc/127/127_04.amc";
  std::ofstream(dir / "MANIFEST.tsv") << "file\tactions\n"
                                      << take.string() << "\tstand>walk>run\n"
                                      << (dir / "broken.bvh").string() << "\twalk\n";
  std::ofstream(dir / "broken.bvh") << "HIERARCHY\n";
  const DatasetLoad load = loadDataset(dir / "MANIFEST.tsv");
  ASSERT_EQ(load.takes.size(), 1u);
  ASSERT_EQ(load.failures.size(), 1u);
  ProtectedInputs inputs;
  inputs.dataset(load, {load.takes.front().source});
  EXPECT_TRUE(holds(inputs, dir / "MANIFEST.tsv"));
  EXPECT_TRUE(holds(inputs, take));
  EXPECT_TRUE(holds(inputs, take.parent_path() / "127.asf")) << "an .amc brings its skeleton";
  EXPECT_TRUE(holds(inputs, dir / "broken.bvh")) << "a take that failed is an input too";
  EXPECT_THROW(inputs.refuse({{"--out", dir / "broken.bvh"}}), io::OutputError);
  EXPECT_THROW(inputs.refuse({{"--out", dir / "x"}, {"--json", dir / "x"}}), io::OutputError);
  EXPECT_NO_THROW(inputs.refuse({{"--out", dir / "report.md"}, {"--json", {}}}));

  // The same list from a session of the same manifest.
  const auto session = openSession({dir / "MANIFEST.tsv"}, {});
  ProtectedInputs fromSession;
  fromSession.session(*session);
  for (const fs::path& p : inputs.list().paths) EXPECT_TRUE(holds(fromSession, p)) << p;
}

TEST(OutputSet, ATableProtectsItsClipDatabaseAndTakes) {
  STEPGRAPH_REQUIRE_MOCAP();
  // The temporary manifests name takes of ../shared/mocap, outside their folder.
  io::FilePolicy outside;
  outside.readOutsideManifestFolder = true;
  const io::ScopedFilePolicy policy(outside);
  const fs::path dir = test::tempDir();
  std::ofstream(dir / "MANIFEST.tsv")
      << "file\tactions\n"
      << (test::mocapDir() / "cmu_asfamc/127/127_04.amc").string() << "\tstand>walk>run\n";
  DatasetAnalysis run = analyzeDataset(dir / "MANIFEST.tsv", {});
  ProtectedInputs analysed;
  analysed.file(dir / "MANIFEST.tsv").dataset(run.load, run.result.table.provenance.takes);
  // The writer refuses a set that would replace an input: --out on the data folder whose
  // manifest is named like an output.
  std::filesystem::rename(dir / "MANIFEST.tsv", dir / "steps.csv");
  ProtectedInputs renamed;
  renamed.file(dir / "steps.csv");
  EXPECT_THROW(writeAnalysisOutputs(dir, run, {}, renamed.list()), io::OutputError);
  EXPECT_FALSE(fs::exists(dir / "lookup.json"));
  writeAnalysisOutputs(dir / "out", run, {}, analysed.list());
  const fs::path table = dir / "out/lookup.json";
  ProtectedInputs inputs;
  inputs.table(table, io::readLookupTable(table));
  EXPECT_TRUE(holds(inputs, table));
  EXPECT_TRUE(holds(inputs, dir / "out/clips.bin"));
  // The takes it names, by path or by the identity recorded when they were read.
  for (const fs::path& take : {test::mocapDir() / "cmu_asfamc/127/127_04.amc",
                               test::mocapDir() / "cmu_asfamc/127/127.asf"})
    EXPECT_THROW(inputs.refuse({{"--out", take}}), io::OutputError) << take;
}

}  // namespace
}  // namespace stepgraph::pipeline
