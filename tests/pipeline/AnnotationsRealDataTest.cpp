// Annotations on the real takes of ../shared/mocap (docs/annotations.md): an excluded take
// leaves every graph, bound and clip; a removed contact merges its take's steps; a set contact
// adds the step it implies; edits survive into the lookup table's provenance and the synthesis'
// clip contacts; wrong annotations are errors with their JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>

#include "TestData.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/DatasetAnnotations.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr const char* kExcluded = "cmu_asfamc/127/127_04.amc";
constexpr const char* kWalk = "cmu_asfamc/16/16_15.amc";

fs::path manifest() {
  return test::mocapDir() / "MANIFEST.tsv";
}

Annotations annotations(const std::string& takesJson) {
  const io::AnnotationsRead r = io::annotationsFromJson(
      R"({"schema": "stepgraph.annotations/1", "takes": )" + takesJson + "}", "test.json");
  EXPECT_TRUE(r.ok()) << r.errors.front().where << ": " << r.errors.front().message;
  return r.annotations;
}

DatasetAnalysis run(const Annotations& a) {
  AnalysisOptions options;
  options.annotations = a;
  options.createdUtc = "2000-01-01T00:00:00Z";
  return analyzeDataset(manifest(), options);
}

// The analysis without annotations, once for the suite.
const DatasetAnalysis& baseline() {
  static const std::unique_ptr<DatasetAnalysis> b = [] {
    AnalysisOptions options;
    options.createdUtc = "2000-01-01T00:00:00Z";
    return std::make_unique<DatasetAnalysis>(analyzeDataset(manifest(), options));
  }();
  return *b;
}

const TakeAnalysis& take(const AnalysisResult& r, const TakeRef& ref) {
  for (const TakeAnalysis& t : r.takes) {
    if (t.take == ref) return t;
  }
  throw std::runtime_error("no take " + ref.name());
}

bool inAnyGraph(const LookupTable& table, const std::string& id) {
  for (const auto& kv : table.graphs) {
    for (const TakeAlignment& a : kv.second.takes) {
      if (a.take.id == id) return true;
    }
  }
  return false;
}

TEST(AnnotationsRealData, AnExcludedTakeLeavesEveryGraphBoundAndClip) {
  STEPGRAPH_REQUIRE_MOCAP();
  const AnalysisResult& before = baseline().result;
  ASSERT_TRUE(inAnyGraph(before.table, kExcluded)) << "127_04 is in walk>run, stand>walk";
  const AnalysisResult after =
      run(annotations(std::string(R"({")") + kExcluded + R"(": {"exclude": "testing"}})")).result;
  ASSERT_TRUE(after.annotationErrors.empty());
  EXPECT_FALSE(inAnyGraph(after.table, kExcluded));
  EXPECT_TRUE(std::none_of(after.table.clips.begin(), after.table.clips.end(),
                           [](const StepClip& c) { return c.take.id == kExcluded; }));
  // Its steps no longer count: every graph it was in loses exactly its two copies, and the
  // bounds of the actions its steps have lose its steps.
  for (const auto& [pair, g] : before.table.graphs) {
    if (g.derived) continue;
    const size_t own = std::count_if(g.takes.begin(), g.takes.end(),
                                     [](const TakeAlignment& a) { return a.take.id == kExcluded; });
    const TransitionGraph* now = after.table.findGraph(pair.first, pair.second);
    if (own == g.takes.size()) {
      EXPECT_TRUE(now == nullptr || now->derived) << pair.first << ">" << pair.second;
      continue;
    }
    ASSERT_NE(now, nullptr) << pair.first << ">" << pair.second;
    EXPECT_EQ(now->takes.size(), g.takes.size() - own) << pair.first << ">" << pair.second;
  }
  const TakeAnalysis& excluded = take(before, {kExcluded, false});
  int walkSteps = 0;
  for (const Step& s : excluded.steps.steps) walkSteps += s.actionClass == ActionClass::Walk;
  ASSERT_GT(walkSteps, 0);
  EXPECT_EQ(after.table.bounds.at("walk").stepCount,
            before.table.bounds.at("walk").stepCount - walkSteps);
  // It is still analysed (the report and the studio show it), and says why it is out.
  const TakeAnalysis& t = take(after, {kExcluded, false});
  EXPECT_TRUE(t.excluded);
  EXPECT_EQ(t.excludeReason, "testing");
  EXPECT_TRUE(take(after, {kExcluded, true}).excluded);
  EXPECT_EQ(t.steps.steps.size(), excluded.steps.steps.size());
  // steps.csv has no rows of it; the report lists it with its reason.
  EXPECT_EQ(io::stepsCsv(after).find(kExcluded), std::string::npos);
  const std::string report = io::reportMarkdown(after, gaitOverview(after), {});
  const size_t section = report.find("## Annotations applied");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(report.find(std::string("| ") + kExcluded + " | testing |", section),
            std::string::npos);
}

// A contact of 16_15's left foot in the middle of the take, as detection finds it (file frames).
struct Contact {
  int onFile = 0, offFile = 0;
  ContactInterval analysis;
};
Contact middleLeftContact() {
  const TakeAnalysis& t = take(baseline().result, {kWalk, false});
  const auto& list = t.steps.contacts.leftIntervals;
  const ContactInterval c = list[list.size() / 2];
  Contact out;
  out.analysis = c;
  t.sourceFrames.toFileRange(c.first, c.last, out.onFile, out.offFile);
  return out;
}

TEST(AnnotationsRealData, RemovingADetectedContactLowersTheStepCount) {
  STEPGRAPH_REQUIRE_MOCAP();
  const TakeAnalysis& before = take(baseline().result, {kWalk, false});
  const Contact c = middleLeftContact();
  const int inside = (c.onFile + c.offFile) / 2;
  const AnalysisResult after =
      run(annotations(std::string(R"({")") + kWalk +
                      R"(": {"contacts": [{"foot": "left", "remove_at_frame": )" +
                      std::to_string(inside) + "}]}}"))
          .result;
  ASSERT_TRUE(after.annotationErrors.empty()) << after.annotationErrors.front().message;
  const TakeAnalysis& t = take(after, {kWalk, false});
  EXPECT_EQ(t.steps.steps.size() + 1, before.steps.steps.size());
  EXPECT_EQ(t.stepsWithoutEdits, static_cast<int>(before.steps.steps.size()));
  ASSERT_EQ(t.contactEdits.size(), 1u);
  EXPECT_EQ(t.contactEdits[0].firstFrame, c.analysis.first);
  EXPECT_EQ(t.contactEdits[0].stepsBefore.size(), 2u);
  // The mirrored copy loses the same contact of its right foot.
  const TakeAnalysis& m = take(after, {kWalk, true});
  EXPECT_EQ(m.steps.steps.size() + 1, take(baseline().result, {kWalk, true}).steps.steps.size());
  ASSERT_EQ(m.contactEdits.size(), 1u);
  EXPECT_EQ(m.contactEdits[0].foot, Foot::Right);
  // The merged step spans the removed strike and is the only one marked edited.
  const auto edited = std::count_if(t.steps.steps.begin(), t.steps.steps.end(),
                                    [](const Step& s) { return s.edited; });
  EXPECT_EQ(edited, 1);
  for (const Step& s : t.steps.steps) {
    if (s.edited) {
      EXPECT_LT(s.startFrame, c.analysis.first);
      EXPECT_GT(s.endFrame, c.analysis.first);
    }
  }
  // 16_15 is a steady walk: its clips follow its steps.
  const auto clips = std::count_if(after.table.clips.begin(), after.table.clips.end(),
                                   [](const StepClip& s) { return s.take.id == kWalk; });
  const auto clipsBefore =
      std::count_if(baseline().result.table.clips.begin(), baseline().result.table.clips.end(),
                    [](const StepClip& s) { return s.take.id == kWalk; });
  EXPECT_EQ(clips + 2, clipsBefore);
}

TEST(AnnotationsRealData, SettingAContactIntervalAddsTheStepItImplies) {
  STEPGRAPH_REQUIRE_MOCAP();
  // A left contact set in the middle of the left foot's swing between two detected contacts:
  // a strike the detector did not find. The step it implies starts at that strike.
  const TakeAnalysis& before = take(baseline().result, {kWalk, false});
  const auto& left = before.steps.contacts.leftIntervals;
  const size_t k = left.size() / 2;
  const int swingFirst = left[k].last + 1, swingLast = left[k + 1].first - 1;
  const int on = before.sourceFrames.toFile(swingFirst + (swingLast - swingFirst) / 3);
  const int off = before.sourceFrames.toFile(swingFirst + 2 * (swingLast - swingFirst) / 3);
  const AnalysisResult after =
      run(annotations(std::string(R"({")") + kWalk +
                      R"(": {"contacts": [{"foot": "left", "on_frame": )" + std::to_string(on) +
                      R"(, "off_frame": )" + std::to_string(off) + "}]}}"))
          .result;
  ASSERT_TRUE(after.annotationErrors.empty()) << after.annotationErrors.front().message;
  const TakeAnalysis& t = take(after, {kWalk, false});
  EXPECT_EQ(t.steps.steps.size(), before.steps.steps.size() + 1);
  const int strike = before.sourceFrames.toAnalysis(on);
  const auto implied = std::find_if(t.steps.steps.begin(), t.steps.steps.end(),
                                    [&](const Step& s) { return s.startFrame == strike; });
  ASSERT_NE(implied, t.steps.steps.end());
  EXPECT_EQ(implied->foot, Foot::Left);
  EXPECT_TRUE(implied->edited);
  ASSERT_EQ(t.contactEdits.size(), 1u);
  EXPECT_TRUE(t.contactEdits[0].replaced.empty());
  EXPECT_EQ(take(after, {kWalk, true}).steps.steps.size(), before.steps.steps.size() + 1);
}

TEST(AnnotationsRealData, LabelsOverrideTheManifestsActions) {
  STEPGRAPH_REQUIRE_MOCAP();
  // 127_20 is labelled run>stop>run but never stands still; as run>walk it measures a graph.
  const std::string id = "cmu_asfamc/127/127_20.amc";
  const AnalysisResult after =
      run(annotations(R"({")" + id + R"(": {"labels": "run>walk"}})")).result;
  const TakeAnalysis& t = take(after, {id, false});
  EXPECT_TRUE(t.labelsFromAnnotations);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"run", "walk"}));
  EXPECT_FALSE(inAnyGraph(baseline().result.table, id));
  EXPECT_TRUE(inAnyGraph(after.table, id));
}

TEST(AnnotationsRealData, UnknownTakesAndEditsThatMatchNothingAreErrorsWithTheirPath) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Contact c = middleLeftContact();
  // Frame inside the right foot's swing? Use the left contact's frames for the right foot only
  // where the right foot is in the air there.
  const TakeAnalysis& before = take(baseline().result, {kWalk, false});
  int rightInAir = -1;
  for (int f = c.analysis.first; f <= c.analysis.last; ++f) {
    if (!before.steps.contacts.right[static_cast<size_t>(f)]) rightInAir = f;
  }
  ASSERT_GE(rightInAir, 0) << "single support in a walk";
  const int file = before.sourceFrames.toFile(rightInAir);
  const AnalysisResult after =
      run(annotations(std::string(R"({"nosuch/take.bvh": {"exclude": "x"}, ")") + kWalk +
                      R"(": {"contacts": [{"foot": "right", "remove_at_frame": )" +
                      std::to_string(file) + R"(}, {"foot": "left", "on_frame": 100000, )" +
                      R"("off_frame": 100010}]}})"))
          .result;
  ASSERT_EQ(after.annotationErrors.size(), 3u);
  EXPECT_EQ(after.annotationErrors[0].where, R"(takes["nosuch/take.bvh"])");
  EXPECT_NE(after.annotationErrors[0].message.find("unknown take"), std::string::npos);
  EXPECT_EQ(after.annotationErrors[1].where,
            std::string(R"(takes[")") + kWalk + R"("].contacts[0])");
  EXPECT_NE(after.annotationErrors[1].message.find("matches nothing"), std::string::npos);
  EXPECT_EQ(after.annotationErrors[2].where,
            std::string(R"(takes[")") + kWalk + R"("].contacts[1])");
  EXPECT_NE(after.annotationErrors[2].message.find("outside"), std::string::npos);
  // annotate check finds the same, without analysing the dataset.
  AnalysisOptions options;
  options.annotations = after.annotations;
  const AnnotationCheck check = checkAnnotations(manifest(), options);
  ASSERT_EQ(check.errors.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(check.errors[i].where, after.annotationErrors[i].where);
    EXPECT_EQ(check.errors[i].message, after.annotationErrors[i].message);
  }
  EXPECT_EQ(check.datasetTakes, static_cast<int>(test::manifestTakes().size()));
}

TEST(AnnotationsRealData, TheTableRecordsTheEditsAndTheClipDatabaseHoldsTheEditedContacts) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Contact c = middleLeftContact();
  const Annotations a = annotations(std::string(R"({")") + kWalk +
                                    R"(": {"contacts": [{"foot": "left", "remove_at_frame": )" +
                                    std::to_string((c.onFile + c.offFile) / 2) + "}]}}");
  const DatasetAnalysis d = run(a);
  const auto& p = d.result.table.provenance.parameters;
  EXPECT_EQ(p.at("annotations.sha256"), a.sha256);
  EXPECT_EQ(p.at("annotations.file"), "test.json");
  EXPECT_EQ(p.at(std::string("annotations.contacts.") + kWalk),
            "left remove_at " + std::to_string((c.onFile + c.offFile) / 2));
  // Without annotations the parameters hold none of this.
  for (const auto& kv : baseline().result.table.provenance.parameters)
    EXPECT_NE(kv.first.rfind("annotations.", 0), 0u) << kv.first;
  // The table's options come back with the edits (a reader of the table knows them), and the
  // clip database the synthesis reads holds the contacts as edited: the removed one is gone.
  std::vector<std::string> ids;
  for (const TakeSource& t : d.result.table.provenance.takes) ids.push_back(t.id);
  const AnalysisOptions back = optionsFromParameters(d.result.table.provenance.parameters, ids);
  ASSERT_NE(back.annotations.find(kWalk), nullptr);
  EXPECT_EQ(back.annotations.find(kWalk)->contacts.size(), 1u);
  // The takes the table's clips index are those the written database holds.
  auto baked = [](const DatasetAnalysis& run) -> std::optional<BakedTake> {
    const std::vector<std::string> used = clipTakeIds(run.result.table);
    if (!run.clipSpool || !std::binary_search(used.begin(), used.end(), kWalk)) return std::nullopt;
    return run.clipSpool->read(kWalk);
  };
  ASSERT_TRUE(baked(d).has_value()) << "16_15 is a steady walk: all its steps are clips";
  ASSERT_TRUE(baked(baseline()).has_value());
  for (int f = c.analysis.first; f <= c.analysis.last; ++f)
    EXPECT_EQ(baked(d)->original.left[static_cast<size_t>(f)], 0) << f;
  EXPECT_EQ(baked(baseline())->original.left[static_cast<size_t>(c.analysis.first + 1)], 1);
  // ... and the mirrored copy's right foot likewise.
  ASSERT_TRUE(baked(d)->mirrored.has_value());
  EXPECT_EQ(baked(d)->mirrored->right[static_cast<size_t>(c.analysis.first + 1)], 0);
}

TEST(AnnotationsRealData, EditedStepsReachTheGraphsAndTheLookupTable) {
  STEPGRAPH_REQUIRE_MOCAP();
  // A contact of 127_04 (in walk>run) moved by a few frames: its steps around the moved strike
  // are edited in the graph's alignment too, and lookup.json keeps the mark.
  const TakeAnalysis& before = take(baseline().result, {kExcluded, false});
  const auto& right = before.steps.contacts.rightIntervals;
  const ContactInterval c = right[right.size() / 2];
  const int on = before.sourceFrames.toFile(c.first + 3), off = before.sourceFrames.toFile(c.last);
  const AnalysisResult after =
      run(annotations(std::string(R"({")") + kExcluded +
                      R"(": {"contacts": [{"foot": "right", "on_frame": )" + std::to_string(on) +
                      R"(, "off_frame": )" + std::to_string(off) + "}]}}"))
          .result;
  ASSERT_TRUE(after.annotationErrors.empty());
  const TransitionGraph* g = after.table.findGraph("walk", "run");
  ASSERT_NE(g, nullptr);
  int edited = 0;
  for (const TakeAlignment& a : g->takes) {
    for (const AlignedStep& s : a.steps) {
      if (s.edited) {
        ++edited;
        EXPECT_EQ(a.take.id, kExcluded);
      }
    }
  }
  EXPECT_GT(edited, 0);
  const fs::path dir = test::tempDir();
  io::writeLookupTable(after.table, dir / "lookup.json");
  const LookupTable back = io::readLookupTable(dir / "lookup.json");
  int backEdited = 0;
  for (const TakeAlignment& a : back.findGraph("walk", "run")->takes) {
    for (const AlignedStep& s : a.steps) backEdited += s.edited;
  }
  EXPECT_EQ(backEdited, edited);
  // Without annotations no step carries the key at all.
  EXPECT_EQ(io::lookupTableToJson(baseline().result.table).find("\"edited\""), std::string::npos);
}

TEST(AnnotationsRealData, TheSameAnnotationsGiveTheSameOutputs) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Contact c = middleLeftContact();
  const Annotations a =
      annotations(std::string(R"({")") + kExcluded + R"(": {"exclude": "x"}, ")" + kWalk +
                  R"(": {"contacts": [{"foot": "left", "remove_at_frame": )" +
                  std::to_string(c.onFile + 1) + "}]}}");
  const AnalysisResult one = run(a).result, two = run(a).result;
  EXPECT_EQ(io::stepsCsv(one), io::stepsCsv(two));
  EXPECT_EQ(io::graphsCsv(one.table), io::graphsCsv(two.table));
  EXPECT_EQ(io::reportMarkdown(one, gaitOverview(one), {}),
            io::reportMarkdown(two, gaitOverview(two), {}));
}

}  // namespace
}  // namespace stepgraph::pipeline
