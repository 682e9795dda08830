#include "stepgraph/analytics/EvaluationSummary.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace stepgraph {

namespace {

std::string transitionName(const std::string& origin, const std::string& target) {
  return origin + ">" + target;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> foldTransitions(const EvaluationResult& result) {
  std::set<std::pair<std::string, std::string>> pairs;
  for (const FoldResult& f : result.folds) pairs.insert({f.origin, f.target});
  return {pairs.begin(), pairs.end()};
}

double FoldBends::takeRmsMps() const {
  return steps ? std::sqrt(take2 / steps) : NAN;
}

double FoldBends::graphRmsMps() const {
  return steps ? std::sqrt(graph2 / steps) : NAN;
}

double FoldBends::cosine() const {
  return take2 > 0 && graph2 > 0 ? cross / std::sqrt(take2 * graph2) : NAN;
}

FoldBends foldBends(const std::vector<FoldResult>& folds, const FoldSelection& s) {
  FoldBends b;
  for (const FoldResult& f : folds) {
    if (!f.counted() || !s.accepts(f)) continue;
    const PredictorScore* e = f.score(Predictor::Endpoint);
    const PredictorScore* l = f.score(Predictor::Linear);
    if (e == nullptr || l == nullptr) continue;
    for (size_t i = 1; i + 1 < f.realMps.size(); ++i) {
      const double take = f.realMps[i] - l->predictedUnclampedMps[i];
      const double graph = e->predictedUnclampedMps[i] - l->predictedUnclampedMps[i];
      b.take2 += take * take;
      b.graph2 += graph * graph;
      b.cross += take * graph;
      ++b.steps;
      if (i < f.graphCaptureCounts.size() &&
          f.graphCaptureCounts[i] < static_cast<int>(f.graphCaptures.size()))
        ++b.partial;
    }
  }
  return b;
}

void MotionSummary::add(const MotionScore& s) {
  if (std::isfinite(s.achievedRmseMps)) {
    achieved2 += s.achievedRmseMps * s.achievedRmseMps;
    ++achievedMotions;
  }
  skatingCm += s.skatingMeanCm;
  maxSkatingCm = std::max(maxSkatingCm, s.skatingMaxCm);
  beforeIkCm += s.skatingBeforeIkMeanCm;
  maxPenetrationCm = std::max(maxPenetrationCm, s.penetrationMaxCm);
  milliseconds += s.milliseconds;
  ++motions;
  if (s.syntheticSteps >= 2) {
    seamRadPs += s.seamJumpRadPs;
    interiorRadPs += s.interiorJumpRadPs;
    ++withSeams;
    if (s.seamJumpRadPs > s.interiorJumpRadPs) ++roughSeams;
  }
}

MotionSummaries summariseMotion(const std::vector<FoldResult>& folds) {
  MotionSummaries out;
  for (const FoldResult& f : folds) {
    for (const MotionScore& s : f.motion) {
      if (!s.error.empty()) out.failures.push_back({f.take, f.origin, f.target, s.kind, s.error});
      if (!s.synthesised) continue;
      if (s.labelClamped && s.kind == ProfileKind::Endpoint) ++out.labelClamped;
      out.byTransition[{transitionName(f.origin, f.target), s.kind}].add(s);
      out.all[s.kind].add(s);
    }
  }
  return out;
}

FoldFacts foldFacts(const std::vector<FoldResult>& folds) {
  FoldFacts out;
  for (const FoldResult& f : folds) {
    const std::string pair = transitionName(f.origin, f.target);
    if (!f.graphAvailable) {
      out.noGraph[pair].push_back(f.take);
    } else if (f.interiorSteps() == 0) {
      out.noInterior[pair].push_back(f.take);
    }
    if (f.graphAvailable && !f.alignedSteps.empty()) {
      if (f.clamped()) ++out.clampedFolds;
      if (f.clamped() && f.counted()) ++out.clampedCounted;
      ++out.nearestFolds;
      if (f.nearestFirstAligned == f.alignedSteps.front() &&
          f.nearestLastAligned == f.alignedSteps.back())
        ++out.nearestSame;
    }
  }
  return out;
}

}  // namespace stepgraph
