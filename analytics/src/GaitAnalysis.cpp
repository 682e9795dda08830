// The gait of an analysis (GaitAnalysis.h).
#include "stepgraph/analytics/GaitAnalysis.h"

#include <map>
#include <utility>

namespace stepgraph {

GaitOverview gaitOverview(const AnalysisResult& result) {
  GaitOverview out;
  // (participant, action) -> index into out.participants.
  std::map<std::pair<std::string, std::string>, size_t> groups;
  std::vector<std::vector<const TakeGait*>> pooled;
  for (const TakeAnalysis& t : result.takes) {
    if (t.take.mirrored || t.failed || t.excluded) continue;
    GaitTakeReport r;
    r.take = &t;
    r.participant = t.participant;
    for (const std::string& label : t.labels) r.action += (r.action.empty() ? "" : ">") + label;
    r.summary = summarizeGait(t.gait);
    const std::optional<GaitRegime> regime =
        t.labels.size() == 1 ? gaitRegimeOf(t.labels.front()) : std::nullopt;
    r.steady = regime.has_value();
    if (regime) r.flags = checkGaitNorms(r.summary, *regime);
    if (r.steady) {
      const auto key = std::make_pair(r.participant, r.action);
      auto it = groups.find(key);
      if (it == groups.end()) {
        it = groups.emplace(key, out.participants.size()).first;
        GaitParticipantReport p;
        p.participant = r.participant;
        p.action = r.action;
        out.participants.push_back(std::move(p));
        pooled.emplace_back();
      }
      GaitParticipantReport& p = out.participants[it->second];
      p.takes.push_back(t.take.id);
      p.flaggedTakes += !r.flags.empty();
      p.takesToCheck += r.needsCheck();
      pooled[it->second].push_back(&t.gait);
    }
    out.takes.push_back(std::move(r));
  }
  for (size_t i = 0; i < out.participants.size(); ++i) {
    out.participants[i].summary = summarizeGait(pooled[i]);
  }
  // By participant, then action (the map's order), for a stable table.
  std::vector<GaitParticipantReport> sorted;
  for (const auto& kv : groups) sorted.push_back(std::move(out.participants[kv.second]));
  out.participants = std::move(sorted);
  return out;
}

}  // namespace stepgraph
