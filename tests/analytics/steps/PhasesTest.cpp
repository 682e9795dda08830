// Phase segmentation on hand-made step sequences.

#include <gtest/gtest.h>

#include "stepgraph/analytics/Phases.h"

namespace stepgraph {
namespace {

std::vector<Step> stepsOf(const std::vector<std::pair<ActionClass, double>>& classesAndSpeeds) {
  std::vector<Step> steps;
  for (const auto& [cls, speed] : classesAndSpeeds) {
    Step s;
    s.index = static_cast<int>(steps.size());
    s.foot = s.index % 2 == 0 ? Foot::Left : Foot::Right;
    s.startS = 0.5 * s.index;
    s.endS = s.startS + 0.5;
    s.speedMps = speed;
    s.actionClass = cls;
    steps.push_back(s);
  }
  return steps;
}

void expectSpans(const std::vector<PhaseSpan>& spans,
                 const std::vector<std::tuple<std::string, int, int>>& want) {
  ASSERT_EQ(spans.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(spans[i].action, std::get<0>(want[i])) << i;
    EXPECT_EQ(spans[i].firstStep, std::get<1>(want[i])) << spans[i].action;
    EXPECT_EQ(spans[i].lastStep, std::get<2>(want[i])) << spans[i].action;
  }
}

using A = ActionClass;

TEST(Phases, SplitsLabels) {
  EXPECT_EQ(splitPhaseLabels("stand>walk>run"), (std::vector<std::string>{"stand", "walk", "run"}));
  EXPECT_EQ(splitPhaseLabels(" run > stop>run "), (std::vector<std::string>{"run", "stop", "run"}));
  EXPECT_EQ(splitPhaseLabels("walk"), (std::vector<std::string>{"walk"}));
  EXPECT_TRUE(splitPhaseLabels("").empty());
  EXPECT_EQ(splitPhaseLabels("walk>>run"), (std::vector<std::string>{"walk", "run"}));
}

TEST(Phases, CleanWalkToRunSplitsAtTheClassChange) {
  const auto steps = stepsOf({{A::Walk, 1.3},
                              {A::Walk, 1.4},
                              {A::Walk, 1.5},
                              {A::Jog, 2.4},
                              {A::Run, 3.5},
                              {A::Run, 4.0},
                              {A::Run, 4.2}});
  const PhaseSegmentation seg = segmentPhasesDetailed(steps, {"walk", "run"});
  // The jog step costs 0.5 in a walk phase and 0.2 in a run phase: it goes to the run.
  expectSpans(seg.phases, {{"walk", 0, 2}, {"run", 3, 6}});
  ASSERT_EQ(seg.disagreements.size(), 1u);
  EXPECT_EQ(seg.disagreements[0].step, 3);
  EXPECT_EQ(seg.disagreements[0].observed, A::Jog);
  EXPECT_EQ(seg.disagreements[0].expected, A::Run);
  EXPECT_FALSE(seg.disagreements[0].major);
  EXPECT_NEAR(seg.cost, 0.2, 1e-12);
  EXPECT_EQ(segmentPhases(steps, {"walk", "run"}).size(), 2u);
}

TEST(Phases, APhaseTheTakeDoesNotContainStaysEmpty) {
  // Walking from the first strike: the stand phase has no step of its own.
  const auto steps = stepsOf({{A::Walk, 1.0}, {A::Walk, 1.2}, {A::Run, 3.6}, {A::Run, 3.9}});
  const PhaseSegmentation seg = segmentPhasesDetailed(steps, {"stand", "walk", "run"});
  expectSpans(seg.phases, {{"stand", 0, -1}, {"walk", 0, 1}, {"run", 2, 3}});
  EXPECT_TRUE(seg.phases[0].empty());
  EXPECT_TRUE(seg.disagreements.empty());
  // All run: the take holds no walk step, so the walk phase stays empty instead of taking a run
  // step (which would then be measured, and indexed, as walking), and a warning says so.
  const auto runs = stepsOf({{A::Run, 3.5}, {A::Run, 3.6}, {A::Run, 3.7}});
  const PhaseSegmentation forced = segmentPhasesDetailed(runs, {"walk", "run"});
  expectSpans(forced.phases, {{"walk", 0, -1}, {"run", 0, 2}});
  EXPECT_TRUE(forced.disagreements.empty());
  ASSERT_EQ(forced.warnings.size(), 1u);
  EXPECT_NE(forced.warnings[0].find("'walk' phase holds no step"), std::string::npos)
      << forced.warnings[0];
  // A stop > run take that ends before running again (CMU 127_19): no second run phase.
  const auto stop = stepsOf({{A::Run, 3.8}, {A::Jog, 2.0}, {A::Walk, 0.7}, {A::Stand, 0.2}});
  expectSpans(segmentPhases(stop, {"run", "stop", "run"}),
              {{"run", 0, 1}, {"stop", 2, 3}, {"run", 4, 3}});
}

TEST(Phases, RestStepsAtTheEndsBelongToRestLabelsOnly) {
  auto steps = stepsOf({{A::Stand, 0.1},
                        {A::StairsUp, 0.3},
                        {A::StairsUp, 0.3},
                        {A::StairsDown, 0.3},
                        {A::Stand, 0.2}});
  steps.front().fromRest = true;
  steps.back().toRest = true;
  // A climb that starts and ends standing: its stair phases start and end at the strikes.
  expectSpans(segmentPhases(steps, {"stairs_up", "stairs_down"}),
              {{"stairs_up", 1, 2}, {"stairs_down", 3, 3}});
  // With rest labels the rest steps are theirs.
  auto walk = stepsOf({{A::Stand, 0.4}, {A::Walk, 1.0}, {A::Walk, 1.2}, {A::Stand, 0.3}});
  walk.front().fromRest = true;
  walk.back().toRest = true;
  expectSpans(segmentPhases(walk, {"stand", "walk", "stop"}),
              {{"stand", 0, 0}, {"walk", 1, 2}, {"stop", 3, 3}});
}

TEST(Phases, RunStopRunPutsTheSlowStepsInTheStop) {
  const auto steps = stepsOf({{A::Run, 3.8},
                              {A::Run, 3.5},
                              {A::Jog, 2.2},
                              {A::Walk, 0.9},
                              {A::Stand, 0.2},
                              {A::Walk, 1.0},
                              {A::Jog, 2.5},
                              {A::Run, 3.6}});
  const PhaseSegmentation seg = segmentPhasesDetailed(steps, {"run", "stop", "run"});
  // The jog at index 2 is cheaper in a run (0.2) than in a stop (0.6), the walks cheaper in
  // the stop (0.2) than in a run (0.6).
  expectSpans(seg.phases, {{"run", 0, 2}, {"stop", 3, 5}, {"run", 6, 7}});
  for (const PhaseDisagreement& d : seg.disagreements) EXPECT_FALSE(d.major) << d.message;
}

TEST(Phases, HopMapsToJumpAndStopToStand) {
  EXPECT_EQ(labelExpectedClass("hop"), A::Jump);
  EXPECT_EQ(labelExpectedClass("stop"), A::Stand);
  EXPECT_EQ(labelExpectedClass("Stairs_Up"), A::StairsUp);
  EXPECT_EQ(labelClassCost("hop", A::Jump), 0.0);
  EXPECT_EQ(labelClassCost("stop", A::Stand), 0.0);
  EXPECT_LT(labelClassCost("stop", A::Walk), labelClassCost("stop", A::Run));
  const auto steps = stepsOf({{A::Run, 3.9}, {A::Run, 4.0}, {A::Jump, 3.0}, {A::Run, 3.7}});
  expectSpans(segmentPhases(steps, {"run", "hop", "run"}),
              {{"run", 0, 1}, {"hop", 2, 2}, {"run", 3, 3}});
}

TEST(Phases, AmbiguousBoundaryFollowsTheSpeed) {
  // Two unclassified steps between a walk and a run cost the same (0.5) in either phase: the
  // speed tie-break sends the slow one to the walk and the fast one to the run.
  const auto steps = stepsOf({{A::Walk, 1.4}, {A::Unknown, 1.6}, {A::Unknown, 3.5}, {A::Run, 3.8}});
  expectSpans(segmentPhases(steps, {"walk", "run"}), {{"walk", 0, 1}, {"run", 2, 3}});
  const auto slow = stepsOf({{A::Walk, 1.4}, {A::Unknown, 1.5}, {A::Unknown, 1.6}, {A::Run, 3.8}});
  expectSpans(segmentPhases(slow, {"walk", "run"}), {{"walk", 0, 2}, {"run", 3, 3}});
}

TEST(Phases, StairsUpThenDown) {
  const auto steps = stepsOf({{A::Walk, 0.6},
                              {A::StairsUp, 0.4},
                              {A::StairsUp, 0.4},
                              {A::Stand, 0.1},
                              {A::StairsDown, 0.4},
                              {A::StairsDown, 0.4},
                              {A::Walk, 0.7}});
  const PhaseSegmentation seg = segmentPhasesDetailed(steps, {"stairs_up", "stairs_down"});
  // The stand step on the landing costs 0.6 in either phase and has no speed to break the
  // tie: the later phase starts as early as it can.
  expectSpans(seg.phases, {{"stairs_up", 0, 2}, {"stairs_down", 3, 6}});
  EXPECT_EQ(seg.disagreements.size(), 3u);  // the walk and stand steps
}

TEST(Phases, EdgeCases) {
  // No steps: every phase empty, and a warning for each.
  const PhaseSegmentation none = segmentPhasesDetailed({}, {"walk", "run"});
  ASSERT_EQ(none.phases.size(), 2u);
  EXPECT_TRUE(none.phases[0].empty());
  EXPECT_TRUE(none.phases[1].empty());
  EXPECT_FALSE(none.warnings.empty());
  // One label: everything in it.
  const auto steps = stepsOf({{A::Walk, 1.0}, {A::Stand, 0.1}});
  expectSpans(segmentPhases(steps, {"walk"}), {{"walk", 0, 1}});
  // No labels.
  EXPECT_TRUE(segmentPhases(steps, {}).empty());
  // A label that is not a class: accepted with a warning, never a disagreement.
  const PhaseSegmentation odd = segmentPhasesDetailed(steps, {"dance"});
  EXPECT_TRUE(odd.disagreements.empty());
  ASSERT_EQ(odd.warnings.size(), 1u);
  EXPECT_NE(odd.warnings[0].find("'dance'"), std::string::npos);
  // Fewer steps than phases: the run step goes to the jog phase (jog and run are one action),
  // the walk phase stays empty with a warning.
  const auto one = stepsOf({{A::Run, 3.5}});
  const PhaseSegmentation few = segmentPhasesDetailed(one, {"walk", "jog", "run"});
  ASSERT_EQ(few.phases.size(), 3u);
  int covered = 0;
  for (const PhaseSpan& p : few.phases) covered += p.stepCount();
  EXPECT_EQ(covered, 1);
  EXPECT_FALSE(few.warnings.empty());
}

TEST(Phases, PhasesAreContiguousAndCoverEveryStep) {
  const auto steps = stepsOf({{A::Stand, 0.1},
                              {A::Walk, 1.2},
                              {A::Jump, 2.0},
                              {A::Run, 3.4},
                              {A::Walk, 1.1},
                              {A::Stand, 0.2},
                              {A::Run, 3.9},
                              {A::Jog, 2.8}});
  for (const auto& labels :
       std::vector<std::vector<std::string>>{{"run", "jump", "stop", "run"},
                                             {"stand", "walk", "run"},
                                             {"run", "stop"},
                                             {"walk", "run", "walk", "run", "walk"}}) {
    const auto spans = segmentPhases(steps, labels);
    ASSERT_EQ(spans.size(), labels.size());
    int next = 0;
    for (const PhaseSpan& p : spans) {
      EXPECT_EQ(p.firstStep, next);
      next = p.lastStep + 1;
    }
    EXPECT_EQ(next, static_cast<int>(steps.size()));
  }
}

}  // namespace
}  // namespace stepgraph
