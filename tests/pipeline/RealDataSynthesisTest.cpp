// Synthesis from a table built from the real takes in ../shared/mocap (skipped with a message
// where they are absent): a walk-to-run must have continuous seams, planted feet and no NaN;
// the table written to disk must load its clips back from the take files, and a table whose
// takes have moved must say so.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>

#include "TestData.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph {
namespace {

SynthesisRequest walkToRunRequest(double fromMps, double toMps) {
  SynthesisRequest r;
  r.origin = "walk";
  r.target = "run";
  r.vFromMps = fromMps;
  r.vToMps = toMps;
  return r;
}

// One analysis of the whole corpus for all tests of this file.
struct Corpus {
  pipeline::DatasetLoad dataset;
  AnalysisOptions options;
  AnalysisResult analysis;
};

const Corpus& corpus() {
  static const std::unique_ptr<Corpus> c = [] {
    auto out = std::make_unique<Corpus>();
    out->dataset = pipeline::loadDataset(test::mocapDir() / "MANIFEST.tsv");
    out->analysis = analyze(out->dataset.takes, out->options);
    return out;
  }();
  return *c;
}

void expectContinuousAndPlanted(const SynthesisResult& r) {
  ASSERT_TRUE(r.metrics.finite);
  const Motion& m = r.motion;
  for (int f = 0; f < m.frameCount(); ++f) {
    for (int j = 0; j < m.jointCount(); ++j) {
      ASSERT_TRUE(m.localTranslationM(f, j).allFinite() &&
                  m.localRotation(f, j).coeffs().allFinite())
          << "NaN at frame " << f << " joint " << j;
    }
  }
  // Root: at 60 fps and under 5 m/s a frame moves the root by less than 8.4 cm; a seam that
  // is not aligned jumps by decimetres.
  double fastest = 0.0;
  for (const auto& s : r.steps) fastest = std::max(fastest, s.plan.wantedMps);
  EXPECT_LT(r.metrics.maxRootStepM, 1.3 * fastest * m.frameTimeS() + 0.01);
  for (int seam : r.seamFrames) {
    const double jump =
        (computePose(m, seam).positionsM[0] - computePose(m, seam - 1).positionsM[0]).norm();
    EXPECT_LT(jump, 1.3 * fastest * m.frameTimeS() + 0.01) << "root jump at seam " << seam;
  }
  ASSERT_FALSE(r.metrics.contacts.empty());
  for (const ContactSlide& c : r.metrics.contacts) {
    EXPECT_LT(c.slideCm, 2.0) << footName(c.foot) << " contact " << c.firstFrame << ".."
                              << c.lastFrame;
  }
  for (const auto& s : r.steps) {
    EXPECT_NEAR(s.achievedMps, s.plan.wantedMps, 0.1 * s.plan.wantedMps + 0.02)
        << "step " << s.plan.step;
  }
}

TEST(SynthesisRealData, WalkToRunFromTheRealTable) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const LookupTable& table = c.analysis.table;
  ASSERT_NE(table.findGraph("walk", "run"), nullptr) << describeTablePairs(table);
  const auto provider = pipeline::memoryClipProvider(c.dataset.takes, c.analysis, c.options);
  for (ProfileKind kind : {ProfileKind::Endpoint, ProfileKind::Literal, ProfileKind::Linear}) {
    SynthesisRequest r = walkToRunRequest(1.3, 3.8);
    r.profile = kind;
    const SynthesisResult result = synthesize(table, r, *provider);
    SCOPED_TRACE(profileKindName(kind));
    EXPECT_GE(result.steps.size(), 2u);
    expectContinuousAndPlanted(result);
    // The lock is doing real work: the raw stitched clips slide.
    EXPECT_GT(result.maxSlideBeforeIkCm, result.metrics.maxSlideCm);
    if (kind != ProfileKind::Literal) {
      EXPECT_DOUBLE_EQ(result.steps.front().plan.wantedMps, 1.3);
      EXPECT_DOUBLE_EQ(result.steps.back().plan.wantedMps, 3.8);
    }
  }
}

TEST(SynthesisRealData, EveryMeasuredTransitionSynthesises) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const auto provider = pipeline::memoryClipProvider(c.dataset.takes, c.analysis, c.options);
  int done = 0;
  for (const auto& [pair, graph] : c.analysis.table.graphs) {
    if (graph.derived || graph.points.size() < 2) continue;
    SynthesisRequest r;
    r.origin = pair.first;
    r.target = pair.second;
    r.vFromMps = graph.points.front().meanMps;
    r.vToMps = graph.points.back().meanMps;
    r.clamp = true;
    SCOPED_TRACE(pair.first + ">" + pair.second);
    const SynthesisResult result = synthesize(c.analysis.table, r, *provider);
    EXPECT_TRUE(result.metrics.finite);
    EXPECT_EQ(result.seamFrames.size() + 1, result.steps.size());
    ++done;
  }
  EXPECT_GE(done, 5);
}

// Standing still at one end of the motion: both feet planted and the pelvis (horizontally)
// slower than 0.1 m/s over the first (atStart) or last 0.2 s.
void expectStanding(const SynthesisResult& r, bool atStart) {
  const Motion& m = r.motion;
  const int frames = static_cast<int>(std::lround(0.2 / m.frameTimeS()));
  ASSERT_GT(m.frameCount(), frames + 2);
  const int first = atStart ? 0 : m.frameCount() - 1 - frames;
  const int last = first + frames;
  for (int f = first; f <= last; ++f) {
    EXPECT_EQ(r.leftContact[static_cast<size_t>(f)], 1) << "left foot at frame " << f;
    EXPECT_EQ(r.rightContact[static_cast<size_t>(f)], 1) << "right foot at frame " << f;
  }
  const std::vector<int> pelvis = pelvisChain(m);
  for (int f = first; f < last; ++f) {
    Eigen::Vector3d d = computePose(m, f + 1).positionsM[static_cast<size_t>(pelvis.back())] -
                        computePose(m, f).positionsM[static_cast<size_t>(pelvis.back())];
    d[static_cast<int>(m.upAxis())] = 0.0;
    EXPECT_LT(d.norm() / m.frameTimeS(), 0.1) << "pelvis speed at frame " << f;
  }
}

// To rest and from rest, at the velocities of rest: walk > stop down to 0.1 m/s ends standing
// (the stop's range starts at 0 m/s), stand > walk from 0 m/s starts standing, and the step out
// of (into) rest keeps a real speed instead of being pinned to the rest's.
TEST(SynthesisRealData, StopsEndAndStartsBeginStanding) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const auto provider = pipeline::memoryClipProvider(c.dataset.takes, c.analysis, c.options);
  struct Case {
    const char* origin;
    const char* target;
    double from, to;
    bool startStanding, endStanding;
  };
  for (const Case& k :
       {Case{"walk", "stop", 1.2, 0.1, false, true}, Case{"stand", "walk", 0.0, 1.3, true, false},
        Case{"run", "stop", 4.0, 0.0, false, true}, Case{"stand", "run", 0.0, 3.8, true, false}}) {
    SCOPED_TRACE(std::string(k.origin) + ">" + k.target);
    SynthesisRequest r;
    r.origin = k.origin;
    r.target = k.target;
    r.vFromMps = k.from;
    r.vToMps = k.to;
    const SynthesisResult result = synthesize(c.analysis.table, r, *provider);
    ASSERT_GE(result.steps.size(), 2u);
    EXPECT_TRUE(result.metrics.finite);
    if (k.startStanding) {
      EXPECT_EQ(result.steps.front().plan.rest, RestKind::From);
      EXPECT_GT(result.leadHoldFrames, 0);
      EXPECT_GT(result.steps.front().plan.wantedMps, 0.2);
      expectStanding(result, true);
    }
    if (k.endStanding) {
      EXPECT_EQ(result.steps.back().plan.rest, RestKind::To);
      EXPECT_GT(result.tailHoldFrames, 0);
      EXPECT_GT(result.steps.back().plan.wantedMps, 0.1);
      expectStanding(result, false);
    }
    // The rest step's clips are rest steps themselves.
    for (const SynthesizedStep& s : result.steps) {
      for (const SynthesizedClip& clip : s.clips) {
        const StepClip& source = c.analysis.table.clips[static_cast<size_t>(clip.clipIndex)];
        EXPECT_EQ(restKindOf(source), s.plan.rest) << "step " << s.plan.step;
      }
    }
  }
}

// Up the CMU stairs (subject 14) and down again: every up step climbs a stair with the pelvis
// (the landing step, whose next strike stays on the same level, once made each chained up
// step drop its 0.2 m climb back at the seam), and the feet stay on the stairs' treads.
TEST(SynthesisRealData, StairsClimbWithThePelvisAndKeepFeetOnTheTreads) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  ASSERT_NE(c.analysis.table.findGraph("stairs_up", "stairs_down"), nullptr)
      << describeTablePairs(c.analysis.table);
  const auto provider = pipeline::memoryClipProvider(c.dataset.takes, c.analysis, c.options);
  SynthesisRequest r;
  r.origin = "stairs_up";
  r.target = "stairs_down";
  r.vFromMps = 0.34;
  r.vToMps = 0.37;
  r.clamp = true;
  const SynthesisResult result = synthesize(c.analysis.table, r, *provider);
  ASSERT_TRUE(result.metrics.finite);
  const int up = static_cast<int>(result.motion.upAxis());
  const auto pelvisHeight = [&](int frame) {
    return computePose(result.motion, frame).positionsM[0][up];
  };
  int upSteps = 0;
  for (const SynthesizedStep& s : result.steps) {
    if (s.plan.action != "stairs_up") continue;
    ++upSteps;
    EXPECT_GT(pelvisHeight(s.endFrame) - pelvisHeight(s.startFrame), 0.12)
        << "up step " << s.plan.step << " (frames " << s.startFrame << ".." << s.endFrame << ")";
  }
  EXPECT_GE(upSteps, 2);
  EXPECT_LT(result.metrics.penetrationMaxCm, 3.0);
  EXPECT_LT(result.metrics.maxSlideCm, 2.0);
}

// Expects the synthesis from `table` and `clips` to fail with a clip-source error naming
// every needle.
void expectClipError(const LookupTable& table, const std::filesystem::path& tablePath,
                     const std::vector<std::string>& needles) {
  try {
    const auto clips = pipeline::openClipDatabase(tablePath, table);
    synthesize(table, walkToRunRequest(1.3, 3.8), *clips);
    FAIL() << "expected a clip database error";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.kind(), SynthesisError::Kind::ClipSource);
    for (const std::string& needle : needles)
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(SynthesisRealData, TheTableOnDiskReadsItsClipDatabaseExactly) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const auto dir = test::tempDir() / "out";
  AnalysisResult result = c.analysis;
  const BakedClips baked = pipeline::bakeClips(c.dataset.takes, result, c.options);
  pipeline::writeAnalysisOutputs(dir, result, baked, {});
  ASSERT_TRUE(result.table.clipDatabase);
  const auto tablePath = dir / "lookup.json";
  const LookupTable table = io::readLookupTable(tablePath);
  ASSERT_TRUE(table.clipDatabase);
  EXPECT_EQ(table.clipDatabase->file, "clips.bin");
  EXPECT_EQ(table.clipDatabase->bytes, std::filesystem::file_size(dir / "clips.bin"));

  // Only the takes the clips index are baked, and the file holds exactly those.
  const io::ClipDatabaseFile file = io::ClipDatabaseFile::open(dir / "clips.bin");
  EXPECT_EQ(file.takeIds(), clipTakeIds(table));
  EXPECT_LE(file.takeIds().size(), c.dataset.takes.size());

  // From the file, synthesis is bit-identical to synthesis from the analysis in memory.
  const auto fromFile = pipeline::openClipDatabase(tablePath, table);
  const auto inMemory = pipeline::memoryClipProvider(c.dataset.takes, c.analysis, c.options);
  const SynthesisResult a = synthesize(table, walkToRunRequest(1.3, 3.8), *fromFile);
  const SynthesisResult b = synthesize(c.analysis.table, walkToRunRequest(1.3, 3.8), *inMemory);
  ASSERT_EQ(a.motion.frameCount(), b.motion.frameCount());
  EXPECT_EQ(a.referenceTake, b.referenceTake);
  for (int f = 0; f < a.motion.frameCount(); ++f) {
    for (int j = 0; j < a.motion.jointCount(); ++j) {
      ASSERT_EQ(a.motion.localRotation(f, j).coeffs(), b.motion.localRotation(f, j).coeffs());
      ASSERT_EQ(a.motion.localTranslationM(f, j), b.motion.localTranslationM(f, j));
    }
  }
  EXPECT_EQ(a.leftContact, b.leftContact);

  // Every copy of every baked take decodes to what the analysis prepared and detected.
  for (const BakedTake& take : baked.takes) {
    const BakedTake back = file.read(take.id);
    ASSERT_EQ(back.prepared.frameCount(), take.prepared.frameCount()) << take.id;
    EXPECT_EQ(back.prepared.skeleton().jointCount(), take.prepared.skeleton().jointCount());
    EXPECT_EQ(back.original.left, take.original.left) << take.id;
    EXPECT_EQ(back.original.supportHeightM, take.original.supportHeightM) << take.id;
    ASSERT_EQ(back.mirrored.has_value(), take.mirrored.has_value()) << take.id;
    if (back.mirrored) {
      EXPECT_EQ(back.mirrored->right, take.mirrored->right) << take.id;
    }
    const int last = take.prepared.frameCount() - 1;
    EXPECT_EQ(back.prepared.rootTranslationM(last), take.prepared.rootTranslationM(last));
  }
}

TEST(SynthesisRealData, AMissingStaleOrDamagedClipDatabaseSaysHowToRebuildIt) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const auto dir = test::tempDir();
  AnalysisResult result = c.analysis;
  pipeline::writeAnalysisOutputs(dir / "a", result,
                                 pipeline::bakeClips(c.dataset.takes, result, c.options), {});
  const auto tablePath = dir / "a" / "lookup.json";
  const LookupTable table = io::readLookupTable(tablePath);

  // The table copied elsewhere without its clips.bin.
  std::filesystem::create_directories(dir / "copy");
  std::filesystem::copy_file(tablePath, dir / "copy" / "lookup.json");
  expectClipError(table, dir / "copy" / "lookup.json",
                  {(dir / "copy" / "clips.bin").string(), "missing", "stepgraph analyze"});

  // A table that names no database (written by an older version, or in memory).
  LookupTable bare = table;
  bare.clipDatabase.reset();
  expectClipError(bare, tablePath, {"names no clip database", "stepgraph analyze"});

  // A clips.bin from another analysis (without mirroring: other clips, another file).
  AnalysisOptions noMirror = c.options;
  noMirror.mirror = false;
  AnalysisResult other = analyze(c.dataset.takes, noMirror);
  pipeline::writeAnalysisOutputs(dir / "b", other,
                                 pipeline::bakeClips(c.dataset.takes, other, noMirror), {});
  std::filesystem::copy_file(dir / "b" / "clips.bin", dir / "copy" / "clips.bin");
  expectClipError(table, dir / "copy" / "lookup.json", {"stale", "stepgraph analyze"});
  // ... and the table edited to name it: its clips are not the database's.
  LookupTable renamed = table;
  renamed.clipDatabase = other.table.clipDatabase;
  expectClipError(renamed, dir / "copy" / "lookup.json", {"holds other clips", "stale"});

  // A damaged block is found when the take is read, and named.
  std::filesystem::copy_file(tablePath.parent_path() / "clips.bin", dir / "damaged.bin");
  {
    const io::ClipDatabaseFile file = io::ClipDatabaseFile::open(dir / "damaged.bin");
    (void)file;
  }
  std::string bytes;
  {
    std::ifstream in(dir / "damaged.bin", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
  {
    std::ofstream out(dir / "damaged.bin", std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  try {
    const io::ClipDatabaseFile file = io::ClipDatabaseFile::open(dir / "damaged.bin");
    for (const std::string& id : file.takeIds()) file.read(id);
    FAIL() << "a flipped byte went unnoticed";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged.bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stepgraph analyze"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stepgraph
