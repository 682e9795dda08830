#pragma once
// The evaluation's report (docs/evaluation.md is one): Markdown with its hand-written part kept
// across reruns, the JSON of every fold (schema stepgraph.evaluation/3, documented in the
// report itself) and the summary `stepgraph evaluate` prints. Formats only: the folds and their
// statistics come from analytics (SynthesisEvaluation.h, EvaluationSummary.h), the run from
// pipeline/Evaluation.h.

#include <string>
#include <vector>

#include "stepgraph/analytics/SynthesisEvaluation.h"
#include "stepgraph/io/Manifest.h"

namespace stepgraph::io {

inline constexpr const char* kEvaluationSchema = "stepgraph.evaluation/3";

/// What the report says about the run that the folds do not know.
struct EvaluationReportContext {
  std::string command;  ///< the command line that reproduces it
  double seconds = 0.0;
  /// Leave out the date and the run times (the header's and the motion table's), so that a
  /// rerun on the same data writes the same file (docs/evaluation.md is checked so).
  bool reproducible = false;
  int loadedTakes = 0;
  std::vector<LoadFailure> failures;  ///< takes that did not load
  /// The same folds with every edge key kept (pipeline::EvaluationRun::edgeKeysKept), for what
  /// the edge-key rule changes; null or empty: not reported.
  const EvaluationResult* edgeKeysKept = nullptr;
};

/// The whole Markdown report of `result` (its folds evaluated with `options`; the same folds
/// with the rest steps given as end steps in `withoutRestAnchors`, when given) on `analysis`
/// (the annotations it applied are named).
std::string evaluationMarkdown(const EvaluationResult& result, const EvaluationOptions& options,
                               const EvaluationResult* withoutRestAnchors,
                               const AnalysisResult& analysis,
                               const EvaluationReportContext& context);

/// `markdown` followed by the hand-written part of the report at `path` (from its marker line
/// on), or by the marker alone when the file has none: a rerun regenerates what is above the
/// marker and keeps the interpretation below it.
std::string withHandWrittenPart(const std::string& markdown, const std::string& path);

/// Every fold's numbers as JSON text (schema kEvaluationSchema).
std::string evaluationJson(const EvaluationResult& result, const EvaluationOptions& options,
                           const AnalysisResult& analysis);

/// What the command prints when it is done: the counted folds, each predictor's interior RMSE
/// and the headline ratios with their reading, one line each.
std::string evaluationSummary(const EvaluationResult& result, const EvaluationOptions& options,
                              double seconds, const std::string& wrote);

}  // namespace stepgraph::io
