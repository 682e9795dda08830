#include "AnnotationsOption.h"

#include <iostream>
#include <system_error>

#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SafeText.h"
#include "stepgraph/pipeline/DatasetAnnotations.h"

namespace stepgraph::cli {

void addAnnotationsOptions(CLI::App* cmd, AnnotationsChoice& choice) {
  auto* file = cmd->add_option(
      "--annotations", choice.path,
      "Annotations file (docs/annotations.md; default: annotations.json beside the manifest)");
  cmd->add_flag("--no-annotations", choice.none, "Ignore annotations.json beside the manifest")
      ->excludes(file);
}

std::filesystem::path chosenAnnotationsFile(const AnnotationsChoice& choice,
                                            const std::filesystem::path& dataset) {
  if (!choice.path.empty()) return choice.path;
  if (choice.none) return {};
  const std::filesystem::path beside = pipeline::annotationsBeside(dataset);
  std::error_code ec;
  return std::filesystem::exists(beside, ec) ? beside : std::filesystem::path();
}

int readAnnotationsFile(const char* command, const std::filesystem::path& file, Annotations& out) {
  try {
    io::AnnotationsRead read = io::readAnnotations(file);
    if (!read.ok()) return reportAnnotationErrors(command, read.annotations, read.errors);
    out = std::move(read.annotations);
    return 0;
  } catch (const io::ParseError& e) {
    std::cerr << "stepgraph " << command << ": annotations: " << e.what() << "\n";
    return 1;
  }
}

void printAnnotationErrors(const char* command, const Annotations& annotations,
                           const std::vector<AnnotationError>& errors) {
  // The first ones, each made printable: a file of 100,000 unknown takes is told in a page
  // (every one of them is in `annotate check --json`).
  constexpr size_t kShown = 50;
  for (size_t i = 0; i < errors.size() && i < kShown; ++i) {
    std::cerr << "stepgraph " << command << ": "
              << io::printable(annotationErrorText(annotations, errors[i])) << "\n";
  }
  if (errors.size() > kShown) {
    std::cerr << "stepgraph " << command << ": ... and " << errors.size() - kShown
              << " more annotation errors\n";
  }
}

int reportAnnotationErrors(const char* command, const Annotations& annotations,
                           const std::vector<AnnotationError>& errors) {
  printAnnotationErrors(command, annotations, errors);
  std::cerr << "stepgraph " << command << ": " << errors.size() << " annotation error"
            << (errors.size() == 1 ? "" : "s")
            << ": nothing written (fix the file, check it with `stepgraph annotate check`, or "
               "run with --no-annotations)\n";
  return 1;
}

namespace {

/// What the annotations did, counted on the originals (a mirrored copy repeats its take).
struct AnnotationsEffect {
  int excludedTakes = 0, contactEdits = 0, editedSteps = 0, labelOverrides = 0;
};

AnnotationsEffect effectOf(const AnalysisResult& result) {
  AnnotationsEffect e;
  for (const TakeAnalysis& t : result.takes) {
    if (t.take.mirrored) continue;
    e.excludedTakes += t.excluded;
    e.contactEdits += static_cast<int>(t.contactEdits.size());
    e.labelOverrides += t.labelsFromAnnotations;
    for (const Step& s : t.steps.steps) e.editedSteps += s.edited;
  }
  return e;
}

}  // namespace

nlohmann::ordered_json annotationsSummary(const AnalysisResult& result) {
  const AnnotationsEffect e = effectOf(result);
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
  const AnnotationsEffect e = effectOf(result);
  auto count = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  return result.annotations.source + ": " +
         count(e.excludedTakes, "take excluded", "takes excluded") + ", " +
         count(e.contactEdits, "contact edit", "contact edits") + " (" +
         count(e.editedSteps, "step edited", "steps edited") + "), " +
         count(e.labelOverrides, "label override", "label overrides");
}

}  // namespace stepgraph::cli
