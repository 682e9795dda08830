#include "stepgraph/pipeline/Evaluation.h"

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/DatasetAnnotations.h"

namespace stepgraph::pipeline {

int EvaluationRun::countedFolds() const {
  return static_cast<int>(std::count_if(result.folds.begin(), result.folds.end(),
                                        [](const FoldResult& f) { return f.counted(); }));
}

namespace {

// Marker takes load with the config's markers (MarkerSets.h), as analyze loads them.
DatasetOptions markerTakeLoading(const EvaluationOptions& options) {
  DatasetOptions d;
  d.markers = options.analysis.steps.markers;
  return d;
}

}  // namespace

EvaluationRun loadEvaluation(const std::filesystem::path& dataset,
                             const EvaluationOptions& options) {
  EvaluationRun run;
  // Takes the dataset does not list stop it before any work, as they stop `analyze`.
  if (options.analysis.annotations.active()) {
    run.annotationErrors = unknownAnnotatedTakes(dataset, options.analysis.annotations);
    if (!run.annotationErrors.empty()) return run;
  }
  run.dataset = loadDataset(dataset, markerTakeLoading(options));
  return run;
}

namespace {

// The file a take reads (its source path, already joined to its dataset's root), spelled one
// way whatever the manifest wrote.
std::filesystem::path canonicalFile(const TakeSource& source) {
  std::error_code ec;
  const std::filesystem::path c =
      std::filesystem::weakly_canonical(std::filesystem::absolute(source.path), ec);
  return ec ? std::filesystem::path(source.path).lexically_normal() : c;
}

}  // namespace

EvaluationRun loadTrainTestEvaluation(const std::filesystem::path& train,
                                      const std::filesystem::path& test,
                                      const EvaluationOptions& options) {
  EvaluationRun run = loadEvaluation(train, options);
  if (!run.annotationErrors.empty()) return run;
  DatasetLoad testLoad = loadDataset(test, markerTakeLoading(options));
  run.testManifest = test;
  run.testFailures = testLoad.failures;
  std::map<std::filesystem::path, std::string> trainFiles;  // file -> training id
  std::set<std::string> trainIds;
  for (const TakeInput& t : run.dataset.takes) {
    trainFiles.emplace(canonicalFile(t.source), t.source.id);
    trainIds.insert(t.source.id);
  }
  std::string both;
  int inBoth = 0;
  for (const TakeInput& t : testLoad.takes) {
    const auto it = trainFiles.find(canonicalFile(t.source));
    if (it == trainFiles.end()) continue;
    if (++inBoth <= 5) {
      both += (both.empty() ? "" : "; ") + it->second + " (" + train.string() +
              ") = " + t.source.id + " (" + test.string() + ")";
    }
  }
  if (inBoth > 0) {
    throw std::invalid_argument(
        std::to_string(inBoth) + " capture" + (inBoth == 1 ? " is" : "s are") +
        " in both the training and the test set, which would score a "
        "take the graphs were fitted on: " +
        both + (inBoth > 5 ? "; ..." : "") + " (remove them from one of the two manifests)");
  }
  for (TakeInput& t : testLoad.takes) {
    // The same relative path in two datasets is two files: keep the ids apart.
    if (trainIds.count(t.source.id) != 0) t.source.id = "test/" + t.source.id;
    run.testCaptures.push_back(t.source.id);
    run.dataset.takes.push_back(std::move(t));
  }
  return run;
}

void runEvaluation(EvaluationRun& run, const EvaluationOptions& requested) {
  // The whole data's analysis and the folds settle the command-dependent defaults alike.
  const EvaluationOptions options = resolvedForEvaluation(requested);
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
  auto evaluate = [&](ClipProvider* provider, const EvaluationOptions& o) {
    return run.testCaptures.empty()
               ? evaluateLeaveOneOut(run.analysis.takes, sources, provider, o)
               : evaluateTestSet(run.analysis.takes, sources, run.testCaptures, provider, o);
  };
  run.result = evaluate(clips.get(), options);
  EvaluationOptions plain = options;
  plain.restAnchors = false;
  plain.synthesiseMotion = false;
  plain.progress = nullptr;
  run.withoutRestAnchors = evaluate(nullptr, plain);
  if (options.analysis.edgeKeys == EdgeKeyRule::Check) {
    // The folds re-assemble their graphs from the analysed takes, so the rule's effect needs
    // no second analysis: only the assembly looks at edge keys.
    EvaluationOptions kept = plain;
    kept.restAnchors = options.restAnchors;
    kept.analysis.edgeKeys = EdgeKeyRule::Keep;
    run.edgeKeysKept = evaluate(nullptr, kept);
  }
  run.evaluated = true;
}

EvaluationRun evaluateDataset(const std::filesystem::path& dataset,
                              const EvaluationOptions& options) {
  EvaluationRun run = loadEvaluation(dataset, options);
  if (run.annotationErrors.empty() && !run.dataset.takes.empty()) runEvaluation(run, options);
  return run;
}

}  // namespace stepgraph::pipeline
