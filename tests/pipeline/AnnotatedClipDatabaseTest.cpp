// The clip database of an annotated analysis, on the real takes of ../shared/mocap: what
// `stepgraph analyze --annotations` bakes into clips.bin (analyzeDataset, then
// writeAnalysisOutputs) and `stepgraph synth` reads back must give the synthesis that the
// studio and `stepgraph evaluate` make from the takes in memory with the same annotations, and
// that synthesis must show the annotations: an excluded take blends no clip, and an edited
// contact is the one the clips carry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include "TestData.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path manifest() {
  return test::mocapDir() / "MANIFEST.tsv";
}

Annotations annotations(const std::string& takesJson) {
  const io::AnnotationsRead r = io::annotationsFromJson(
      R"({"schema": "stepgraph.annotations/1", "takes": )" + takesJson + "}", "test.json");
  EXPECT_TRUE(r.ok()) << r.errors.front().where << ": " << r.errors.front().message;
  return r.annotations;
}

AnalysisOptions optionsWith(const Annotations& a) {
  AnalysisOptions options;
  options.annotations = a;
  options.createdUtc = "2000-01-01T00:00:00Z";
  return options;
}

SynthesisRequest walkToRun() {
  SynthesisRequest r;
  r.origin = "walk";
  r.target = "run";
  r.vFromMps = 1.3;
  r.vToMps = 3.8;
  return r;
}

// The takes in memory, loaded once (what the studio holds).
const DatasetLoad& loaded() {
  static const std::unique_ptr<DatasetLoad> d =
      std::make_unique<DatasetLoad>(loadDataset(manifest()));
  return *d;
}

// A table, the clips it reads and the walk-to-run synthesis from them.
struct ClipPath {
  std::unique_ptr<AnalysisResult> result;  ///< in memory (the memory provider reads it)
  LookupTable table;
  std::unique_ptr<ClipProvider> clips;
  SynthesisResult synthesis;
};

// The in-memory path (the studio's, evaluate's): the takes analysed with the annotations,
// clips baked from them on first use.
ClipPath inMemory(const Annotations& a) {
  const AnalysisOptions options = optionsWith(a);
  ClipPath run;
  run.result = std::make_unique<AnalysisResult>(analyze(loaded().takes, options));
  EXPECT_TRUE(run.result->annotationErrors.empty());
  run.table = run.result->table;
  run.clips = memoryClipProvider(loaded().takes, *run.result, options);
  run.synthesis = synthesize(run.table, walkToRun(), *run.clips);
  return run;
}

// The CLI's path: the dataset analysed as `stepgraph analyze` does, its outputs written to
// `dir`, and the table and its clips.bin read back as `stepgraph synth` does.
ClipPath fromFile(const Annotations& a, const fs::path& dir) {
  DatasetAnalysis d = analyzeDataset(manifest(), optionsWith(a));
  EXPECT_TRUE(d.result.annotationErrors.empty());
  writeAnalysisOutputs(dir, d, {});
  ClipPath run;
  run.table = io::readLookupTable(dir / "lookup.json");
  run.clips = openClipDatabase(dir / "lookup.json", run.table);
  run.synthesis = synthesize(run.table, walkToRun(), *run.clips);
  return run;
}

// Every copy the two tables' clips index reads the same from both providers: contacts,
// support levels and motion.
void expectSameClips(const ClipPath& file, const ClipPath& memory) {
  ASSERT_EQ(clipTableDigest(file.table), clipTableDigest(memory.table));
  std::set<TakeRef> copies;
  for (const StepClip& c : file.table.clips) copies.insert(c.take);
  ASSERT_FALSE(copies.empty());
  for (const TakeRef& ref : copies) {
    const ClipSource& a = file.clips->source(ref);
    const ClipSource& b = memory.clips->source(ref);
    EXPECT_EQ(a.leftContact, b.leftContact) << ref.name();
    EXPECT_EQ(a.rightContact, b.rightContact) << ref.name();
    EXPECT_EQ(a.supportHeightM, b.supportHeightM) << ref.name();
    EXPECT_EQ(a.floorHeightM, b.floorHeightM) << ref.name();
    ASSERT_EQ(a.motion.frameCount(), b.motion.frameCount()) << ref.name();
    const int last = a.motion.frameCount() - 1;
    EXPECT_EQ(a.motion.rootTranslationM(last), b.motion.rootTranslationM(last)) << ref.name();
  }
}

std::set<std::string> blendedTakes(const SynthesisResult& r) {
  std::set<std::string> out;
  for (const SynthesizedStep& s : r.steps) {
    for (const SynthesizedClip& c : s.clips) out.insert(c.take.name());
  }
  return out;
}

void expectSameSynthesis(const SynthesisResult& a, const SynthesisResult& b) {
  ASSERT_EQ(a.motion.frameCount(), b.motion.frameCount());
  ASSERT_EQ(a.motion.jointCount(), b.motion.jointCount());
  EXPECT_EQ(a.referenceTake, b.referenceTake);
  EXPECT_EQ(blendedTakes(a), blendedTakes(b));
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    ASSERT_EQ(a.steps[i].clips.size(), b.steps[i].clips.size()) << "step " << i;
    for (size_t k = 0; k < a.steps[i].clips.size(); ++k) {
      EXPECT_EQ(a.steps[i].clips[k].take, b.steps[i].clips[k].take) << "step " << i;
      EXPECT_EQ(a.steps[i].clips[k].startFrame, b.steps[i].clips[k].startFrame) << "step " << i;
    }
  }
  for (int f = 0; f < a.motion.frameCount(); ++f) {
    for (int j = 0; j < a.motion.jointCount(); ++j) {
      ASSERT_EQ(a.motion.localRotation(f, j).coeffs(), b.motion.localRotation(f, j).coeffs())
          << "frame " << f << " joint " << j;
      ASSERT_EQ(a.motion.localTranslationM(f, j), b.motion.localTranslationM(f, j))
          << "frame " << f << " joint " << j;
    }
  }
  EXPECT_EQ(a.leftContact, b.leftContact);
  EXPECT_EQ(a.rightContact, b.rightContact);
  EXPECT_EQ(a.supportLevelM, b.supportLevelM);
}

// The analysis and synthesis without annotations, in memory.
const ClipPath& plain() {
  static const ClipPath p = inMemory({});
  return p;
}

const TakeAnalysis& analysisOf(const AnalysisResult& r, const TakeRef& ref) {
  for (const TakeAnalysis& t : r.takes) {
    if (t.take == ref) return t;
  }
  throw std::runtime_error("no take " + ref.name());
}

TEST(AnnotatedClipDatabase, AnExcludedTakeIsInNoClipAndTheFileSynthesisIsTheInMemoryOne) {
  STEPGRAPH_REQUIRE_MOCAP();
  // Exclude the take of the clip that the plain synthesis blends first.
  ASSERT_FALSE(plain().synthesis.steps.empty());
  ASSERT_FALSE(plain().synthesis.steps.front().clips.empty());
  const std::string id = plain().synthesis.steps.front().clips.front().take.id;
  const Annotations a = annotations(R"({")" + id + R"(": {"exclude": "testing the database"}})");
  const fs::path dir = test::tempDir() / "out";
  const ClipPath file = fromFile(a, dir);
  const ClipPath memory = inMemory(a);
  expectSameClips(file, memory);
  expectSameSynthesis(file.synthesis, memory.synthesis);
  // The database holds no copy of it, and no step of either synthesis blends it.
  EXPECT_FALSE(io::ClipDatabaseFile::open(dir / "clips.bin").contains(id));
  for (const std::string& name : blendedTakes(file.synthesis))
    EXPECT_NE(TakeRef::fromName(name).id, id) << name;
  EXPECT_NE(file.synthesis.referenceTake.id, id);
  // Without the annotation it is baked (it was blended).
  const fs::path plainDir = test::tempDir() / "plain";
  const ClipPath plainFile = fromFile({}, plainDir);
  expectSameClips(plainFile, plain());
  expectSameSynthesis(plainFile.synthesis, plain().synthesis);
  EXPECT_TRUE(io::ClipDatabaseFile::open(plainDir / "clips.bin").contains(id));
}

TEST(AnnotatedClipDatabase, AnEditedContactIsTheOneTheBakedClipsCarry) {
  STEPGRAPH_REQUIRE_MOCAP();
  // The stance foot of the first blended clip lifts earlier, three quarters into what was its
  // stance inside the clip, and is in the air for the rest of it: a contact interval the
  // detector did not find, which the clips must carry.
  const SynthesizedClip& clip = plain().synthesis.steps.front().clips.front();
  const TakeAnalysis& copy = analysisOf(*plain().result, clip.take);
  const FootContacts& contacts = copy.steps.contacts;
  const ContactInterval* chosen = nullptr;
  Foot copyFoot = Foot::Left;
  int newLast = 0;
  for (Foot foot : {Foot::Left, Foot::Right}) {
    for (const ContactInterval& c :
         foot == Foot::Left ? contacts.leftIntervals : contacts.rightIntervals) {
      const int from = std::max(c.first, clip.startFrame), to = std::min(c.last, clip.endFrame);
      if (!chosen && to - from >= 8) {
        chosen = &c;
        copyFoot = foot;
        newLast = from + 3 * (to - from) / 4;
      }
    }
  }
  ASSERT_NE(chosen, nullptr) << clip.take.name() << " frames " << clip.startFrame << ".."
                             << clip.endFrame << ": a foot planted for most of the clip";
  int on = 0, off = 0;
  copy.sourceFrames.toFileRange(chosen->first, newLast, on, off);
  // The annotation names the take's own foot: the mirrored copy has them swapped.
  const Foot annotated =
      clip.take.mirrored ? (copyFoot == Foot::Left ? Foot::Right : Foot::Left) : copyFoot;
  const Annotations a =
      annotations(R"({")" + clip.take.id + R"(": {"contacts": [{"foot": ")" + footName(annotated) +
                  R"(", "on_frame": )" + std::to_string(on) + R"(, "off_frame": )" +
                  std::to_string(off) + "}]}}");
  const fs::path dir = test::tempDir() / "out";
  const ClipPath file = fromFile(a, dir);
  const ClipPath memory = inMemory(a);
  expectSameClips(file, memory);
  expectSameSynthesis(file.synthesis, memory.synthesis);

  // clips.bin carries the edited contact: planted up to the new off frame, lifted after it,
  // where the detector had the foot down.
  const BakedTake baked = io::ClipDatabaseFile::open(dir / "clips.bin").read(clip.take.id);
  ASSERT_TRUE(!clip.take.mirrored || baked.mirrored.has_value());
  const CopyContacts& bakedCopy = clip.take.mirrored ? *baked.mirrored : baked.original;
  const std::vector<unsigned char>& track =
      copyFoot == Foot::Left ? bakedCopy.left : bakedCopy.right;
  const std::vector<unsigned char>& detected =
      copyFoot == Foot::Left ? contacts.left : contacts.right;
  // The edit as the analysis applied it (file frames are coarser than analysis frames in a
  // 30 fps take: its strike may move by a frame).
  const TakeAnalysis& editedCopy = analysisOf(*memory.result, clip.take);
  ASSERT_EQ(editedCopy.contactEdits.size(), 1u);
  const int editedFirst = editedCopy.contactEdits[0].firstFrame;
  const int editedLast = editedCopy.contactEdits[0].lastFrame;
  ASSERT_LT(editedLast, chosen->last);
  EXPECT_LE(std::abs(editedFirst - chosen->first), 1);
  EXPECT_EQ(track, copyFoot == Foot::Left ? editedCopy.steps.contacts.left
                                          : editedCopy.steps.contacts.right);
  EXPECT_EQ(track[static_cast<size_t>(editedFirst)], 1);
  EXPECT_EQ(track[static_cast<size_t>(editedLast)], 1);
  for (int f = editedLast + 1; f <= chosen->last; ++f) {
    EXPECT_EQ(detected[static_cast<size_t>(f)], 1) << f;
    EXPECT_EQ(track[static_cast<size_t>(f)], 0) << f;
  }
}

}  // namespace
}  // namespace stepgraph::pipeline
