#include "stepgraph/pipeline/Evaluation.h"

#include <algorithm>
#include <memory>

#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/DatasetAnnotations.h"

namespace stepgraph::pipeline {

int EvaluationRun::countedFolds() const {
  return static_cast<int>(std::count_if(result.folds.begin(), result.folds.end(),
                                        [](const FoldResult& f) { return f.counted(); }));
}

EvaluationRun loadEvaluation(const std::filesystem::path& dataset,
                             const EvaluationOptions& options) {
  EvaluationRun run;
  // Takes the dataset does not list stop it before any work, as they stop `analyze`.
  if (options.analysis.annotations.active()) {
    run.annotationErrors = unknownAnnotatedTakes(dataset, options.analysis.annotations);
    if (!run.annotationErrors.empty()) return run;
  }
  run.dataset = loadDataset(dataset);
  return run;
}

void runEvaluation(EvaluationRun& run, const EvaluationOptions& options) {
  // One analysis of every take; the folds re-assemble it without their capture, and their
  // syntheses read clips baked from the takes in memory (the analysis' own motions).
  run.analysis = analyze(run.dataset.takes, options.analysis);
  if (!run.analysis.annotationErrors.empty()) {
    run.annotationErrors = run.analysis.annotationErrors;
    return;
  }
  std::vector<TakeSource> sources;
  for (const TakeInput& t : run.dataset.takes) sources.push_back(t.source);
  const std::unique_ptr<ClipProvider> clips =
      memoryClipProvider(run.dataset.takes, run.analysis, options.analysis);
  run.result = evaluateLeaveOneOut(run.analysis.takes, sources, clips.get(), options);
  EvaluationOptions plain = options;
  plain.restAnchors = false;
  plain.synthesiseMotion = false;
  plain.progress = nullptr;
  run.withoutRestAnchors = evaluateLeaveOneOut(run.analysis.takes, sources, nullptr, plain);
  run.evaluated = true;
}

EvaluationRun evaluateDataset(const std::filesystem::path& dataset,
                              const EvaluationOptions& options) {
  EvaluationRun run = loadEvaluation(dataset, options);
  if (run.annotationErrors.empty() && !run.dataset.takes.empty()) runEvaluation(run, options);
  return run;
}

}  // namespace stepgraph::pipeline
