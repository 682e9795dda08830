#pragma once
// Rest is rest, whatever the label says: "stand" and "stop" both mean standing still, so
// run>stop and run>stand are one transition (coming to rest from a run), and stand>walk and
// stop>walk another (starting a walk from rest). A pair the captures did not label the same way
// is served by the measured graph of the same meaning, never by reversing the opposite
// direction: a stop is no start played backwards (docs/method.md, "Inverse transitions").

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "stepgraph/analytics/TransitionGraph.h"

namespace stepgraph {

using GraphPair = std::pair<std::string, std::string>;  ///< (origin, target)
/// A pair with no graph of its own -> the measured pair of the same meaning that serves it.
using RestAliases = std::map<GraphPair, GraphPair>;

/// The same transition with the other rest label (stand <-> stop) on its rest side; nullopt
/// when neither side or both sides are rest.
std::optional<GraphPair> otherRestLabel(const GraphPair& pair);

/// For every measured graph to or from rest, its pair with the other rest label when that pair
/// has no measured graph of its own. Derived graphs are never aliased (they are no measurement).
RestAliases restEquivalents(const std::map<GraphPair, TransitionGraph>& graphs);

/// What a derived graph was reversed from: "start" (the measured graph leaves rest), "stop"
/// (it comes to rest), or "" (not derived, or no rest transition).
std::string derivedFromRest(const TransitionGraph& graph);

/// "derived from a start (stand>walk)", "derived from stairs_up>stairs_down", or "" when the
/// graph is measured: the one label the report, the table listing and the studio use.
std::string derivedNote(const TransitionGraph& graph);

}  // namespace stepgraph
