// Request validation against the table: per-action bounds (error naming the range, or a clamp
// with a warning), unknown actions and pairs (error listing the pairs), the nearest-neighbour
// step count.
#include <gtest/gtest.h>

#include "SynthFixtures.h"
#include "stepgraph/analytics/SynthesisPlan.h"
#include "stepgraph/analytics/SynthesisRequest.h"
#include "stepgraph/analytics/SynthesisStepCount.h"

namespace stepgraph {
namespace {

class SynthesisBounds : public ::testing::Test {
 protected:
  void SetUp() override { table = test::constructedWalkRunTable(provider); }
  static SynthesisRequest request(double from, double to) {
    return test::walkToRunRequest(from, to);
  }
  MemoryClipProvider provider;
  LookupTable table;
};

TEST_F(SynthesisBounds, InRangeIsAccepted) {
  const ValidatedRequest v = validateRequest(table, request(1.3, 3.8));
  ASSERT_NE(v.graph, nullptr);
  EXPECT_EQ(v.graph->origin, "walk");
  EXPECT_TRUE(v.warnings.empty());
}

TEST_F(SynthesisBounds, OutOfRangeNamesTheAllowedRange) {
  try {
    validateRequest(table, request(2.5, 3.8));
    FAIL() << "expected an out-of-range error";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.kind(), SynthesisError::Kind::OutOfRange);
    const std::string what = e.what();
    EXPECT_NE(what.find("--v-from 2.500"), std::string::npos) << what;
    EXPECT_NE(what.find("[0.800, 2.000]"), std::string::npos) << what;
    EXPECT_NE(what.find("walk"), std::string::npos) << what;
  }
  try {
    validateRequest(table, request(1.3, 5.0));
    FAIL() << "expected an out-of-range error";
  } catch (const SynthesisError& e) {
    EXPECT_NE(std::string(e.what()).find("[2.200, 4.500]"), std::string::npos) << e.what();
  }
}

TEST_F(SynthesisBounds, ClampWarnsAndClamps) {
  SynthesisRequest r = request(0.3, 6.0);
  r.clamp = true;
  const ValidatedRequest v = validateRequest(table, r);
  EXPECT_DOUBLE_EQ(v.request.vFromMps, 0.8);
  EXPECT_DOUBLE_EQ(v.request.vToMps, 4.5);
  ASSERT_EQ(v.warnings.size(), 2u);
  EXPECT_NE(v.warnings[0].find("clamped to 0.800"), std::string::npos) << v.warnings[0];
  EXPECT_NE(v.warnings[1].find("clamped to 4.500"), std::string::npos) << v.warnings[1];
}

TEST_F(SynthesisBounds, UnknownPairListsThePairs) {
  SynthesisRequest r = request(3.0, 1.3);
  r.origin = "run";
  r.target = "walk";
  try {
    validateRequest(table, r);
    FAIL() << "expected an unknown-pair error";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.kind(), SynthesisError::Kind::UnknownPair);
    EXPECT_NE(std::string(e.what()).find("walk>run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run>walk"), std::string::npos) << e.what();
  }
}

TEST_F(SynthesisBounds, UnknownActionListsActionsAndPairs) {
  SynthesisRequest r = request(1.3, 3.0);
  r.target = "swim";
  try {
    validateRequest(table, r);
    FAIL() << "expected an unknown-action error";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.kind(), SynthesisError::Kind::UnknownAction);
    const std::string what = e.what();
    EXPECT_NE(what.find("'swim'"), std::string::npos) << what;
    EXPECT_NE(what.find("walk>run"), std::string::npos) << what;
  }
}

TEST_F(SynthesisBounds, NonFiniteOrNegativeVelocityIsInvalid) {
  EXPECT_THROW(validateRequest(table, request(-1.0, 3.0)), SynthesisError);
  EXPECT_THROW(validateRequest(table, request(1.3, std::nan(""))), SynthesisError);
}

TEST_F(SynthesisBounds, StepCountIsThatOfTheNearestRecordedTake) {
  const TransitionGraph& graph = *table.findGraph("walk", "run");
  // recorded_a ends at 3.55 m/s over aligned -2..2; recorded_b at 3.0 m/s over -2..1.
  StepWindow w = chooseStepWindow(table, graph, 3.6);
  EXPECT_EQ(w.nearestTake, TakeRef{"recorded_a"});
  EXPECT_EQ(w.firstAligned, -2);
  EXPECT_EQ(w.lastAligned, 2);
  EXPECT_EQ(w.count(), 5);
  w = chooseStepWindow(table, graph, 2.9);
  EXPECT_EQ(w.nearestTake, TakeRef{"recorded_b"});
  EXPECT_EQ(w.count(), 4);
  EXPECT_EQ(w.lastAligned, 1);
  EXPECT_NEAR(w.nearestTargetMps, 3.0, 1e-12);
}

TEST_F(SynthesisBounds, DerivedGraphReadsTheMeasuredTakesBackwards) {
  TransitionGraph derived;
  derived.origin = "run";
  derived.target = "walk";
  derived.derived = true;
  derived.derivedFrom = "walk>run";
  for (int s = -2; s <= 2; ++s) {
    GraphPoint p;
    p.alignedStep = s;
    p.meanMps = 2.0;
    derived.points.push_back(p);
  }
  // The measured takes' first kept steps (1.35 and 1.0 m/s) are the inverse's target side.
  StepWindow w = chooseStepWindow(table, derived, 1.05);
  EXPECT_EQ(w.nearestTake, TakeRef{"recorded_b"});
  EXPECT_EQ(w.firstAligned, -1);  // -(1) .. -(-2)
  EXPECT_EQ(w.lastAligned, 2);
}

TEST_F(SynthesisBounds, PlanFollowsTheProfileAndAlternatesFeet) {
  const SynthesisPlan plan = planSynthesis(table, request(1.3, 3.6));
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_DOUBLE_EQ(plan.steps.front().wantedMps, 1.3);
  EXPECT_DOUBLE_EQ(plan.steps.back().wantedMps, 3.6);
  for (size_t s = 1; s < plan.steps.size(); ++s) {
    EXPECT_NE(plan.steps[s].foot, plan.steps[s - 1].foot);
  }
  // Without clip labels of the transition, steps before the key are the origin's.
  EXPECT_EQ(plan.steps[0].action, "walk");
  EXPECT_EQ(plan.steps[1].action, "walk");
  EXPECT_EQ(plan.steps[2].action, "run");
  for (const PlannedStep& step : plan.steps) {
    ASSERT_GE(step.clips.primary, 0);
    EXPECT_EQ(table.clips[static_cast<size_t>(step.clips.primary)].action, step.action);
    EXPECT_EQ(table.clips[static_cast<size_t>(step.clips.primary)].foot, step.foot);
  }
}

}  // namespace
}  // namespace stepgraph
