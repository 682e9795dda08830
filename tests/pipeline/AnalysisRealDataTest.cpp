// The paper's pipeline on the real takes of ../shared/mocap (skipped where absent): 127_04
// walk-to-run keys on its velocity maximum, 127_05 run-to-stop on a minimum, starts rise from
// rest and stops fall to it, every transition take contributes or says why not, statistics
// count captures, and the outputs are complete and consistent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "TestData.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {
namespace {

using io::LoadFailure;
using test::readText;

struct Corpus {
  DatasetLoad data;
  AnalysisResult result;
};

// Loaded and analysed once for the whole suite (about a second).
const Corpus& corpus() {
  static const std::unique_ptr<Corpus> c = [] {
    auto out = std::make_unique<Corpus>();
    out->data = loadDataset(test::mocapDir() / "MANIFEST.tsv");
    const AnalysisOptions options;
    out->result = analyze(out->data.takes, options);
    return out;
  }();
  return *c;
}

const TakeAlignment* alignmentOf(const TransitionGraph& g, const TakeRef& take) {
  for (const TakeAlignment& a : g.takes) {
    if (a.take == take) return &a;
  }
  return nullptr;
}

TEST(AnalysisRealData, WalkToRun127_04KeysOnTheVelocityMaximum) {
  STEPGRAPH_REQUIRE_MOCAP();
  const TransitionGraph* g = corpus().result.table.findGraph("walk", "run");
  ASSERT_NE(g, nullptr);
  EXPECT_FALSE(g->derived);
  EXPECT_EQ(g->extreme, KeyExtreme::Max);
  for (const std::string take : {"cmu_asfamc/127/127_04.amc", "cmu_asfamc/127/127_04.amc#mirror"}) {
    const TakeAlignment* a = alignmentOf(*g, TakeRef::fromName(take));
    ASSERT_NE(a, nullptr) << take;
    ASSERT_GE(a->steps.size(), 2u) << take;
    double maxSpeed = 0.0;
    for (const AlignedStep& s : a->steps) maxSpeed = std::max(maxSpeed, s.speedMps);
    EXPECT_DOUBLE_EQ(a->keySpeedMps, maxSpeed) << take;
    // The key is a running step, reached from slower (walking) steps before it.
    EXPECT_GT(a->keySpeedMps, 3.0) << take;
    EXPECT_LT(a->steps.front().speedMps, 2.0) << take;
    EXPECT_LT(a->steps.front().alignedIndex, 0) << take;
    for (const AlignedStep& s : a->steps) {
      EXPECT_EQ(s.alignedIndex, s.stepIndex - a->keyStepIndex);
      if (s.stepIndex == a->keyStepIndex) {
        EXPECT_TRUE(s.kept);
      }
    }
  }
}

TEST(AnalysisRealData, RunToStop127_05KeysOnAMinimum) {
  STEPGRAPH_REQUIRE_MOCAP();
  const TransitionGraph* g = corpus().result.table.findGraph("run", "stop");
  ASSERT_NE(g, nullptr);
  EXPECT_FALSE(g->derived);
  EXPECT_EQ(g->extreme, KeyExtreme::Min);
  const TakeAlignment* a = alignmentOf(*g, {"cmu_asfamc/127/127_05.amc"});
  ASSERT_NE(a, nullptr);
  ASSERT_GE(a->steps.size(), 3u);
  double minSpeed = 1e9;
  for (const AlignedStep& s : a->steps) minSpeed = std::min(minSpeed, s.speedMps);
  EXPECT_DOUBLE_EQ(a->keySpeedMps, minSpeed);
  EXPECT_LT(a->keySpeedMps, 1.0);                  // nearly stopped
  EXPECT_GT(a->steps.front().speedMps, 3.0);       // from a run
  EXPECT_GT(a->keyStepIndex, a->windowFirstStep);  // the stop comes after running steps
  // In the graph the key step is the slowest mean, and the run is faster before it.
  const GraphPoint* key = nullptr;
  for (const GraphPoint& p : g->points) {
    if (p.alignedStep == 0) key = &p;
  }
  ASSERT_NE(key, nullptr);
  EXPECT_GT(g->points.front().meanMps, key->meanMps + 1.0);
}

TEST(AnalysisRealData, WholeManifestEveryTransitionTakeContributesOrSaysWhy) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  for (const LoadFailure& f : c.data.failures) ADD_FAILURE() << f.text();
  const size_t takes = test::manifestTakes().size();
  ASSERT_GE(takes, 97u);
  ASSERT_EQ(c.data.takes.size(), takes);
  ASSERT_EQ(c.result.takes.size(), 2 * takes);  // with mirrored copies
  std::set<std::pair<std::string, std::string>> pairs;
  int contributing = 0, notMeasured = 0;
  for (const TakeAnalysis& t : c.result.takes) {
    EXPECT_FALSE(t.failed) << t.take << ": " << t.error;
    if (t.labels.size() < 2) continue;
    ASSERT_EQ(t.transitions.size(), t.labels.size() - 1) << t.take;
    for (const TransitionWindow& w : t.transitions) {
      if (w.empty()) {
        // Not measured, and the take says which phase it lacks.
        EXPECT_FALSE(w.notMeasured.empty()) << t.take << " " << w.origin << ">" << w.target;
        ++notMeasured;
        continue;
      }
      EXPECT_TRUE(w.notMeasured.empty()) << t.take;
      pairs.insert({w.origin, w.target});
      ++contributing;
      EXPECT_GE(w.keyStepIndex, w.firstStep) << t.take;
      const TransitionGraph* g = c.result.table.findGraph(w.origin, w.target);
      ASSERT_NE(g, nullptr) << w.origin << ">" << w.target;
      EXPECT_FALSE(g->derived);
      EXPECT_NE(alignmentOf(*g, t.take), nullptr)
          << t.take << " does not contribute to " << w.origin << ">" << w.target;
    }
  }
  EXPECT_EQ(c.result.transitionsAnalysed, contributing);
  // Most transition takes measure every transition they are labelled with.
  EXPECT_GT(contributing, 2 * notMeasured);
  // Derived: the inverses of measured pairs without captures, and nothing else.
  int measured = 0, derived = 0;
  for (const auto& kv : c.result.table.graphs) {
    if (kv.second.derived) {
      ++derived;
      EXPECT_EQ(pairs.count(kv.first), 0u);
      EXPECT_NE(c.result.table.findGraph(kv.second.target, kv.second.origin), nullptr);
    } else {
      ++measured;
      EXPECT_EQ(pairs.count(kv.first), 1u);
    }
  }
  EXPECT_EQ(measured, static_cast<int>(pairs.size()));
  EXPECT_GE(measured, 10);
  EXPECT_GE(derived, 4);
  // run > walk is captured (ACCAD C04): measured, not derived.
  ASSERT_NE(c.result.table.findGraph("run", "walk"), nullptr);
  EXPECT_FALSE(c.result.table.findGraph("run", "walk")->derived);
}

// A rest phase must hold rest: CMU 127_20 slows to 0.2 m/s between its runs without ever
// standing still, so its stop is not measured, and the take says so.
TEST(AnalysisRealData, ARestPhaseWithoutRestIsNotMeasured) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const TakeAnalysis& t : corpus().result.takes) {
    if (t.take.id != "cmu_asfamc/127/127_20.amc") continue;
    ASSERT_EQ(t.transitions.size(), 2u);
    for (const TransitionWindow& w : t.transitions) {
      EXPECT_TRUE(w.empty()) << w.origin << ">" << w.target;
      EXPECT_NE(w.notMeasured.find("'stop' phase"), std::string::npos) << w.notMeasured;
    }
    return;
  }
  FAIL() << "127_20 not analysed";
}

TEST(AnalysisRealData, GraphPointsCountCapturesAndBandEveryClip) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const auto& kv : corpus().result.table.graphs) {
    const TransitionGraph& g = kv.second;
    ASSERT_FALSE(g.points.empty()) << kv.first.first << ">" << kv.first.second;
    for (const GraphPoint& p : g.points) {
      EXPECT_LE(p.minMps, p.meanMps + 1e-12);
      EXPECT_LE(p.meanMps, p.maxMps + 1e-12);
      EXPECT_GE(p.alignedStep, -g.stepsBefore);
      EXPECT_LE(p.alignedStep, g.stepsAfter);
      EXPECT_GE(p.takes, p.count);
      if (g.derived) continue;
      // Independently: per capture the mean of its clips, then the mean and sample std of
      // those; min and max over every clip.
      std::map<std::string, std::vector<double>> byCapture;
      double lo = 1e9, hi = -1e9;
      int clips = 0;
      for (const TakeAlignment& a : g.takes) {
        for (const AlignedStep& s : a.steps) {
          if (!s.kept || s.alignedIndex != p.alignedStep) continue;
          byCapture[a.take.id].push_back(s.speedMps);
          lo = std::min(lo, s.speedMps);
          hi = std::max(hi, s.speedMps);
          ++clips;
        }
      }
      std::vector<double> means;
      for (const auto& [capture, speeds] : byCapture) {
        double sum = 0.0;
        for (double v : speeds) sum += v;
        means.push_back(sum / static_cast<double>(speeds.size()));
      }
      double mean = 0.0;
      for (double m : means) mean += m;
      mean /= static_cast<double>(means.size());
      double ss = 0.0;
      for (double m : means) ss += (m - mean) * (m - mean);
      const double stdMps =
          means.size() > 1 ? std::sqrt(ss / static_cast<double>(means.size() - 1)) : 0.0;
      EXPECT_EQ(p.count, static_cast<int>(means.size()));
      EXPECT_EQ(p.takes, clips);
      EXPECT_NEAR(p.meanMps, mean, 1e-12);
      EXPECT_NEAR(p.stdMps, stdMps, 1e-12);
      EXPECT_DOUBLE_EQ(p.minMps, lo);
      EXPECT_DOUBLE_EQ(p.maxMps, hi);
    }
  }
}

// What a biomechanist checks first: starts rise from rest, stops fall to it.
TEST(AnalysisRealData, StartsRiseFromRestAndStopsFallToIt) {
  STEPGRAPH_REQUIRE_MOCAP();
  const LookupTable& table = corpus().result.table;
  const TransitionGraph* standWalk = table.findGraph("stand", "walk");
  ASSERT_NE(standWalk, nullptr);
  EXPECT_EQ(standWalk->extreme, KeyExtreme::Min);
  const GraphPoint& first = standWalk->points.front();
  EXPECT_EQ(first.alignedStep, 0);  // the step from rest is the key and comes first
  EXPECT_LT(first.meanMps, 0.6);
  EXPECT_LE(first.minMps, 0.5);
  EXPECT_GE(first.count, 5);  // CMU 16_31, 16_32, 127_04, Bandai, ACCAD
  for (size_t i = 1; i < standWalk->points.size(); ++i)
    EXPECT_GT(standWalk->points[i].meanMps, first.meanMps + 0.4) << i;

  const TransitionGraph* standRun = table.findGraph("stand", "run");
  ASSERT_NE(standRun, nullptr);
  // Rises from the step out of rest to running, and holds running (within the step-to-step
  // wobble of a steady run, a tenth of its speed).
  double peak = 0.0;
  for (const GraphPoint& p : standRun->points) peak = std::max(peak, p.meanMps);
  EXPECT_LT(standRun->points.front().meanMps, 1.2);
  EXPECT_GT(peak, standRun->points.front().meanMps + 2.0);
  EXPECT_GE(standRun->points.back().meanMps, 0.9 * peak);

  for (const char* origin : {"walk", "run"}) {
    const TransitionGraph* stop = table.findGraph(origin, "stop");
    ASSERT_NE(stop, nullptr) << origin;
    EXPECT_FALSE(stop->derived);
    EXPECT_EQ(stop->points.back().alignedStep, 0) << origin;
    EXPECT_LT(stop->points.back().meanMps, 0.6) << origin;
    EXPECT_GT(stop->points.front().meanMps, stop->points.back().meanMps + 0.5) << origin;
  }
  // A request of 0 m/s is inside the rest actions' bounds.
  for (const char* rest : {"stand", "stop"}) {
    ASSERT_TRUE(table.bounds.count(rest)) << rest;
    EXPECT_EQ(table.bounds.at(rest).minMps, 0.0) << rest;
  }
}

// Table I on the captured pairs: jump > run keys on its max (the paper's cell), run > walk on
// its min; derived graphs are re-keyed on their own cell.
TEST(AnalysisRealData, GraphsKeyOnTheirTableICell) {
  STEPGRAPH_REQUIRE_MOCAP();
  const LookupTable& table = corpus().result.table;
  const TableI cells = TableI::paperDefault();
  ASSERT_NE(table.findGraph("jump", "run"), nullptr);
  EXPECT_EQ(table.findGraph("jump", "run")->extreme, KeyExtreme::Max);
  EXPECT_EQ(table.findGraph("run", "walk")->extreme, KeyExtreme::Min);
  int derived = 0;
  for (const auto& [pair, g] : table.graphs) {
    EXPECT_EQ(g.extreme, cells.resolve(pair.first, pair.second).extreme)
        << pair.first << ">" << pair.second;
    derived += g.derived;
  }
  EXPECT_GE(derived, 4);
  // Each derived graph is its measured opposite played backwards (aligned step i becomes -i),
  // then moved so that step 0 is the derived cell's extreme.
  for (const auto& [pair, g] : table.graphs) {
    if (!g.derived) continue;
    const TransitionGraph* m = table.findGraph(pair.second, pair.first);
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(g.points.size(), m->points.size());
    const int shift = g.points.front().alignedStep + m->points.back().alignedStep;
    for (size_t i = 0; i < g.points.size(); ++i) {
      const GraphPoint& back = m->points[m->points.size() - 1 - i];
      EXPECT_EQ(g.points[i].alignedStep, -back.alignedStep + shift);
      EXPECT_DOUBLE_EQ(g.points[i].meanMps, back.meanMps);
    }
    EXPECT_FALSE(checkGraphKey(g).has_value()) << pair.first << ">" << pair.second;
  }
  // The sanity rule: each graph's key mean is its extreme, or the analysis lists the graph.
  std::set<std::pair<std::string, std::string>> listed;
  for (const GraphCheck& check : corpus().result.graphChecks) {
    listed.insert({check.origin, check.target});
    EXPECT_FALSE(check.message.empty());
  }
  for (const auto& [pair, g] : table.graphs) {
    EXPECT_EQ(checkGraphKey(g).has_value(), listed.count(pair) == 1)
        << pair.first << ">" << pair.second;
  }
}

// Every step of every take lasts at least 0.15 s (no human steps faster), and a stop > run
// graph holds running after its key: walking steps never pass for running.
TEST(AnalysisRealData, PlausibleStepsAndHonestPhases) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  for (const TakeAnalysis& t : c.result.takes) {
    for (const Step& s : t.steps.steps) {
      EXPECT_GE(s.durationS, 0.15 - 1e-9) << t.take << " step " << s.index;
    }
  }
  for (const StepClip& clip : c.result.table.clips) {
    if (clip.action == "run") {
      EXPECT_TRUE(clip.stepClass == "run" || clip.stepClass == "jog")
          << clip.take << " frames " << clip.startFrame << ": a " << clip.stepClass
          << " step indexed as a run clip";
    }
    if (clip.action == "walk") {
      EXPECT_EQ(clip.stepClass, "walk") << clip.take;
    }
  }
  const TransitionGraph* stopRun = c.result.table.findGraph("stop", "run");
  ASSERT_NE(stopRun, nullptr);
  for (const GraphPoint& p : stopRun->points) {
    if (p.alignedStep > 0) {
      EXPECT_GT(p.meanMps, 2.2) << p.alignedStep;
    }
  }
  EXPECT_GT(stopRun->points.back().meanMps, stopRun->points.front().meanMps + 1.5);
}

TEST(AnalysisRealData, BoundsOrderTheGaits) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto& b = corpus().result.table.bounds;
  ASSERT_TRUE(b.count("walk") && b.count("run") && b.count("jog"));
  EXPECT_GT(b.at("walk").stepCount, 50);
  EXPECT_GT(b.at("walk").minMps, 0.4);
  EXPECT_LT(b.at("walk").maxMps, 2.5);
  EXPECT_GE(b.at("run").minMps, 2.5);
  EXPECT_LT(b.at("walk").maxMps, b.at("run").minMps);
  EXPECT_LT(b.at("jog").minMps, b.at("run").minMps);
  for (const auto& kv : b) EXPECT_LE(kv.second.minMps, kv.second.maxMps) << kv.first;
}

TEST(AnalysisRealData, ClipIndexCoversKeptStepsAndSteadyTakes) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  std::map<TakeRef, int> frames;
  for (const TakeAnalysis& t : c.result.takes) frames[t.take] = t.frameCount;
  int steadyWalk = 0, steadyRun = 0, inTransitions = 0;
  for (const StepClip& clip : c.result.table.clips) {
    const TakeRef& take = clip.take;
    ASSERT_TRUE(frames.count(take)) << take;
    EXPECT_GE(clip.startFrame, 0);
    EXPECT_LT(clip.startFrame, clip.endFrame);
    EXPECT_LT(clip.endFrame, frames[take]) << take;
    EXPECT_DOUBLE_EQ(clip.frameTimeS, 1.0 / 60.0);
    if (clip.origin.empty()) {
      steadyWalk += clip.action == "walk";
      steadyRun += clip.action == "run";
    } else {
      ++inTransitions;
    }
  }
  EXPECT_GT(steadyWalk, 100);
  EXPECT_GT(steadyRun, 30);
  int kept = 0;
  for (const auto& kv : c.result.table.graphs) {
    for (const TakeAlignment& a : kv.second.takes) {
      for (const AlignedStep& s : a.steps) kept += s.kept;
    }
  }
  EXPECT_EQ(inTransitions, kept);
}

TEST(AnalysisRealData, PreparedMotionIsReproducibleFromTheSource) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const AnalysisOptions options;
  for (const TakeAnalysis& t : c.result.takes) {
    if (t.take.id != "cmu_bvh/07/07_12.bvh" && t.take.id != "cmu_asfamc/127/127_04.amc") continue;
    const TakeSource& src = c.result.table.provenance.takes[static_cast<size_t>(t.sourceIndex)];
    const Motion prepared = prepareMotion(io::loadTake(src).motion, t.take.mirrored, options);
    ASSERT_EQ(prepared.frameCount(), t.frameCount) << t.take;
    const TakeSteps again = detectSteps(prepared, options.steps);
    ASSERT_EQ(again.steps.size(), t.steps.steps.size()) << t.take;
    for (size_t i = 0; i < again.steps.size(); ++i) {
      EXPECT_EQ(again.steps[i].startFrame, t.steps.steps[i].startFrame);
      EXPECT_DOUBLE_EQ(again.steps[i].speedMps, t.steps.steps[i].speedMps);
    }
  }
}

TEST(AnalysisRealData, OutputsAreCompleteAndTheTableRoundTrips) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Corpus& c = corpus();
  const auto dir = test::tempDir();
  io::ReportContext ctx;
  ctx.input = (test::mocapDir() / "MANIFEST.tsv").string();
  io::writeFileSet(dir, io::analysisOutputFiles(dir, c.result, gaitOverview(c.result), ctx));
  for (const char* f :
       {"lookup.json", "steps.csv", "graphs.csv", "gait.csv", "report.md", "outputs.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / f)) << f;
  }
  // No temporary files left behind by the atomic writes (outputs.json: the set's manifest).
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 6);

  const LookupTable back = io::readLookupTable(dir / "lookup.json");
  EXPECT_EQ(back.graphs.size(), c.result.table.graphs.size());
  EXPECT_EQ(back.clips.size(), c.result.table.clips.size());
  EXPECT_EQ(back.provenance.takes.size(), test::manifestTakes().size());
  // Take paths are stored relative to the table and resolve back to the files.
  for (const TakeSource& t : back.provenance.takes) {
    EXPECT_FALSE(std::filesystem::path(t.path).is_absolute()) << t.path;
    EXPECT_TRUE(std::filesystem::exists(io::resolveTakePath(dir / "lookup.json", t))) << t.path;
  }
  // Re-serialising the read table reproduces the file (apart from nothing: paths already
  // relative).
  EXPECT_EQ(io::lookupTableToJson(back), readText(dir / "lookup.json"));

  const std::string steps = readText(dir / "steps.csv");
  EXPECT_EQ(steps.substr(0, steps.find('\n')), io::kStepsCsvHeader);
  size_t stepRows = 0;
  for (const TakeAnalysis& t : c.result.takes) stepRows += t.steps.steps.size();
  const size_t lines = static_cast<size_t>(std::count(steps.begin(), steps.end(), '\n'));
  EXPECT_GE(lines - 1, stepRows);  // shared middle steps have one row per transition
  EXPECT_NE(steps.find("cmu_asfamc/127/127_04.amc#mirror,cmu127,walk,run,"), std::string::npos);
  EXPECT_NE(steps.find("cmu_bvh/02/02_01.bvh,cmu02,,,0,,1,"), std::string::npos);

  const std::string graphs = readText(dir / "graphs.csv");
  EXPECT_EQ(graphs.substr(0, graphs.find('\n')), io::kGraphsCsvHeader);
  EXPECT_NE(graphs.find("\nrun,walk,"), std::string::npos);
  EXPECT_NE(graphs.find("\nstairs_down,stairs_up,0,"), std::string::npos);
  for (size_t at = graphs.find("\nstairs_down,stairs_up,"); at != std::string::npos;
       at = graphs.find("\nstairs_down,stairs_up,", at + 1)) {
    // derived rows are flagged (derived, then the takes column)
    const std::string row = graphs.substr(at + 1, graphs.find('\n', at + 1) - at - 1);
    EXPECT_NE(row.find(",1,"), std::string::npos) << row;
  }
  // walk>stand is no reversed stand>walk: the captured walk>stop serves it, and no graph of its
  // own is written (issue 22, item 6).
  EXPECT_EQ(graphs.find("\nwalk,stand,"), std::string::npos);
  ASSERT_EQ(back.restAliases.count({"walk", "stand"}), 1u);
  EXPECT_EQ(back.restAliases.at({"walk", "stand"}), (GraphPair{"walk", "stop"}));
  EXPECT_EQ(back.findGraph("walk", "stand"), &back.graphs.at({"walk", "stop"}));

  const std::string report = readText(dir / "report.md");
  for (const char* section :
       {"## Summary", "## Takes to check", "## Velocity bounds", "## Transition graphs",
        "### walk > run", "### run > walk", "| walk > stand | walk > stop |", "## Table I as used",
        "### cmu_asfamc/127/127_04.amc", "label/classification disagreements", "cadence",
        "contacts:"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  // The T-pose of the CMU BVH takes is reported with the automatic skip.
  EXPECT_NE(report.find("anomaly (file frame 0, skipped)"), std::string::npos);
  // ... and handled anomalies do not put a take on the list to check.
  const std::string check =
      report.substr(report.find("## Takes to check"),
                    report.find("## Velocity bounds") - report.find("## Takes to check"));
  EXPECT_EQ(check.find("cmu_bvh/02/02_01.bvh"), std::string::npos) << check;
  // The take's own section says the skip was done, and advises it nowhere.
  const size_t take = report.find("### cmu_bvh/02/02_01.bvh");
  ASSERT_NE(take, std::string::npos);
  const std::string section = report.substr(take, report.find("\n### ", take + 1) - take);
  EXPECT_NE(section.find("- load: file frame 0 skipped automatically (no skip_frames given): "
                         "synthetic T-pose at frame 0"),
            std::string::npos)
      << section;
  EXPECT_NE(section.find("- anomaly (file frame 0, skipped): synthetic T-pose at frame 0"),
            std::string::npos)
      << section;
  EXPECT_EQ(section.find("--skip-frames"), std::string::npos) << section;
  EXPECT_EQ(section.find("- warning:"), std::string::npos) << section;
}

TEST(AnalysisRealData, NoMirrorNoResample) {
  STEPGRAPH_REQUIRE_MOCAP();
  AnalysisOptions options;
  options.mirror = false;
  options.resample = false;
  std::vector<TakeInput> some;
  for (const TakeInput& t : corpus().data.takes) {
    if (t.source.id.find("/127/") != std::string::npos) some.push_back(t);
  }
  const AnalysisResult r = analyze(some, options);
  ASSERT_EQ(r.takes.size(), some.size());
  for (const TakeAnalysis& t : r.takes) {
    EXPECT_FALSE(t.take.mirrored);
    EXPECT_NEAR(t.frameTimeS, 1.0 / 120.0, 1e-6);
  }
  EXPECT_NEAR(r.table.analysisFrameTimeS, 1.0 / 120.0, 1e-6);
  EXPECT_NE(r.table.findGraph("walk", "run"), nullptr);
  EXPECT_EQ(r.table.provenance.parameters.at("analysis.mirror"), "false");
}

TEST(AnalysisRealData, FolderWithoutManifestUsesTheStepClasses) {
  STEPGRAPH_REQUIRE_MOCAP();
  const DatasetLoad d = loadDataset(test::mocapDir() / "cmu_asfamc" / "127");
  ASSERT_EQ(d.takes.size(), 16u);
  const AnalysisOptions options;
  const AnalysisResult r = analyze(d.takes, options);
  int multi = 0;
  for (const TakeAnalysis& t : r.takes) {
    EXPECT_TRUE(t.labelsFromClassification);
    multi += t.labels.size() >= 2;
  }
  EXPECT_GT(multi, 0);
  EXPECT_GT(r.transitionsAnalysed, 0);
}

}  // namespace
}  // namespace stepgraph::pipeline
