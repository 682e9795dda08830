// Alignment and trimming on hand-made step sequences, checked against the paper's rule: the key
// step is the window's velocity extreme (Table I), indices are re-based on it, and the kept
// window is the rounded mean number of steps before and after the key.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/Graph.h"

namespace stepgraph {
namespace {

// A window of steps with the given speeds; step indices start at `firstIndex`.
TransitionTake makeTake(const std::string& name, const std::vector<double>& speeds,
                        int firstIndex = 0, double durationS = 0.5) {
  TransitionTake t;
  t.take = TakeRef::fromName(name);
  t.participant = "p";
  for (size_t i = 0; i < speeds.size(); ++i) {
    Step s;
    s.index = firstIndex + static_cast<int>(i);
    s.foot = i % 2 == 0 ? Foot::Left : Foot::Right;
    s.speedMps = speeds[i];
    s.durationS = durationS;
    s.startS = s.index * durationS;
    s.startFrame = s.index * 30;
    s.endFrame = s.startFrame + 30;
    t.windowSteps.push_back(s);
  }
  return t;
}

TEST(FindKeyStep, PicksMaximumOrMinimum) {
  const auto t = makeTake("a", {1.0, 1.5, 3.9, 3.2, 0.2, 2.0});
  EXPECT_EQ(findKeyStep(t.windowSteps, KeyExtreme::Max), 2);
  EXPECT_EQ(findKeyStep(t.windowSteps, KeyExtreme::Min), 4);
}

TEST(FindKeyStep, TiesGoToTheEarliestStep) {
  const auto t = makeTake("a", {1.0, 3.0, 2.0, 3.0, 1.0});
  EXPECT_EQ(findKeyStep(t.windowSteps, KeyExtreme::Max), 1);
  EXPECT_EQ(findKeyStep(t.windowSteps, KeyExtreme::Min), 0);
}

// The step from rest is gait initiation: never the key while the window has other steps (a
// stair climb from standing would otherwise align on its first, slowest step).
// A step from rest is the key of a start (stand > walk keys on its min), like any other step:
// rest steps that are not part of a transition never reach its window (Phases.h).
TEST(FindKeyStep, StepFromRestIsTheKeyOfAStart) {
  auto t = makeTake("stand_walk", {0.35, 0.95, 1.15, 1.20, 1.18});
  t.windowSteps.front().fromRest = true;
  EXPECT_EQ(findKeyStep(t.windowSteps, KeyExtreme::Min), 0);
  EXPECT_EQ(findKeyStep(t.windowSteps, KeyExtreme::Max), 3);
  const TakeAlignment a = alignTake(t, KeyExtreme::Min);
  EXPECT_TRUE(a.steps.front().fromRest);
  EXPECT_EQ(a.steps.front().alignedIndex, 0);
}

TEST(FindKeyStep, EmptyWindowHasNoKey) {
  EXPECT_EQ(findKeyStep({}, KeyExtreme::Max), -1);
  EXPECT_THROW(alignTake(TransitionTake{}, KeyExtreme::Max), std::invalid_argument);
}

TEST(AlignTake, KeepsBothIndexings) {
  // Window starts at take step 3: the key (max 4.0) is take step 6, aligned 0.
  const auto t = makeTake("walk_run", {1.2, 1.4, 2.5, 4.0, 3.6}, 3);
  const TakeAlignment a = alignTake(t, KeyExtreme::Max);
  EXPECT_EQ(a.keyStepIndex, 6);
  EXPECT_DOUBLE_EQ(a.keySpeedMps, 4.0);
  EXPECT_EQ(a.windowFirstStep, 3);
  EXPECT_EQ(a.windowLastStep, 7);
  ASSERT_EQ(a.steps.size(), 5u);
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].stepIndex, 3 + static_cast<int>(i));
    EXPECT_EQ(a.steps[i].alignedIndex, static_cast<int>(i) - 3);
    EXPECT_TRUE(a.steps[i].kept);
  }
  EXPECT_EQ(a.steps[3].startFrame, 6 * 30);
}

TEST(Rounding, HalfAwayFromZeroNotBankers) {
  EXPECT_EQ(roundHalfAwayFromZero(0.5), 1);
  EXPECT_EQ(roundHalfAwayFromZero(1.5), 2);
  EXPECT_EQ(roundHalfAwayFromZero(2.5), 3);  // banker's rounding would give 2
  EXPECT_EQ(roundHalfAwayFromZero(2.49), 2);
  EXPECT_EQ(roundHalfAwayFromZero(3.0), 3);
}

TEST(Trim, MeanWindowOddCountExact) {
  // Before counts 2, 3, 4 -> mean 3; after counts 1, 1, 4 -> mean 2.
  std::vector<TakeAlignment> takes = {
      alignTake(makeTake("a", {1, 2, 9, 3}), KeyExtreme::Max),
      alignTake(makeTake("b", {1, 2, 3, 9, 4}), KeyExtreme::Max),
      alignTake(makeTake("c", {1, 2, 3, 4, 9, 5, 4, 3, 2}), KeyExtreme::Max),
  };
  const TrimWindow w = meanTrimWindow(takes);
  EXPECT_DOUBLE_EQ(w.meanBefore, 3.0);
  EXPECT_DOUBLE_EQ(w.meanAfter, 2.0);
  EXPECT_EQ(w.stepsBefore, 3);
  EXPECT_EQ(w.stepsAfter, 2);
}

TEST(Trim, MeanWindowEvenCountRoundsHalfUp) {
  // Before 1 and 2 -> 1.5 -> 2; after 2 and 3 -> 2.5 -> 3 (banker's would give 2 and 2).
  std::vector<TakeAlignment> takes = {
      alignTake(makeTake("a", {1, 9, 2, 3}), KeyExtreme::Max),
      alignTake(makeTake("b", {1, 2, 9, 3, 2, 1}), KeyExtreme::Max),
  };
  const TrimWindow w = meanTrimWindow(takes);
  EXPECT_DOUBLE_EQ(w.meanBefore, 1.5);
  EXPECT_DOUBLE_EQ(w.meanAfter, 2.5);
  EXPECT_EQ(w.stepsBefore, 2);
  EXPECT_EQ(w.stepsAfter, 3);
  // Rounded below .5: before 1 and 1 and 2 -> 1.33 -> 1.
  takes.push_back(alignTake(makeTake("c", {1, 9, 3, 3, 2}), KeyExtreme::Max));
  EXPECT_EQ(meanTrimWindow(takes).stepsBefore, 1);
}

TEST(AlignTransition, DropsStepsOutsideTheMeanWindowAndKeepsThem) {
  // Run to stop, keyed on the minimum.
  const std::vector<TransitionTake> takes = {
      makeTake("t1", {3.8, 3.6, 3.0, 1.5, 0.3, 0.5}),       // key 4: before 4, after 1
      makeTake("t2", {3.9, 2.8, 1.2, 0.2, 0.4, 0.6, 0.7}),  // key 3: before 3, after 3
  };
  const TransitionGraph g = alignTransition("run", "stop", KeyExtreme::Min, takes);
  // before (4 + 3) / 2 = 3.5 -> 4; after (1 + 3) / 2 = 2.
  EXPECT_EQ(g.stepsBefore, 4);
  EXPECT_EQ(g.stepsAfter, 2);
  ASSERT_EQ(g.takes.size(), 2u);
  const TakeAlignment& t1 = g.takes[0];
  EXPECT_EQ(t1.keyStepIndex, 4);
  for (const AlignedStep& s : t1.steps) EXPECT_TRUE(s.kept) << s.stepIndex;
  const TakeAlignment& t2 = g.takes[1];
  EXPECT_EQ(t2.keyStepIndex, 3);
  ASSERT_EQ(t2.steps.size(), 7u);  // dropped steps stay in the output
  EXPECT_TRUE(t2.steps[5].kept);   // aligned +2
  EXPECT_FALSE(t2.steps[6].kept);  // aligned +3 is outside the window
  EXPECT_EQ(t2.steps[6].alignedIndex, 3);

  // Points: -4..2; t2 has no step at -4 (a take shorter than the window), so count 1 there.
  ASSERT_EQ(g.points.size(), 7u);
  EXPECT_EQ(g.points.front().alignedStep, -4);
  EXPECT_EQ(g.points.front().count, 1);
  EXPECT_DOUBLE_EQ(g.points.front().meanMps, 3.8);
  EXPECT_DOUBLE_EQ(g.points.front().stdMps, 0.0);
  const GraphPoint& key = g.points[4];
  EXPECT_EQ(key.alignedStep, 0);
  EXPECT_EQ(key.count, 2);
  EXPECT_DOUBLE_EQ(key.meanMps, 0.25);
  EXPECT_DOUBLE_EQ(key.minMps, 0.2);
  EXPECT_DOUBLE_EQ(key.maxMps, 0.3);
  EXPECT_NEAR(key.stdMps, std::sqrt(0.005), 1e-12);  // sample std of {0.3, 0.2}
  EXPECT_DOUBLE_EQ(key.meanDurationS, 0.5);
  const GraphPoint& last = g.points.back();
  EXPECT_EQ(last.alignedStep, 2);
  EXPECT_EQ(last.count, 1);  // t1 ends at +1
  EXPECT_DOUBLE_EQ(last.meanMps, 0.6);
}

TEST(AlignTransition, TakeShorterThanTheWindowContributesWhatItHas) {
  // One take has only the key step: it counts 0 before and 0 after.
  const std::vector<TransitionTake> takes = {
      makeTake("long", {1.0, 2.0, 3.0, 4.0, 3.5, 3.4}),  // key 3: 3 before, 2 after
      makeTake("short", {4.2}),                          // key 0: 0 before, 0 after
  };
  const TransitionGraph g = alignTransition("walk", "run", KeyExtreme::Max, takes);
  EXPECT_EQ(g.stepsBefore, 2);  // 1.5 -> 2
  EXPECT_EQ(g.stepsAfter, 1);   // 1.0
  ASSERT_EQ(g.points.size(), 4u);
  EXPECT_EQ(g.points[0].count, 1);
  EXPECT_EQ(g.points[2].alignedStep, 0);
  EXPECT_EQ(g.points[2].count, 2);
  EXPECT_DOUBLE_EQ(g.points[2].meanMps, 4.1);
  EXPECT_DOUBLE_EQ(g.points[2].maxMps, 4.2);
  // The long take's first step (aligned -3) is dropped.
  EXPECT_FALSE(g.takes[0].steps[0].kept);
}

TEST(AlignTransition, SkipsEmptyWindowsAndRejectsAllEmpty) {
  std::vector<TransitionTake> takes = {TransitionTake{}, makeTake("a", {1.0, 2.0})};
  const TransitionGraph g = alignTransition("stand", "walk", KeyExtreme::Max, takes);
  EXPECT_EQ(g.takes.size(), 1u);
  EXPECT_THROW(alignTransition("stand", "walk", KeyExtreme::Max, {TransitionTake{}}),
               std::invalid_argument);
}

TEST(AlignTransition, TiesAcrossTakesKeyOnTheEarliestExtreme) {
  const std::vector<TransitionTake> takes = {makeTake("a", {0.5, 0.2, 0.9, 0.2, 0.8})};
  const TransitionGraph g = alignTransition("run", "stop", KeyExtreme::Min, takes);
  EXPECT_EQ(g.takes[0].keyStepIndex, 1);
  EXPECT_EQ(g.stepsBefore, 1);
  EXPECT_EQ(g.stepsAfter, 3);
}

TEST(GraphPoints, AMirroredCopyAddsATakeNotACapture) {
  TransitionTake a = makeTake("x", {1.0, 3.0, 2.0});
  TransitionTake b = a;
  b.take = {"x", true};  // the same capture (take.id), mirrored
  const TransitionGraph g = alignTransition("walk", "run", KeyExtreme::Max, {a, b});
  for (const GraphPoint& p : g.points) {
    EXPECT_EQ(p.count, 1);  // captures
    EXPECT_EQ(p.takes, 2);  // clips
    EXPECT_DOUBLE_EQ(p.stdMps, 0.0);
  }
  EXPECT_TRUE(g.takes[1].take.mirrored);
}

}  // namespace
}  // namespace stepgraph
