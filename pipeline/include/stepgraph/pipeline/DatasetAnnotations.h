#pragma once
// Annotations (docs/annotations.md) against a dataset: where the default file lives, and the
// check `stepgraph annotate check` runs without analysing the dataset.

#include <filesystem>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/io/Manifest.h"

namespace stepgraph::pipeline {

/// The annotations file `stepgraph analyze` picks up by default: annotations.json in the
/// manifest's folder (or in the folder given). It may not exist.
std::filesystem::path annotationsBeside(const std::filesystem::path& manifestOrFolder);

/// The annotated takes the dataset does not list, loaded or not (a take that fails to load is
/// reported as such, not as unknown), as analyzeDataset reports them: for callers that load and
/// analyse apart (`stepgraph evaluate`). Reads only the manifest; throws like planDataset.
std::vector<AnnotationError> unknownAnnotatedTakes(const std::filesystem::path& manifestOrFolder,
                                                   const Annotations& annotations);

struct AnnotationCheck {
  std::string dataset;   ///< the manifest (or folder) checked against
  int datasetTakes = 0;  ///< takes the dataset lists
  /// Unknown takes first, then per annotated take the edits that match nothing or lie outside
  /// its frames (as the analysis would report them).
  std::vector<AnnotationError> errors;
  /// Annotated takes that could not be loaded: their edits could not be checked.
  std::vector<io::LoadFailure> failures;
  /// The annotated takes with contact edits, analysed with them (take, then mirrored copy):
  /// what each edit does to their steps.
  std::vector<TakeAnalysis> edited;
  bool ok() const { return errors.empty() && failures.empty(); }
};

/// Checks `options.annotations` against the dataset without analysing it: the take keys
/// against the manifest's rows, and the contact edits of each annotated take against the
/// contacts detected with `options` (only those takes are loaded). Throws like planDataset.
AnnotationCheck checkAnnotations(const std::filesystem::path& manifestOrFolder,
                                 const AnalysisOptions& options);

}  // namespace stepgraph::pipeline
