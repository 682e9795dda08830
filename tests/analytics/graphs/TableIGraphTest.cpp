// Table I defaults, overrides, inverse transitions and the robust velocity bounds.
#include <gtest/gtest.h>

#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/Graph.h"
#include "stepgraph/analytics/GraphBounds.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/RestEquivalence.h"
#include "stepgraph/analytics/TableI.h"

namespace stepgraph {
namespace {

TEST(TableI, DefaultCoversEveryOrderedPairOfTheEightActions) {
  const TableI t = TableI::paperDefault();
  EXPECT_EQ(TableI::actions().size(), 8u);
  EXPECT_EQ(t.size(), 56u);
  for (const auto& o : TableI::actions()) {
    EXPECT_FALSE(t.lookup(o, o).has_value());
    for (const auto& g : TableI::actions()) {
      if (o == g) continue;
      const auto cell = t.lookup(o, g);
      ASSERT_TRUE(cell) << o << ">" << g;
      // In the extensions exactly one direction of each pair is asterisked (the paper leaves
      // both stair-stepping jump cells unasterisked in one direction only, too).
      if (!TableI::isPaperCell(o, g)) {
        EXPECT_NE(cell->derived, t.lookup(g, o)->derived) << o << ">" << g;
      }
    }
  }
}

// The paper's Table I, verbatim (../shared/paper/README.md: rows are the origin, columns the
// target, * = not measured, derived by inversion), with stair stepping as both stairs_up and
// stairs_down.
TEST(TableI, DefaultHoldsThePapersTwentyCellsVerbatim) {
  const std::vector<std::string> cols = {"walk", "jog", "run", "stairs", "jump"};
  const std::vector<std::vector<std::string>> rows = {
      {"-", "max", "max", "min", "max"},      // walk
      {"min*", "-", "max", "min", "max"},     // jog
      {"min*", "min*", "-", "min", "min"},    // run
      {"min*", "max*", "max*", "-", "max"},   // stair stepping
      {"min*", "min*", "max*", "min*", "-"},  // jump
  };
  const auto expand = [](const std::string& a) {
    return a == "stairs" ? std::vector<std::string>{"stairs_up", "stairs_down"}
                         : std::vector<std::string>{a};
  };
  const TableI t = TableI::paperDefault();
  int cells = 0;
  for (size_t r = 0; r < cols.size(); ++r) {
    for (size_t c = 0; c < cols.size(); ++c) {
      if (r == c) continue;
      ++cells;
      const std::string& want = rows[r][c];
      for (const std::string& o : expand(cols[r])) {
        for (const std::string& g : expand(cols[c])) {
          SCOPED_TRACE(o + ">" + g);
          EXPECT_TRUE(TableI::isPaperCell(o, g));
          const auto cell = t.lookup(o, g);
          ASSERT_TRUE(cell);
          EXPECT_EQ(std::string(keyExtremeName(cell->extreme)) + (cell->derived ? "*" : ""), want);
          const auto paper = TableI::paperEntry(o, g);
          ASSERT_TRUE(paper);
          EXPECT_EQ(paper->extreme, cell->extreme);
          EXPECT_EQ(paper->derived, cell->derived);
        }
      }
    }
  }
  EXPECT_EQ(cells, 20);
  // The five cells the project's old rule got wrong.
  EXPECT_EQ(t.lookup("walk", "jump")->extreme, KeyExtreme::Max);
  EXPECT_EQ(t.lookup("jog", "jump")->extreme, KeyExtreme::Max);
  EXPECT_EQ(t.lookup("stairs_up", "jump")->extreme, KeyExtreme::Max);
  EXPECT_EQ(t.lookup("jump", "run")->extreme, KeyExtreme::Max);
  EXPECT_TRUE(t.lookup("jump", "run")->derived);
  EXPECT_EQ(t.lookup("stairs_down", "walk")->extreme, KeyExtreme::Min);
  // hop reads as jump.
  EXPECT_EQ(TableI::paperEntry("walk", "hop")->extreme, KeyExtreme::Max);
}

// The extensions: rest on either side keys on the min (the rest step), measured from stand and
// towards stop; stairs_up <-> stairs_down keys on the min (the turn).
TEST(TableI, ExtensionsKeyRestAndTheStairTurnOnTheMin) {
  const TableI t = TableI::paperDefault();
  for (const auto& a : TableI::actions()) {
    for (const char* rest : {"stand", "stop"}) {
      if (a == rest) continue;
      for (const auto& cell : {t.lookup(rest, a), t.lookup(a, rest)}) {
        ASSERT_TRUE(cell);
        EXPECT_FALSE(TableI::isPaperCell(cell->origin, cell->target));
        EXPECT_EQ(cell->extreme, KeyExtreme::Min) << cell->origin << ">" << cell->target;
      }
    }
  }
  EXPECT_FALSE(t.lookup("stand", "walk")->derived);
  EXPECT_TRUE(t.lookup("walk", "stand")->derived);
  EXPECT_FALSE(t.lookup("run", "stop")->derived);
  EXPECT_TRUE(t.lookup("stop", "run")->derived);
  EXPECT_EQ(t.lookup("stairs_up", "stairs_down")->extreme, KeyExtreme::Min);
  EXPECT_FALSE(t.lookup("stairs_up", "stairs_down")->derived);
  EXPECT_TRUE(t.lookup("stairs_down", "stairs_up")->derived);
  EXPECT_TRUE(isRestAction("stop"));
  EXPECT_FALSE(isRestAction("walk"));
}

TEST(TableI, OverridesAndUnknownLabels) {
  TableI t = TableI::paperDefault();
  t.set({"walk", "run", KeyExtreme::Min, true});
  EXPECT_EQ(t.lookup("walk", "run")->extreme, KeyExtreme::Min);
  EXPECT_TRUE(t.lookup("walk", "run")->derived);
  bool fromTable = true;
  // hop is not in the table but the paper's cells read it as jump (run>jump: min).
  const TableIEntry hop = t.resolve("run", "hop", &fromTable);
  EXPECT_FALSE(fromTable);
  EXPECT_EQ(hop.extreme, KeyExtreme::Min);
  EXPECT_EQ(t.resolve("hop", "run", &fromTable).extreme, KeyExtreme::Max);
  // An unknown label falls back to Max.
  EXPECT_EQ(t.resolve("walk", "moonwalk", &fromTable).extreme, KeyExtreme::Max);
  EXPECT_FALSE(fromTable);
  EXPECT_TRUE(t.erase("walk", "run"));
  EXPECT_FALSE(t.lookup("walk", "run"));
  KeyExtreme e;
  EXPECT_TRUE(keyExtremeFromName("min", e));
  EXPECT_EQ(e, KeyExtreme::Min);
  EXPECT_FALSE(keyExtremeFromName("Maximum", e));
}

TransitionGraph measuredWalkRun() {
  TransitionTake t;
  t.take = {"a"};
  const double speeds[] = {1.2, 1.5, 2.6, 4.2, 3.9};
  for (int i = 0; i < 5; ++i) {
    Step s;
    s.index = i;
    s.speedMps = speeds[i];
    s.durationS = 0.6 - 0.05 * i;
    t.windowSteps.push_back(s);
  }
  return alignTransition("walk", "run", KeyExtreme::Max, {t});
}

TEST(InverseGraph, ReverseAsWrittenMirrorsTheAlignedAxis) {
  const TransitionGraph m = measuredWalkRun();
  ASSERT_EQ(m.stepsBefore, 3);
  ASSERT_EQ(m.stepsAfter, 1);
  const TransitionGraph d = invertGraph(m, InverseMode::Reverse, KeyExtreme::Min);
  EXPECT_EQ(d.origin, "run");
  EXPECT_EQ(d.target, "walk");
  EXPECT_TRUE(d.derived);
  EXPECT_EQ(d.derivedFrom, "walk>run");
  EXPECT_EQ(d.extreme, KeyExtreme::Max);  // as written: the key stays on the same step
  EXPECT_EQ(d.stepsBefore, 1);
  EXPECT_EQ(d.stepsAfter, 3);
  ASSERT_EQ(d.points.size(), m.points.size());
  for (size_t i = 0; i < d.points.size(); ++i) {
    const GraphPoint& p = d.points[i];
    const GraphPoint& q = m.points[m.points.size() - 1 - i];
    EXPECT_EQ(p.alignedStep, -q.alignedStep);
    EXPECT_DOUBLE_EQ(p.meanMps, q.meanMps);
    EXPECT_DOUBLE_EQ(p.meanDurationS, q.meanDurationS);
  }
  EXPECT_TRUE(d.takes.empty());
}

TEST(InverseGraph, RekeyMovesTheKeyToTheTableExtreme) {
  const TransitionGraph m = measuredWalkRun();
  const TransitionGraph d = invertGraph(m, InverseMode::ReverseAndRekey, KeyExtreme::Min);
  // Reversed means: 3.9, 4.2, 2.6, 1.5, 1.2 -> the minimum 1.2 is the last point.
  EXPECT_EQ(d.extreme, KeyExtreme::Min);
  EXPECT_EQ(d.stepsBefore, 4);
  EXPECT_EQ(d.stepsAfter, 0);
  EXPECT_EQ(d.points.back().alignedStep, 0);
  EXPECT_DOUBLE_EQ(d.points.back().meanMps, 1.2);
}

TEST(InverseGraph, MeasuredDataWinsAndDerivedAreNotDerivedAgain) {
  std::map<std::pair<std::string, std::string>, TransitionGraph> graphs;
  graphs[{"walk", "run"}] = measuredWalkRun();
  TransitionGraph runStop = measuredWalkRun();
  runStop.origin = "run";
  runStop.target = "stop";
  graphs[{"run", "stop"}] = runStop;
  TransitionGraph stopRun = runStop;
  stopRun.origin = "stop";
  stopRun.target = "run";
  stopRun.points[0].meanMps = 99.0;  // a marker: must survive
  graphs[{"stop", "run"}] = stopRun;
  const auto added = addInverseGraphs(graphs, TableI::paperDefault(), InverseMode::Reverse);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0], std::make_pair(std::string("run"), std::string("walk")));
  EXPECT_TRUE(graphs.at({"run", "walk"}).derived);
  EXPECT_FALSE(graphs.at({"stop", "run"}).derived);
  EXPECT_DOUBLE_EQ(graphs.at({"stop", "run"}).points[0].meanMps, 99.0);
  // Running again adds nothing.
  EXPECT_TRUE(addInverseGraphs(graphs, TableI::paperDefault(), InverseMode::Reverse).empty());
}

TEST(InverseGraph, RekeyingOntoTheWindowsEdgeLeavesNoNegativeMeanStepCount) {
  // run>walk keyed on its min, its takes' means 0.5 steps before the key and 1.5 after (the
  // shared takes' case). Reversed as walk>run and re-keyed on the max, the key moves onto the
  // last point: nothing after it, and the takes' mean must not go below 0 (a table holding
  // -0.5 is refused on reading).
  TransitionGraph m;
  m.origin = "run";
  m.target = "walk";
  m.extreme = KeyExtreme::Min;
  m.stepsBefore = m.stepsAfter = 1;
  m.meanStepsBefore = 0.5;
  m.meanStepsAfter = 1.5;
  const double means[] = {3.0, 1.0, 1.5};
  for (int i = -1; i <= 1; ++i) {
    GraphPoint p;
    p.alignedStep = i;
    p.meanMps = means[i + 1];
    m.points.push_back(p);
  }
  const TransitionGraph d = invertGraph(m, InverseMode::ReverseAndRekey, KeyExtreme::Max);
  EXPECT_EQ(d.extreme, KeyExtreme::Max);
  EXPECT_EQ(d.stepsBefore, 2);
  EXPECT_EQ(d.stepsAfter, 0);
  EXPECT_DOUBLE_EQ(d.points.back().meanMps, 3.0);
  EXPECT_DOUBLE_EQ(d.meanStepsBefore, 2.5);
  EXPECT_DOUBLE_EQ(d.meanStepsAfter, 0.0);
}

// Rest is rest: a pair captured under one rest label serves the other, and is never derived by
// reversing the opposite direction (issue 22, item 6).
TEST(RestEquivalence, AMeasuredStopServesTheOtherLabelInsteadOfAReversedStart) {
  EXPECT_EQ(otherRestLabel({"run", "stand"}), (GraphPair{"run", "stop"}));
  EXPECT_EQ(otherRestLabel({"stop", "walk"}), (GraphPair{"stand", "walk"}));
  EXPECT_FALSE(otherRestLabel({"walk", "run"}));
  EXPECT_FALSE(otherRestLabel({"stand", "stop"}));

  auto measured = [](const std::string& o, const std::string& t) {
    TransitionGraph g = measuredWalkRun();
    g.origin = o;
    g.target = t;
    return g;
  };
  LookupTable table;
  table.graphs[{"run", "stop"}] = measured("run", "stop");
  table.graphs[{"stand", "run"}] = measured("stand", "run");
  table.graphs[{"stand", "walk"}] = measured("stand", "walk");
  table.graphs[{"stop", "run"}] = measured("stop", "run");  // both labels captured: no alias
  table.restAliases = restEquivalents(table.graphs);
  EXPECT_EQ(table.restAliases, (RestAliases{{{"run", "stand"}, {"run", "stop"}},
                                            {{"stop", "walk"}, {"stand", "walk"}}}));
  const auto added = addInverseGraphs(table.graphs, TableI::paperDefault(),
                                      InverseMode::ReverseAndRekey, table.restAliases);
  // run>stand and stop>walk are served, not derived; walk>stand has no stop measured: derived
  // from the start, and says so.
  EXPECT_EQ(added, (std::vector<GraphPair>{{"walk", "stand"}}));
  EXPECT_EQ(table.findGraph("run", "stand"), &table.graphs.at({"run", "stop"}));
  EXPECT_EQ(table.findGraph("stop", "walk"), &table.graphs.at({"stand", "walk"}));
  EXPECT_EQ(table.findGraph("walk", "stop"), nullptr);
  const TransitionGraph& walkStand = table.graphs.at({"walk", "stand"});
  EXPECT_EQ(derivedFromRest(walkStand), "start");
  EXPECT_EQ(derivedNote(walkStand), "derived from a start (stand>walk)");
  TransitionGraph reversedStop =
      invertGraph(table.graphs.at({"run", "stop"}), InverseMode::ReverseAndRekey, KeyExtreme::Min);
  EXPECT_EQ(derivedFromRest(reversedStop), "stop");
  EXPECT_EQ(derivedFromRest(table.graphs.at({"run", "stop"})), "");
  reversedStop.derivedFrom = "stairs_up>stairs_down";
  EXPECT_EQ(derivedNote(reversedStop), "derived from stairs_up>stairs_down");
}

TEST(Bounds, PercentilesAreRobustToOneOutlier) {
  std::vector<double> v;
  for (int i = 0; i < 99; ++i) v.push_back(1.0 + 0.01 * i);  // 1.00 .. 1.98
  v.push_back(9.0);                                          // one mis-detected step
  const VelocityBounds b = boundsFromSpeeds(v, BoundsOptions{});
  EXPECT_EQ(b.stepCount, 100);
  EXPECT_NEAR(b.minMps, 1.0495, 1e-9);  // rank 4.95
  EXPECT_NEAR(b.maxMps, 1.9405, 1e-9);  // rank 94.05
  const VelocityBounds all = boundsFromSpeeds(v, BoundsOptions{0.0, 100.0});
  EXPECT_DOUBLE_EQ(all.minMps, 1.0);
  EXPECT_DOUBLE_EQ(all.maxMps, 9.0);
  EXPECT_DOUBLE_EQ(percentile({3.0}, 50.0), 3.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0}, 50.0), 1.5);
  EXPECT_EQ(boundsFromSpeeds({}, BoundsOptions{}).stepCount, 0);
}

}  // namespace
}  // namespace stepgraph
