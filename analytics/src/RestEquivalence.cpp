#include "stepgraph/analytics/RestEquivalence.h"

#include "stepgraph/analytics/TableI.h"

namespace stepgraph {

namespace {

std::string otherRest(const std::string& rest) {
  return rest == "stand" ? "stop" : "stand";
}

}  // namespace

std::optional<GraphPair> otherRestLabel(const GraphPair& pair) {
  const bool originRest = isRestAction(pair.first), targetRest = isRestAction(pair.second);
  if (originRest == targetRest) return std::nullopt;
  if (originRest) return GraphPair{otherRest(pair.first), pair.second};
  return GraphPair{pair.first, otherRest(pair.second)};
}

RestAliases restEquivalents(const std::map<GraphPair, TransitionGraph>& graphs) {
  RestAliases aliases;
  for (const auto& [pair, graph] : graphs) {
    if (graph.derived) continue;
    const auto other = otherRestLabel(pair);
    if (!other) continue;
    const auto it = graphs.find(*other);
    if (it == graphs.end() || it->second.derived) aliases.emplace(*other, pair);
  }
  return aliases;
}

std::string derivedFromRest(const TransitionGraph& graph) {
  if (!graph.derived) return {};
  const size_t at = graph.derivedFrom.find('>');
  if (at == std::string::npos) return {};
  const std::string origin = graph.derivedFrom.substr(0, at);
  const std::string target = graph.derivedFrom.substr(at + 1);
  if (isRestAction(origin) == isRestAction(target)) return {};
  return isRestAction(origin) ? "start" : "stop";
}

std::string derivedNote(const TransitionGraph& graph) {
  if (!graph.derived) return {};
  const std::string kind = derivedFromRest(graph);
  return kind.empty() ? "derived from " + graph.derivedFrom
                      : "derived from a " + kind + " (" + graph.derivedFrom + ")";
}

}  // namespace stepgraph
