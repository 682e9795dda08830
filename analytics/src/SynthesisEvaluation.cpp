#include "stepgraph/analytics/SynthesisEvaluation.h"

#include <chrono>
#include <cmath>
#include <map>

namespace stepgraph {

namespace {

bool isMirrorId(const std::string& id) {
  const std::string suffix = "#mirror";
  return id.size() > suffix.size() &&
         id.compare(id.size() - suffix.size(), suffix.size(), suffix) == 0;
}

double rmse(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size()) return NAN;
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// The profile on the take's own steps (see ProfileScore::shapeRmseMps).
void scoreShape(const TransitionGraph& graph, const FoldResult& fold, ProfileKind kind,
                ProfileScore& score) {
  std::vector<double> means, real;
  for (size_t i = 0; i < fold.alignedSteps.size(); ++i) {
    for (const GraphPoint& p : graph.points) {
      if (p.alignedStep != fold.alignedSteps[i]) continue;
      means.push_back(p.meanMps);
      real.push_back(fold.realMps[i]);
    }
  }
  score.shapeSteps = static_cast<int>(real.size());
  if (real.size() < 3) return;
  try {
    const VelocityProfile profile = computeVelocityProfile(means, real.front(), real.back(), kind);
    score.shapeRmseMps = rmse(profile.speedsMps, real);
  } catch (const std::exception&) {
    score.shapeRmseMps = NAN;
  }
}

void scoreProfile(const LookupTable& table, const FoldResult& fold, ProfileKind kind,
                  ClipProvider& clips, const EvaluationOptions& options, ProfileScore& score) {
  score.kind = kind;
  if (const TransitionGraph* graph = table.findGraph(fold.origin, fold.target)) {
    scoreShape(*graph, fold, kind, score);
  }
  SynthesisRequest request;
  request.origin = fold.origin;
  request.target = fold.target;
  request.vFromMps = fold.vFromMps;
  request.vToMps = fold.vToMps;
  request.profile = kind;
  request.clamp = true;  // the held-out take may lie outside the others' bounds (noted)
  PlanOptions planOptions;
  planOptions.selectClips = false;
  SynthesisPlan plan;
  try {
    plan = planSynthesis(table, request, planOptions);
  } catch (const std::exception& e) {
    score.error = e.what();
    return;
  }
  score.planned = true;
  score.syntheticSteps = static_cast<int>(plan.steps.size());
  std::map<int, double> wanted;
  for (const PlannedStep& s : plan.steps) wanted[s.alignedStep] = s.wantedMps;
  for (size_t i = 0; i < fold.alignedSteps.size(); ++i) {
    const auto it = wanted.find(fold.alignedSteps[i]);
    score.wantedMps.push_back(it == wanted.end() ? NAN : it->second);
  }
  // Only steps present on both sides count (the nearest neighbour may choose fewer steps).
  std::vector<double> a, b;
  for (size_t i = 0; i < fold.alignedSteps.size(); ++i) {
    if (std::isnan(score.wantedMps[i])) continue;
    a.push_back(score.wantedMps[i]);
    b.push_back(fold.realMps[i]);
  }
  score.rmseMps = rmse(a, b);
  if (!a.empty()) {
    score.firstErrorMps = a.front() - b.front();
    score.lastErrorMps = a.back() - b.back();
  }
  if (!options.synthesiseMotion) return;
  try {
    const auto start = std::chrono::steady_clock::now();
    const SynthesisResult result = synthesize(table, request, clips, options.synthesis);
    score.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    score.synthesised = true;
    std::map<int, double> achieved;
    for (const SynthesizedStep& s : result.steps) achieved[s.plan.alignedStep] = s.achievedMps;
    std::vector<double> x, y;
    for (size_t i = 0; i < fold.alignedSteps.size(); ++i) {
      const auto it = achieved.find(fold.alignedSteps[i]);
      if (it == achieved.end()) continue;
      x.push_back(it->second);
      y.push_back(fold.realMps[i]);
    }
    score.achievedRmseMps = rmse(x, y);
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
}

}  // namespace

EvaluationResult evaluateLeaveOneOut(const std::vector<TakeInput>& takes, ClipProvider& clips,
                                     const EvaluationOptions& options) {
  EvaluationResult result;
  const AnalysisResult full = analyze(takes, options.analysis);
  result.analysedTakes = static_cast<int>(full.takes.size());

  // The real transition takes: every unmirrored take aligned in a measured graph.
  std::map<std::string, std::vector<const TransitionGraph*>> byTake;
  for (const auto& [pair, graph] : full.table.graphs) {
    if (graph.derived) continue;
    for (const TakeAlignment& a : graph.takes) {
      if (!isMirrorId(a.take)) byTake[a.take].push_back(&graph);
    }
  }
  int done = 0;
  for (const auto& [take, graphs] : byTake) {
    std::vector<TakeInput> rest;
    for (const TakeInput& t : takes) {
      if (t.source.id != take) rest.push_back(t);
    }
    AnalysisResult loo;
    bool looOk = true;
    std::string looError;
    try {
      loo = analyze(rest, options.analysis);
    } catch (const std::exception& e) {
      looOk = false;
      looError = e.what();
    }
    for (const TransitionGraph* graph : graphs) {
      FoldResult fold;
      fold.take = take;
      fold.origin = graph->origin;
      fold.target = graph->target;
      for (const TakeAlignment& a : graph->takes) {
        if (a.take != take) continue;
        fold.participant = a.participant;
        for (const AlignedStep& s : a.steps) {
          if (!s.kept) continue;
          fold.alignedSteps.push_back(s.alignedIndex);
          fold.realMps.push_back(s.speedMps);
        }
        break;
      }
      fold.realSteps = static_cast<int>(fold.alignedSteps.size());
      if (fold.realSteps == 0) {
        fold.note = "the take has no kept steps in the graph";
        result.folds.push_back(fold);
        continue;
      }
      fold.vFromMps = fold.realMps.front();
      fold.vToMps = fold.realMps.back();
      if (!looOk) {
        fold.note = "analysis without the take failed: " + looError;
        result.folds.push_back(fold);
        continue;
      }
      const TransitionGraph* without = loo.table.findGraph(fold.origin, fold.target);
      fold.graphAvailable = without != nullptr && !without->points.empty();
      if (!fold.graphAvailable) {
        fold.note = "no " + fold.origin + ">" + fold.target +
                    " graph without this take (it was the only capture)";
        result.folds.push_back(fold);
        continue;
      }
      fold.derivedGraph = without->derived;
      fold.takesInGraph = static_cast<int>(without->takes.size());
      for (const std::string* action : {&fold.origin, &fold.target}) {
        const auto b = loo.table.bounds.find(*action);
        const double v = action == &fold.origin ? fold.vFromMps : fold.vToMps;
        if (b != loo.table.bounds.end() && (v < b->second.minMps || v > b->second.maxMps)) {
          fold.clamped = true;
        }
      }
      for (ProfileKind kind : options.profiles) {
        fold.scores.emplace_back();
        scoreProfile(loo.table, fold, kind, clips, options, fold.scores.back());
      }
      result.folds.push_back(fold);
    }
    ++done;
    if (options.progress) options.progress(done, static_cast<int>(byTake.size()));
  }
  return result;
}

PooledScore poolScores(const std::vector<FoldResult>& folds, size_t profileIndex,
                       const std::string& origin, const std::string& target) {
  PooledScore pooled;
  double sum = 0.0;
  for (const FoldResult& fold : folds) {
    if (!origin.empty() && (fold.origin != origin || fold.target != target)) continue;
    if (profileIndex >= fold.scores.size() || !fold.scores[profileIndex].planned) continue;
    const ProfileScore& s = fold.scores[profileIndex];
    bool counted = false;
    for (size_t i = 0; i < fold.realMps.size(); ++i) {
      if (i >= s.wantedMps.size() || std::isnan(s.wantedMps[i])) continue;
      sum += (s.wantedMps[i] - fold.realMps[i]) * (s.wantedMps[i] - fold.realMps[i]);
      ++pooled.steps;
      counted = true;
    }
    if (!counted) continue;
    ++pooled.folds;
    bool best = true;
    for (size_t k = 0; k < fold.scores.size(); ++k) {
      if (k != profileIndex && fold.scores[k].planned &&
          fold.scores[k].rmseMps < s.rmseMps - 1e-12) {
        best = false;
      }
    }
    if (best) ++pooled.wins;
  }
  if (pooled.steps > 0) pooled.rmseMps = std::sqrt(sum / pooled.steps);
  return pooled;
}

PooledScore poolShapeScores(const std::vector<FoldResult>& folds, size_t profileIndex,
                            const std::string& origin, const std::string& target) {
  PooledScore pooled;
  double sum = 0.0;
  for (const FoldResult& fold : folds) {
    if (!origin.empty() && (fold.origin != origin || fold.target != target)) continue;
    if (profileIndex >= fold.scores.size()) continue;
    const ProfileScore& s = fold.scores[profileIndex];
    if (!std::isfinite(s.shapeRmseMps)) continue;
    sum += s.shapeRmseMps * s.shapeRmseMps * s.shapeSteps;
    pooled.steps += s.shapeSteps;
    ++pooled.folds;
    bool best = true;
    for (size_t k = 0; k < fold.scores.size(); ++k) {
      if (k != profileIndex && std::isfinite(fold.scores[k].shapeRmseMps) &&
          fold.scores[k].shapeRmseMps < s.shapeRmseMps - 1e-12) {
        best = false;
      }
    }
    if (best) ++pooled.wins;
  }
  if (pooled.steps > 0) pooled.rmseMps = std::sqrt(sum / pooled.steps);
  return pooled;
}

}  // namespace stepgraph
