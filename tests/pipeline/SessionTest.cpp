// Sessions (pipeline/Session.h): manifests and single files opened together, failures
// collected per input, the takes kept, re-analysis of one take equal to the whole, progress in
// stages and cancellation at a checkpoint. On a small manifest of shared takes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/pipeline/Session.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

const char* kWalkRun = "cmu_asfamc/127/127_04.amc";
const char* kSingle = "accad_CC-BY-3.0/Male1/Male1_C05_WalkToRun.bvh";

// A manifest of two shared takes and a row whose file does not exist; its file column points
// into the shared folder (absolute paths), so nothing of the corpus is copied.
fs::path smallManifest(const fs::path& dir) {
  const fs::path mocap = test::mocapDir();
  std::ofstream m(dir / "MANIFEST.tsv");
  m << "file\tsubject\tactions\n"
    << (mocap / kWalkRun).string() << "\tcmu127\tstand>walk>run\n"
    << (mocap / "cmu_asfamc/127/127_07.amc").string() << "\tcmu127\twalk>run\n"
    << (dir / "absent.bvh").string() << "\tnobody\twalk\n";
  return dir / "MANIFEST.tsv";
}

TEST(Session, OpensManifestsAndFilesAndKeepsFailuresPerInput) {
  // The temporary manifests name takes of ../shared/mocap, outside their folder.
  io::FilePolicy outside;
  outside.readOutsideManifestFolder = true;
  const io::ScopedFilePolicy policy(outside);
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const fs::path manifest = smallManifest(dir);
  const fs::path single = test::mocapDir() / kSingle;
  std::vector<std::pair<SessionStage, int>> stages;
  int advanced = 0;
  SessionProgress progress;
  progress.stage = [&](SessionStage s, int count, int) { stages.emplace_back(s, count); };
  progress.advance = [&] { ++advanced; };
  AnalysisOptions options;
  options.threads = 2;
  const auto session = openSession({manifest, single, dir / "missing-folder"}, options, progress);
  ASSERT_TRUE(session->analysisError.empty()) << session->analysisError;
  ASSERT_EQ(session->takes.size(), 3u);
  // The manifest's row that does not load and the input that does not exist, each once.
  ASSERT_EQ(session->failures.size(), 2u);
  EXPECT_NE(session->failures[0].file.find("absent.bvh"), std::string::npos);
  EXPECT_NE(session->failures[1].file.find("missing-folder"), std::string::npos);
  EXPECT_EQ(session->manifests, std::vector<fs::path>{manifest});
  // A file opened alone: its name is its id, its folder the participant, no labels.
  const TakeInput* alone = session->input(single.filename().string());
  ASSERT_NE(alone, nullptr);
  EXPECT_EQ(alone->source.participant, "Male1");
  EXPECT_TRUE(alone->source.actions.empty());
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0], std::make_pair(SessionStage::Loading, 3));
  EXPECT_EQ(stages[1], std::make_pair(SessionStage::Analysing, 3));
  EXPECT_EQ(advanced, 3 + 3);  // one per input, one per take (with its copy)
  // Both copies of every take are analysed and a take's copies share its prepared motion.
  const std::string id = (test::mocapDir() / kWalkRun).string();
  const TakeAnalysis* take = session->analysis({id, false});
  const TakeAnalysis* mirror = session->analysis({id, true});
  ASSERT_TRUE(take && mirror);
  EXPECT_EQ(session->prepared({id, false})->frameCount(), take->frameCount);
  EXPECT_EQ(session->prepared({id, false}), session->prepared({id, false}));  // cached
  EXPECT_FALSE(session->transitionsOf({id, false}).empty());
  EXPECT_EQ(session->analysis({"no such take", false}), nullptr);
}

TEST(Session, ReanalysingOneTakeEqualsTheWholeAnalysis) {
  // The temporary manifests name takes of ../shared/mocap, outside their folder.
  io::FilePolicy outside;
  outside.readOutsideManifestFolder = true;
  const io::ScopedFilePolicy policy(outside);
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  AnalysisOptions options;
  options.createdUtc = "2000-01-01T00:00:00Z";
  const auto session = openSession({smallManifest(dir)}, options);
  ASSERT_TRUE(session->analysisError.empty());
  // An annotation that changes one take: its contact edits move its steps.
  const std::string id = (test::mocapDir() / kWalkRun).string();
  AnalysisOptions edited = options;
  edited.annotations.source = "constructed";
  edited.annotations.takes[id].excludeReason = "checked apart";
  const auto part = reanalyseSessionTakes(*session, edited, {id});
  const auto whole = reanalyseSession(*session, edited);
  ASSERT_TRUE(part->analysisError.empty() && whole->analysisError.empty());
  EXPECT_TRUE(part->analysis({id, false})->excluded);
  // Everything written from them is the same, byte for byte.
  EXPECT_EQ(io::stepsCsv(part->result), io::stepsCsv(whole->result));
  EXPECT_EQ(io::graphsCsv(part->table()), io::graphsCsv(whole->table()));
  EXPECT_NE(io::graphsCsv(part->table()), io::graphsCsv(session->table()));
  // The loaded takes are the session's own, not loaded again.
  EXPECT_EQ(part->takes.size(), session->takes.size());
  EXPECT_EQ(part->failures.size(), session->failures.size());
}

TEST(Session, CancellingStopsAtTheNextCheckpoint) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  int checked = 0;
  SessionProgress progress;
  progress.cancelled = [&] { return ++checked > 1; };  // after the first input
  EXPECT_THROW(openSession({smallManifest(dir), test::mocapDir() / kSingle}, {}, progress),
               SessionCancelled);
  EXPECT_EQ(checked, 2);
}

TEST(Session, NoTakeIsAnAnalysisErrorNotAnException) {
  const fs::path dir = test::tempDir();
  const auto session = openSession({dir / "nothing.bvh"}, {});
  EXPECT_TRUE(session->takes.empty());
  ASSERT_EQ(session->failures.size(), 1u);
  EXPECT_FALSE(session->analysisError.empty());
}

}  // namespace
}  // namespace stepgraph::pipeline
