// Gait parameters on the real takes of ../shared/mocap (fail, not skip, under
// STEPGRAPH_REQUIRE_DATA=1): the steady walks are within the published norms or out only as
// their speed predicts, the runs fly and have no double support, leg lengths and step widths
// are those of adults walking on their own two sides, the mirrored copies are the same gait with
// the sides swapped, and gait.csv as written holds what the analysis measured.
//
// The detector's strike timing is being retuned (its strikes are about 3 frames late at
// 120 Hz). Late strikes shorten stance and double support by about 2 and 4 % of the cycle;
// cadence, step length and width do not depend on it. The expectations below hold with the
// current timing and leave that margin (timingMarginPct, and the takes of kNamed).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "TestData.h"
#include "stepgraph/analytics/GaitAnalysis.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/GaitCsv.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {
namespace {

const DatasetAnalysis& corpus() {
  static const std::unique_ptr<DatasetAnalysis> c = [] {
    DatasetOptions options;
    options.bakeClips = false;
    const AnalysisOptions analysis;
    return std::make_unique<DatasetAnalysis>(
        analyzeDataset(test::mocapDir() / "MANIFEST.tsv", analysis, options));
  }();
  return *c;
}

// Steady takes that the norms do not (or may not) accept, and why. Each must be a take of the
// corpus; it need not be flagged (the strike timing may change that).
const std::map<std::string, std::string> kNamed = {
    {"cmu_bvh/09/09_02.bvh",
     "a two-step run: the first step's stride starts before the take, the second ends in a "
     "contact the take cuts two frames after its strike, so no step is complete"},
    {"bandai_namco_CC-BY-NC/dataset-1/dataset-1_run_tired_001.bvh",
     "a tired jog at 1.77 m/s, a grounded run at the edge of the norms: a flight phase in 5 of "
     "its 8 complete steps (at least half are required) and up to 5 % double support, where "
     "a frame of strike timing decides"},
};

// How far stance and double support may pass a walking norm's bound before the take counts
// as out of it here: what the strike timing being retuned moves them by (strikes 3 frames at
// 120 Hz, 25 ms, late: about 2.5 % of a 1.1 s cycle off the stance, twice that off the double
// support). The product flags them all the same; cadence and step length have no margin.
double timingMarginPct(const GaitFlag& f) {
  if (f.measure == "stance_pct") return 2.5;
  if (f.measure == "double_support_pct") return 5.0;
  return 0.0;
}

bool beyondMargin(const GaitFlag& f) {
  const double excess = f.value < f.low ? f.low - f.value : f.value - f.high;
  return excess > timingMarginPct(f);
}

bool isWalk(const GaitTakeReport& t) {
  return t.steady && t.action == "walk";
}

TEST(GaitRealData, SteadyWalksAreWithinTheNormsOrOutOnlyAsTheirSpeedPredicts) {
  STEPGRAPH_REQUIRE_MOCAP();
  const GaitOverview overview = gaitOverview(corpus().result);
  std::set<std::string> ids;
  int walks = 0, within = 0, bySpeed = 0;
  for (const GaitTakeReport& t : overview.takes) {
    ids.insert(t.take->take.id);
    if (!isWalk(t)) continue;
    ++walks;
    SCOPED_TRACE(t.take->take.id);
    // Every steady walk has complete steps to measure.
    EXPECT_GE(t.summary.completeSteps, 2);
    if (kNamed.count(t.take->take.id)) continue;
    bool explained = true;
    for (const GaitFlag& f : t.flags) {
      if (f.explainedBySpeed || !beyondMargin(f)) continue;
      explained = false;
      ADD_FAILURE() << gaitFlagText(f) << " (" << gaitContextText(t.summary, GaitRegime::Walk)
                    << ")";
    }
    within += t.flags.empty();
    bySpeed += !t.flags.empty() && explained;
  }
  for (const auto& kv : kNamed) EXPECT_TRUE(ids.count(kv.first)) << kv.first << ": " << kv.second;
  // The corpus' 24 steady walks: some within every norm, the slow ones (07_04, 07_05 and 49_01
  // at 0.9-1.0 m/s) and the brisk ones (07_12, 08_01 and 08_05 at 1.6-1.9 m/s) out as their
  // speed predicts.
  EXPECT_EQ(walks, 24);
  EXPECT_GE(within, 5);
  EXPECT_GE(bySpeed, 6);
}

TEST(GaitRealData, AtSelfSelectedSpeedTheWalksAreWithinEveryNorm) {
  STEPGRAPH_REQUIRE_MOCAP();
  // The norms are for self-selected speed: there, no excuse.
  int checked = 0;
  for (const GaitTakeReport& t : gaitOverview(corpus().result).takes) {
    const double v = t.summary.stat(GaitMeasure::Speed).mean;
    if (!isWalk(t) || !(v >= kSelfSelectedWalkMinMps) || !(v <= kSelfSelectedWalkMaxMps)) continue;
    ++checked;
    for (const GaitFlag& f : t.flags) {
      if (beyondMargin(f)) ADD_FAILURE() << t.take->take.id << ": " << f.message;
    }
  }
  EXPECT_GE(checked, 5);
}

TEST(GaitRealData, RunsFlyAndHaveNoDoubleSupport) {
  STEPGRAPH_REQUIRE_MOCAP();
  int runs = 0;
  for (const GaitTakeReport& t : gaitOverview(corpus().result).takes) {
    if (!t.steady || t.action == "walk") continue;
    ++runs;
    if (kNamed.count(t.take->take.id)) continue;
    SCOPED_TRACE(t.take->take.id);
    for (const GaitFlag& f : t.flags) ADD_FAILURE() << f.message;
    EXPECT_GT(t.summary.stat(GaitMeasure::Flight).mean, 0.0);
    // Stance under half the cycle: the feet are never down together.
    EXPECT_LT(t.summary.stat(GaitMeasure::StancePct).mean, 50.0);
  }
  EXPECT_GE(runs, 20);
}

TEST(GaitRealData, LegLengthsAndStepWidthsAreAnAdultsOnTheirOwnSides) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const GaitTakeReport& t : gaitOverview(corpus().result).takes) {
    SCOPED_TRACE(t.take->take.id);
    // Hip joint centre to sole, from the skeleton: 0.77-1.00 m in the corpus.
    EXPECT_GT(t.take->gait.legLengthM, 0.7);
    EXPECT_LT(t.take->gait.legLengthM, 1.1);
    if (!isWalk(t)) continue;
    // Walking forward, each foot lands on its own side of the other's line of progression.
    // 09_12 navigates forward, backward and sideways: walking backward the feet land on the
    // far side of the progression (negative widths), as the definition says.
    if (t.take->take.id == "cmu_bvh/09/09_12.bvh") {
      EXPECT_LT(t.summary.stat(GaitMeasure::StepWidth).mean, 0.05);
      continue;
    }
    EXPECT_GT(t.summary.stat(GaitMeasure::StepWidth).mean, 0.0);
    EXPECT_LT(t.summary.stat(GaitMeasure::StepWidth).mean, 0.25);
    // Speed = step length x step frequency: the root's path, which sways from side to side,
    // is up to 10 % longer than the feet's progression; the product of two means is within a
    // few % of the mean of the products.
    const double v = t.summary.stat(GaitMeasure::Speed).mean;
    const double fl = t.summary.stat(GaitMeasure::StepLength).mean *
                      t.summary.stat(GaitMeasure::Cadence).mean / 60.0;
    EXPECT_GT(v / fl, 0.95) << "v " << v << " vs f L " << fl;
    EXPECT_LT(v / fl, 1.10) << "v " << v << " vs f L " << fl;
  }
}

TEST(GaitRealData, FlightAndSpeedAreTheDetectorsOwn) {
  STEPGRAPH_REQUIRE_MOCAP();
  // The same definitions as Step::flightS and Step::speedMps (StepDetection.h), measured from
  // the gait input: they must agree step for step.
  int steps = 0;
  for (const TakeAnalysis& t : corpus().result.takes) {
    if (t.failed) continue;
    ASSERT_EQ(t.gait.steps.size(), t.steps.steps.size()) << t.take.name();
    for (size_t i = 0; i < t.gait.steps.size(); ++i) {
      ++steps;
      EXPECT_EQ(t.gait.steps[i].index, t.steps.steps[i].index);
      EXPECT_NEAR(t.gait.steps[i].flightS, t.steps.steps[i].flightS, 1e-9) << t.take.name() << i;
      EXPECT_NEAR(t.gait.steps[i].speedMps, t.steps.steps[i].speedMps, 1e-9) << t.take.name() << i;
    }
  }
  EXPECT_GT(steps, 1000);
}

TEST(GaitRealData, TheMirroredCopyIsTheSameGaitWithTheSidesSwapped) {
  STEPGRAPH_REQUIRE_MOCAP();
  const std::vector<TakeAnalysis>& takes = corpus().result.takes;
  int compared = 0;
  for (size_t i = 0; i + 1 < takes.size(); ++i) {
    const TakeAnalysis& a = takes[i];
    const TakeAnalysis& b = takes[i + 1];
    if (a.take.mirrored || !b.take.mirrored || a.take.id != b.take.id || a.failed) continue;
    SCOPED_TRACE(a.take.id);
    ASSERT_EQ(a.gait.steps.size(), b.gait.steps.size());
    const GaitSummary sa = summarizeGait(a.gait);
    const GaitSummary sb = summarizeGait(b.gait);
    EXPECT_EQ(sa.completeSteps, sb.completeSteps);
    if (sa.completeSteps == 0) continue;
    ++compared;
    // The contacts are the same, so are the times; the positions differ by millimetres (the
    // mirrored copy moves the skeleton's other leg, whose bones are not quite as long).
    for (GaitMeasure m : {GaitMeasure::StancePct, GaitMeasure::DoubleSupportPct,
                          GaitMeasure::Cadence, GaitMeasure::StrideTime}) {
      EXPECT_NEAR(sa.stat(m).mean, sb.stat(m).mean, 1e-9) << gaitMeasureInfo(m).key;
    }
    for (GaitMeasure m : {GaitMeasure::StepLength, GaitMeasure::StepWidth}) {
      EXPECT_NEAR(sa.stat(m).mean, sb.stat(m).mean, 5e-3) << gaitMeasureInfo(m).key;
    }
    // The sides swap: what was the right foot's is the left's.
    if (std::isfinite(sa.stepTime.indexPct)) {
      EXPECT_NEAR(sa.stepTime.indexPct, -sb.stepTime.indexPct, 1e-9);
      EXPECT_NEAR(sa.stance.indexPct, -sb.stance.indexPct, 1e-9);
    }
  }
  EXPECT_GE(compared, 80);
}

TEST(GaitRealData, GaitCsvAsWrittenHoldsTheParticipantTable) {
  STEPGRAPH_REQUIRE_MOCAP();
  const std::filesystem::path dir = test::tempDir();
  io::writeFileSet(
      dir, io::analysisOutputFiles(dir, corpus().result, gaitOverview(corpus().result), {}));
  const std::vector<io::GaitCsvRow> rows =
      io::readGaitCsv(io::readFileText(dir / "gait.csv"), "gait.csv");
  const GaitOverview overview = gaitOverview(corpus().result);
  std::map<std::pair<std::string, std::string>, const io::GaitCsvRow*> participants;
  int steps = 0, takes = 0;
  for (const io::GaitCsvRow& r : rows) {
    if (r.row == "participant") participants[{r.participant, r.action}] = &r;
    steps += r.row == "step";
    takes += r.row == "take";
  }
  EXPECT_EQ(takes, static_cast<int>(overview.takes.size()));
  int expectedSteps = 0;
  for (const GaitTakeReport& t : overview.takes) {
    expectedSteps += static_cast<int>(t.take->gait.steps.size());
  }
  EXPECT_EQ(steps, expectedSteps);
  ASSERT_EQ(participants.size(), overview.participants.size());
  for (const GaitParticipantReport& p : overview.participants) {
    const auto it = participants.find({p.participant, p.action});
    ASSERT_NE(it, participants.end()) << p.participant << " " << p.action;
    const io::GaitCsvRow& r = *it->second;
    EXPECT_EQ(r.takes, static_cast<int>(p.takes.size()));
    EXPECT_EQ(r.completeSteps, p.summary.completeSteps);
    for (GaitMeasure m : {GaitMeasure::Cadence, GaitMeasure::StepLength, GaitMeasure::StancePct,
                          GaitMeasure::DoubleSupportPct}) {
      EXPECT_NEAR(r.value(m), p.summary.stat(m).mean, 5e-7) << gaitMeasureInfo(m).key;
    }
  }
  // Walking participants of the corpus: per participant the mean cadence and step length.
  for (const GaitParticipantReport& p : overview.participants) {
    if (p.action != "walk") continue;
    const double cadence = p.summary.stat(GaitMeasure::Cadence).mean;
    EXPECT_GT(cadence, 85.0) << p.participant;
    EXPECT_LT(cadence, 125.0) << p.participant;
  }
  // The report's Gait section has the table.
  const std::string report = io::readFileText(dir / "report.md");
  EXPECT_NE(report.find("## Gait\n"), std::string::npos);
  EXPECT_NE(report.find("| cmu16 | walk | 6 | 22 |"), std::string::npos);
}

}  // namespace
}  // namespace stepgraph::pipeline
