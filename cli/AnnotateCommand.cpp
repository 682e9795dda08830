// stepgraph annotate check FILE MANIFEST_OR_FOLDER [--config C] [--no-resample] [--no-mirror]
//                                                 [--json]
// Validates an annotations file (docs/annotations.md) against a dataset without analysing it:
// the schema, every key and value, the take keys against the manifest's rows, and each contact
// edit against the contacts detected on its take (only the annotated takes are loaded). Prints
// what each edit does to its take's steps, so the analyst sees the effect before a full run.
// Exit codes: 0 when the file is valid, 1 when it is not (every problem is printed, with the
// JSON path), 2 for usage errors.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "AnnotationsOption.h"
#include "Commands.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/pipeline/DatasetAnnotations.h"

namespace stepgraph::cli {

namespace {

struct AnnotateArgs {
  std::string file;
  std::string dataset;
  AnalysisFlags analysis;  ///< --config, --no-mirror, --no-resample
  bool json = false;
};

std::string editText(const AppliedContactEdit& a, const SourceFrames& frames) {
  const ContactEdit& e = a.edit;
  std::string text = footName(e.foot);
  if (e.kind == ContactEdit::Kind::Remove) {
    int first = 0, last = 0;
    frames.toFileRange(a.firstFrame, a.lastFrame, first, last);
    text += " remove_at_frame " + std::to_string(e.atFrame) + ": removes the detected contact " +
            std::to_string(first) + "-" + std::to_string(last);
  } else {
    text += " on_frame " + std::to_string(e.onFrame) + " off_frame " + std::to_string(e.offFrame) +
            ": sets a contact";
    if (!a.replaced.empty()) {
      text += ", replacing";
      for (const ContactInterval& c : a.replaced) {
        int first = 0, last = 0;
        frames.toFileRange(c.first, c.last, first, last);
        text += " " + std::to_string(first) + "-" + std::to_string(last);
      }
    }
  }
  return text + "; " + std::to_string(a.stepsBefore.size()) + " step" +
         (a.stepsBefore.size() == 1 ? "" : "s") + " changed into " +
         std::to_string(a.stepsAfter.size());
}

int runCheck(const AnnotateArgs& args) {
  AnalysisOptions options;
  if (!readAnalysisFlags("annotate", args.analysis, options)) return 2;
  io::AnnotationsRead read;
  try {
    read = io::readAnnotations(args.file);
  } catch (const io::ParseError& e) {
    std::cerr << "stepgraph annotate: " << e.what() << "\n";
    return 1;
  }
  std::vector<AnnotationError> errors = read.errors;
  options.annotations = read.annotations;
  pipeline::AnnotationCheck check;
  if (read.ok()) {
    // Checking the edits against the dataset is meaningful only for a well-formed file.
    try {
      check = pipeline::checkAnnotations(args.dataset, options);
    } catch (const std::exception& e) {
      std::cerr << "stepgraph annotate: " << e.what() << "\n";
      return 1;
    }
    errors.insert(errors.end(), check.errors.begin(), check.errors.end());
  }
  const Annotations& a = options.annotations;
  printAnnotationErrors("annotate", a, errors);
  for (const io::LoadFailure& f : check.failures)
    std::cerr << "stepgraph annotate: cannot check an annotated take: " << f.text() << "\n";
  const bool ok = errors.empty() && check.failures.empty();

  if (args.json) {
    nlohmann::ordered_json j;
    j["file"] = args.file;
    j["sha256"] = a.sha256;
    j["dataset"] = check.dataset;
    j["dataset_takes"] = check.datasetTakes;
    j["ok"] = ok;
    j["errors"] = nlohmann::json::array();
    for (const AnnotationError& e : errors)
      j["errors"].push_back({{"path", e.where}, {"message", e.message}});
    j["takes"] = nlohmann::json::array();
    for (const TakeAnalysis& t : check.edited) {
      if (t.take.mirrored) continue;
      j["takes"].push_back({{"take", t.take.id},
                            {"steps_detected", t.stepsWithoutEdits},
                            {"steps_with_edits", t.steps.steps.size()}});
    }
    std::cout << j.dump(2) << "\n";
    return ok ? 0 : 1;
  }
  int excluded = 0, edits = 0, labels = 0;
  for (const auto& kv : a.takes) {
    excluded += kv.second.excludeReason.has_value();
    edits += static_cast<int>(kv.second.contacts.size());
    labels += kv.second.labels.has_value();
  }
  std::cout << args.file << ": " << a.takes.size() << " take" << (a.takes.size() == 1 ? "" : "s")
            << " annotated (" << excluded << " excluded, " << edits << " contact edit"
            << (edits == 1 ? "" : "s") << ", " << labels << " label override"
            << (labels == 1 ? "" : "s") << "); SHA-256 " << a.sha256 << "\n";
  if (!check.dataset.empty()) {
    std::cout << "checked against " << check.dataset << " (" << check.datasetTakes
              << " takes, without analysing it)\n";
  }
  for (const TakeAnalysis& t : check.edited) {
    if (t.take.mirrored) continue;
    std::cout << "  " << t.take.id << ": " << t.stepsWithoutEdits << " steps detected, "
              << t.steps.steps.size() << " with the edits\n";
    for (const AppliedContactEdit& e : t.contactEdits)
      std::cout << "    " << e.edit.where << ": " << editText(e, t.sourceFrames) << "\n";
  }
  std::cout << (ok ? "ok: the annotations are valid for this dataset\n"
                   : "not valid: " + std::to_string(errors.size() + check.failures.size()) +
                         " problem(s), listed above\n");
  return ok ? 0 : 1;
}

}  // namespace

void addAnnotateCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("annotate", "Work with annotations files (docs/annotations.md)");
  cmd->require_subcommand(1);
  auto args = std::make_shared<AnnotateArgs>();
  auto* check = cmd->add_subcommand(
      "check", "Validate an annotations file against a dataset, without analysing it");
  check->add_option("file", args->file, "The annotations file (JSON)")->required();
  check->add_option("dataset", args->dataset, "MANIFEST.tsv, or a folder")->required();
  // Edits are matched against the contacts the analysis with these options detects.
  addAnalysisFlags(check, args->analysis);
  check->add_flag("--json", args->json, "Print the result as JSON on stdout");
  check->callback([args, &exitCode] { exitCode = runCheck(*args); });
}

}  // namespace stepgraph::cli
