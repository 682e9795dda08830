// Transition windows from phase spans (k phases -> k-1 transitions, each over its own part of
// the take) and labels from the step classes for takes without manifest actions.
#include <gtest/gtest.h>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"

namespace stepgraph {
namespace {

PhaseSpan span(const char* action, int first, int last) {
  return PhaseSpan{action, first, last};
}

TEST(TransitionWindows, TwoPhasesCoverTheWholeTake) {
  const auto w = transitionWindows({span("walk", 0, 4), span("run", 5, 9)});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].origin, "walk");
  EXPECT_EQ(w[0].target, "run");
  EXPECT_EQ(w[0].firstStep, 0);
  EXPECT_EQ(w[0].lastStep, 9);
}

TEST(TransitionWindows, SinglePhaseHasNoTransition) {
  EXPECT_TRUE(transitionWindows({span("walk", 0, 7)}).empty());
  EXPECT_TRUE(transitionWindows({}).empty());
}

TEST(TransitionWindows, MiddlePhaseIsSplitInHalf) {
  // run (0-3) > stop (4-7, even: 4-5 | 6-7) > run (8-11)
  const auto w = transitionWindows({span("run", 0, 3), span("stop", 4, 7), span("run", 8, 11)});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].origin, "run");
  EXPECT_EQ(w[0].target, "stop");
  EXPECT_EQ(w[0].firstStep, 0);
  EXPECT_EQ(w[0].lastStep, 5);
  EXPECT_EQ(w[1].origin, "stop");
  EXPECT_EQ(w[1].target, "run");
  EXPECT_EQ(w[1].firstStep, 6);
  EXPECT_EQ(w[1].lastStep, 11);
  EXPECT_EQ(w[1].phase, 1);
}

TEST(TransitionWindows, OddMiddleStepBelongsToBothNeighbours) {
  // run > jump (one step) > run: the jump step is in both transitions.
  const auto w = transitionWindows({span("run", 0, 2), span("jump", 3, 3), span("run", 4, 6)});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].lastStep, 3);
  EXPECT_EQ(w[1].firstStep, 3);
  // Three middle steps: 4-5 | 5-6.
  const auto v = transitionWindows(
      {span("run", 0, 3), span("jump", 4, 6), span("stop", 7, 8), span("run", 9, 12)});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].firstStep, 0);
  EXPECT_EQ(v[0].lastStep, 5);
  EXPECT_EQ(v[1].firstStep, 5);
  EXPECT_EQ(v[1].lastStep, 7);  // stop 7-8 split 7 | 8
  EXPECT_EQ(v[2].firstStep, 8);
  EXPECT_EQ(v[2].lastStep, 12);
}

TEST(TransitionWindows, APhaseWithoutStepsIsNotMeasured) {
  // stand has no steps (the take starts walking on its first strike): stand>walk is not
  // measured (its graph would start walking, not from rest), walk>run is, over both phases.
  const auto w = transitionWindows({span("stand", 0, -1), span("walk", 0, 5), span("run", 6, 9)});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(w[0].empty());
  EXPECT_NE(w[0].notMeasured.find("'stand' phase has no step"), std::string::npos)
      << w[0].notMeasured;
  EXPECT_EQ(w[1].firstStep, 3);  // the upper half of walk
  EXPECT_EQ(w[1].lastStep, 9);
  EXPECT_TRUE(w[1].notMeasured.empty());
  // Both phases empty: an empty window, reported and not measured.
  const auto e = transitionWindows({span("stand", 0, -1), span("stop", 0, -1)});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].empty());
  EXPECT_NE(e[0].notMeasured.find("'stand' and 'stop' phases"), std::string::npos);
}

TEST(TransitionWindows, AMiddleStopSplitsAtItsRest) {
  // run 0-2, stop 3-6 (a slow step, the step to rest, the step from rest, a slow step),
  // run 7-8: run>stop ends with the step to rest, stop>run starts with the step from rest.
  std::vector<Step> steps(9);
  for (size_t i = 0; i < steps.size(); ++i) steps[i].index = static_cast<int>(i);
  steps[4].toRest = true;
  steps[5].fromRest = true;
  const auto w =
      transitionWindows({span("run", 0, 2), span("stop", 3, 6), span("run", 7, 8)}, steps);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].firstStep, 0);
  EXPECT_EQ(w[0].lastStep, 4);
  EXPECT_EQ(w[1].firstStep, 5);
  EXPECT_EQ(w[1].lastStep, 8);
  // Without a rest in it the stop is split in half, its middle step shared.
  const auto halves = transitionWindows({span("run", 0, 2), span("stop", 3, 5), span("run", 6, 8)});
  EXPECT_EQ(halves[0].lastStep, 4);
  EXPECT_EQ(halves[1].firstStep, 4);
}

std::vector<Step> classed(const std::vector<ActionClass>& classes) {
  std::vector<Step> steps;
  for (size_t i = 0; i < classes.size(); ++i) {
    Step s;
    s.index = static_cast<int>(i);
    s.actionClass = classes[i];
    steps.push_back(s);
  }
  return steps;
}

TEST(LabelsFromClassification, CollapsesRunsAndMergesNoise) {
  using A = ActionClass;
  EXPECT_EQ(labelsFromClassification(classed({A::Walk, A::Walk, A::Jog, A::Walk, A::Run, A::Run})),
            (std::vector<std::string>{"walk", "run"}));
  // A one-step jump is an action, not noise.
  EXPECT_EQ(labelsFromClassification(classed({A::Run, A::Run, A::Jump, A::Run})),
            (std::vector<std::string>{"run", "jump", "run"}));
  EXPECT_EQ(labelsFromClassification(classed({A::Stand, A::Walk, A::Walk, A::Unknown, A::Walk})),
            (std::vector<std::string>{"stand", "walk"}));
  EXPECT_TRUE(labelsFromClassification({}).empty());
}

TEST(AnalysisParameters, RecordTableIAndOptions) {
  AnalysisOptions o;
  o.mirror = false;
  o.tableI.set({"walk", "run", KeyExtreme::Min, true});
  o.takeOverrides["a.bvh"] = {{"contact.on_height_m", "0.08"}};
  const auto p = optionsToParameters(o);
  EXPECT_EQ(p.at("analysis.mirror"), "false");
  EXPECT_EQ(p.at("analysis.resample"), "true");
  EXPECT_EQ(p.at("table_i.walk>run"), "min*");
  EXPECT_EQ(p.at("table_i.run>stop"), "min");
  EXPECT_EQ(p.at("take_override.a.bvh.contact.on_height_m"), "0.08");
  EXPECT_EQ(p.at("contact.on_speed_mps"), "0.6");  // shortest round-trip text
  // And back: every option, Table I cell and override survives.
  const AnalysisOptions back = optionsFromParameters(p, {"a.bvh"});
  EXPECT_EQ(optionsToParameters(back), p);
}

TEST(Analyze, RejectsBadOverridesUpFront) {
  AnalysisOptions o;
  o.takeOverrides["a.bvh"] = {{"contact.no_such_key", "1"}};
  EXPECT_THROW(analyze({}, o), std::invalid_argument);
}

TEST(Analyze, EmptyInputGivesAnEmptyTable) {
  const AnalysisOptions options;
  const AnalysisResult r = analyze({}, options);
  EXPECT_TRUE(r.takes.empty());
  EXPECT_TRUE(r.table.graphs.empty());
  EXPECT_EQ(r.transitionsAnalysed, 0);
  EXPECT_EQ(r.table.provenance.softwareVersion, STEPGRAPH_VERSION);
}

}  // namespace
}  // namespace stepgraph
