#pragma once
// Transition-graph statistics (step 5 of the method) and inverse transitions.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/RestEquivalence.h"
#include "stepgraph/analytics/TableI.h"
#include "stepgraph/analytics/TransitionGraph.h"

namespace stepgraph {

/// Per aligned step in [-stepsBefore, stepsAfter], over the kept steps: per capture (a take and
/// its mirrored copy averaged into one value) the mean, the standard deviation (sample, n - 1;
/// 0 for a single capture), the count and the mean duration; over every clip the min and max
/// (the band) and the number of takes. Aligned steps no take reaches are omitted.
std::vector<GraphPoint> computeGraphPoints(const std::vector<TakeAlignment>& takes, int stepsBefore,
                                           int stepsAfter);

/// How a missing transition is derived from the measured opposite one.
enum class InverseMode : unsigned char {
  /// As written in the paper: reverse the measured graph in time. Aligned step i becomes -i,
  /// before/after swap, and the key stays on the same step, so the derived graph keeps the
  /// measured graph's extreme (which may disagree with Table I's cell for the derived pair).
  Reverse,
  /// Reverse, then move the key to the Table I extreme of the derived pair on the reversed
  /// mean curve, so aligned step 0 always means "the Table I extreme" (docs/method.md).
  ReverseAndRekey,
};
const char* inverseModeName(InverseMode mode);
bool inverseModeFromName(const std::string& name, InverseMode& out);

/// The graph of (measured.target, measured.origin) derived from `measured`.
TransitionGraph invertGraph(const TransitionGraph& measured, InverseMode mode,
                            KeyExtreme tableExtreme);

/// Adds a derived graph for every pair that has no measured graph but whose opposite pair is
/// measured. Measured data always wins, including a measured graph of the same meaning
/// (`aliases`, RestEquivalence.h: run>stand is not derived from stand>run when run>stop was
/// captured); derived graphs are never derived again. Returns the pairs added.
std::vector<std::pair<std::string, std::string>> addInverseGraphs(
    std::map<std::pair<std::string, std::string>, TransitionGraph>& graphs, const TableI& table,
    InverseMode mode, const RestAliases& aliases = {});

}  // namespace stepgraph
