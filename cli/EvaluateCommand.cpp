// stepgraph evaluate: held-out evaluation of the synthesis' velocity profiles against the
// real transition takes of a dataset, written as a Markdown report (docs/evaluation.md) and,
// optionally, JSON (schema stepgraph.evaluation/3, documented in the report):
//   stepgraph evaluate ../shared/mocap/MANIFEST.tsv --out docs/evaluation.md [--json F]
//                      [--folds participant|capture] [--reproducible]
//                      [--no-motion] [--config C] [--no-mirror] [--no-resample]
//                      [--annotations A | --no-annotations]
//   stepgraph evaluate --train MANIFEST --test MANIFEST --out R.md   (fit on one, score the other)
// The annotations (docs/annotations.md) are read as `analyze` reads them: excluded takes are
// neither held out nor in any fold's graph, and contact edits change the steps compared.
// Exit codes: 0 when at least one fold was counted, 1 when none could be, 2 usage error.
// The command parses and prints: the run is pipeline/Evaluation.h, the report
// io/EvaluationReport.h.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "AnnotationsOption.h"
#include "Commands.h"
#include "stepgraph/frontend/Progress.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/EvaluationReport.h"
#include "stepgraph/pipeline/Evaluation.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph::cli {

namespace {

struct EvaluateArgs {
  std::string dataset, out, json;
  std::string train, test;            // --train/--test instead of the one dataset
  std::string folds = "participant";  // participant | capture
  bool noMotion = false;
  bool reproducible = false;
  AnalysisFlags analysis;  ///< --config, --no-mirror, --no-resample, as `analyze` reads them
  AnnotationsChoice annotations;
  std::string command;  // as typed, for the report
};

int runEvaluate(const EvaluateArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  EvaluationOptions options;
  if (!readAnalysisFlags("evaluate", args.analysis, options.analysis)) return 2;
  options.synthesiseMotion = !args.noMotion;
  options.foldUnit = args.folds == "capture" ? FoldUnit::Capture : FoldUnit::Participant;
  const bool trainTest = !args.train.empty();
  if (trainTest == !args.dataset.empty() || args.train.empty() != args.test.empty()) {
    std::cerr << "stepgraph evaluate: give either a dataset or both --train and --test\n";
    return 2;
  }
  const std::string dataset = trainTest ? args.train : args.dataset;
  const std::filesystem::path annotationsFile = chosenAnnotationsFile(args.annotations, dataset);
  if (!annotationsFile.empty()) {
    if (const int code =
            readAnnotationsFile("evaluate", annotationsFile, options.analysis.annotations))
      return code;
  }
  pipeline::EvaluationRun run;
  setCurrentFile(dataset);
  try {
    run = trainTest ? pipeline::loadTrainTestEvaluation(args.train, args.test, options)
                    : pipeline::loadEvaluation(dataset, options);
    if (!run.annotationErrors.empty())
      return reportAnnotationErrors("evaluate", options.analysis.annotations, run.annotationErrors);
    // Neither report may replace the manifest, a take, the annotations or the other report.
    io::ProtectedInputs inputs;
    pipeline::protectDataset(inputs, run.dataset, dataset);
    inputs.addFile(args.test).addFile(args.analysis.config).addFile(annotationsFile);
    io::refuseOverwritingInputs({{"--out", args.out}, {"--json", args.json}}, inputs.list());
  } catch (const std::exception& e) {
    std::cerr << "stepgraph evaluate: " << e.what() << "\n";
    return 1;
  }
  for (const auto& f : run.dataset.failures) std::cerr << "warning: " << f.text() << "\n";
  for (const auto& f : run.testFailures) std::cerr << "warning: " << f.text() << "\n";
  if (run.dataset.takes.empty()) {
    std::cerr << "stepgraph evaluate: " << dataset << " holds no take that loaded\n";
    return 1;
  }
  if (trainTest && run.testCaptures.empty()) {
    std::cerr << "stepgraph evaluate: " << args.test << " holds no take that loaded\n";
    return 1;
  }
  TerminalProgress progress("evaluating captures");
  options.progress = [&progress](int done, int total) { progress.update(done, total); };
  try {
    pipeline::runEvaluation(run, options);
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "stepgraph evaluate: " << e.what() << "\n";
    return 1;
  }
  progress.finish();
  if (!run.annotationErrors.empty())
    return reportAnnotationErrors("evaluate", run.analysis.annotations, run.annotationErrors);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::EvaluationReportContext context;
  context.command = args.command;
  context.seconds = seconds;
  context.reproducible = args.reproducible;
  context.edgeKeysKept = &run.edgeKeysKept;
  context.loadedTakes = static_cast<int>(run.dataset.takes.size());
  context.failures = run.dataset.failures;
  context.failures.insert(context.failures.end(), run.testFailures.begin(), run.testFailures.end());
  try {
    io::writeFileAtomic(
        args.out,
        io::withHandWrittenPart(io::evaluationMarkdown(run.result, options, &run.withoutRestAnchors,
                                                       run.analysis, context),
                                args.out));
    if (!args.json.empty())
      io::writeFileAtomic(args.json, io::evaluationJson(run.result, options, run.analysis));
  } catch (const std::exception& e) {
    std::cerr << "stepgraph evaluate: " << e.what() << "\n";
    return 1;
  }
  std::cout << io::evaluationSummary(run.result, options, seconds,
                                     args.out + (args.json.empty() ? "" : " and " + args.json));
  const int counted = run.countedFolds();
  if (counted == 0) {
    std::cerr << "stepgraph evaluate: no fold of " << (trainTest ? args.test : dataset)
              << " could be counted (a fold needs a transition take whose graph remains "
                 "without it, with at least one interior step)\n";
  }
  return counted > 0 ? 0 : 1;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* cmd = app.add_subcommand(
      "evaluate",
      "Held-out evaluation: does the transition graph predict a held-out real take's "
      "per-step velocities better than the baselines built from the training takes? (Markdown "
      "report)");
  cmd->add_option("dataset", args->dataset, "Manifest (.tsv) or folder of takes")
      ->check(CLI::ExistingPath);
  cmd->add_option("--train", args->train,
                  "Fit on this manifest or folder (with --test instead of a dataset)")
      ->check(CLI::ExistingPath);
  cmd->add_option("--test", args->test,
                  "Score the takes of this manifest or folder against one analysis of --train "
                  "(no refitting; a capture in both is refused)")
      ->check(CLI::ExistingPath);
  cmd->add_option("--folds", args->folds,
                  "What a fold holds out: every capture of one participant (default) or one "
                  "capture")
      ->check(CLI::IsMember({"participant", "capture"}));
  cmd->add_flag("--reproducible", args->reproducible,
                "Leave the date and the run times out of the report, so that a rerun on the "
                "same data writes the same file");
  cmd->add_option("--out", args->out, "Markdown report to write (e.g. docs/evaluation.md)")
      ->required();
  cmd->add_option("--json", args->json,
                  std::string("Also write every fold's numbers as JSON (schema ") +
                      io::kEvaluationSchema + ")");
  cmd->add_flag("--no-motion", args->noMotion,
                "Compare velocity profiles only (skip motion synthesis and its metrics)");
  addAnalysisFlags(cmd, args->analysis);
  addAnnotationsOptions(cmd, args->annotations);
  cmd->callback([args, &exitCode] {
    args->command =
        "./build/cli/stepgraph evaluate " +
        (args->train.empty() ? args->dataset : "--train " + args->train + " --test " + args->test) +
        (args->folds == "participant" ? "" : " --folds " + args->folds) + " --out " + args->out +
        (args->json.empty() ? "" : " --json " + args->json) +
        (args->noMotion ? " --no-motion" : "") + (args->reproducible ? " --reproducible" : "") +
        (args->analysis.config.empty() ? "" : " --config " + args->analysis.config) +
        (args->analysis.noMirror ? " --no-mirror" : "") +
        (args->analysis.noResample ? " --no-resample" : "") +
        (args->annotations.path.empty() ? "" : " --annotations " + args->annotations.path) +
        (args->annotations.none ? " --no-annotations" : "");
    exitCode = runEvaluate(*args);
  });
}

}  // namespace stepgraph::cli
