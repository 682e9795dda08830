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
  /// The takes as loaded (kept: the folds' clips are baked from them). With a test set, the
  /// training takes followed by the test takes (the load's root and manifest: the training's).
  DatasetLoad dataset;
  /// With a test set (--train/--test): the test takes' ids (renamed "test/<id>" where a
  /// training take has the same id but another file), scored against one analysis of the
  /// training takes. Empty: held-out folds within the one dataset.
  std::vector<std::string> testCaptures;
  std::filesystem::path testManifest;         ///< the test set's manifest or folder
  std::vector<io::LoadFailure> testFailures;  ///< takes of the test set that did not load
  /// Annotations that cannot be applied: annotated takes the dataset does not list (then
  /// nothing was loaded), or the analysis' own (edits that match nothing; then no fold ran).
  /// The results would pass for corrected ones: report them, write nothing.
  std::vector<AnnotationError> annotationErrors;
  AnalysisResult analysis;  ///< of every take, once
  EvaluationResult result;  ///< the folds
  /// The same folds with the rest steps given as end steps (EvaluationOptions::restAnchors
  /// off, no motion): the comparison without the rest anchors, reported beside every figure.
  EvaluationResult withoutRestAnchors;
  /// The same folds (rest anchors, no motion) with every edge key kept
  /// (AnalysisOptions::edgeKeys Keep): what the edge-key rule changes. Empty when the rule
  /// is off already.
  EvaluationResult edgeKeysKept;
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

/// Stage 1 for a training and a test set: both loaded, the test takes marked. Throws
/// std::invalid_argument naming the files when a capture is in both (the same file, however
/// the manifests spell it): a take cannot be fitted and scored at once. Stage 2 then fits on
/// the training takes once and scores every test take (no refitting).
EvaluationRun loadTrainTestEvaluation(const std::filesystem::path& train,
                                      const std::filesystem::path& test,
                                      const EvaluationOptions& options);

/// Both stages (stage 2 only when stage 1 found no annotation error and loaded a take).
EvaluationRun evaluateDataset(const std::filesystem::path& dataset,
                              const EvaluationOptions& options);

}  // namespace stepgraph::pipeline
