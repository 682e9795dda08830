// Files in other axes, end to end, on the real takes of ../shared/mocap: the ACCAD takes written
// Z-up, -Y up and X-up (as Blender, camera-frame and other tools would), analysed and
// synthesised, must give what the files as published give: the same steps and speeds on both
// copies (the mirrored one too), the same graphs, and the same synthesised transition.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

// The ACCAD rows of the shared manifest, written as BVH into `dir` in the axes of `up` (a copy
// whose file says so: +Y copies go through the same writer, so both sides lose the same
// precision), with a manifest naming them.
fs::path writeCopies(const fs::path& dir, const UpDirection& up) {
  fs::create_directories(dir);
  std::ofstream manifest(dir / "MANIFEST.tsv");
  manifest << "file\tactions\tparticipant\n";
  for (const test::ManifestTake& take : test::manifestTakes()) {
    if (take.file.rfind("accad", 0) != 0) continue;
    Motion m = io::loadMotion(test::mocapDir() / take.file);
    m.source().fileUp = up;  // as if the file were in these axes: the writer turns it so
    const std::string name = fs::path(take.file).filename().string();
    io::writeBvh(m, dir / name);
    manifest << name << "\t" << take.actions << "\t" << take.subject << "\n";
  }
  return dir / "MANIFEST.tsv";
}

struct Analysed {
  DatasetLoad data;
  AnalysisOptions options;
  AnalysisResult result;
};

Analysed analyse(const fs::path& manifest) {
  Analysed run;
  run.options.createdUtc = "2000-01-01T00:00:00Z";
  run.data = loadDataset(manifest);
  run.result = analyze(run.data.takes, run.options);
  return run;
}

SynthesisResult walkToRun(const Analysed& run) {
  const auto clips = memoryClipProvider(run.data.takes, run.result, run.options);
  SynthesisRequest r;
  r.origin = "walk";
  r.target = "run";
  r.vFromMps = 1.4;
  r.vToMps = 3.0;
  r.clamp = true;
  return synthesize(run.result.table, r, *clips);
}

TEST(UpAxisRealData, TakesInOtherAxesAnalyseAndSynthesiseAsTheirPlusYCopies) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const Analysed reference = analyse(writeCopies(dir / "plus-y", UpDirection{}));
  ASSERT_FALSE(reference.data.takes.empty());
  ASSERT_TRUE(reference.data.failures.empty()) << reference.data.failures.front().text();
  ASSERT_GT(reference.result.transitionsAnalysed, 0);
  const SynthesisResult referenceMotion = walkToRun(reference);
  const auto referencePositions = computeAllPositions(referenceMotion.motion);
  for (const UpDirection up :
       {UpDirection{Axis::Z, false}, UpDirection{Axis::Y, true}, UpDirection{Axis::X, false}}) {
    SCOPED_TRACE(upDirectionName(up));
    const Analysed turned = analyse(writeCopies(dir / upDirectionName(up), up));
    ASSERT_EQ(turned.data.takes.size(), reference.data.takes.size());
    for (const TakeInput& t : turned.data.takes) {
      EXPECT_EQ(t.motion.source().fileUp, up) << t.source.id;
      EXPECT_EQ(t.motion.source().upChoice, "detected") << t.source.id;
      EXPECT_EQ(t.source.up, up) << t.source.id;  // recorded for the table's provenance
    }
    // Every copy (mirrored ones included) has the same steps.
    ASSERT_EQ(turned.result.takes.size(), reference.result.takes.size());
    for (size_t i = 0; i < reference.result.takes.size(); ++i) {
      const TakeAnalysis& a = reference.result.takes[i];
      const TakeAnalysis& b = turned.result.takes[i];
      SCOPED_TRACE(a.take.name());
      EXPECT_EQ(a.take.name(), b.take.name());
      ASSERT_EQ(a.steps.steps.size(), b.steps.steps.size());
      for (size_t s = 0; s < a.steps.steps.size(); ++s) {
        EXPECT_EQ(a.steps.steps[s].startFrame, b.steps.steps[s].startFrame);
        EXPECT_EQ(a.steps.steps[s].endFrame, b.steps.steps[s].endFrame);
        EXPECT_EQ(a.steps.steps[s].foot, b.steps.steps[s].foot);
        EXPECT_NEAR(a.steps.steps[s].speedMps, b.steps.steps[s].speedMps, 1e-6);
      }
    }
    ASSERT_EQ(turned.result.table.graphs.size(), reference.result.table.graphs.size());
    for (const auto& [pair, graph] : reference.result.table.graphs) {
      const TransitionGraph* other = turned.result.table.findGraph(pair.first, pair.second);
      ASSERT_NE(other, nullptr) << pair.first << ">" << pair.second;
      ASSERT_EQ(other->points.size(), graph.points.size());
      for (size_t p = 0; p < graph.points.size(); ++p)
        EXPECT_NEAR(other->points[p].meanMps, graph.points[p].meanMps, 1e-6);
    }
    // The synthesis blends the same clips into the same motion (the model's axes are +Y up
    // whatever the files'), so the positions agree.
    const SynthesisResult motion = walkToRun(turned);
    ASSERT_EQ(motion.motion.frameCount(), referenceMotion.motion.frameCount());
    const auto positions = computeAllPositions(motion.motion);
    double worst = 0.0;
    for (size_t k = 0; k < positions.size(); ++k)
      worst = std::max(worst, (positions[k] - referencePositions[k]).norm());
    EXPECT_LT(worst, 1e-5);
  }
}

}  // namespace
}  // namespace stepgraph::pipeline
