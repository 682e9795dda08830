#pragma once
// What the annotations did to an analysis (analytics/AnnotationsEffect.h), as the commands
// state it: the JSON object `analyze --json` and `evaluate --json` give under "annotations",
// and the one line their reports and summaries print.

#include <nlohmann/json.hpp>
#include <string>

#include "stepgraph/analytics/Analysis.h"

namespace stepgraph::io {

/// {"file", "sha256", "excluded_takes", "contact_edits", "edited_steps", "label_overrides"}.
nlohmann::ordered_json annotationsSummaryJson(const AnalysisResult& result);

/// "FILE: 1 take excluded, 2 contact edits (3 steps edited), 0 label overrides".
std::string annotationsSummaryLine(const AnalysisResult& result);

}  // namespace stepgraph::io
