#include "stepgraph/analytics/SynthesisRequest.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

std::string mps(double v) {
  return fixedText(v, 3);
}

std::set<std::string> knownActions(const LookupTable& table) {
  std::set<std::string> actions;
  for (const auto& [action, bounds] : table.bounds) actions.insert(action);
  for (const auto& [pair, graph] : table.graphs) {
    actions.insert(pair.first);
    actions.insert(pair.second);
  }
  return actions;
}

std::string joinActions(const std::set<std::string>& actions) {
  std::string out;
  for (const auto& a : actions) out += (out.empty() ? "" : ", ") + a;
  return out.empty() ? "(none)" : out;
}

// The speeds a graph measured (every point's min..max): the bounds of an action the table has
// no bounds for, so that no request is ever unbounded (--v-to 1e9 would stretch clips into
// absurd motion).
VelocityBounds graphRange(const TransitionGraph& graph) {
  VelocityBounds b;
  b.minMps = graph.points.front().minMps;
  b.maxMps = graph.points.front().maxMps;
  for (const GraphPoint& p : graph.points) {
    b.minMps = std::min(b.minMps, p.minMps);
    b.maxMps = std::max(b.maxMps, p.maxMps);
    b.stepCount += p.count;
  }
  return b;
}

// Checks one velocity against its action's bounds (or, where the table has none, the graph's
// measured range); clamps when allowed.
void checkBounds(const LookupTable& table, const TransitionGraph& graph, const std::string& action,
                 const char* option, bool clamp, double& speedMps,
                 std::vector<std::string>& warnings) {
  const auto it = table.bounds.find(action);
  const bool own = it != table.bounds.end();
  const VelocityBounds b = own ? it->second : graphRange(graph);
  const std::string range = "[" + mps(b.minMps) + ", " + mps(b.maxMps) + "] m/s";
  if (speedMps >= b.minMps - 1e-9 && speedMps <= b.maxMps + 1e-9) return;
  const std::string where = own ? "the '" + action + "' range " + range + " measured on " +
                                      std::to_string(b.stepCount) + " steps"
                                : "the range " + range + " the " + graph.origin + ">" +
                                      graph.target +
                                      " graph measured (the table has no bounds "
                                      "for '" +
                                      action + "')";
  if (!clamp) {
    throw SynthesisError(SynthesisError::Kind::OutOfRange,
                         std::string(option) + " " + mps(speedMps) + " m/s is outside " + where +
                             " (choose a velocity inside it, or pass --clamp)");
  }
  const double clamped = std::clamp(speedMps, b.minMps, b.maxMps);
  warnings.push_back(std::string(option) + " " + mps(speedMps) + " m/s is outside the '" + action +
                     "' range " + range + "; clamped to " + mps(clamped) + " m/s");
  speedMps = clamped;
}

}  // namespace

std::string describeTablePairs(const LookupTable& table) {
  std::string out;
  for (const auto& [pair, graph] : table.graphs) {
    if (!out.empty()) out += ", ";
    out += pair.first + ">" + pair.second;
    if (graph.derived) out += " (" + derivedNote(graph) + ")";
  }
  for (const auto& [pair, measured] : table.restAliases) {
    if (!out.empty()) out += ", ";
    out += pair.first + ">" + pair.second + " (as " + measured.first + ">" + measured.second + ")";
  }
  return out.empty() ? "(the table holds no graphs)" : out;
}

ValidatedRequest validateRequest(const LookupTable& table, const SynthesisRequest& request) {
  ValidatedRequest out;
  out.request = request;
  if (request.origin.empty() || request.target.empty()) {
    throw SynthesisError(SynthesisError::Kind::InvalidInput,
                         "origin and target actions must be named (pairs in the table: " +
                             describeTablePairs(table) + ")");
  }
  for (const auto& [option, v] : {std::pair<const char*, double>{"--v-from", request.vFromMps},
                                  std::pair<const char*, double>{"--v-to", request.vToMps}}) {
    if (!std::isfinite(v) || v < 0.0) {
      throw SynthesisError(
          SynthesisError::Kind::InvalidInput,
          std::string(option) + " must be a finite velocity >= 0 m/s (got " + mps(v) + ")");
    }
  }
  const std::set<std::string> actions = knownActions(table);
  for (const std::string* action : {&request.origin, &request.target}) {
    if (!actions.count(*action)) {
      throw SynthesisError(SynthesisError::Kind::UnknownAction,
                           "unknown action '" + *action + "': the table knows " +
                               joinActions(actions) + "; its transition pairs are " +
                               describeTablePairs(table));
    }
  }
  out.graph = table.findGraph(request.origin, request.target);
  if (!out.graph) {
    throw SynthesisError(SynthesisError::Kind::UnknownPair,
                         "the table has no graph for " + request.origin + ">" + request.target +
                             "; it holds " + describeTablePairs(table));
  }
  if (out.graph->points.empty()) {
    throw SynthesisError(SynthesisError::Kind::UnknownPair,
                         "the graph " + request.origin + ">" + request.target +
                             " has no steps; it holds " + describeTablePairs(table));
  }
  checkBounds(table, *out.graph, request.origin, "--v-from", request.clamp, out.request.vFromMps,
              out.warnings);
  checkBounds(table, *out.graph, request.target, "--v-to", request.clamp, out.request.vToMps,
              out.warnings);
  return out;
}

}  // namespace stepgraph
