// The standard requests of issue 18 on the real corpus (../shared/mocap), each judged on its BVH
// as written and read back, contacts re-detected by the analysis' own detector, against the
// acceptance thresholds of analytics/SynthesisAcceptance.h (the one place they are kept):
// flights at 7.5-12.5 m/s^2, heading drift under 20 degrees, the pelvis within 30 degrees of its
// travel, no seam rougher than 1.3 x the interior's 99th percentile, moving ends within 0.1 m/s,
// rest ends still with both feet down, at most 2 % of the planted frames missed. Also: knees
// never straighter than 0.1 degree while planted, and every step's clips straight ahead.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "TestData.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisAcceptance.h"
#include "stepgraph/analytics/SynthesisSteps.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/WrittenQuality.h"

namespace stepgraph {
namespace {

struct Corpus {
  pipeline::DatasetLoad dataset;
  AnalysisOptions options;
  AnalysisResult analysis;
  std::unique_ptr<ClipProvider> clips;
};

const Corpus& corpus() {
  static const std::unique_ptr<Corpus> c = [] {
    auto out = std::make_unique<Corpus>();
    out->dataset = pipeline::loadDataset(test::mocapDir() / "MANIFEST.tsv");
    out->analysis = analyze(out->dataset.takes, out->options);
    out->clips = pipeline::memoryClipProvider(out->dataset.takes, out->analysis, out->options);
    return out;
  }();
  return *c;
}

struct Standard {
  const char* origin;
  const char* target;
  double fromMps, toMps;
};

// The six the issue measured, and walk>jog and jog>run where the corpus has their graphs.
constexpr Standard kStandard[] = {{"walk", "run", 1.3, 3.8},   {"run", "walk", 3.8, 1.3},
                                  {"stand", "walk", 0.0, 1.3}, {"walk", "stop", 1.2, 0.0},
                                  {"stand", "run", 0.0, 3.5},  {"run", "stop", 4.0, 0.0}};
constexpr Standard kWhereGraphsExist[] = {{"walk", "jog", 1.3, 2.4}, {"jog", "run", 2.4, 3.8}};

void expectAccepted(const Standard& s) {
  const Corpus& c = corpus();
  SynthesisRequest request;
  request.origin = s.origin;
  request.target = s.target;
  request.vFromMps = s.fromMps;
  request.vToMps = s.toMps;
  const SynthesisResult result = synthesize(c.analysis.table, request, *c.clips);
  const auto path = test::tempDir() / (std::string(s.origin) + "_" + s.target + ".bvh");
  io::writeBvh(result.motion, path);
  const QualityExpectations expect = synthesisExpectations(result);
  QualityOptions options;
  options.steps = pipeline::tableStepConfig(c.analysis.table);
  const MotionQuality q = pipeline::measureWrittenFile(path, expect, options);
  std::string flights;
  for (const FlightQuality& f : q.flights) {
    char buf[48];
    std::snprintf(buf, sizeof buf, " %.2fs@%s", f.durationS,
                  f.gravityMps2 ? std::to_string(*f.gravityMps2).substr(0, 5).c_str() : "-");
    flights += buf;
  }
  std::printf(
      "%s>%s: flights%s; drift %.1f deg, facing %.1f deg, seams %.2f, knees >= %.1f deg, "
      "lock %d/%d, ends %.2f / %.2f m/s\n",
      s.origin, s.target, flights.c_str(), q.headingDriftDeg, q.maxFacingVsTravelDeg,
      q.maxSeamAccelerationRatio, q.minPlantedKneeFlexionDeg(), q.lock.missedFrames,
      q.lock.plantedFrames, q.start.meanSpeedMps, q.end.meanSpeedMps);
  for (const AcceptanceCheck& check : checkAcceptance(q, expect)) {
    EXPECT_TRUE(check.met) << check.key << ": " << check.measured << " (must: " << check.limit
                           << ")";
  }
  EXPECT_GT(q.minPlantedKneeFlexionDeg(), 0.1) << "a planted knee was straightened";
  // Every step was reached and chose straight clips (no rule of the ranking relaxed).
  for (const SynthesizedStep& step : result.steps) {
    EXPECT_FALSE(step.plan.ranking.rulesRelaxed) << "step " << step.plan.step;
    EXPECT_TRUE(step.note.empty()) << "step " << step.plan.step << ": " << step.note;
  }
  EXPECT_EQ(result.footLock.unreachedFrames * 50 <= result.footLock.lockedFrames, true)
      << result.footLock.unreachedFrames << " of " << result.footLock.lockedFrames
      << " held frames unreached";
}

TEST(StandardRequests, TheSixOfIssue18MeetTheAcceptanceThresholdsAsWritten) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const Standard& s : kStandard) {
    SCOPED_TRACE(std::string(s.origin) + ">" + s.target);
    ASSERT_NE(corpus().analysis.table.findGraph(s.origin, s.target), nullptr)
        << describeTablePairs(corpus().analysis.table);
    expectAccepted(s);
  }
}

TEST(StandardRequests, WalkToJogAndJogToRunWhereTheCorpusHasThem) {
  STEPGRAPH_REQUIRE_MOCAP();
  int measured = 0;
  for (const Standard& s : kWhereGraphsExist) {
    if (!corpus().analysis.table.findGraph(s.origin, s.target)) {
      std::printf("%s>%s: no graph in this corpus (%s)\n", s.origin, s.target,
                  describeTablePairs(corpus().analysis.table).c_str());
      continue;
    }
    SCOPED_TRACE(std::string(s.origin) + ">" + s.target);
    expectAccepted(s);
    ++measured;
  }
  RecordProperty("measured", measured);
}

}  // namespace
}  // namespace stepgraph
