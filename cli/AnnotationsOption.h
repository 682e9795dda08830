#pragma once
// The annotations a dataset command reads (docs/annotations.md): `--annotations A`, else
// annotations.json beside the manifest when there is one, or none with `--no-annotations`.
// `analyze` and `evaluate` share these options so that both measure the same corrected data.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Annotations.h"

namespace stepgraph::cli {

struct AnnotationsChoice {
  std::string path;   ///< --annotations (empty: the file beside the dataset, if any)
  bool none = false;  ///< --no-annotations
};

/// Adds --annotations and --no-annotations (exclusive) to `cmd`.
void addAnnotationsOptions(CLI::App* cmd, AnnotationsChoice& choice);

/// The annotations file the choice names for `dataset` (a manifest or a folder), or an empty
/// path when none applies.
std::filesystem::path chosenAnnotationsFile(const AnnotationsChoice& choice,
                                            const std::filesystem::path& dataset);

/// Reads `file` into `out`. Returns 0, or 1 after printing, as `stepgraph COMMAND: ...`, every
/// error with its JSON path (or the file's parse error with its line).
int readAnnotationsFile(const char* command, const std::filesystem::path& file, Annotations& out);

/// Prints annotation errors on stderr, each made printable, the first 50 (and how many more).
void printAnnotationErrors(const char* command, const Annotations& annotations,
                           const std::vector<AnnotationError>& errors);

/// Prints the errors an analysis found in its annotations (edits that match nothing, takes the
/// dataset does not hold) and returns 1: results that ignore part of the annotations would pass
/// for corrected ones, so the caller writes nothing.
int reportAnnotationErrors(const char* command, const Annotations& annotations,
                           const std::vector<AnnotationError>& errors);

}  // namespace stepgraph::cli
