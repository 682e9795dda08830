#pragma once
// What an analyst's annotations did to an analysis, counted once: the report's "Annotations
// applied", `analyze --json`, `evaluate`'s report and JSON all state these numbers.

#include "stepgraph/analytics/Analysis.h"

namespace stepgraph {

struct AnnotationsEffect {
  int excludedTakes = 0;   ///< takes the file excludes
  int contactEdits = 0;    ///< contact edits in the file
  int editedTakes = 0;     ///< takes with at least one contact edit
  int labelOverrides = 0;  ///< takes whose labels the file replaces
  int editedSteps = 0;     ///< steps an edit changed, counted on the originals (not their copies)
};

/// The annotations as applied (result.annotations) and the steps their edits changed.
AnnotationsEffect annotationsEffect(const AnalysisResult& result);

}  // namespace stepgraph
