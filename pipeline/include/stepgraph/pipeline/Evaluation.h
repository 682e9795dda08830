#pragma once
// The leave-one-out evaluation of a dataset (docs/evaluation.md), orchestrated: the dataset
// loaded once, analysed once with the annotations applied, every capture held out in turn
// (analytics/SynthesisEvaluation.h) with its syntheses reading clips baked from the takes in
// memory, and the same folds again with the rest steps given as end steps. `stepgraph evaluate`
// parses its options, calls these and formats the result (io/EvaluationReport.h); another
// front end or a new evaluation builds on the same two stages.

#include <filesystem>
#include <vector>

#include "stepgraph/analytics/SynthesisEvaluation.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {

struct EvaluationRun {
  DatasetLoad dataset;  ///< the takes as loaded (kept: the folds' clips are baked from them)
  /// Annotations that cannot be applied: annotated takes the dataset does not list (then
  /// nothing was loaded), or the analysis' own (edits that match nothing; then no fold ran).
  /// The results would pass for corrected ones: report them, write nothing.
  std::vector<AnnotationError> annotationErrors;
  AnalysisResult analysis;  ///< of every take, once
  EvaluationResult result;  ///< the folds
  /// The same folds with the rest steps given as end steps (EvaluationOptions::restAnchors
  /// off, no motion): the comparison without the rest extension, for the report's robustness.
  EvaluationResult withoutRestAnchors;
  bool evaluated = false;  ///< the folds ran
  int countedFolds() const;
};

/// Stage 1: the annotations' takes checked against the dataset's rows, then every take loaded.
/// Throws io::ParseError when the dataset cannot be read at all.
EvaluationRun loadEvaluation(const std::filesystem::path& dataset,
                             const EvaluationOptions& options);

/// Stage 2, on a run whose takes loaded: one analysis, the folds, the folds without rest
/// anchors. Stops after the analysis when it has annotation errors. Throws
/// std::invalid_argument for inconsistent options.
void runEvaluation(EvaluationRun& run, const EvaluationOptions& options);

/// Both stages (stage 2 only when stage 1 found no annotation error and loaded a take).
EvaluationRun evaluateDataset(const std::filesystem::path& dataset,
                              const EvaluationOptions& options);

}  // namespace stepgraph::pipeline
