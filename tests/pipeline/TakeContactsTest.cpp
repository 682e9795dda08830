// One take's contacts (pipeline/TakeContacts.h), as `inspect --contacts` and `render skeleton`
// read them: the same steps, contacts and frames as the take's analysis in a whole dataset
// (what the studio shows), per-take overrides found for a file given by its path, and a take
// without feet coming back failed but playable.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestData.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/Session.h"
#include "stepgraph/pipeline/TakeContacts.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(TakeContacts, AreTheDatasetAnalysisOfTheTake) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path manifest = test::mocapDir() / "MANIFEST.tsv";
  const AnalysisOptions defaults;
  for (const char* id : {"cmu_asfamc/127/127_04.amc", "cmu_bvh/07/07_12.bvh"}) {
    const std::optional<TakeSource> source = findDatasetTake(manifest, test::mocapDir() / id);
    ASSERT_TRUE(source) << id;
    EXPECT_EQ(source->id, id);
    const TakeContacts take = takeContacts(*source, defaults);
    ASSERT_FALSE(take.analysis.failed) << take.analysis.error;
    // The session (the studio) analyses the same take in its dataset.
    const auto session = openSession({manifest}, defaults);
    const TakeAnalysis* analysed = session->analysis({id, false});
    ASSERT_NE(analysed, nullptr);
    EXPECT_EQ(take.analysis.steps.contacts.left, analysed->steps.contacts.left) << id;
    EXPECT_EQ(take.analysis.steps.contacts.right, analysed->steps.contacts.right) << id;
    ASSERT_EQ(take.analysis.steps.steps.size(), analysed->steps.steps.size()) << id;
    for (size_t i = 0; i < analysed->steps.steps.size(); ++i) {
      EXPECT_EQ(take.analysis.steps.steps[i].startFrame, analysed->steps.steps[i].startFrame);
      EXPECT_EQ(take.analysis.steps.steps[i].endFrame, analysed->steps.steps[i].endFrame);
    }
    // Frames are the analysis' (60 per second), the ones the studio's timeline counts.
    EXPECT_EQ(take.prepared.frameCount(), session->prepared({id, false})->frameCount());
    EXPECT_DOUBLE_EQ(take.prepared.frameTimeS(), 1.0 / 60.0);
    EXPECT_EQ(take.analysis.sourceFrames.firstFileFrame, analysed->sourceFrames.firstFileFrame);
  }
}

TEST(TakeContacts, AFileFindsItsPerTakeOverrideByPath) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path file = test::mocapDir() / "cmu_asfamc/127/127_04.amc";
  AnalysisOptions options;
  options.takeOverrides["127/127_04.amc"] = {{"contact.on_speed_mps", "0.05"}};
  options.takeOverrides["cmu_asfamc/127/127_05.amc"] = {{"contact.on_height_m", "0.2"}};
  const TakeSource source = fileTakeSource(file, options);
  EXPECT_EQ(source.id, "127/127_04.amc");
  EXPECT_EQ(source.participant, "127");
  const TakeContacts with = takeContacts(source, options);
  const AnalysisOptions defaults;
  const TakeContacts without = takeContacts(fileTakeSource(file, defaults), defaults);
  ASSERT_FALSE(with.analysis.failed || without.analysis.failed);
  EXPECT_EQ(with.analysis.overrides, options.takeOverrides.at("127/127_04.amc"));
  EXPECT_NE(with.analysis.steps.contacts.left, without.analysis.steps.contacts.left)
      << "feet still below 5 cm/s only: other contacts";
  // A suffix must be whole path components: "7/127_04.amc" names no folder of the path.
  AnalysisOptions partial;
  partial.takeOverrides["7/127_04.amc"] = {{"contact.on_height_m", "0.02"}};
  EXPECT_EQ(fileTakeSource(file, partial).id, file.string());
}

TEST(TakeContacts, ATakeWithoutFeetIsFailedButPlayable) {
  const fs::path dir = test::tempDir();
  std::ofstream(dir / "stick.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
                                      "  CHANNELS 3 Xposition Yposition Zposition\n"
                                      "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\n"
                                      "MOTION\nFrames: 3\nFrame Time: 0.0333333\n"
                                      "0 0.9 0\n0.01 0.9 0\n0.02 0.9 0\n";
  const AnalysisOptions defaults;
  const TakeContacts take = takeContacts(fileTakeSource(dir / "stick.bvh", defaults), defaults);
  EXPECT_TRUE(take.analysis.failed);
  EXPECT_FALSE(take.analysis.error.empty());
  EXPECT_GT(take.prepared.frameCount(), 3) << "resampled to 60 fps all the same";
}

}  // namespace
}  // namespace stepgraph::pipeline
