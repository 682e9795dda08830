#include "TakeStepsGraph.h"

#include "stepgraph/analytics/Alignment.h"

namespace stepgraph::studio {

TransitionGraph takeStepsGraph(const Session& session) {
  TransitionGraph graph;
  for (const TakeAnalysis& t : session.result.takes) {
    if (t.failed || t.steps.steps.empty()) continue;
    // The alignment's own conversion of steps, then no key: nothing is aligned on it.
    TakeAlignment a = alignTake({t.take, t.participant, t.steps.steps}, KeyExtreme::Max);
    a.keyStepIndex = -1;
    a.keySpeedMps = 0.0;
    for (AlignedStep& s : a.steps) s.alignedIndex = s.stepIndex;
    graph.takes.push_back(std::move(a));
  }
  return graph;
}

std::optional<TakeRef> firstShownTake(const Session& session) {
  const SessionTree tree = sessionTree(session);
  for (const ParticipantRow& p : tree.participants) {
    for (const TransitionRow& r : p.transitions)
      for (const TakeRow& t : r.takes)
        if (!t.take.mirrored && t.status != TakeStatus::Failed && session.analysis(t.take))
          return t.take;
    for (const TakeRow& t : p.otherTakes)
      if (!t.take.mirrored && t.status != TakeStatus::Failed && session.analysis(t.take))
        return t.take;
  }
  return std::nullopt;
}

}  // namespace stepgraph::studio
