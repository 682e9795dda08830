#include "stepgraph/analytics/AnnotationsEffect.h"

namespace stepgraph {

AnnotationsEffect annotationsEffect(const AnalysisResult& result) {
  AnnotationsEffect e;
  for (const auto& [id, take] : result.annotations.takes) {
    e.excludedTakes += take.excludeReason.has_value();
    e.contactEdits += static_cast<int>(take.contacts.size());
    e.editedTakes += !take.contacts.empty();
    e.labelOverrides += take.labels.has_value();
  }
  // A mirrored copy repeats its original's edited steps.
  for (const TakeAnalysis& t : result.takes) {
    if (t.take.mirrored) continue;
    for (const Step& s : t.steps.steps) e.editedSteps += s.edited;
  }
  return e;
}

}  // namespace stepgraph
