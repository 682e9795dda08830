#include "stepgraph/analytics/SynthesisStepCount.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stepgraph {

namespace {

// "walk>run" -> {"walk", "run"}; empty pair when malformed.
std::pair<std::string, std::string> splitPair(const std::string& text) {
  const size_t at = text.find('>');
  if (at == std::string::npos) return {};
  return {text.substr(0, at), text.substr(at + 1)};
}

}  // namespace

StepWindow chooseStepWindow(const LookupTable& table, const TransitionGraph& graph, double vToMps) {
  StepWindow window;
  if (graph.points.empty()) return window;
  const int graphFirst = graph.points.front().alignedStep;
  const int graphLast = graph.points.back().alignedStep;
  window.firstAligned = graphFirst;
  window.lastAligned = graphLast;

  const std::vector<TakeAlignment>* takes = &graph.takes;
  int sign = 1;
  if (takes->empty() && graph.derived) {
    const auto [o, t] = splitPair(graph.derivedFrom);
    const TransitionGraph* measured = table.findGraph(o, t);
    if (measured && !measured->takes.empty()) {
      takes = &measured->takes;
      sign = -1;  // reading the measured takes backwards
    }
  }

  double bestDistance = std::numeric_limits<double>::infinity();
  for (const TakeAlignment& take : *takes) {
    int first = std::numeric_limits<int>::max();
    int last = std::numeric_limits<int>::min();
    int kept = 0;
    // Target side: the last kept step in time for a measured graph, the first one when the
    // takes are read backwards.
    double targetMps = 0.0;
    bool haveTarget = false;
    for (const AlignedStep& step : take.steps) {
      if (!step.kept) continue;
      const int aligned = sign * step.alignedIndex;
      if (aligned < graphFirst || aligned > graphLast) continue;
      first = std::min(first, aligned);
      last = std::max(last, aligned);
      ++kept;
      if (sign > 0 || !haveTarget) targetMps = step.speedMps;
      haveTarget = true;
    }
    if (kept < 2) continue;
    const double distance = std::abs(targetMps - vToMps);
    if (distance < bestDistance) {
      bestDistance = distance;
      window.firstAligned = first;
      window.lastAligned = last;
      window.nearestTake = take.take;
      window.nearestTargetMps = targetMps;
      window.fromTakes = true;
    }
  }
  return window;
}

}  // namespace stepgraph
