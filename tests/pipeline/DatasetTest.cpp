// Datasets: a manifest or a folder loaded on all cores, bad takes collected while the rest
// loads, the shared manifest as it is, frame ranges in file frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "TestData.h"
#include "WildBvh.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {
namespace {

using io::FilePolicy;
using io::LoadFailure;
using io::ParseError;
using io::ScopedFilePolicy;

// Whether a BVH file's first frame is the synthetic T-pose of the CMU conversion: the root's
// rotations and nearly every joint angle exactly zero (the conversion writes a few constant
// shoulder and hand angles, which differ by subject). Read from the text itself, not through
// the reader; a captured frame has hardly any exact zero but the unused channels.
bool firstFrameIsSyntheticTPose(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("Frame Time", 0) != 0) {
  }
  if (!std::getline(in, line)) return false;
  std::istringstream values(line);
  std::string value;
  int index = 0, nonZero = 0;
  bool rootRotationZero = true;
  while (values >> value) {
    if (index++ < 3) continue;  // root position
    const bool zero = std::stod(value) == 0.0;
    if (index <= 6 && !zero) rootRotationZero = false;
    if (!zero) ++nonZero;
  }
  return index > 6 && rootRotationZero && nonZero * 10 <= index;
}

TEST(Dataset, MissingPathThrowsAndBadTakesAreCollected) {
  const auto dir = test::tempDir();
  EXPECT_THROW(loadDataset(dir / "absent.tsv"), ParseError);
  {
    std::ofstream m(dir / "MANIFEST.tsv");
    m << "file\tactions\n"
         "missing.bvh\twalk\n"
         "broken.bvh\twalk>run\n"
         "x.bvh\t\n";
    std::ofstream b(dir / "broken.bvh");
    b << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
  }
  const DatasetLoad d = loadDataset(dir);  // a folder holding MANIFEST.tsv
  EXPECT_TRUE(d.takes.empty());
  ASSERT_EQ(d.failures.size(), 3u);
  // Row errors first (parse time), then load failures in manifest order.
  EXPECT_EQ(d.failures[0].line, 4);
  EXPECT_NE(d.failures[1].file.find("missing.bvh"), std::string::npos) << d.failures[1].text();
  EXPECT_NE(d.failures[2].file.find("broken.bvh"), std::string::npos) << d.failures[2].text();
  EXPECT_NE(d.failures[2].message.find("line 3"), std::string::npos) << d.failures[2].text();
}

TEST(Dataset, SharedManifestLoadsAsIs) {
  STEPGRAPH_REQUIRE_MOCAP();
  const DatasetLoad d = loadDataset(test::mocapDir() / "MANIFEST.tsv");
  for (const LoadFailure& f : d.failures) ADD_FAILURE() << f.text();
  EXPECT_EQ(d.takes.size(), test::manifestTakes().size());
  EXPECT_GE(d.takes.size(), 97u);
  EXPECT_EQ(d.ignoredRows, 16);  // 5 skeleton rows, 11 doc rows (licences, READMEs, provenance)
  int autoSkipped = 0;
  int withTPose[2] = {0, 0};
  for (const TakeInput& t : d.takes) {
    EXPECT_FALSE(t.source.actions.empty()) << t.source.id;
    EXPECT_FALSE(t.source.participant.empty()) << t.source.id;
    EXPECT_GT(t.motion.frameCount(), 50) << t.source.id;
    if (t.source.id.rfind("cmu_bvh/", 0) == 0) {
      // Most CMU BVH takes start with a synthetic T-pose (every rotation exactly 0), some
      // copies (104_06, 104_53, ...) do not: the file's own first frame decides, and the
      // loader must skip it exactly where it is there, without skip_frames.
      const bool tPose = firstFrameIsSyntheticTPose(test::mocapDir() / t.source.id);
      if (tPose) {
        EXPECT_GE(t.source.skipFrames, 1) << t.source.id;
        EXPECT_FALSE(t.notes.empty()) << t.source.id;
        ++autoSkipped;
      } else {
        EXPECT_EQ(t.source.skipFrames, 0) << t.source.id;
      }
      ++withTPose[tPose];
      // Skipped is handled: no warning still advises the skip.
      for (const std::string& w : t.motion.source().warnings)
        EXPECT_EQ(w.find("--skip-frames"), std::string::npos) << t.source.id << ": " << w;
    }
    if (t.source.id == "cmu_bvh/07/07_12.bvh") {
      EXPECT_EQ(t.source.skipFrames, 2);  // T-pose plus the root-at-origin frame
      EXPECT_EQ(t.motion.source().fileFrameOffset, 2);
    }
    if (t.source.id == "cmu_asfamc/127/127_04.amc") {
      EXPECT_EQ(t.source.actions, (std::vector<std::string>{"stand", "walk", "run"}));
      EXPECT_EQ(t.source.participant, "cmu127");
      EXPECT_EQ(t.source.skipFrames, 0);
    }
  }
  EXPECT_EQ(autoSkipped, withTPose[1]);
  EXPECT_GE(withTPose[1], 25);  // 21 of subjects 01-09, 104_56, 104_57 and both 143 takes
  EXPECT_GE(withTPose[0], 5);   // 104_06, 104_08, 104_09, 104_53, 104_54
  // Reloading from the recorded source reproduces the motion the analysis saw.
  for (const TakeInput& t : d.takes) {
    if (t.source.id != "cmu_bvh/07/07_12.bvh") continue;
    const Motion again = io::loadTake(t.source).motion;
    ASSERT_EQ(again.frameCount(), t.motion.frameCount());
    EXPECT_EQ(again.rootTranslationM(0), t.motion.rootTranslationM(0));
  }
}

// Manifests naming the shared takes by absolute path, as a lab's generated manifest may: read
// with --allow-outside-manifest's policy (refused otherwise, OutsideTheManifestsFolder...).
FilePolicy outsideAllowed() {
  FilePolicy policy;
  policy.readOutsideManifestFolder = true;
  return policy;
}

TEST(Dataset, FrameRangeCropsInFileFrames) {
  const ScopedFilePolicy allowed(outsideAllowed());
  STEPGRAPH_REQUIRE_MOCAP();
  const auto dir = test::tempDir();
  {
    std::ofstream m(dir / "M.tsv");
    m << "file\tactions\tfirst_frame\tlast_frame\n"
      << (test::mocapDir() / "cmu_bvh/07/07_12.bvh").string() << "\twalk\t0\t99\n";
  }
  const DatasetLoad d = loadDataset(dir / "M.tsv");
  ASSERT_EQ(d.takes.size(), 1u) << (d.failures.empty() ? "" : d.failures[0].text());
  const TakeInput& t = d.takes[0];
  EXPECT_EQ(t.source.skipFrames, 2);
  EXPECT_EQ(t.motion.frameCount(), 98);  // file frames 2..99
  EXPECT_EQ(t.motion.source().fileFrameOffset, 2);
  EXPECT_EQ(t.notes.size(), 2u);  // the automatic skip, and first_frame inside it
}

TEST(Dataset, FolderWithoutManifestLoadsEveryMotionFile) {
  STEPGRAPH_REQUIRE_MOCAP();
  const DatasetLoad d = loadDataset(test::mocapDir() / "cmu_asfamc" / "16");
  EXPECT_TRUE(d.manifest.empty());
  EXPECT_TRUE(d.failures.empty());
  EXPECT_EQ(d.takes.size(), 22u);  // the .amc files of subject 16, not its .asf
  for (const TakeInput& t : d.takes) {
    EXPECT_TRUE(t.source.actions.empty()) << t.source.id;  // from classification later
    EXPECT_EQ(t.source.id.find('/'), std::string::npos) << t.source.id;
    EXPECT_EQ(t.source.participant, "16");
  }
}

TEST(Dataset, TheLimitsApplyToEveryTakeLoadedOrAnalysed) {
  const ScopedFilePolicy allowed(outsideAllowed());
  // The one way a take is read (io::loadTake) and both dataset paths enforce the limits of
  // Limits.h: a 3-frame take under a 2-frame limit, and a frame-time override below the
  // shortest frame time, are load failures naming the file, the limit and the flag.
  const auto dir = test::tempDir();
  const auto take = test::sourceDir() / "tests/data/bvh/mixed_orders.bvh";
  Limits small;
  small.frames = 2;
  {
    const ScopedLimits scoped(small);
    TakeSource source;
    source.id = "mixed_orders.bvh";
    source.path = take.string();
    try {
      (void)io::loadTake(source);
      FAIL() << "expected the frames limit";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(take.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--limit frames=N"), std::string::npos) << e.what();
    }
    {
      std::ofstream m(dir / "MANIFEST.tsv");
      m << "file\tactions\n" << take.string() << "\twalk>run\n";
    }
    const AnalysisOptions options;
    for (const std::vector<LoadFailure>& failures :
         {loadDataset(dir / "MANIFEST.tsv").failures,
          analyzeDataset(dir / "MANIFEST.tsv", options).load.failures}) {
      ASSERT_EQ(failures.size(), 1u);
      EXPECT_NE(failures[0].text().find("mixed_orders.bvh"), std::string::npos)
          << failures[0].text();
      EXPECT_NE(failures[0].text().find("limit frames = 2"), std::string::npos)
          << failures[0].text();
    }
  }
  // Within the default limits the same take loads, so the limit was the only reason.
  EXPECT_TRUE(loadDataset(dir / "MANIFEST.tsv").failures.empty());
  TakeSource tooFast;
  tooFast.id = "mixed_orders.bvh";
  tooFast.path = take.string();
  tooFast.frameTimeS = 1e-7;
  try {
    (void)io::loadTake(tooFast);
    FAIL() << "expected the frame-time limit";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("--limit min_frame_time_s=N"), std::string::npos)
        << e.what();
  }
}

// The up axis of a take: its manifest row's `up` column, else DatasetOptions::up (analyze
// --up), else detected from its data; what was used is recorded in the take's source.
TEST(Dataset, TheUpAxisComesFromTheRowTheOptionOrTheData) {
  const auto dir = test::tempDir();
  test::BvhShape zUp;
  zUp.up = "+Z";
  io::writeFileAtomic(dir / "z.bvh", test::wildBvh(zUp));
  io::writeFileAtomic(dir / "y.bvh", test::wildBvh(test::BvhShape{}));
  // Two rows for z.bvh: told apart by a repetition.
  io::writeFileAtomic(dir / "MANIFEST.tsv",
                      "file\tactions\tup\trepetition\nz.bvh\twalk\tz\t1\ny.bvh\twalk\t\t1\n"
                      "z.bvh\twalk\tauto\t2\n");
  DatasetLoad d = loadDataset(dir / "MANIFEST.tsv");
  ASSERT_EQ(d.takes.size(), 3u) << (d.failures.empty() ? "" : d.failures.front().text());
  EXPECT_EQ(d.takes[0].motion.source().upChoice, "given");
  EXPECT_EQ(d.takes[0].source.up, (UpDirection{Axis::Z, false}));
  EXPECT_EQ(d.takes[1].motion.source().upChoice, "detected");
  EXPECT_EQ(d.takes[1].source.up, UpDirection{});
  EXPECT_EQ(d.takes[2].motion.source().upChoice, "detected");
  EXPECT_EQ(d.takes[2].source.up, (UpDirection{Axis::Z, false}));
  // The option is for the rows that give none; a row's own axis wins.
  DatasetOptions options;
  options.up = UpDirection{Axis::X, true};
  d = loadDataset(dir / "MANIFEST.tsv", options);
  ASSERT_EQ(d.takes.size(), 3u);
  EXPECT_EQ(d.takes[0].source.up, (UpDirection{Axis::Z, false}));
  EXPECT_EQ(d.takes[1].source.up, (UpDirection{Axis::X, true}));
  EXPECT_EQ(d.takes[1].motion.source().upChoice, "given");
  bool warned = false;
  for (const std::string& w : d.takes[1].motion.source().warnings)
    warned = warned || w.find("up axis -X as given, but the data looks +Y up") != std::string::npos;
  EXPECT_TRUE(warned);
}

// A manifest names files below its folder: "../x.bvh" and absolute paths are row failures
// (a manifest from elsewhere read /proc/self/environ and files anywhere into the outputs),
// unless --allow-outside-manifest. Files of /proc and /sys are refused whatever the policy.
TEST(Dataset, RowsOutsideTheManifestsFolderAreRefusedUnlessAllowed) {
  const auto dir = test::tempDir();
  io::writeFileAtomic(dir / "elsewhere" / "walk.bvh", test::wildBvh(test::BvhShape{}));
  io::writeFileAtomic(dir / "data" / "inside.bvh", test::wildBvh(test::BvhShape{}));
  io::writeFileAtomic(dir / "data" / "MANIFEST.tsv",
                      "file\tactions\ninside.bvh\twalk\n../elsewhere/walk.bvh\twalk\n" +
                          (dir / "elsewhere" / "walk.bvh").string() + "\twalk\n");
  DatasetLoad d = loadDataset(dir / "data" / "MANIFEST.tsv");
  EXPECT_EQ(d.takes.size(), 1u);
  ASSERT_EQ(d.failures.size(), 2u);
  EXPECT_NE(d.failures[0].text().find("MANIFEST.tsv:3: column file: '../elsewhere/walk.bvh' is "
                                      "outside the manifest's folder"),
            std::string::npos)
      << d.failures[0].text();
  EXPECT_NE(d.failures[1].text().find("--allow-outside-manifest"), std::string::npos);
  {
    const ScopedFilePolicy allowed(outsideAllowed());
    d = loadDataset(dir / "data" / "MANIFEST.tsv");
    EXPECT_EQ(d.takes.size(), 3u);
    EXPECT_TRUE(d.failures.empty());
  }
  // A take linked to /proc: refused as an input, named.
  std::filesystem::create_symlink("/proc/self/environ", dir / "data" / "env.bvh");
  io::writeFileAtomic(dir / "data" / "MANIFEST.tsv", "file\tactions\nenv.bvh\twalk\n");
  d = loadDataset(dir / "data" / "MANIFEST.tsv");
  ASSERT_EQ(d.failures.size(), 1u);
  EXPECT_NE(d.failures[0].text().find("env.bvh: is a file of /proc"), std::string::npos)
      << d.failures[0].text();
  EXPECT_EQ(d.failures[0].text().find("PATH="), std::string::npos);
}

}  // namespace
}  // namespace stepgraph::pipeline
