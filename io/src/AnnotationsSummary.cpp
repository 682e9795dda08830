#include "stepgraph/io/AnnotationsSummary.h"

#include "stepgraph/analytics/AnnotationsEffect.h"

namespace stepgraph::io {

nlohmann::ordered_json annotationsSummaryJson(const AnalysisResult& result) {
  const AnnotationsEffect e = annotationsEffect(result);
  nlohmann::ordered_json j;
  j["file"] = result.annotations.source;
  j["sha256"] = result.annotations.sha256;
  j["excluded_takes"] = e.excludedTakes;
  j["contact_edits"] = e.contactEdits;
  j["edited_steps"] = e.editedSteps;
  j["label_overrides"] = e.labelOverrides;
  return j;
}

std::string annotationsSummaryLine(const AnalysisResult& result) {
  const AnnotationsEffect e = annotationsEffect(result);
  auto count = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  return result.annotations.source + ": " +
         count(e.excludedTakes, "take excluded", "takes excluded") + ", " +
         count(e.contactEdits, "contact edit", "contact edits") + " (" +
         count(e.editedSteps, "step edited", "steps edited") + "), " +
         count(e.labelOverrides, "label override", "label overrides");
}

}  // namespace stepgraph::io
