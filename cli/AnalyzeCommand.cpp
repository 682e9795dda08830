// stepgraph analyze MANIFEST_OR_FOLDER --out DIR [--config C] [--no-mirror] [--no-resample]
//                   [--annotations A | --no-annotations] [--json] [--threads N] [--up AXIS]
//                   (or: stepgraph analyze --print-config [--config C])
// The paper's measurement pipeline on a dataset: writes DIR/lookup.json, steps.csv, graphs.csv,
// report.md and clips.bin as one set (outputs.json last). A bad take is reported and skipped.
// The annotations (docs/annotations.md) are --annotations A, else annotations.json beside the
// manifest when there is one. Exit codes: 0 when at least one transition was analysed, 1
// otherwise (nothing is written then: the previous set stays), or when nothing could be read or
// written, or an annotation is wrong (nothing is written either), 2 for usage errors (bad
// options, an unreadable or invalid config file).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <nlohmann/json.hpp>
#include <string>

#include "AnnotationsOption.h"
#include "Commands.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/frontend/Progress.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AnnotationsSummary.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph::cli {

namespace {

struct AnalyzeArgs {
  std::string input;
  std::string out;
  AnalysisFlags analysis;  ///< --config, --no-mirror, --no-resample
  AnnotationsChoice annotations;
  bool json = false;
  bool printConfig = false;
  bool listOptions = false;
  int threads = -1;
  std::optional<UpDirection> up;  ///< --up: for takes whose manifest row gives none
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int runAnalyze(const AnalyzeArgs& args) {
  AnalysisOptions options;
  if (!readAnalysisFlags("analyze", args.analysis, options)) return 2;
  if (args.threads >= 0) options.threads = args.threads;
  if (args.printConfig) {
    std::cout << io::analysisConfigToJson(options);
    return 0;
  }
  if (args.listOptions) {
    std::cout << analysisOptionsMarkdown();
    return 0;
  }

  // The annotations: given, or beside the manifest. A wrong one stops here, before any work.
  const std::filesystem::path annotationsFile = chosenAnnotationsFile(args.annotations, args.input);
  if (!annotationsFile.empty()) {
    if (const int code = readAnnotationsFile("analyze", annotationsFile, options.annotations))
      return code;
  }

  setCurrentFile(args.input);
  TerminalProgress bar("analysing");
  const auto t0 = std::chrono::steady_clock::now();
  pipeline::DatasetAnalysis run;
  try {
    // Each take is loaded and analysed in one task (both cores busy, no motion kept).
    pipeline::DatasetOptions load;
    load.threads = options.threads;
    load.up = args.up;
    load.progress = [&bar](int done, int total) { bar.update(done, total); };
    run = pipeline::analyzeDataset(args.input, options, load);
  } catch (const io::ParseError& e) {
    bar.finish();
    std::cerr << "stepgraph analyze: " << e.what() << "\n";
    return 1;
  } catch (const LimitError& e) {
    // The run's memory (memory_bytes): stopped before the allocation, nothing written.
    bar.finish();
    std::cerr << "stepgraph analyze: " << args.input << ": " << e.what() << "; nothing written\n";
    return 1;
  } catch (const std::bad_alloc&) {
    bar.finish();
    std::cerr << "stepgraph analyze: out of memory analysing " << args.input
              << "; nothing written (the run stops sooner, with a message, under a lower "
                 "--limit memory_bytes=N)\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    // Inconsistent options: they come from the config file when one is given.
    bar.finish();
    std::cerr << "stepgraph analyze: "
              << (args.analysis.config.empty() ? "" : "config " + args.analysis.config + ": ")
              << e.what() << "\n";
    return 2;
  }
  const double totalS = secondsSince(t0);
  bar.finish();
  const pipeline::DatasetLoad& data = run.load;
  AnalysisResult& result = run.result;
  for (const io::LoadFailure& f : data.failures) {
    std::cerr << "stepgraph analyze: skipped: " << f.text() << "\n";
  }
  for (const std::string& w : result.warnings) {
    std::cerr << "stepgraph analyze: skipped: " << w << "\n";
  }
  if (!result.annotationErrors.empty())
    return reportAnnotationErrors("analyze", result.annotations, result.annotationErrors);
  // A run that measured nothing (a typo in the manifest, a dataset not mounted) writes nothing:
  // the previous good set stays for synth, instead of an empty one in its place.
  const bool written = result.transitionsAnalysed > 0;
  if (written) {
    io::ReportContext context;
    context.input = args.input;
    context.failures = data.failures;
    context.ignoredRows = data.ignoredRows;
    context.analysisSeconds = totalS;
    context.configPath = args.analysis.config;
    setCurrentFile(args.out);
    try {
      // No output of the set may replace an input (a take named report.md, --out on the data).
      io::ProtectedInputs inputs;
      pipeline::protectDataset(inputs, data, args.input);
      inputs.addFile(args.analysis.config)
          .addFile(annotationsFile)
          .addTakes(result.table.provenance.takes);
      pipeline::writeAnalysisOutputs(args.out, result, run.clips, context, inputs.list());
    } catch (const std::exception& e) {
      std::cerr << "stepgraph analyze: cannot write the outputs: " << e.what() << "\n";
      return 1;
    }
  }
  int measured = 0, derived = 0, analysed = 0, failed = 0;
  for (const auto& kv : result.table.graphs) (kv.second.derived ? derived : measured)++;
  // A take and its mirrored copy are one capture: the report and the studio count captures,
  // and so does the summary line (the JSON keeps both counts).
  int capturesAnalysed = 0, capturesFailed = 0;
  for (const TakeAnalysis& t : result.takes) {
    (t.failed ? failed : analysed)++;
    if (!t.take.mirrored) (t.failed ? capturesFailed : capturesAnalysed)++;
  }
  const int copiesAnalysed = analysed - capturesAnalysed;
  if (args.json) {
    nlohmann::ordered_json j;
    j["input"] = args.input;
    j["out"] = args.out;
    j["takes_loaded"] = run.loadedTakes;
    j["takes_analysed"] = analysed;             // copies included
    j["captures_analysed"] = capturesAnalysed;  // copies not counted
    j["captures_failed"] = capturesFailed;
    j["load_failures"] = nlohmann::json::array();
    for (const io::LoadFailure& f : data.failures) j["load_failures"].push_back(f.text());
    j["analysis_failures"] = result.warnings;
    j["transitions_analysed"] = result.transitionsAnalysed;
    j["graphs"] = nlohmann::json::array();
    for (const auto& kv : result.table.graphs) {
      j["graphs"].push_back({{"origin", kv.second.origin},
                             {"target", kv.second.target},
                             {"extreme", keyExtremeName(kv.second.extreme)},
                             {"derived", kv.second.derived},
                             {"derived_from_rest", derivedFromRest(kv.second)},
                             {"takes", kv.second.takes.size()},
                             {"steps_before", kv.second.stepsBefore},
                             {"steps_after", kv.second.stepsAfter}});
    }
    j["rest_aliases"] = nlohmann::json::object();
    for (const auto& [pair, servedBy] : result.table.restAliases) {
      j["rest_aliases"][pair.first + ">" + pair.second] = servedBy.first + ">" + servedBy.second;
    }
    j["bounds"] = nlohmann::json::object();
    for (const auto& kv : result.table.bounds) {
      j["bounds"][kv.first] = {kv.second.minMps, kv.second.maxMps};
    }
    j["clips"] = result.table.clips.size();
    if (result.annotations.active()) j["annotations"] = io::annotationsSummaryJson(result);
    j["seconds"] = totalS;
    j["outputs"] = written ? nlohmann::ordered_json{"lookup.json", "steps.csv", "graphs.csv",
                                                    "gait.csv",    "report.md", "clips.bin"}
                           : nlohmann::ordered_json::array();
    std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  } else {
    std::cout << "analysed " << capturesAnalysed << " takes";
    if (copiesAnalysed > 0) std::cout << " and their " << copiesAnalysed << " mirrored copies";
    std::cout << " (" << capturesFailed << " failed, " << data.failures.size()
              << " not loaded): " << result.transitionsAnalysed
              << " take transitions measured (copies included), " << measured
              << " measured graphs, " << derived << " derived"
              << (result.table.restAliases.empty()
                      ? std::string()
                      : ", " + std::to_string(result.table.restAliases.size()) +
                            " served under the other rest label")
              << "; "
              << (written ? "wrote " + args.out +
                                "/{lookup.json,steps.csv,graphs.csv,gait.csv,report.md,"
                                "clips.bin}"
                          : std::string("nothing written"))
              << "\n";
    if (result.annotations.active()) {
      std::cout << "annotations " << io::annotationsSummaryLine(result) << " (report.md, "
                << "\"Annotations applied\")\n";
    }
  }
  if (!written) {
    std::cerr << "stepgraph analyze: no transition was analysed (takes need at least two phases, "
                 "e.g. actions walk>run); nothing written"
              << (std::filesystem::exists(args.out) ? ", " + args.out + " left as it was" : "")
              << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void addAnalyzeCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* cmd = app.add_subcommand(
      "analyze", "Measure the transition graphs of a dataset (manifest TSV or folder)");
  cmd->alias("analyse");
  // input and --out are required unless --print-config (checked in the callback).
  cmd->add_option("input", args->input, "MANIFEST.tsv, or a folder (with or without a manifest)");
  cmd->add_option("--out,-o", args->out,
                  "Output folder (lookup.json, steps.csv, graphs.csv, gait.csv, report.md)");
  addAnalysisFlags(cmd, args->analysis);
  addAnnotationsOptions(cmd, args->annotations);
  addUpOption(cmd, args->up,
              "The takes' up axis where the manifest's up column gives none (default auto: "
              "detected from each take's data, +Y when it does not tell)");
  cmd->add_flag("--json", args->json, "Print a JSON summary on stdout");
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->check(wholeNumber(0));
  cmd->add_flag("--print-config", args->printConfig,
                "Print the effective config (defaults, --config, flags) as JSON and exit");
  cmd->add_flag("--list-options", args->listOptions,
                "Print every analysis option (key, type, default, unit, range, meaning) as a "
                "Markdown table and exit (docs/config.md)");
  cmd->callback([args, &exitCode] {
    if (!args->printConfig && !args->listOptions) {
      if (args->input.empty()) throw CLI::RequiredError("input (MANIFEST_OR_FOLDER)");
      if (args->out.empty()) throw CLI::RequiredError("--out");
    }
    exitCode = runAnalyze(*args);
  });
}

}  // namespace stepgraph::cli
