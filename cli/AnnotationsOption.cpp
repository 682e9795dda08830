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

}  // namespace stepgraph::cli
