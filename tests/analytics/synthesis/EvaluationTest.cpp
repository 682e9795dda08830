// The leave-one-out evaluation on constructed, already analysed takes whose answer is known
// (an S-curve the graph must predict better than both ramps, a straight line where they tie),
// the rules that make it fair (the held-out capture is absent from its fold's graph, window
// and bounds; steps are matched by aligned index; only interior steps count; clamping into the
// step's own class) and the bootstrap interval. The real-data checks are in
// tests/pipeline/EvaluationRealDataTest.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/SynthesisEvaluation.h"
#include "stepgraph/analytics/TableI.h"

namespace stepgraph {
namespace {

// ---- Constructed analyses -----------------------------------------------------------------

struct TakeSpec {
  std::string id;
  std::vector<std::string> labels;  ///< one or two phases
  std::vector<double> speedsMps;
  int split = 0;  ///< first step of the second phase
  /// Per step; empty: walk below 2 m/s, run from it.
  std::vector<ActionClass> classes;
  /// Per step; empty: 0.55 s for a walking step, 0.35 s for a running one.
  std::vector<double> durationsS;
};

ActionClass speedClass(double speedMps) {
  return speedMps < 2.0 ? ActionClass::Walk : ActionClass::Run;
}

// The take as the step detector would leave it, and its mirrored copy (same speeds).
struct Corpus {
  std::vector<TakeAnalysis> analysed;
  std::vector<TakeSource> sources;

  void add(std::string id, std::vector<std::string> labels, std::vector<double> speedsMps,
           int split = 0, std::vector<ActionClass> classes = {},
           std::vector<double> durationsS = {}) {
    add(TakeSpec{std::move(id), std::move(labels), std::move(speedsMps), split, std::move(classes),
                 std::move(durationsS)});
  }

  void add(const TakeSpec& spec) {
    TakeSource source;
    source.id = spec.id;
    source.participant = "p_" + spec.id;
    source.actions = spec.labels;
    const int sourceIndex = static_cast<int>(sources.size());
    sources.push_back(source);
    TakeAnalysis t;
    t.take = {spec.id};
    t.sourceIndex = sourceIndex;
    t.participant = source.participant;
    t.labels = spec.labels;
    t.frameTimeS = 1.0 / 60.0;
    double startS = 0.0;
    for (size_t i = 0; i < spec.speedsMps.size(); ++i) {
      Step s;
      s.index = static_cast<int>(i);
      s.foot = i % 2 == 0 ? Foot::Left : Foot::Right;
      s.endFoot = i % 2 == 0 ? Foot::Right : Foot::Left;
      s.speedMps = spec.speedsMps[i];
      s.actionClass = spec.classes.empty() ? speedClass(s.speedMps) : spec.classes[i];
      s.durationS = !spec.durationsS.empty()            ? spec.durationsS[i]
                    : s.actionClass == ActionClass::Run ? 0.35
                                                        : 0.55;
      s.startS = startS;
      s.endS = startS + s.durationS;
      s.startFrame = static_cast<int>(std::lround(s.startS * 60.0));
      s.endFrame = static_cast<int>(std::lround(s.endS * 60.0));
      s.lengthM = s.speedMps * s.durationS;
      startS = s.endS;
      t.steps.steps.push_back(s);
    }
    t.frameCount = t.steps.steps.empty() ? 0 : t.steps.steps.back().endFrame + 1;
    const int n = static_cast<int>(spec.speedsMps.size());
    if (spec.labels.size() == 1) {
      t.phases = {PhaseSpan{spec.labels[0], 0, n - 1}};
    } else {
      t.phases = {PhaseSpan{spec.labels[0], 0, spec.split - 1},
                  PhaseSpan{spec.labels[1], spec.split, n - 1}};
    }
    t.transitions = transitionWindows(t.phases, t.steps.steps);
    analysed.push_back(t);
    TakeAnalysis m = t;
    m.take = {spec.id, true};
    analysed.push_back(m);
  }

  // Gives the capture `id` (and its mirror) to `participant`.
  void setParticipant(const std::string& id, const std::string& participant) {
    for (TakeSource& s : sources) {
      if (s.id == id) s.participant = participant;
    }
    for (TakeAnalysis& t : analysed) {
      if (t.take.id == id) t.participant = participant;
    }
  }

  // Single-action takes that set wide velocity bounds, so the transitions are not clamped.
  void addBoundTakes() {
    add("steady_walk", {"walk"}, {0.5, 0.9, 1.3, 1.7, 1.95});
    add("steady_run", {"run"}, {2.0, 2.8, 3.6, 4.4, 5.2});
  }
};

EvaluationOptions profileOnly() {
  EvaluationOptions options;
  options.synthesiseMotion = false;
  // Bounds from the extreme steps, so a constructed test can say exactly where they lie.
  options.analysis.bounds.lowerPercentile = 0.0;
  options.analysis.bounds.upperPercentile = 100.0;
  options.analysis.createdUtc = "2000-01-01T00:00:00Z";
  options.bootstrap.resamples = 2000;
  // Constructed ramps peak at their last step; the edge-key rule has its own test.
  options.analysis.checkEdgeKeys = false;
  return options;
}

EvaluationResult evaluate(const Corpus& c, const EvaluationOptions& options = profileOnly()) {
  return evaluateLeaveOneOut(c.analysed, c.sources, nullptr, options);
}

const FoldResult& foldOf(const EvaluationResult& r, const std::string& take) {
  for (const FoldResult& f : r.folds) {
    if (f.take == take) return f;
  }
  static const FoldResult kNone;
  ADD_FAILURE() << "no fold for " << take;
  return kNone;
}

double logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

// ---- Known answers ------------------------------------------------------------------------

// Six walk>run takes, each a + b S(s) with S a logistic over 7 steps (the key on step 3): affine
// images of one S-curve, so the other takes' mean is one too.
Corpus sCurves() {
  Corpus c;
  c.addBoundTakes();
  const double a[] = {1.0, 1.1, 1.2, 1.3, 1.15, 1.05};
  const double b[] = {2.0, 2.4, 2.2, 2.6, 2.3, 2.1};
  for (int k = 0; k < 6; ++k) {
    std::vector<double> v;
    for (int s = 0; s < 7; ++s) v.push_back(a[k] + b[k] * logistic(1.6 * (s - 3)));
    c.add("s" + std::to_string(k), {"walk", "run"}, v, 3);
  }
  return c;
}

TEST(Evaluation, TheGraphBeatsBothRampsOnAnSCurve) {
  // The endpoint profile recovers each held-out S-curve take exactly, while a ramp through its
  // ends misses the S on every interior step.
  const EvaluationResult r = evaluate(sCurves());
  ASSERT_EQ(r.folds.size(), 6u);
  for (const FoldResult& f : r.folds) {
    ASSERT_TRUE(f.counted()) << f.take << ": " << f.note;
    EXPECT_EQ(f.interiorSteps(), 5) << f.take;
    EXPECT_FALSE(f.clamped()) << f.take;
    EXPECT_LT(f.score(Predictor::Endpoint)->interiorRmseMps, 1e-9) << f.take;
    EXPECT_GT(f.score(Predictor::Linear)->interiorRmseMps, 0.1) << f.take;
    EXPECT_GT(f.score(Predictor::LinearTime)->interiorRmseMps, 0.1) << f.take;
  }
  for (Predictor ramp : {Predictor::Linear, Predictor::LinearTime}) {
    const RatioInterval ri = bootstrapRmseRatio(r.folds, Predictor::Endpoint, ramp);
    EXPECT_LT(ri.ratio, 1e-6) << predictorName(ramp);
    EXPECT_LT(ri.high, 1.0) << predictorName(ramp);
    EXPECT_EQ(ri.captures, 6);
    const FoldComparison cmp = compareFolds(r.folds, Predictor::Endpoint, ramp);
    EXPECT_EQ(cmp.better, 6) << predictorName(ramp);
  }
}

TEST(Evaluation, OnATrulyLinearTransitionTheGraphAndTheRampsTie) {
  // a + b s with equal step durations: the mean of the other takes is a straight line too, so
  // the endpoint profile is the ramp, and the time ramp is the step ramp.
  Corpus c;
  c.addBoundTakes();
  const double a[] = {1.0, 1.2, 1.1, 1.3, 0.9};
  const double b[] = {0.45, 0.5, 0.55, 0.4, 0.6};
  for (int k = 0; k < 5; ++k) {
    std::vector<double> v, d;
    for (int s = 0; s < 6; ++s) {
      v.push_back(a[k] + b[k] * s);
      d.push_back(0.45);
    }
    c.add("l" + std::to_string(k), {"walk", "run"}, v, 2, {}, d);
  }
  const EvaluationResult r = evaluate(c);
  ASSERT_EQ(r.folds.size(), 5u);
  for (const FoldResult& f : r.folds) {
    ASSERT_TRUE(f.counted()) << f.take << ": " << f.note;
    for (Predictor p : {Predictor::Endpoint, Predictor::Linear, Predictor::LinearTime}) {
      EXPECT_LT(f.score(p)->interiorRmseMps, 1e-9) << f.take << " " << predictorName(p);
    }
  }
  for (Predictor ramp : {Predictor::Linear, Predictor::LinearTime}) {
    const FoldComparison cmp = compareFolds(r.folds, Predictor::Endpoint, ramp);
    EXPECT_EQ(cmp.tied, 5) << predictorName(ramp);
    const RatioInterval ri = bootstrapRmseRatio(r.folds, Predictor::Endpoint, ramp);
    EXPECT_EQ(ri.ratio, 1.0);
    EXPECT_EQ(ri.low, 1.0);
    EXPECT_EQ(ri.high, 1.0);
  }
}

TEST(Evaluation, OnANoisyLinearTransitionTheGraphCannotWin) {
  // The same straight lines with independent step-to-step noise: the graph has no shape to
  // add, only the other takes' averaged noise (variance sigma^2 / 15 per step here), so the
  // best it can do is tie, and it comes out a little behind (about sqrt(1 + 1/15) = 1.03).
  Corpus c;
  c.addBoundTakes();
  std::uint64_t state = 12345;
  auto noise = [&state] {  // a fixed LCG: the data are the same on every platform
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 0.3;
  };
  for (int k = 0; k < 16; ++k) {
    std::vector<double> v, d;
    for (int s = 0; s < 6; ++s) {
      v.push_back(1.0 + 0.02 * k + 0.5 * s + noise());
      d.push_back(0.45);
    }
    c.add("n" + std::to_string(k), {"walk", "run"}, v, 2, {}, d);
  }
  const EvaluationResult r = evaluate(c);
  const RatioInterval ri = bootstrapRmseRatio(r.folds, Predictor::Endpoint, Predictor::Linear);
  EXPECT_EQ(ri.captures, 16);
  EXPECT_GE(ri.high, 1.0) << "the graph must not be declared better";
  EXPECT_GE(ri.ratio, 1.0);
  EXPECT_NEAR(ri.ratio, 1.0, 0.1);
}

// ---- Fairness rules -----------------------------------------------------------------------

// walk>run keys on the max. A and B keep one step before the key; C has four, so with C in the
// data the window would be round((1 + 1 + 4) / 3) = 2 steps before; without it, 1. C's step
// before the key (0.7 m/s) is the slowest walk step: with C in the data the walk bounds would
// start there.
Corpus heldOutCorpus() {
  Corpus c;
  c.add("A", {"walk", "run"}, {1.3, 3.8, 3.3}, 1);
  c.add("B", {"walk", "run"}, {1.4, 3.9, 3.4}, 1);
  c.add("C", {"walk", "run"}, {1.0, 1.1, 1.2, 0.7, 3.7, 3.2}, 4);
  return c;
}

TEST(Evaluation, TheHeldOutCaptureIsAbsentFromItsFoldsGraphWindowAndBounds) {
  const Corpus c = heldOutCorpus();
  const EvaluationResult r = evaluate(c);
  const FoldResult& f = foldOf(r, "C");
  ASSERT_TRUE(f.graphAvailable) << f.note;
  // Graph: the other two captures and their mirrors only.
  EXPECT_EQ(f.graphCaptures, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(f.graphClips, 4);
  // Window: trimmed as A and B trim it (1 before, 1 after), not as all three would (2 before).
  EXPECT_EQ(f.graphStepsBefore, 1);
  EXPECT_EQ(f.graphStepsAfter, 1);
  EXPECT_EQ(f.alignedSteps, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(f.trimmedSteps, 3);
  ASSERT_EQ(f.graphMeanMps.size(), 3u);
  EXPECT_NEAR(f.graphMeanMps[0], 1.35, 1e-12);
  EXPECT_NEAR(f.graphMeanMps[1], 3.85, 1e-12);
  EXPECT_NEAR(f.graphMeanMps[2], 3.35, 1e-12);
  // Bounds: walk is [1.3, 1.4] without C, so C's 0.7 m/s is clamped into it.
  EXPECT_EQ(f.from.action, "walk");
  EXPECT_TRUE(f.from.clamped);
  EXPECT_DOUBLE_EQ(f.from.minMps, 1.3);
  EXPECT_DOUBLE_EQ(f.from.speedMps, 1.3);
  EXPECT_DOUBLE_EQ(f.vFromMps, 0.7);

  // The re-assembled analysis itself holds nothing of C: no alignment, clip or provenance.
  const AnalysisResult without =
      analysisWithout(c.analysed, c.sources, "C", profileOnly().analysis);
  const TransitionGraph* g = without.table.findGraph("walk", "run");
  ASSERT_NE(g, nullptr);
  for (const TakeAlignment& a : g->takes) EXPECT_NE(a.take.id, "C") << a.take;
  for (const StepClip& clip : without.table.clips) EXPECT_NE(clip.take.id, "C");
  for (const TakeSource& s : without.table.provenance.takes) EXPECT_NE(s.id, "C");
  EXPECT_DOUBLE_EQ(without.table.bounds.at("walk").minMps, 1.3);
  // ... while the whole data does hold C (the test would prove nothing otherwise).
  const AnalysisResult all = analysisWithout(c.analysed, c.sources, "", profileOnly().analysis);
  EXPECT_EQ(all.table.findGraph("walk", "run")->stepsBefore, 2);
  EXPECT_DOUBLE_EQ(all.table.bounds.at("walk").minMps, 0.7);
}

TEST(Evaluation, AnExcludedCaptureIsNeitherHeldOutNorInAnyFoldsGraph) {
  // The annotations exclude C (docs/annotations.md): it stays analysed, as the analysis keeps
  // it, but is no evidence. A and B are each held out against the other alone, and C's slow
  // first step does not widen the walk bounds A's fold clamps into.
  Corpus c = heldOutCorpus();
  for (TakeAnalysis& t : c.analysed) {
    if (t.take.id == "C") {
      t.excluded = true;
      t.excludeReason = "a marker swap";
    }
  }
  const EvaluationResult r = evaluate(c);
  EXPECT_EQ(r.excludedCaptures, 1);
  EXPECT_EQ(r.heldOutCaptures, 2);
  EXPECT_EQ(r.analysedTakes, 6) << "analysed, with its mirror, but not scored";
  ASSERT_EQ(r.folds.size(), 2u);
  for (const FoldResult& f : r.folds) {
    EXPECT_NE(f.take, "C");
    ASSERT_TRUE(f.graphAvailable) << f.take << ": " << f.note;
    EXPECT_EQ(f.graphCaptures.size(), 1u) << f.take;
    EXPECT_NE(f.graphCaptures.front(), "C") << f.take;
    EXPECT_NE(f.graphCaptures.front(), f.take);
  }
  EXPECT_EQ(foldOf(r, "A").graphCaptures, (std::vector<std::string>{"B"}));
  EXPECT_DOUBLE_EQ(foldOf(r, "A").from.minMps, 1.4) << "walk bounds from B alone, not C's 0.7";
  // Without the exclusion the same corpus holds C out too (the test would prove nothing else).
  const EvaluationResult all = evaluate(heldOutCorpus());
  EXPECT_EQ(all.excludedCaptures, 0);
  EXPECT_EQ(all.heldOutCaptures, 3);
}

TEST(Evaluation, StepsAreComparedByAlignedIndexNotByPosition) {
  // A and B span aligned steps -2..+1; the held-out C only -1..+1. Its first step must meet
  // the graph's step -1, not the graph's first step (-2, whose mean is far off).
  Corpus c;
  c.add("A", {"walk", "run"}, {1.0, 1.6, 3.8, 3.3}, 2);
  c.add("B", {"walk", "run"}, {1.2, 1.8, 4.0, 3.5}, 2);
  c.add("C", {"walk", "run"}, {1.5, 3.6, 3.4}, 1);
  const EvaluationResult r = evaluate(c);
  const FoldResult& f = foldOf(r, "C");
  ASSERT_TRUE(f.counted()) << f.note;
  EXPECT_EQ(f.graphStepsBefore, 2);
  EXPECT_EQ(f.alignedSteps, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(f.trimmedSteps, 0);
  ASSERT_EQ(f.graphMeanMps.size(), 3u);
  EXPECT_NEAR(f.graphMeanMps[0], 1.7, 1e-12);  // the graph at -1, not at -2 (1.1)
  EXPECT_NEAR(f.graphMeanMps[1], 3.9, 1e-12);
  EXPECT_NEAR(f.graphMeanMps[2], 3.4, 1e-12);
  // Endpoint at the key: v1 + lambda' (m(0) - m(-1)), lambda' = (vn - v1) / (m(1) - m(-1)).
  const double lambda = (3.4 - 1.5) / (3.4 - 1.7);
  const PredictorScore* e = f.score(Predictor::Endpoint);
  ASSERT_EQ(e->predictedMps.size(), 3u);
  EXPECT_NEAR(e->predictedMps[0], 1.5, 1e-12);
  EXPECT_NEAR(e->predictedMps[1], 1.5 + lambda * (3.9 - 1.7), 1e-12);
  EXPECT_NEAR(e->predictedMps[2], 3.4, 1e-12);
  EXPECT_NEAR(e->interiorRmseMps, std::abs(1.5 + lambda * 2.2 - 3.6), 1e-12);
  const PredictorScore* l = f.score(Predictor::Linear);
  EXPECT_NEAR(l->predictedMps[1], (1.5 + 3.4) / 2.0, 1e-12);
}

FoldResult constructedFold(const std::string& take, const std::vector<double>& realMps,
                           const std::vector<double>& endpointMps,
                           const std::vector<double>& linearMps) {
  FoldResult f;
  f.take = take;
  f.origin = "walk";
  f.target = "run";
  f.graphAvailable = true;
  for (size_t i = 0; i < realMps.size(); ++i) f.alignedSteps.push_back(static_cast<int>(i));
  f.realMps = realMps;
  for (const auto& [p, v] :
       {std::pair{Predictor::Endpoint, endpointMps}, std::pair{Predictor::Linear, linearMps}}) {
    PredictorScore s;
    s.predictor = p;
    s.predictedMps = v;
    s.predictedUnclampedMps = v;
    double sum = 0.0;
    for (size_t i = 1; i + 1 < v.size(); ++i) sum += (v[i] - realMps[i]) * (v[i] - realMps[i]);
    if (f.interiorSteps() > 0) s.interiorRmseMps = std::sqrt(sum / f.interiorSteps());
    f.predictors.push_back(s);
  }
  return f;
}

TEST(Evaluation, OnlyInteriorStepsOfFoldsThatHaveThemCount) {
  // Huge errors on the end steps and on folds of one or two steps must not count.
  std::vector<FoldResult> folds;
  folds.push_back(constructedFold("one", {1.0}, {9.0}, {9.0}));
  folds.push_back(constructedFold("two", {1.0, 2.0}, {9.0, 9.0}, {9.0, 9.0}));
  folds.push_back(constructedFold("three", {1.0, 2.0, 3.0}, {9.0, 2.1, 9.0}, {9.0, 2.3, 9.0}));
  folds.push_back(constructedFold("five", {1, 2, 3, 4, 5}, {9.0, 2.0, 3.2, 4.0, 9.0},
                                  {9.0, 2.3, 3.0, 4.3, 9.0}));
  EXPECT_FALSE(folds[0].counted());
  EXPECT_FALSE(folds[1].counted());
  EXPECT_TRUE(folds[2].counted());
  EXPECT_EQ(folds[3].interiorSteps(), 3);
  const PooledScore e = poolInterior(folds, Predictor::Endpoint);
  EXPECT_EQ(e.steps, 4);
  EXPECT_EQ(e.folds, 2);
  EXPECT_EQ(e.captures, 2);
  EXPECT_NEAR(e.rmseMps, std::sqrt((0.01 + 0.04) / 4.0), 1e-12);
  const PooledScore l = poolInterior(folds, Predictor::Linear);
  EXPECT_NEAR(l.rmseMps, std::sqrt((0.09 + 0.09 + 0.09) / 4.0), 1e-12);
  const RatioInterval ri = bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::Linear);
  EXPECT_EQ(ri.folds, 2);
  EXPECT_EQ(ri.steps, 4);
  EXPECT_NEAR(ri.ratio, e.rmseMps / l.rmseMps, 1e-12);

  // And through the whole evaluation: a capture with two steps on the graph is not counted.
  Corpus c = heldOutCorpus();
  c.add("D", {"walk", "run"}, {1.35, 3.75}, 1);
  const EvaluationResult r = evaluate(c);
  const FoldResult& d = foldOf(r, "D");
  EXPECT_TRUE(d.graphAvailable);
  EXPECT_EQ(d.alignedSteps.size(), 2u);
  EXPECT_FALSE(d.counted());
  int steps = 0;
  for (const FoldResult& f : r.folds) steps += f.counted() ? f.interiorSteps() : 0;
  EXPECT_EQ(poolInterior(r.folds, Predictor::Endpoint).steps, steps);
}

TEST(Evaluation, TheBootstrapIsReproducibleAndHoldsThePointEstimate) {
  std::vector<FoldResult> folds;
  const double errors[][2] = {{0.10, 0.20}, {0.30, 0.25}, {0.05, 0.30}, {0.20, 0.20},
                              {0.15, 0.40}, {0.25, 0.10}, {0.12, 0.22}, {0.08, 0.18}};
  for (int k = 0; k < 8; ++k) {
    const double e = errors[k][0], l = errors[k][1];
    folds.push_back(constructedFold("c" + std::to_string(k), {1, 2, 3, 4}, {1, 2 + e, 3 - e, 4},
                                    {1, 2 + l, 3 + l, 4}));
  }
  // A second fold of capture c0 (another transition of the same take): resampled with it.
  folds.push_back(constructedFold("c0", {1, 2, 3}, {1, 2.5, 3}, {1, 2.1, 3}));
  BootstrapOptions options;
  options.resamples = 4000;
  const RatioInterval a =
      bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::Linear, options);
  const RatioInterval b =
      bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::Linear, options);
  EXPECT_EQ(a.captures, 8);
  EXPECT_EQ(a.folds, 9);
  EXPECT_EQ(a.resamples, 4000);
  EXPECT_EQ(a.seed, options.seed);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, a.ratio);
  EXPECT_GE(a.high, a.ratio);
  EXPECT_LT(a.low, a.high);
  const PooledScore e = poolInterior(folds, Predictor::Endpoint);
  const PooledScore l = poolInterior(folds, Predictor::Linear);
  EXPECT_NEAR(a.ratio, e.rmseMps / l.rmseMps, 1e-12);
  options.seed += 1;
  const RatioInterval c =
      bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::Linear, options);
  EXPECT_EQ(c.ratio, a.ratio);
  EXPECT_TRUE(c.low != a.low || c.high != a.high) << "the seed drives the resampling";

  options.resamples = 0;
  EXPECT_THROW(bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::Linear, options),
               std::invalid_argument);
  const RatioInterval none = bootstrapRmseRatio({}, Predictor::Endpoint, Predictor::Linear);
  EXPECT_EQ(none.captures, 0);
  EXPECT_TRUE(std::isnan(none.ratio));
}

TEST(Evaluation, VelocitiesAreClampedIntoTheirOwnStepsClass) {
  LookupTable table;
  table.bounds["walk"] = {0.8, 1.9, 10};
  table.bounds["run"] = {2.2, 4.5, 10};
  const ClampedVelocity runStep = clampToStepClass(table, "run", 2.6);
  EXPECT_FALSE(runStep.clamped);
  EXPECT_DOUBLE_EQ(runStep.speedMps, 2.6);  // clamping into the origin label (walk) gives 1.9
  const ClampedVelocity walkStep = clampToStepClass(table, "walk", 2.6);
  EXPECT_TRUE(walkStep.clamped);
  EXPECT_DOUBLE_EQ(walkStep.speedMps, 1.9);
  EXPECT_DOUBLE_EQ(clampToStepClass(table, "run", 5.0).speedMps, 4.5);
  EXPECT_DOUBLE_EQ(clampToStepClass(table, "walk", 0.3).speedMps, 0.8);
  const ClampedVelocity jump = clampToStepClass(table, "jump", 3.0);
  EXPECT_TRUE(jump.unchecked);
  EXPECT_FALSE(jump.clamped);
  EXPECT_DOUBLE_EQ(jump.speedMps, 3.0);

  // In a fold: a walk>run take whose first compared step is already a run step keeps its
  // 2.6 m/s (clamping into the origin label's bounds, walk's [0.5, 1.95], would make it 1.95),
  // and its last step is clamped into its own class's bounds, run's [2.0, 5.2].
  Corpus d;
  d.addBoundTakes();
  d.add("A", {"walk", "run"}, {1.8, 3.8, 3.0}, 1);
  d.add("B", {"walk", "run"}, {1.9, 3.9, 3.1}, 1);
  d.add("C", {"walk", "run"}, {2.6, 5.6, 5.4}, 1,
        {ActionClass::Run, ActionClass::Run, ActionClass::Run});
  const EvaluationResult r = evaluate(d);
  const FoldResult& g = foldOf(r, "C");
  ASSERT_TRUE(g.counted()) << g.note;
  EXPECT_EQ(g.alignedSteps, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(g.from.action, "run");
  EXPECT_FALSE(g.from.clamped);
  EXPECT_DOUBLE_EQ(g.from.speedMps, 2.6);
  EXPECT_EQ(g.to.action, "run");
  EXPECT_TRUE(g.to.clamped);
  EXPECT_DOUBLE_EQ(g.to.speedMps, 5.2);  // steady_run's fastest step
}

TEST(Evaluation, TimeRampUsesStepMidpoints) {
  // Midpoints 0.3, 0.8, 1.2, 1.7 s: the ramp over 1.4 s.
  const std::vector<double> v = timeLinearProfile({0.6, 0.4, 0.4, 0.6}, 1.0, 2.4);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_NEAR(v[1], 1.0 + 1.4 * 0.5 / 1.4, 1e-12);
  EXPECT_NEAR(v[2], 1.0 + 1.4 * 0.9 / 1.4, 1e-12);
  EXPECT_DOUBLE_EQ(v[3], 2.4);
  const std::vector<double> equal = timeLinearProfile({0.5, 0.5, 0.5}, 1.0, 2.0);
  EXPECT_NEAR(equal[1], 1.5, 1e-12);
  EXPECT_EQ(timeLinearProfile({0.5}, 1.0, 2.0), std::vector<double>{1.0});
  EXPECT_THROW(timeLinearProfile({}, 1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(timeLinearProfile({0.5, -0.1}, 1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(timeLinearProfile({0.5, 0.5}, NAN, 2.0), std::invalid_argument);
}

TEST(Evaluation, BadInputIsAClearErrorNotACrash) {
  Corpus c = heldOutCorpus();
  c.analysed[0].sourceIndex = 7;
  EXPECT_THROW(evaluate(c), std::invalid_argument);
  const EvaluationResult empty = evaluateLeaveOneOut({}, {}, nullptr, profileOnly());
  EXPECT_TRUE(empty.folds.empty());
  // A capture that is the only one of its transition: reported, not evaluated.
  Corpus single;
  single.add("A", {"walk", "run"}, {1.3, 3.8, 3.3}, 1);
  const EvaluationResult r = evaluate(single);
  ASSERT_EQ(r.folds.size(), 1u);
  EXPECT_FALSE(r.folds[0].graphAvailable);
  EXPECT_FALSE(r.folds[0].counted());
  EXPECT_NE(r.folds[0].note.find("only one"), std::string::npos);
}

// ---- The design: participants, baselines, test sets ----------------------------------------

TEST(EvaluationDesign, AParticipantFoldLeavesEveryCaptureOfTheParticipantOut) {
  Corpus c = sCurves();
  c.setParticipant("s0", "P");
  c.setParticipant("s1", "P");
  c.setParticipant("s2", "Q");
  const EvaluationResult r = evaluate(c);  // participant folds are the default
  EXPECT_EQ(r.foldUnit, FoldUnit::Participant);
  EXPECT_EQ(r.heldOutCaptures, 6);
  EXPECT_EQ(r.heldOutGroups, 5);  // P, Q, s3, s4, s5
  for (const char* id : {"s0", "s1"}) {
    const FoldResult& f = foldOf(r, id);
    ASSERT_TRUE(f.counted()) << f.note;
    EXPECT_EQ(f.heldOut, "P");
    EXPECT_EQ(f.unit, "P");
    // Neither capture of P trains the other's fold.
    EXPECT_EQ(f.graphCaptures, (std::vector<std::string>{"s2", "s3", "s4", "s5"})) << id;
    EXPECT_EQ(f.graphClips, 8);
    ASSERT_TRUE(f.nearestTrainingTake.has_value());
    EXPECT_NE(f.nearestTrainingTake->id, "s0");
    EXPECT_NE(f.nearestTrainingTake->id, "s1");
  }
  // The bootstrap draws participants: P's two captures come as one.
  const RatioInterval ri = bootstrapRmseRatio(r.folds, Predictor::Endpoint, Predictor::Linear);
  EXPECT_EQ(ri.captures, 6);
  EXPECT_EQ(ri.units, 5);
  EXPECT_EQ(poolInterior(r.folds, Predictor::Endpoint).units, 5);
  FoldSelection onlyP;
  onlyP.participant = "P";
  EXPECT_EQ(poolInterior(r.folds, Predictor::Endpoint, onlyP).folds, 2);

  // Leave one capture out: s1 is back in s0's graph, and captures are the units.
  EvaluationOptions byCapture = profileOnly();
  byCapture.foldUnit = FoldUnit::Capture;
  const EvaluationResult rc = evaluate(c, byCapture);
  EXPECT_EQ(rc.heldOutGroups, 6);
  const FoldResult& f0 = foldOf(rc, "s0");
  EXPECT_EQ(f0.graphCaptures, (std::vector<std::string>{"s1", "s2", "s3", "s4", "s5"}));
  EXPECT_EQ(f0.unit, "s0");
  EXPECT_EQ(bootstrapRmseRatio(rc.folds, Predictor::Endpoint, Predictor::Linear).units, 6);
}

TEST(EvaluationDesign, RampThenHoldAndTimingHaveKnownValues) {
  // Hold 1, ramp over positions 1..3, hold 3.
  const std::vector<double> x = {0, 1, 2, 3, 4};
  const std::vector<double> v = rampHoldProfile(x, 1.0, 2.0, 1.0, 3.0);
  const std::vector<double> expected = {1.0, 1.0, 2.0, 3.0, 3.0};
  ASSERT_EQ(v.size(), expected.size());
  for (size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], expected[i], 1e-12) << i;
  // A ramp beyond the positions changes nothing there: the straight ramp over them.
  const std::vector<double> outside = rampHoldProfile(x, 10.0, 2.0, 1.0, 3.0);
  for (size_t i = 0; i < outside.size(); ++i) EXPECT_NEAR(outside[i], 1.0 + 0.5 * i, 1e-12);
  // Rescaled through both ends when the ramp starts before the first position.
  const std::vector<double> early = rampHoldProfile({0, 1, 2}, -1.0, 2.0, 0.0, 1.0);
  EXPECT_NEAR(early[0], 0.0, 1e-12);
  EXPECT_NEAR(early[1], 1.0, 1e-12);
  EXPECT_NEAR(early[2], 1.0, 1e-12);
  EXPECT_THROW(rampHoldProfile({}, 0, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(rampHoldProfile(x, NAN, 1, 0, 1), std::invalid_argument);

  const std::optional<TransitionTiming> t = transitionTiming(x, {1, 1, 2, 3, 3});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(t->onsetAligned, 1.2, 1e-12);  // 10 % of the change, 1.2 m/s
  EXPECT_NEAR(t->endAligned, 2.8, 1e-12);    // 90 %, 2.8 m/s
  EXPECT_NEAR(transitionTiming(x, {3, 3, 2, 1, 1})->onsetAligned, 1.2, 1e-12);  // falling
  EXPECT_FALSE(transitionTiming(x, {1, 1.01, 1, 1.02, 1.03}).has_value());      // nothing to time
}

TEST(EvaluationDesign, TheBaselinesComeFromTheTrainingTakesWithAKnownScore) {
  // Training takes A and B change speed at different moments; C is held out. The ramp-then-hold
  // starts where A and B start on average, whatever C does, and the nearest take is A, whose
  // end velocities are C's.
  Corpus c;
  c.addBoundTakes();
  c.add("A", {"walk", "run"}, {1.0, 1.0, 1.0, 1.5, 3.0, 3.0}, 3);
  c.add("B", {"walk", "run"}, {1.0, 1.0, 1.0, 1.0, 3.0, 3.4}, 3);
  c.add("C", {"walk", "run"}, {1.0, 1.0, 1.0, 2.0, 3.0, 3.0}, 3);
  const EvaluationResult r = evaluate(c);
  const FoldResult& f = foldOf(r, "C");
  ASSERT_TRUE(f.counted()) << f.note;
  EXPECT_EQ(f.graphCaptures, (std::vector<std::string>{"A", "B"}));
  ASSERT_EQ(f.alignedSteps, (std::vector<int>{-4, -3, -2, -1, 0, 1})) << "key: the first 3 m/s";
  EXPECT_EQ(f.trainingTimedCaptures, 2);
  // A over -4..1 (1, 1, 1, 1.5, 3, 3): 10 % (1.2 m/s) at -2 + 0.4, 90 % (2.8) at -1 + 13/15.
  // B keys on its 3.4 m/s, over -5..0 (1, 1, 1, 1, 3, 3.4): 10 % (1.24) at -2 + 0.12, 90 %
  // (3.16) at -1 + 0.4.
  const double onset10 = 0.5 * ((-2 + 0.4) + (-2 + 0.12));
  const double end90 = 0.5 * ((-1 + 13.0 / 15.0) + (-1 + 0.4));
  const double span = (end90 - onset10) / 0.8;
  EXPECT_NEAR(f.trainingOnsetAligned, onset10 - 0.1 * span, 1e-9);
  EXPECT_NEAR(f.trainingDurationSteps, span, 1e-9);
  const PredictorScore* hold = f.score(Predictor::RampHold);
  ASSERT_NE(hold, nullptr);
  const std::vector<double> expected =
      rampHoldProfile({-4, -3, -2, -1, 0, 1}, onset10 - 0.1 * span, span, 1.0, 3.0);
  ASSERT_EQ(hold->predictedMps.size(), expected.size());
  double sum = 0.0;
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(hold->predictedMps[i], expected[i], 1e-12) << i;
    if (i >= 1 && i <= 4) sum += (expected[i] - f.realMps[i]) * (expected[i] - f.realMps[i]);
  }
  EXPECT_NEAR(hold->interiorRmseMps, std::sqrt(sum / 4.0), 1e-12);
  // Nearest take: A (ends 1 -> 3 like C's; B ends at 3.4), rescaled through C's ends.
  ASSERT_TRUE(f.nearestTrainingTake.has_value());
  EXPECT_EQ(f.nearestTrainingTake->id, "A");
  EXPECT_EQ(f.nearestTrainingMps, (std::vector<double>{1.0, 1.0, 1.0, 1.5, 3.0, 3.0}));
  // Interior errors against C (1, 1, 2, 3 on -3..0): 0, 0, 0.5, 0.
  EXPECT_NEAR(f.score(Predictor::NearestTake)->interiorRmseMps, std::sqrt(0.25 / 4.0), 1e-12);
  // The strongest baseline is the lower of the two here (the ramps miss the held 1 m/s steps).
  const double nearest = f.score(Predictor::NearestTake)->interiorRmseMps;
  EXPECT_LT(f.score(Predictor::Linear)->interiorRmseMps, 1.0);
  EXPECT_EQ(strongestBaseline({f}),
            hold->interiorRmseMps < nearest ? Predictor::RampHold : Predictor::NearestTake);
}

TEST(EvaluationDesign, ATestSetIsScoredAgainstOneAnalysisOfTheOthers) {
  Corpus c = sCurves();
  c.setParticipant("s4", "T");
  c.setParticipant("s5", "T");
  const EvaluationResult r =
      evaluateTestSet(c.analysed, c.sources, {"s4", "s5"}, nullptr, profileOnly());
  EXPECT_TRUE(r.testSet);
  EXPECT_EQ(r.heldOutGroups, 1);
  ASSERT_EQ(r.folds.size(), 2u);
  for (const FoldResult& f : r.folds) {
    EXPECT_TRUE(f.take == "s4" || f.take == "s5") << f.take;
    EXPECT_EQ(f.heldOut, "test set");
    EXPECT_EQ(f.graphCaptures, (std::vector<std::string>{"s0", "s1", "s2", "s3"}));
  }
  EXPECT_EQ(bootstrapRmseRatio(r.folds, Predictor::Endpoint, Predictor::Linear).units, 1);
}

TEST(EvaluationDesign, RestFiltersSplitTheTransitions) {
  FoldResult gait, rest;
  gait.origin = "walk";
  gait.target = "run";
  rest.origin = "run";
  rest.target = "stop";
  FoldSelection between, rested;
  between.rest = RestFilter::BetweenGaits;
  rested.rest = RestFilter::RestOnly;
  EXPECT_TRUE(between.accepts(gait));
  EXPECT_FALSE(between.accepts(rest));
  EXPECT_TRUE(rested.accepts(rest));
  EXPECT_FALSE(rested.accepts(gait));
}

TEST(EvaluationDesign, AKeyAtTheTakesEdgeWithTheSpeedStillChangingIsATakeToCheck) {
  // E's fastest step is its last, 0.9 m/s above the one before: the capture volume, not the
  // runner, ended it. L's last step is its fastest too, but levelled off (0.05 m/s).
  std::vector<Step> steps(4);
  const double still[] = {1.0, 2.0, 2.9, 3.8};
  const double level[] = {1.0, 2.0, 3.0, 3.05};
  for (size_t i = 0; i < steps.size(); ++i) steps[i].speedMps = still[i];
  EdgeKey e = edgeKeyOf(steps, 3);
  EXPECT_TRUE(e.atEdge);
  EXPECT_FALSE(e.levelled);
  EXPECT_NEAR(e.changeMps, 0.9, 1e-12);
  EXPECT_FALSE(edgeKeyOf(steps, 2).atEdge);
  for (size_t i = 0; i < steps.size(); ++i) steps[i].speedMps = level[i];
  EXPECT_TRUE(edgeKeyOf(steps, 3).atEdge);
  EXPECT_TRUE(edgeKeyOf(steps, 3).levelled);
  steps[3].toRest = true;  // a step into rest is the performer's own end
  EXPECT_FALSE(edgeKeyOf(steps, 3).atEdge);

  Corpus c;
  c.addBoundTakes();
  c.add("A", {"walk", "run"}, {1.0, 1.2, 2.5, 3.5, 3.4}, 2);
  c.add("B", {"walk", "run"}, {1.1, 1.3, 2.6, 3.6, 3.5}, 2);
  c.add("E", {"walk", "run"}, {1.0, 1.2, 1.4, 2.6, 3.5}, 3);
  c.add("L", {"walk", "run"}, {1.0, 1.3, 2.5, 3.45, 3.5}, 2);
  EvaluationOptions checked = profileOnly();
  checked.analysis.checkEdgeKeys = true;
  const AnalysisResult all = analysisWithout(c.analysed, c.sources, "", checked.analysis);
  const TransitionGraph* g = all.table.findGraph("walk", "run");
  ASSERT_NE(g, nullptr);
  std::set<std::string> inGraph;
  for (const TakeAlignment& a : g->takes) inGraph.insert(a.take.id);
  EXPECT_EQ(inGraph, (std::set<std::string>{"A", "B", "L"}));
  for (const TakeAnalysis& t : all.takes) {
    if (t.take.id == "E") {
      EXPECT_TRUE(t.transitions[0].leftOut);
      EXPECT_TRUE(t.transitions[0].edgeKey.suspect());
    }
    if (t.take.id == "L") {
      EXPECT_FALSE(t.transitions[0].leftOut);
      EXPECT_TRUE(t.transitions[0].edgeKey.atEdge);
    }
  }
  // E's fold is scored but not counted, and says why.
  const EvaluationResult r = evaluate(c, checked);
  const FoldResult& fe = foldOf(r, "E");
  EXPECT_TRUE(fe.keyLeftOut);
  EXPECT_FALSE(fe.counted());
  EXPECT_NE(fe.note.find("take to check"), std::string::npos) << fe.note;
  EXPECT_TRUE(foldOf(r, "L").counted());
  // Kept (the rule off): E is in the graph and counted.
  const AnalysisResult kept = analysisWithout(c.analysed, c.sources, "", profileOnly().analysis);
  EXPECT_EQ(kept.table.findGraph("walk", "run")->takes.size(), 8u);
  EXPECT_TRUE(foldOf(evaluate(c), "E").counted());
}

}  // namespace
}  // namespace stepgraph
