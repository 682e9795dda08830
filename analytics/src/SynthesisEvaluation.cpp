#include "stepgraph/analytics/SynthesisEvaluation.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/GraphBounds.h"
#include "stepgraph/analytics/SynthesisStepCount.h"
#include "stepgraph/analytics/TableI.h"

namespace stepgraph {

namespace {

// Below this an RMSE is rounding, not error: two predictors that both reach it are equal.
constexpr double kZeroRmseMps = 1e-9;

double rmseOf(double sumSquared, int n) {
  return n > 0 ? std::sqrt(sumSquared / n) : NAN;
}

// Squared error summed over the fold's interior steps (FoldResult::interiorSteps).
double interiorSumSquared(const FoldResult& fold, const std::vector<double>& predicted) {
  const std::vector<double>& real = fold.realMps;
  const int first = fold.firstInterior();
  const int count = fold.interiorSteps();
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<size_t>(first + k);
    if (i >= real.size() || i >= predicted.size()) break;
    sum += (predicted[i] - real[i]) * (predicted[i] - real[i]);
  }
  return sum;
}

double allRmse(const std::vector<double>& predicted, const std::vector<double>& real) {
  if (predicted.size() != real.size() || real.empty()) return NAN;
  double sum = 0.0;
  for (size_t i = 0; i < real.size(); ++i)
    sum += (predicted[i] - real[i]) * (predicted[i] - real[i]);
  return rmseOf(sum, static_cast<int>(real.size()));
}

std::vector<double> predict(Predictor predictor, const FoldResult& fold, double v1Mps,
                            double vnMps) {
  if (predictor == Predictor::LinearTime) {
    // A rest anchor is a point in time too: the instant the step out of rest begins (or the
    // one into it ends), a virtual step of no duration.
    std::vector<double> durations = fold.graphMeanDurationS;
    if (fold.anchors.restBefore) durations.insert(durations.begin(), 0.0);
    if (fold.anchors.restAfter) durations.push_back(0.0);
    std::vector<double> out = timeLinearProfile(durations, v1Mps, vnMps);
    if (fold.anchors.restBefore) out.erase(out.begin());
    if (fold.anchors.restAfter) out.pop_back();
    return out;
  }
  return computeVelocityProfile(fold.graphMeanMps, v1Mps, vnMps, *predictorProfile(predictor),
                                fold.anchors)
      .speedsMps;
}

// The captures a graph's statistics come from: its own alignments, or for a derived graph
// those of the measured graph it inverts.
const TransitionGraph* measuredSource(const LookupTable& table, const TransitionGraph& graph) {
  if (!graph.derived) return &graph;
  const size_t at = graph.derivedFrom.find('>');
  if (at == std::string::npos) return nullptr;
  return table.findGraph(graph.derivedFrom.substr(0, at), graph.derivedFrom.substr(at + 1));
}

const GraphPoint* pointAt(const TransitionGraph& graph, int alignedStep) {
  for (const GraphPoint& p : graph.points) {
    if (p.alignedStep == alignedStep) return &p;
  }
  return nullptr;
}

// The held-out take's window aligned on its own key step and trimmed to the fold graph's
// window: the compared steps, with the fold graph's statistics on them.
void alignHeldOut(const TakeAnalysis& take, const TransitionWindow& window,
                  const TransitionGraph& graph, FoldResult& fold) {
  TransitionTake input;
  input.take = take.take;
  input.participant = take.participant;
  input.windowSteps.assign(take.steps.steps.begin() + window.firstStep,
                           take.steps.steps.begin() + window.lastStep + 1);
  const TakeAlignment aligned = alignTake(input, graph.extreme);
  fold.windowSteps = static_cast<int>(aligned.steps.size());
  fold.keyStepIndex = aligned.keyStepIndex;
  for (size_t i = 0; i < aligned.steps.size(); ++i) {
    const AlignedStep& s = aligned.steps[i];
    if (s.alignedIndex < -graph.stepsBefore || s.alignedIndex > graph.stepsAfter) {
      ++fold.trimmedSteps;
      continue;
    }
    const GraphPoint* point = pointAt(graph, s.alignedIndex);
    if (point == nullptr) {
      ++fold.uncoveredSteps;
      continue;
    }
    fold.alignedSteps.push_back(s.alignedIndex);
    fold.realMps.push_back(s.speedMps);
    fold.stepClasses.emplace_back(actionClassName(input.windowSteps[i].actionClass));
    if (fold.alignedSteps.size() == 1) fold.firstFromRest = input.windowSteps[i].fromRest;
    fold.lastToRest = input.windowSteps[i].toRest;
    fold.graphMeanMps.push_back(point->meanMps);
    fold.graphMeanDurationS.push_back(point->meanDurationS);
    fold.graphCaptureCounts.push_back(point->count);
  }
}

void scorePredictors(FoldResult& fold) {
  for (Predictor p : kPredictors) {
    PredictorScore score;
    score.predictor = p;
    score.predictedMps = predict(p, fold, fold.from.speedMps, fold.to.speedMps);
    score.predictedUnclampedMps = predict(p, fold, fold.vFromMps, fold.vToMps);
    const int interior = fold.interiorSteps();
    if (interior > 0) {
      score.interiorRmseMps = rmseOf(interiorSumSquared(fold, score.predictedMps), interior);
      score.interiorUnclampedRmseMps =
          rmseOf(interiorSumSquared(fold, score.predictedUnclampedMps), interior);
    }
    score.rmseMps = allRmse(score.predictedMps, fold.realMps);
    fold.predictors.push_back(std::move(score));
  }
}

void synthesiseMotion(const LookupTable& table, FoldResult& fold, ClipProvider& clips,
                      const EvaluationOptions& options) {
  for (ProfileKind kind : {ProfileKind::Endpoint, ProfileKind::Literal, ProfileKind::Linear}) {
    MotionScore score;
    score.kind = kind;
    SynthesisRequest request;
    request.origin = fold.origin;
    request.target = fold.target;
    request.vFromMps = fold.from.speedMps;
    request.vToMps = fold.to.speedMps;
    request.profile = kind;
    // synthesize() checks the request against the labels' bounds; clamping there (counted in
    // labelClamped) keeps a fold whose endpoint step is of another class synthesisable.
    request.clamp = true;
    try {
      const auto start = std::chrono::steady_clock::now();
      const SynthesisResult result = synthesize(table, request, clips, options.synthesis);
      score.milliseconds =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      score.synthesised = true;
      score.syntheticSteps = static_cast<int>(result.steps.size());
      score.labelClamped = std::abs(result.request.vFromMps - request.vFromMps) > 1e-12 ||
                           std::abs(result.request.vToMps - request.vToMps) > 1e-12;
      std::map<int, double> achieved;
      for (const SynthesizedStep& s : result.steps) achieved[s.plan.alignedStep] = s.achievedMps;
      double sum = 0.0;
      int n = 0;
      for (size_t i = 0; i < fold.alignedSteps.size(); ++i) {
        const auto it = achieved.find(fold.alignedSteps[i]);
        if (it == achieved.end()) continue;
        sum += (it->second - fold.realMps[i]) * (it->second - fold.realMps[i]);
        ++n;
      }
      score.achievedRmseMps = rmseOf(sum, n);
      score.velocityErrorRmseMps = result.metrics.velocityRmseMps;
      score.skatingMeanCm = result.metrics.meanSlideCm;
      score.skatingMaxCm = result.metrics.maxSlideCm;
      score.skatingBeforeIkMeanCm = result.meanSlideBeforeIkCm;
      score.seamJumpRadPs = result.metrics.seamAngularJumpRadPs;
      score.interiorJumpRadPs = result.metrics.interiorAngularJumpRadPs;
      score.penetrationMaxCm = result.metrics.penetrationMaxCm;
      score.warnings = result.warnings;
    } catch (const std::exception& e) {
      score.error = e.what();
    }
    fold.motion.push_back(std::move(score));
  }
}

FoldResult evaluateFold(const TakeAnalysis& take, size_t windowIndex, const AnalysisResult& loo,
                        ClipProvider* clips, const EvaluationOptions& options) {
  const TransitionWindow& window = take.transitions[windowIndex];
  FoldResult fold;
  fold.take = take.take.id;
  fold.participant = take.participant;
  fold.origin = window.origin;
  fold.target = window.target;
  fold.window = static_cast<int>(windowIndex);
  fold.windowSteps = window.lastStep - window.firstStep + 1;
  const TransitionGraph* graph = loo.table.findGraph(fold.origin, fold.target);
  if (graph == nullptr || graph->points.empty()) {
    fold.note = "no " + fold.origin + ">" + fold.target +
                " graph without this capture (it was the only one)";
    return fold;
  }
  fold.graphAvailable = true;
  fold.derivedGraph = graph->derived;
  fold.graphStepsBefore = graph->stepsBefore;
  fold.graphStepsAfter = graph->stepsAfter;
  if (const TransitionGraph* measured = measuredSource(loo.table, *graph)) {
    std::set<std::string> captures;
    for (const TakeAlignment& a : measured->takes) captures.insert(a.take.id);
    fold.graphCaptures.assign(captures.begin(), captures.end());
    fold.graphClips = static_cast<int>(measured->takes.size());
  }
  alignHeldOut(take, window, *graph, fold);
  if (fold.alignedSteps.empty()) {
    fold.note = "no step of the take lies in the fold graph's window";
    return fold;
  }
  // From (to) rest, the requested velocity is the rest's: the held-out capture stands still
  // before its step from rest (after its step to rest), so 0 m/s, in the rest action's bounds.
  fold.anchors.restBefore = options.restAnchors && isRestAction(fold.origin) && fold.firstFromRest;
  fold.anchors.restAfter = options.restAnchors && isRestAction(fold.target) && fold.lastToRest;
  fold.vFromMps = fold.anchors.restBefore ? 0.0 : fold.realMps.front();
  fold.vToMps = fold.anchors.restAfter ? 0.0 : fold.realMps.back();
  fold.from = fold.anchors.restBefore
                  ? clampToStepClass(loo.table, fold.origin, 0.0)
                  : clampToStepClass(loo.table, fold.stepClasses.front(), fold.vFromMps);
  fold.to = fold.anchors.restAfter
                ? clampToStepClass(loo.table, fold.target, 0.0)
                : clampToStepClass(loo.table, fold.stepClasses.back(), fold.vToMps);
  try {
    scorePredictors(fold);
  } catch (const std::exception& e) {
    fold.predictors.clear();
    fold.graphAvailable = false;  // nothing to compare: out of every summary
    fold.note = std::string("no profile: ") + e.what();
    return fold;
  }
  const StepWindow nearest = chooseStepWindow(loo.table, *graph, fold.to.speedMps);
  fold.nearestFirstAligned = nearest.firstAligned;
  fold.nearestLastAligned = nearest.lastAligned;
  fold.nearestTake = nearest.nearestTake;
  if (options.synthesiseMotion && clips != nullptr) {
    synthesiseMotion(loo.table, fold, *clips, options);
  }
  return fold;
}

// Squared interior errors of one fold for a predictor, as the selection scores it.
double foldSumSquared(const FoldResult& fold, Predictor predictor, bool unclamped) {
  const PredictorScore* s = fold.score(predictor);
  if (s == nullptr) return NAN;
  return interiorSumSquared(fold, unclamped ? s->predictedUnclampedMps : s->predictedMps);
}

double ratioOf(double numeratorSum, double denominatorSum, int steps) {
  if (steps <= 0) return NAN;
  const double a = rmseOf(numeratorSum, steps), b = rmseOf(denominatorSum, steps);
  if (a < kZeroRmseMps && b < kZeroRmseMps) return 1.0;
  if (b < kZeroRmseMps) return INFINITY;
  return a / b;
}

}  // namespace

const char* predictorName(Predictor predictor) {
  switch (predictor) {
    case Predictor::Endpoint:
      return "endpoint";
    case Predictor::Literal:
      return "literal";
    case Predictor::Linear:
      return "linear";
    case Predictor::LinearTime:
      return "linear_time";
  }
  return "endpoint";
}

std::optional<ProfileKind> predictorProfile(Predictor predictor) {
  switch (predictor) {
    case Predictor::Endpoint:
      return ProfileKind::Endpoint;
    case Predictor::Literal:
      return ProfileKind::Literal;
    case Predictor::Linear:
      return ProfileKind::Linear;
    case Predictor::LinearTime:
      return std::nullopt;
  }
  return std::nullopt;
}

std::vector<double> timeLinearProfile(const std::vector<double>& durationsS, double v1Mps,
                                      double vnMps) {
  if (durationsS.empty()) throw std::invalid_argument("time ramp: no steps");
  if (!std::isfinite(v1Mps) || !std::isfinite(vnMps)) {
    throw std::invalid_argument("time ramp: velocities must be finite");
  }
  std::vector<double> midpointsS;
  double elapsedS = 0.0;
  for (double d : durationsS) {
    if (!std::isfinite(d) || d < 0.0) {
      throw std::invalid_argument("time ramp: step durations must be finite and >= 0 s");
    }
    midpointsS.push_back(elapsedS + 0.5 * d);
    elapsedS += d;
  }
  const double spanS = midpointsS.back() - midpointsS.front();
  std::vector<double> out(durationsS.size());
  for (size_t s = 0; s < out.size(); ++s) {
    // Zero-length steps leave no time to ramp over: fall back to the step ramp.
    const double t = spanS > 1e-12    ? (midpointsS[s] - midpointsS.front()) / spanS
                     : out.size() > 1 ? static_cast<double>(s) / static_cast<double>(out.size() - 1)
                                      : 0.0;
    out[s] = v1Mps + t * (vnMps - v1Mps);
  }
  if (out.size() > 1) out.back() = vnMps;  // exact by contract, whatever the rounding
  return out;
}

ClampedVelocity clampToStepClass(const LookupTable& table, const std::string& stepClass,
                                 double speedMps) {
  ClampedVelocity out;
  out.speedMps = speedMps;
  out.action = stepClass;
  const auto it = table.bounds.find(stepClass);
  if (it == table.bounds.end()) {
    out.unchecked = true;
    return out;
  }
  out.minMps = it->second.minMps;
  out.maxMps = it->second.maxMps;
  out.speedMps = std::clamp(speedMps, out.minMps, out.maxMps);
  out.clamped = out.speedMps != speedMps;
  return out;
}

const PredictorScore* FoldResult::score(Predictor p) const {
  for (const PredictorScore& s : predictors) {
    if (s.predictor == p) return &s;
  }
  return nullptr;
}

bool FoldSelection::accepts(const FoldResult& fold) const {
  if (!origin.empty() && fold.origin != origin) return false;
  if (!target.empty() && fold.target != target) return false;
  return !(measuredOnly && fold.derivedGraph);
}

AnalysisResult analysisWithout(const std::vector<TakeAnalysis>& analysed,
                               const std::vector<TakeSource>& sources, const std::string& capture,
                               const AnalysisOptions& options) {
  std::vector<TakeAnalysis> rest;
  std::vector<TakeSource> restSources;
  std::map<int, int> reindex;  // sourceIndex in `sources` -> in restSources
  for (const TakeAnalysis& t : analysed) {
    if (t.sourceIndex < 0 || static_cast<size_t>(t.sourceIndex) >= sources.size()) {
      throw std::invalid_argument("evaluation: take " + t.take.name() + " has source index " +
                                  std::to_string(t.sourceIndex) + ", but there are " +
                                  std::to_string(sources.size()) + " sources");
    }
    if (t.take.id == capture) continue;
    const auto [it, added] = reindex.emplace(t.sourceIndex, static_cast<int>(restSources.size()));
    if (added) restSources.push_back(sources[static_cast<size_t>(t.sourceIndex)]);
    rest.push_back(t);
    rest.back().sourceIndex = it->second;
  }
  return assembleAnalysis(std::move(rest), restSources, options);
}

EvaluationResult evaluateLeaveOneOut(const std::vector<TakeAnalysis>& analysed,
                                     const std::vector<TakeSource>& sources, ClipProvider* clips,
                                     const EvaluationOptions& options) {
  EvaluationResult result;
  result.analysedTakes = static_cast<int>(analysed.size());
  {
    // The whole data once more, for the descriptive shapes (and to validate the indices).
    const AnalysisResult full = analysisWithout(analysed, sources, std::string(), options.analysis);
    result.shapes = transitionShapes(full.table);
  }
  // The held-out captures, in input order: every analysed original with a measured window.
  std::vector<const TakeAnalysis*> heldOut;
  for (const TakeAnalysis& t : analysed) {
    if (t.failed || t.take.mirrored) continue;
    // An excluded capture is not evidence (docs/annotations.md): assembleAnalysis leaves it out
    // of every graph, so holding it out would score a take the analyst rejected.
    if (t.excluded) {
      ++result.excludedCaptures;
      continue;
    }
    const bool measures = std::any_of(t.transitions.begin(), t.transitions.end(),
                                      [](const TransitionWindow& w) { return !w.empty(); });
    if (measures) heldOut.push_back(&t);
  }
  result.heldOutCaptures = static_cast<int>(heldOut.size());
  int done = 0;
  for (const TakeAnalysis* take : heldOut) {
    std::optional<AnalysisResult> loo;
    std::string error;
    try {
      loo = analysisWithout(analysed, sources, take->take.id, options.analysis);
    } catch (const std::exception& e) {
      error = e.what();
    }
    for (size_t w = 0; w < take->transitions.size(); ++w) {
      if (take->transitions[w].empty()) continue;
      if (!loo) {
        FoldResult fold;
        fold.take = take->take.id;
        fold.participant = take->participant;
        fold.origin = take->transitions[w].origin;
        fold.target = take->transitions[w].target;
        fold.window = static_cast<int>(w);
        fold.note = "the analysis without this capture failed: " + error;
        result.folds.push_back(std::move(fold));
        continue;
      }
      result.folds.push_back(evaluateFold(*take, w, *loo, clips, options));
    }
    ++done;
    if (options.progress) options.progress(done, static_cast<int>(heldOut.size()));
  }
  return result;
}

PooledScore poolInterior(const std::vector<FoldResult>& folds, Predictor predictor,
                         const FoldSelection& selection) {
  PooledScore pooled;
  std::set<std::string> captures;
  for (const FoldResult& fold : folds) {
    if (!fold.counted() || !selection.accepts(fold)) continue;
    const double sum = foldSumSquared(fold, predictor, selection.unclamped);
    if (!std::isfinite(sum)) continue;
    pooled.sumSquaredMps2 += sum;
    pooled.steps += fold.interiorSteps();
    ++pooled.folds;
    captures.insert(fold.take);
  }
  pooled.captures = static_cast<int>(captures.size());
  pooled.rmseMps = rmseOf(pooled.sumSquaredMps2, pooled.steps);
  return pooled;
}

FoldComparison compareFolds(const std::vector<FoldResult>& folds, Predictor a, Predictor b,
                            const FoldSelection& selection, double toleranceMps) {
  FoldComparison out;
  for (const FoldResult& fold : folds) {
    if (!fold.counted() || !selection.accepts(fold)) continue;
    const PredictorScore* sa = fold.score(a);
    const PredictorScore* sb = fold.score(b);
    if (sa == nullptr || sb == nullptr) continue;
    const double ra = selection.unclamped ? sa->interiorUnclampedRmseMps : sa->interiorRmseMps;
    const double rb = selection.unclamped ? sb->interiorUnclampedRmseMps : sb->interiorRmseMps;
    if (std::abs(ra - rb) <= toleranceMps) {
      ++out.tied;
    } else if (ra < rb) {
      ++out.better;
    } else {
      ++out.worse;
    }
  }
  return out;
}

RatioInterval bootstrapRmseRatio(const std::vector<FoldResult>& folds, Predictor numerator,
                                 Predictor denominator, const BootstrapOptions& options,
                                 const FoldSelection& selection) {
  if (options.resamples < 1) throw std::invalid_argument("bootstrap: resamples must be >= 1");
  if (!(options.level > 0.0 && options.level < 1.0)) {
    throw std::invalid_argument("bootstrap: the interval level must lie in (0, 1)");
  }
  RatioInterval out;
  out.numerator = numerator;
  out.denominator = denominator;
  out.seed = options.seed;
  out.level = options.level;
  // The resampling unit: a capture, with all of its counted folds.
  struct Unit {
    double numeratorSum = 0.0, denominatorSum = 0.0;
    int steps = 0;
  };
  std::map<std::string, Unit> byCapture;
  for (const FoldResult& fold : folds) {
    if (!fold.counted() || !selection.accepts(fold)) continue;
    const double a = foldSumSquared(fold, numerator, selection.unclamped);
    const double b = foldSumSquared(fold, denominator, selection.unclamped);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    Unit& u = byCapture[fold.take];
    u.numeratorSum += a;
    u.denominatorSum += b;
    u.steps += fold.interiorSteps();
    ++out.folds;
  }
  std::vector<Unit> units;
  for (const auto& kv : byCapture) units.push_back(kv.second);
  out.captures = static_cast<int>(units.size());
  if (units.empty()) return out;
  Unit total;
  for (const Unit& u : units) {
    total.numeratorSum += u.numeratorSum;
    total.denominatorSum += u.denominatorSum;
    total.steps += u.steps;
  }
  out.steps = total.steps;
  out.ratio = ratioOf(total.numeratorSum, total.denominatorSum, total.steps);
  // mt19937_64 is specified bit for bit by the standard, and the modulo draw below (unlike
  // std::uniform_int_distribution) is too, so the interval is the same on every platform. Its
  // bias is below 1e-17 for a few hundred captures.
  std::mt19937_64 rng(options.seed);
  std::vector<double> ratios;
  ratios.reserve(static_cast<size_t>(options.resamples));
  for (int r = 0; r < options.resamples; ++r) {
    Unit drawn;
    for (size_t i = 0; i < units.size(); ++i) {
      const Unit& u = units[static_cast<size_t>(rng() % units.size())];
      drawn.numeratorSum += u.numeratorSum;
      drawn.denominatorSum += u.denominatorSum;
      drawn.steps += u.steps;
    }
    ratios.push_back(ratioOf(drawn.numeratorSum, drawn.denominatorSum, drawn.steps));
  }
  out.resamples = options.resamples;
  out.low = percentile(ratios, 50.0 * (1.0 - options.level));
  out.high = percentile(ratios, 50.0 * (1.0 + options.level));
  return out;
}

std::vector<TransitionShape> transitionShapes(const LookupTable& table) {
  std::vector<TransitionShape> out;
  for (const auto& [pair, graph] : table.graphs) {
    if (graph.derived || graph.points.empty()) continue;
    TransitionShape shape;
    shape.origin = pair.first;
    shape.target = pair.second;
    std::set<std::string> captures;
    for (const TakeAlignment& a : graph.takes) captures.insert(a.take.id);
    shape.captures = static_cast<int>(captures.size());
    const std::vector<GraphPoint>& p = graph.points;
    shape.points = static_cast<int>(p.size());
    double shortest = INFINITY, longest = -INFINITY;
    for (const GraphPoint& q : p) {
      shortest = std::min(shortest, q.meanDurationS);
      longest = std::max(longest, q.meanDurationS);
    }
    shape.meanDurationRangeS = longest - shortest;
    if (p.size() < 3) {
      out.push_back(shape);
      continue;
    }
    double bend = 0.0, spread = 0.0;
    int spreadSteps = 0;
    const double first = p.front().meanMps, last = p.back().meanMps;
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(p.size() - 1);
      const double chord = first + t * (last - first);
      bend += (p[i].meanMps - chord) * (p[i].meanMps - chord);
      if (p[i].count >= 2) {
        spread += p[i].stdMps * p[i].stdMps;
        ++spreadSteps;
      }
    }
    shape.bendRmsMps = rmseOf(bend, static_cast<int>(p.size()) - 2);
    shape.spreadRmsMps = rmseOf(spread, spreadSteps);
    out.push_back(shape);
  }
  return out;
}

}  // namespace stepgraph
