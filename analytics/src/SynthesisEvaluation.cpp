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
#include "stepgraph/analytics/Text.h"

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

// The compared steps' aligned positions with the rest anchors as virtual points one step
// before (after) them.
std::vector<double> anchoredPositions(const FoldResult& fold) {
  std::vector<double> x;
  if (fold.anchors.restBefore) x.push_back(fold.alignedSteps.front() - 1.0);
  for (int a : fold.alignedSteps) x.push_back(a);
  if (fold.anchors.restAfter) x.push_back(fold.alignedSteps.back() + 1.0);
  return x;
}

std::vector<double> predict(Predictor predictor, const FoldResult& fold, double v1Mps,
                            double vnMps) {
  if (predictor == Predictor::RampHold) {
    if (!std::isfinite(fold.trainingOnsetAligned)) {
      // No training take with a change to time: the hold has no start, only the ramp remains.
      return computeVelocityProfile(fold.graphMeanMps, v1Mps, vnMps, ProfileKind::Linear,
                                    fold.anchors)
          .speedsMps;
    }
    std::vector<double> out = rampHoldProfile(anchoredPositions(fold), fold.trainingOnsetAligned,
                                              fold.trainingDurationSteps, v1Mps, vnMps);
    if (fold.anchors.restBefore) out.erase(out.begin());
    if (fold.anchors.restAfter) out.pop_back();
    return out;
  }
  if (predictor == Predictor::NearestTake) {
    const std::vector<double>& shape =
        fold.nearestTrainingMps.empty() ? fold.graphMeanMps : fold.nearestTrainingMps;
    return computeVelocityProfile(shape, v1Mps, vnMps, ProfileKind::Endpoint, fold.anchors)
        .speedsMps;
  }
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
                  const TransitionGraph& graph, FoldResult& fold, bool checkEdgeKeys) {
  TransitionTake input;
  input.take = take.take;
  input.participant = take.participant;
  input.windowSteps.assign(take.steps.steps.begin() + window.firstStep,
                           take.steps.steps.begin() + window.lastStep + 1);
  const TakeAlignment aligned = alignTake(input, graph.extreme);
  fold.windowSteps = static_cast<int>(aligned.steps.size());
  fold.keyStepIndex = aligned.keyStepIndex;
  fold.edgeKey = edgeKeyOf(take.steps.steps, aligned.keyStepIndex);
  fold.keyLeftOut = checkEdgeKeys && fold.edgeKey.suspect();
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

// A training take's speeds on the fold graph's aligned steps (its kept steps), re-indexed for a
// derived graph, which reads its measured graph backwards (and shifted where it was re-keyed).
struct TrainingTake {
  TakeRef take;
  std::vector<int> aligned;
  std::vector<double> speedsMps;
  bool firstFromRest = false, lastToRest = false;
  double at(int alignedStep) const {  // the nearest kept step's speed (held beyond the ends)
    size_t best = 0;
    for (size_t i = 1; i < aligned.size(); ++i) {
      if (std::abs(aligned[i] - alignedStep) < std::abs(aligned[best] - alignedStep)) best = i;
    }
    return speedsMps[best];
  }
};

std::vector<TrainingTake> trainingTakes(const LookupTable& table, const TransitionGraph& graph) {
  const TransitionGraph* measured = measuredSource(table, graph);
  std::vector<TrainingTake> out;
  if (measured == nullptr || measured->points.empty() || graph.points.empty()) return out;
  // Derived: aligned = -measured aligned - shift, the shift that maps the reversed measured
  // window onto the derived one (0 unless re-keyed).
  const int shift =
      graph.derived ? -measured->points.back().alignedStep - graph.points.front().alignedStep : 0;
  for (const TakeAlignment& a : measured->takes) {
    TrainingTake t;
    t.take = a.take;
    std::vector<const AlignedStep*> kept;
    for (const AlignedStep& s : a.steps) {
      if (s.kept) kept.push_back(&s);
    }
    if (kept.empty()) continue;
    if (graph.derived) std::reverse(kept.begin(), kept.end());
    for (const AlignedStep* s : kept) {
      t.aligned.push_back(graph.derived ? -s->alignedIndex - shift : s->alignedIndex);
      t.speedsMps.push_back(s->speedMps);
    }
    // Reversed, a step from rest becomes one into rest.
    t.firstFromRest = graph.derived ? kept.front()->toRest : kept.front()->fromRest;
    t.lastToRest = graph.derived ? kept.back()->fromRest : kept.back()->toRest;
    out.push_back(std::move(t));
  }
  return out;
}

// The RampHold and NearestTake baselines' statistics, from the fold graph's training takes.
void trainBaselines(const LookupTable& table, const TransitionGraph& graph, FoldResult& fold,
                    const EvaluationOptions& options) {
  const std::vector<TrainingTake> takes = trainingTakes(table, graph);
  // Timing per capture (a take and its mirror averaged first), then over captures.
  std::map<std::string, std::pair<double, double>> sums;  // capture -> (onset, end) summed
  std::map<std::string, int> counts;
  for (const TrainingTake& t : takes) {
    std::vector<double> x(t.aligned.begin(), t.aligned.end());
    std::vector<double> v = t.speedsMps;
    // As the held-out take is requested: a rest anchor is a 0 m/s point beside the rest step.
    if (options.restAnchors && isRestAction(graph.origin) && t.firstFromRest) {
      x.insert(x.begin(), x.front() - 1.0);
      v.insert(v.begin(), 0.0);
    }
    if (options.restAnchors && isRestAction(graph.target) && t.lastToRest) {
      x.push_back(x.back() + 1.0);
      v.push_back(0.0);
    }
    const std::optional<TransitionTiming> timing = transitionTiming(x, v);
    if (!timing) continue;
    auto& sum = sums[t.take.id];
    sum.first += timing->onsetAligned;
    sum.second += timing->endAligned;
    ++counts[t.take.id];
  }
  double onset = 0.0, end = 0.0;
  for (const auto& [capture, sum] : sums) {
    onset += sum.first / counts[capture];
    end += sum.second / counts[capture];
  }
  fold.trainingTimedCaptures = static_cast<int>(sums.size());
  if (!sums.empty()) {
    onset /= static_cast<double>(sums.size());
    end /= static_cast<double>(sums.size());
    // The 10-90 % span is 0.8 of the whole ramp: extend it by a tenth of the ramp each side.
    const double span = std::max(0.0, end - onset) / 0.8;
    fold.trainingOnsetAligned = onset - 0.1 * span;
    fold.trainingDurationSteps = span;
  }
  // The nearest training take: end velocities closest to the request (a rest end is 0 m/s for
  // every take, so it does not choose). Originals only: a mirror has the same speeds.
  double bestDistance = INFINITY;
  for (const TrainingTake& t : takes) {
    if (t.take.mirrored) continue;
    double d = 0.0;
    if (!fold.anchors.restBefore)
      d += std::abs(t.at(fold.alignedSteps.front()) - fold.from.speedMps);
    if (!fold.anchors.restAfter) d += std::abs(t.at(fold.alignedSteps.back()) - fold.to.speedMps);
    if (d < bestDistance) {
      bestDistance = d;
      fold.nearestTrainingTake = t.take;
      fold.nearestTrainingMps.clear();
      for (int a : fold.alignedSteps) fold.nearestTrainingMps.push_back(t.at(a));
    }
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
  if (graph->origin != fold.origin || graph->target != fold.target) {
    fold.servedBy = graph->origin + ">" + graph->target;
  }
  fold.graphStepsBefore = graph->stepsBefore;
  fold.graphStepsAfter = graph->stepsAfter;
  if (const TransitionGraph* measured = measuredSource(loo.table, *graph)) {
    std::set<std::string> captures;
    for (const TakeAlignment& a : measured->takes) captures.insert(a.take.id);
    fold.graphCaptures.assign(captures.begin(), captures.end());
    fold.graphClips = static_cast<int>(measured->takes.size());
  }
  alignHeldOut(take, window, *graph, fold, options.analysis.checkEdgeKeys);
  if (fold.keyLeftOut) {
    fold.note = "take to check: its key is the take's " +
                std::string(fold.keyStepIndex == 0 ? "first" : "last") +
                " step, the speed still changing by " + fixedText(fold.edgeKey.changeMps, 2) +
                " m/s there";
  }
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
    trainBaselines(loo.table, *graph, fold, options);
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
    case Predictor::RampHold:
      return "ramp_hold";
    case Predictor::NearestTake:
      return "nearest_take";
  }
  return "endpoint";
}

const char* foldUnitName(FoldUnit unit) {
  return unit == FoldUnit::Capture ? "capture" : "participant";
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
    case Predictor::RampHold:
    case Predictor::NearestTake:
      return std::nullopt;
  }
  return std::nullopt;
}

std::vector<double> rampHoldProfile(const std::vector<double>& alignedX, double onsetAligned,
                                    double durationSteps, double v1Mps, double vnMps) {
  if (alignedX.empty()) throw std::invalid_argument("ramp-then-hold: no steps");
  if (!std::isfinite(onsetAligned) || !std::isfinite(durationSteps) || !std::isfinite(v1Mps) ||
      !std::isfinite(vnMps)) {
    throw std::invalid_argument("ramp-then-hold: onset, duration and velocities must be finite");
  }
  auto f = [&](double x) {
    if (durationSteps <= 1e-9) return x >= onsetAligned ? 1.0 : 0.0;
    return std::clamp((x - onsetAligned) / durationSteps, 0.0, 1.0);
  };
  const size_t n = alignedX.size();
  const double f0 = f(alignedX.front()), fn = f(alignedX.back());
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    // Outside the positions the ramp changes nothing: the straight ramp over them instead.
    const double w = std::abs(fn - f0) > 1e-9 ? (f(alignedX[i]) - f0) / (fn - f0)
                     : n > 1                  ? static_cast<double>(i) / static_cast<double>(n - 1)
                                              : 0.0;
    out[i] = v1Mps + w * (vnMps - v1Mps);
  }
  if (n > 1) out.back() = vnMps;
  return out;
}

std::optional<TransitionTiming> transitionTiming(const std::vector<double>& alignedX,
                                                 const std::vector<double>& speedsMps) {
  if (alignedX.size() != speedsMps.size() || alignedX.size() < 2) return std::nullopt;
  const double change = speedsMps.back() - speedsMps.front();
  if (std::abs(change) < 0.05) return std::nullopt;
  auto crossing = [&](double fraction) {
    const double level = speedsMps.front() + fraction * change;
    for (size_t i = 1; i < speedsMps.size(); ++i) {
      const double a = (speedsMps[i - 1] - level) * (change > 0 ? 1 : -1);
      const double b = (speedsMps[i] - level) * (change > 0 ? 1 : -1);
      if (a < 0.0 && b >= 0.0) {
        const double t = a == b ? 1.0 : -a / (b - a);
        return alignedX[i - 1] + t * (alignedX[i] - alignedX[i - 1]);
      }
    }
    return alignedX.back();
  };
  TransitionTiming out;
  out.onsetAligned = crossing(0.1);
  out.endAligned = crossing(0.9);
  return out;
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
  if (!participant.empty() && fold.participant != participant) return false;
  const bool rested = isRestAction(fold.origin) || isRestAction(fold.target);
  if (rest == RestFilter::BetweenGaits && rested) return false;
  if (rest == RestFilter::RestOnly && !rested) return false;
  return !(measuredOnly && fold.derivedGraph);
}

AnalysisResult analysisWithout(const std::vector<TakeAnalysis>& analysed,
                               const std::vector<TakeSource>& sources, const std::string& capture,
                               const AnalysisOptions& options) {
  return analysisWithout(
      analysed, sources,
      capture.empty() ? std::vector<std::string>{} : std::vector<std::string>{capture}, options);
}

AnalysisResult analysisWithout(const std::vector<TakeAnalysis>& analysed,
                               const std::vector<TakeSource>& sources,
                               const std::vector<std::string>& captures,
                               const AnalysisOptions& options) {
  const std::set<std::string> out(captures.begin(), captures.end());
  std::vector<TakeAnalysis> rest;
  std::vector<TakeSource> restSources;
  std::map<int, int> reindex;  // sourceIndex in `sources` -> in restSources
  for (const TakeAnalysis& t : analysed) {
    if (t.sourceIndex < 0 || static_cast<size_t>(t.sourceIndex) >= sources.size()) {
      throw std::invalid_argument("evaluation: take " + t.take.name() + " has source index " +
                                  std::to_string(t.sourceIndex) + ", but there are " +
                                  std::to_string(sources.size()) + " sources");
    }
    if (out.count(t.take.id) != 0) continue;
    const auto [it, added] = reindex.emplace(t.sourceIndex, static_cast<int>(restSources.size()));
    if (added) restSources.push_back(sources[static_cast<size_t>(t.sourceIndex)]);
    rest.push_back(t);
    rest.back().sourceIndex = it->second;
  }
  return assembleAnalysis(std::move(rest), restSources, options);
}

namespace {

// One fold of the design: the captures it holds out together, and the name of the group.
struct HeldOutGroup {
  std::string name;
  std::vector<const TakeAnalysis*> takes;  ///< the scored captures (originals with a window)
  std::vector<std::string> captures;       ///< every capture left out of the training analysis
};

// A participant's name for grouping: a take without one is its own participant.
std::string participantOf(const TakeAnalysis& t) {
  return t.participant.empty() ? t.take.id : t.participant;
}

bool measures(const TakeAnalysis& t) {
  return std::any_of(t.transitions.begin(), t.transitions.end(),
                     [](const TransitionWindow& w) { return !w.empty(); });
}

EvaluationResult evaluateGroups(const std::vector<TakeAnalysis>& analysed,
                                const std::vector<TakeSource>& sources,
                                const std::vector<HeldOutGroup>& groups, bool unitIsCapture,
                                ClipProvider* clips, const EvaluationOptions& options,
                                EvaluationResult result) {
  result.heldOutGroups = static_cast<int>(groups.size());
  int done = 0;
  for (const HeldOutGroup& group : groups) {
    std::optional<AnalysisResult> loo;
    std::string error;
    try {
      loo = analysisWithout(analysed, sources, group.captures, options.analysis);
    } catch (const std::exception& e) {
      error = e.what();
    }
    for (const TakeAnalysis* take : group.takes) {
      for (size_t w = 0; w < take->transitions.size(); ++w) {
        if (take->transitions[w].empty()) continue;
        FoldResult fold;
        if (!loo) {
          fold.take = take->take.id;
          fold.participant = take->participant;
          fold.origin = take->transitions[w].origin;
          fold.target = take->transitions[w].target;
          fold.window = static_cast<int>(w);
          fold.note = "the analysis without this capture failed: " + error;
        } else {
          fold = evaluateFold(*take, w, *loo, clips, options);
        }
        fold.heldOut = group.name;
        fold.unit = unitIsCapture ? take->take.id : participantOf(*take);
        result.folds.push_back(std::move(fold));
      }
    }
    ++done;
    if (options.progress) options.progress(done, static_cast<int>(groups.size()));
  }
  return result;
}

// What every design shares: the whole data's shapes, the excluded captures counted.
EvaluationResult startResult(const std::vector<TakeAnalysis>& analysed,
                             const std::vector<TakeSource>& sources,
                             const EvaluationOptions& options) {
  EvaluationResult result;
  result.analysedTakes = static_cast<int>(analysed.size());
  result.foldUnit = options.foldUnit;
  // The whole data once more, for the descriptive shapes (and to validate the indices).
  const AnalysisResult full = analysisWithout(analysed, sources, std::string(), options.analysis);
  result.shapes = transitionShapes(full.table);
  for (const TakeAnalysis& t : analysed) {
    if (!t.failed && !t.take.mirrored && t.excluded) ++result.excludedCaptures;
  }
  return result;
}

// An analysed original that can be held out: not failed, not excluded by the annotations (an
// excluded capture is no evidence, docs/annotations.md), with a measured window.
bool heldOutCandidate(const TakeAnalysis& t) {
  return !t.failed && !t.take.mirrored && !t.excluded && measures(t);
}

}  // namespace

EvaluationResult evaluateLeaveOneOut(const std::vector<TakeAnalysis>& analysed,
                                     const std::vector<TakeSource>& sources, ClipProvider* clips,
                                     const EvaluationOptions& options) {
  EvaluationResult result = startResult(analysed, sources, options);
  // The groups, in input order of their first capture. A participant's group leaves out every
  // capture of the participant, those without a transition too (they give bounds and clips).
  std::vector<HeldOutGroup> groups;
  std::map<std::string, size_t> groupOf;
  const bool byCapture = options.foldUnit == FoldUnit::Capture;
  for (const TakeAnalysis& t : analysed) {
    if (!heldOutCandidate(t)) continue;
    ++result.heldOutCaptures;
    const std::string name = byCapture ? t.take.id : participantOf(t);
    const auto [it, added] = groupOf.emplace(name, groups.size());
    if (added) groups.push_back(HeldOutGroup{name, {}, {}});
    groups[it->second].takes.push_back(&t);
  }
  for (HeldOutGroup& g : groups) {
    std::set<std::string> captures;
    for (const TakeAnalysis& t : analysed) {
      const bool inGroup = byCapture ? t.take.id == g.name : participantOf(t) == g.name;
      if (inGroup) captures.insert(t.take.id);
    }
    g.captures.assign(captures.begin(), captures.end());
  }
  return evaluateGroups(analysed, sources, groups, byCapture, clips, options, std::move(result));
}

EvaluationResult evaluateTestSet(const std::vector<TakeAnalysis>& analysed,
                                 const std::vector<TakeSource>& sources,
                                 const std::vector<std::string>& testCaptures, ClipProvider* clips,
                                 const EvaluationOptions& options) {
  EvaluationResult result = startResult(analysed, sources, options);
  result.testSet = true;
  const std::set<std::string> test(testCaptures.begin(), testCaptures.end());
  HeldOutGroup group{"test set", {}, testCaptures};
  for (const TakeAnalysis& t : analysed) {
    if (test.count(t.take.id) == 0 || !heldOutCandidate(t)) continue;
    ++result.heldOutCaptures;
    group.takes.push_back(&t);
  }
  return evaluateGroups(analysed, sources, {group}, false, clips, options, std::move(result));
}

PooledScore poolInterior(const std::vector<FoldResult>& folds, Predictor predictor,
                         const FoldSelection& selection) {
  PooledScore pooled;
  std::set<std::string> captures, units;
  for (const FoldResult& fold : folds) {
    if (!fold.counted() || !selection.accepts(fold)) continue;
    const double sum = foldSumSquared(fold, predictor, selection.unclamped);
    if (!std::isfinite(sum)) continue;
    pooled.sumSquaredMps2 += sum;
    pooled.steps += fold.interiorSteps();
    ++pooled.folds;
    captures.insert(fold.take);
    units.insert(fold.unit.empty() ? fold.take : fold.unit);
  }
  pooled.captures = static_cast<int>(captures.size());
  pooled.units = static_cast<int>(units.size());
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

Predictor strongestBaseline(const std::vector<FoldResult>& folds, const FoldSelection& selection) {
  Predictor best = kBaselines[0];
  double bestRmse = INFINITY;
  for (Predictor p : kBaselines) {
    const double rmse = poolInterior(folds, p, selection).rmseMps;
    if (std::isfinite(rmse) && rmse < bestRmse) {
      bestRmse = rmse;
      best = p;
    }
  }
  return best;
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
  // The resampling unit (a participant, or a capture), with all of its counted folds.
  struct Unit {
    double numeratorSum = 0.0, denominatorSum = 0.0;
    int steps = 0;
  };
  std::map<std::string, Unit> byCapture;
  std::set<std::string> captures;
  for (const FoldResult& fold : folds) {
    if (!fold.counted() || !selection.accepts(fold)) continue;
    const double a = foldSumSquared(fold, numerator, selection.unclamped);
    const double b = foldSumSquared(fold, denominator, selection.unclamped);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    captures.insert(fold.take);
    Unit& u = byCapture[fold.unit.empty() ? fold.take : fold.unit];
    u.numeratorSum += a;
    u.denominatorSum += b;
    u.steps += fold.interiorSteps();
    ++out.folds;
  }
  std::vector<Unit> units;
  for (const auto& kv : byCapture) units.push_back(kv.second);
  out.captures = static_cast<int>(captures.size());
  out.units = static_cast<int>(units.size());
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
