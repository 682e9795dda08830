#include "stepgraph/analytics/Graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace stepgraph {

std::vector<GraphPoint> computeGraphPoints(const std::vector<TakeAlignment>& takes, int stepsBefore,
                                           int stepsAfter) {
  std::vector<GraphPoint> points;
  struct Capture {
    double speedSum = 0.0, durationSum = 0.0;
    int clips = 0;
  };
  for (int i = -stepsBefore; i <= stepsAfter; ++i) {
    GraphPoint p;
    p.alignedStep = i;
    p.minMps = std::numeric_limits<double>::infinity();
    p.maxMps = -std::numeric_limits<double>::infinity();
    // Clips per capture (a take and its mirrored copy), in first-seen order.
    std::map<std::string, Capture> captures;
    for (const TakeAlignment& t : takes) {
      for (const AlignedStep& s : t.steps) {
        if (!s.kept || s.alignedIndex != i) continue;
        Capture& c = captures[t.take.id];
        c.speedSum += s.speedMps;
        c.durationSum += s.durationS;
        ++c.clips;
        ++p.takes;
        p.minMps = std::min(p.minMps, s.speedMps);
        p.maxMps = std::max(p.maxMps, s.speedMps);
      }
    }
    if (captures.empty()) continue;
    p.count = static_cast<int>(captures.size());
    std::vector<double> values;
    double sum = 0.0, durationSum = 0.0;
    for (const auto& kv : captures) {
      values.push_back(kv.second.speedSum / kv.second.clips);
      sum += values.back();
      durationSum += kv.second.durationSum / kv.second.clips;
    }
    p.meanMps = sum / p.count;
    p.meanDurationS = durationSum / p.count;
    double ss = 0.0;
    for (double v : values) ss += (v - p.meanMps) * (v - p.meanMps);
    p.stdMps = p.count > 1 ? std::sqrt(ss / (p.count - 1)) : 0.0;
    points.push_back(p);
  }
  return points;
}

const char* inverseModeName(InverseMode mode) {
  return mode == InverseMode::Reverse ? "reverse" : "reverse_rekey";
}

bool inverseModeFromName(const std::string& name, InverseMode& out) {
  if (name == "reverse") {
    out = InverseMode::Reverse;
    return true;
  }
  if (name == "reverse_rekey") {
    out = InverseMode::ReverseAndRekey;
    return true;
  }
  return false;
}

TransitionGraph invertGraph(const TransitionGraph& measured, InverseMode mode,
                            KeyExtreme tableExtreme) {
  TransitionGraph g;
  g.origin = measured.target;
  g.target = measured.origin;
  g.derived = true;
  g.derivedFrom = measured.origin + ">" + measured.target;
  g.extreme = measured.extreme;
  g.stepsBefore = measured.stepsAfter;
  g.stepsAfter = measured.stepsBefore;
  g.meanStepsBefore = measured.meanStepsAfter;
  g.meanStepsAfter = measured.meanStepsBefore;
  g.points.reserve(measured.points.size());
  for (auto it = measured.points.rbegin(); it != measured.points.rend(); ++it) {
    GraphPoint p = *it;
    p.alignedStep = -p.alignedStep;
    g.points.push_back(p);
  }
  if (mode == InverseMode::ReverseAndRekey && !g.points.empty() && tableExtreme != g.extreme) {
    // Move aligned step 0 onto the reversed mean curve's Table I extreme (earliest on ties, as
    // for measured keys).
    size_t key = 0;
    for (size_t i = 1; i < g.points.size(); ++i) {
      const double v = g.points[i].meanMps, b = g.points[key].meanMps;
      if (tableExtreme == KeyExtreme::Max ? v > b : v < b) key = i;
    }
    const int shift = g.points[key].alignedStep;
    for (GraphPoint& p : g.points) p.alignedStep -= shift;
    g.stepsBefore = -g.points.front().alignedStep;
    g.stepsAfter = g.points.back().alignedStep;
    // The unrounded means move with the key, but no further than the window's end: a key moved
    // onto the window's last step leaves no step after it, although the takes' mean (a half
    // step under the rounded window) would go below 0 (run>walk re-keyed as walk>run).
    g.meanStepsBefore = std::max(0.0, g.meanStepsBefore + shift);
    g.meanStepsAfter = std::max(0.0, g.meanStepsAfter - shift);
    g.extreme = tableExtreme;
  }
  return g;
}

std::vector<std::pair<std::string, std::string>> addInverseGraphs(
    std::map<std::pair<std::string, std::string>, TransitionGraph>& graphs, const TableI& table,
    InverseMode mode, const RestAliases& aliases) {
  std::vector<std::pair<std::string, std::string>> added;
  std::vector<TransitionGraph> derived;
  for (const auto& kv : graphs) {
    const TransitionGraph& m = kv.second;
    if (m.derived) continue;
    if (graphs.count({m.target, m.origin})) continue;   // measured data wins
    if (aliases.count({m.target, m.origin})) continue;  // ... under the other rest label too
    const TableIEntry cell = table.resolve(m.target, m.origin);
    derived.push_back(invertGraph(m, mode, cell.extreme));
  }
  for (TransitionGraph& g : derived) {
    added.emplace_back(g.origin, g.target);
    auto key = std::make_pair(g.origin, g.target);
    graphs.emplace(std::move(key), std::move(g));
  }
  return added;
}

}  // namespace stepgraph
