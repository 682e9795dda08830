// The leave-one-out evaluation on the real takes: re-assembling the analysis without a
// capture equals analysing the other takes again, and no fold sees its own capture.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/SynthesisEvaluation.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph {
namespace {

// ---- Real takes ---------------------------------------------------------------------------

struct RealCorpus {
  pipeline::DatasetLoad dataset;
  AnalysisOptions options;
  AnalysisResult analysis;
};

const RealCorpus& realCorpus() {
  static const std::unique_ptr<RealCorpus> c = [] {
    auto out = std::make_unique<RealCorpus>();
    out->dataset = pipeline::loadDataset(test::mocapDir() / "MANIFEST.tsv");
    out->options.createdUtc = "2000-01-01T00:00:00Z";
    out->analysis = analyze(out->dataset.takes, out->options);
    return out;
  }();
  return *c;
}

void expectSameGraph(const TransitionGraph& a, const TransitionGraph& b) {
  EXPECT_EQ(a.derived, b.derived);
  EXPECT_EQ(a.stepsBefore, b.stepsBefore);
  EXPECT_EQ(a.stepsAfter, b.stepsAfter);
  EXPECT_DOUBLE_EQ(a.meanStepsBefore, b.meanStepsBefore);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].alignedStep, b.points[i].alignedStep);
    EXPECT_DOUBLE_EQ(a.points[i].meanMps, b.points[i].meanMps);
    EXPECT_DOUBLE_EQ(a.points[i].stdMps, b.points[i].stdMps);
    EXPECT_DOUBLE_EQ(a.points[i].minMps, b.points[i].minMps);
    EXPECT_DOUBLE_EQ(a.points[i].maxMps, b.points[i].maxMps);
    EXPECT_DOUBLE_EQ(a.points[i].meanDurationS, b.points[i].meanDurationS);
    EXPECT_EQ(a.points[i].count, b.points[i].count);
    EXPECT_EQ(a.points[i].takes, b.points[i].takes);
  }
  ASSERT_EQ(a.takes.size(), b.takes.size());
  for (size_t i = 0; i < a.takes.size(); ++i) {
    EXPECT_EQ(a.takes[i].take, b.takes[i].take);
    EXPECT_EQ(a.takes[i].keyStepIndex, b.takes[i].keyStepIndex);
    ASSERT_EQ(a.takes[i].steps.size(), b.takes[i].steps.size());
    for (size_t s = 0; s < a.takes[i].steps.size(); ++s) {
      EXPECT_EQ(a.takes[i].steps[s].alignedIndex, b.takes[i].steps[s].alignedIndex);
      EXPECT_EQ(a.takes[i].steps[s].kept, b.takes[i].steps[s].kept);
      EXPECT_DOUBLE_EQ(a.takes[i].steps[s].speedMps, b.takes[i].steps[s].speedMps);
    }
  }
}

TEST(EvaluationRealData, AssemblingWithoutACaptureEqualsAnalysingTheOtherTakesAgain) {
  STEPGRAPH_REQUIRE_MOCAP();
  const RealCorpus& c = realCorpus();
  std::vector<TakeSource> sources;
  for (const TakeInput& t : c.dataset.takes) sources.push_back(t.source);
  // A take with two transitions (run>stop, stop>run) and one of the two run>walk captures.
  for (const std::string capture :
       {"cmu_asfamc/127/127_17.amc", "accad_CC-BY-3.0/Male1/Male1_C04_RunToWalk.bvh"}) {
    SCOPED_TRACE(capture);
    std::vector<TakeInput> rest;
    for (const TakeInput& t : c.dataset.takes) {
      if (t.source.id != capture) rest.push_back(t);
    }
    ASSERT_EQ(rest.size() + 1, c.dataset.takes.size()) << "the capture is in the corpus";
    const AnalysisResult again = analyze(rest, c.options);
    const AnalysisResult assembled = analysisWithout(c.analysis.takes, sources, capture, c.options);
    EXPECT_EQ(assembled.takes.size(), again.takes.size());
    EXPECT_EQ(assembled.transitionsAnalysed, again.transitionsAnalysed);
    ASSERT_EQ(assembled.table.graphs.size(), again.table.graphs.size());
    for (const auto& [pair, graph] : again.table.graphs) {
      SCOPED_TRACE(pair.first + ">" + pair.second);
      const TransitionGraph* other = assembled.table.findGraph(pair.first, pair.second);
      ASSERT_NE(other, nullptr);
      expectSameGraph(*other, graph);
    }
    ASSERT_EQ(assembled.table.bounds.size(), again.table.bounds.size());
    for (const auto& [action, b] : again.table.bounds) {
      EXPECT_DOUBLE_EQ(assembled.table.bounds.at(action).minMps, b.minMps) << action;
      EXPECT_DOUBLE_EQ(assembled.table.bounds.at(action).maxMps, b.maxMps) << action;
    }
    ASSERT_EQ(assembled.table.clips.size(), again.table.clips.size());
    for (size_t i = 0; i < again.table.clips.size(); ++i) {
      const StepClip &x = assembled.table.clips[i], &y = again.table.clips[i];
      EXPECT_EQ(x.take, y.take);
      EXPECT_EQ(x.action, y.action);
      EXPECT_EQ(x.alignedStep, y.alignedStep);
      EXPECT_EQ(x.startFrame, y.startFrame);
      EXPECT_EQ(x.endFrame, y.endFrame);
      EXPECT_DOUBLE_EQ(x.speedMps, y.speedMps);
    }
    ASSERT_EQ(assembled.table.provenance.takes.size(), again.table.provenance.takes.size());
    for (size_t i = 0; i < again.table.provenance.takes.size(); ++i) {
      EXPECT_EQ(assembled.table.provenance.takes[i].id, again.table.provenance.takes[i].id);
    }
  }
}

TEST(EvaluationRealData, FoldsNeverSeeTheirCapture) {
  STEPGRAPH_REQUIRE_MOCAP();
  const RealCorpus& c = realCorpus();
  std::vector<TakeSource> sources;
  for (const TakeInput& t : c.dataset.takes) sources.push_back(t.source);
  EvaluationOptions options;
  options.synthesiseMotion = false;
  options.bootstrap.resamples = 500;
  const EvaluationResult r = evaluateLeaveOneOut(c.analysis.takes, sources, nullptr, options);
  int counted = 0;
  for (const FoldResult& f : r.folds) {
    for (const std::string& capture : f.graphCaptures) EXPECT_NE(capture, f.take);
    if (!f.counted()) continue;
    ++counted;
    // Aligned steps are contiguous and lie inside the fold graph's window.
    for (size_t i = 1; i < f.alignedSteps.size(); ++i) {
      EXPECT_EQ(f.alignedSteps[i], f.alignedSteps[i - 1] + 1) << f.take;
    }
    EXPECT_GE(f.alignedSteps.front(), -f.graphStepsBefore) << f.take;
    EXPECT_LE(f.alignedSteps.back(), f.graphStepsAfter) << f.take;
    // Endpoint and both ramps are pinned to the request at the two end steps, except at a
    // rest anchor: there the request is the rest's 0 m/s before the first step (after the
    // last), which the profile predicts.
    EXPECT_EQ(f.anchors.restBefore, isRestAction(f.origin) && f.firstFromRest) << f.take;
    for (Predictor p : {Predictor::Endpoint, Predictor::Linear, Predictor::LinearTime}) {
      if (f.anchors.restBefore) {
        EXPECT_EQ(f.from.speedMps, 0.0);
        EXPECT_GT(f.score(p)->predictedMps.front(), 0.05) << f.take;
      } else {
        EXPECT_NEAR(f.score(p)->predictedMps.front(), f.from.speedMps, 1e-9) << f.take;
      }
      if (f.anchors.restAfter) {
        EXPECT_EQ(f.to.speedMps, 0.0);
        EXPECT_GT(f.score(p)->predictedMps.back(), 0.05) << f.take;
      } else {
        EXPECT_NEAR(f.score(p)->predictedMps.back(), f.to.speedMps, 1e-9) << f.take;
      }
    }
  }
  EXPECT_GE(counted, 15) << "the corpus has run>stop, stand>walk, stairs, run>walk, walk>run";
}

}  // namespace
}  // namespace stepgraph
