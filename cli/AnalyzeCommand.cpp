// stepgraph analyze MANIFEST_OR_FOLDER --out DIR [--config C] [--no-mirror] [--no-resample]
//                   [--annotations A | --no-annotations] [--json] [--threads N] [--up AXIS]
//                   [--shard I/N]
//                   (or: stepgraph analyze --print-config [--config C])
// The paper's measurement pipeline on a dataset: writes DIR/lookup.json, steps.csv, graphs.csv,
// report.md and clips.bin as one set (outputs.json last). A bad take is reported and skipped.
// The annotations (docs/annotations.md) are --annotations A, else annotations.json beside the
// manifest when there is one. Exit codes: 0 when at least one transition was analysed, 1
// otherwise (nothing is written then: the previous set stays), or when nothing could be read or
// written, or an annotation is wrong (nothing is written either), 2 for usage errors (bad
// options, an unreadable or invalid config file). With --shard I/N it analyses only its share of
// the takes and writes a shard folder instead (shard.json, takes.bin, clips.bin; exit 0 once
// written), which `stepgraph merge` assembles with the other shards (MergeCommand.cpp).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <nlohmann/json.hpp>
#include <string>

#include "AnalysisOutcome.h"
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
#include "stepgraph/pipeline/Shard.h"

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
  /// --shard I/N: only the takes whose plan index is I modulo N, into a shard folder for
  /// `stepgraph merge` (a command flag, not an analysis option: it changes no result).
  std::optional<pipeline::ShardSpec> shard;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A shard writes its folder whatever it measured (one shard may hold no transition: the merge
// decides what the run measured); its takes that failed are reported as analyze reports them.
int finishShard(const AnalyzeArgs& args, const pipeline::ShardAnalysis& shard,
                const std::filesystem::path& annotationsFile) {
  const io::ShardManifest& m = shard.manifest;
  std::vector<std::string> failures;
  for (const io::LoadFailure& f : m.planFailures) failures.push_back(f.text());
  std::vector<TakeSource> sources;
  for (const io::TakeRecord& r : shard.takes.records) {
    if (r.failure) failures.push_back(r.failure->text());
    if (r.source) sources.push_back(*r.source);
  }
  for (const std::string& f : failures) std::cerr << "stepgraph analyze: skipped: " << f << "\n";
  io::ProtectedInputs inputs;
  pipeline::protectDataset(inputs, shard.takes.load, args.input);
  inputs.addFile(args.analysis.config).addFile(annotationsFile).addTakes(sources);
  setCurrentFile(args.out);
  try {
    pipeline::writeShard(args.out, shard, inputs.list());
  } catch (const std::exception& e) {
    std::cerr << "stepgraph analyze: cannot write the shard: " << e.what() << "\n";
    return 1;
  }
  const std::string shardName = std::to_string(m.index) + "/" + std::to_string(m.count);
  if (args.json) {
    nlohmann::ordered_json j;
    j["input"] = args.input;
    j["out"] = args.out;
    j["shard"] = m.index;
    j["of"] = m.count;
    j["planned_takes"] = m.plannedTakes;
    j["takes"] = m.takes.size();
    j["takes_loaded"] = sources.size();
    j["load_failures"] = failures;
    j["seconds"] = m.seconds;
    j["outputs"] = {io::kShardManifestFileName, io::kTakeRecordsFileName, "clips.bin"};
    std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  } else {
    std::cout << "shard " << shardName << ": analysed " << sources.size() << " of its "
              << m.takes.size() << " takes (" << m.plannedTakes << " planned, "
              << m.takes.size() - sources.size() << " not loaded); wrote " << args.out
              << "/{shard.json,takes.bin,clips.bin} (`stepgraph merge` assembles the " << m.count
              << " shards)\n";
  }
  return 0;
}

// Runs the analysis `work`, turning what it throws into the command's message and exit code
// (nothing is written then); 0 when it returned.
template <typename Work>
int guardedAnalysis(const AnalyzeArgs& args, TerminalProgress& bar, Work work) {
  try {
    work();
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
  } catch (const io::OutputError& e) {
    // The clip database's spool (a full disk): the outputs cannot be written; the previous set
    // stays as it was.
    bar.finish();
    std::cerr << "stepgraph analyze: cannot write the outputs: " << e.what()
              << "; nothing written\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    // Inconsistent options: they come from the config file when one is given.
    bar.finish();
    std::cerr << "stepgraph analyze: "
              << (args.analysis.config.empty() ? "" : "config " + args.analysis.config + ": ")
              << e.what() << "\n";
    return 2;
  }
  return 0;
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
    std::cout << optionsReferenceMarkdown();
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
  // Each take is loaded and analysed in one task (both cores busy, no motion kept).
  pipeline::DatasetOptions load;
  load.threads = options.threads;
  load.up = args.up;
  load.progress = [&bar](int done, int total) { bar.update(done, total); };
  if (args.shard) {
    const pipeline::ShardRun how{args.input, args.analysis.config, annotationsFile, args.up};
    std::optional<pipeline::ShardAnalysis> shard;
    if (const int code = guardedAnalysis(args, bar, [&] {
          shard = pipeline::analyzeShard(args.input, *args.shard, options, how, load);
        }))
      return code;
    bar.finish();
    return finishShard(args, *shard, annotationsFile);
  }
  pipeline::DatasetAnalysis run;
  if (const int code = guardedAnalysis(
          args, bar, [&] { run = pipeline::analyzeDataset(args.input, options, load); }))
    return code;
  const double totalS = secondsSince(t0);
  bar.finish();
  io::ReportContext context;
  context.input = args.input;
  context.failures = run.load.failures;
  context.ignoredRows = run.load.ignoredRows;
  context.analysisSeconds = totalS;
  context.configPath = args.analysis.config;
  io::ProtectedInputs inputs;
  pipeline::protectDataset(inputs, run.load, args.input);
  inputs.addFile(args.analysis.config)
      .addFile(annotationsFile)
      .addTakes(run.result.table.provenance.takes);
  return finishAnalysis({"analyze", args.input, args.out, args.json, totalS}, run, context, inputs);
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
                  "Output folder (lookup.json, steps.csv, graphs.csv, gait.csv, report.md; with "
                  "--shard: shard.json, takes.bin, clips.bin)");
  addAnalysisFlags(cmd, args->analysis);
  addAnnotationsOptions(cmd, args->annotations);
  addUpOption(cmd, args->up,
              "The takes' up axis where the manifest's up column gives none (default auto: "
              "detected from each take's data, +Y when it does not tell)");
  cmd->add_flag("--json", args->json, "Print a JSON summary on stdout");
  cmd->add_option_function<std::string>(
         "--shard",
         [args](const std::string& text) { args->shard = pipeline::parseShardSpec(text); },
         "Analyse only shard I of N (0-based: the takes whose manifest row index is I modulo "
         "N) into a shard folder for `stepgraph merge` (docs/sharding.md)")
      ->type_name("I/N")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              pipeline::parseShardSpec(text);
              return {};
            } catch (const std::invalid_argument& e) {
              return e.what();
            }
          },
          "I/N"));
  // Not given (-1): the config file's analysis.threads, else the table's default.
  const OptionSpec& threads = option("analysis.threads");
  cmd->add_option(threads.flag, args->threads, tableHelp(threads))
      ->type_name("INT")
      ->check(tableCheck(threads));
  cmd->add_flag("--print-config", args->printConfig,
                "Print the effective config (defaults, --config, flags) as JSON and exit");
  cmd->add_flag("--list-options", args->listOptions,
                "Print every option of the option table (key, type, default, unit, range, "
                "meaning) as the Markdown of docs/config.md's reference and exit");
  cmd->callback([args, &exitCode] {
    if (!args->printConfig && !args->listOptions) {
      if (args->input.empty()) throw CLI::RequiredError("input (MANIFEST_OR_FOLDER)");
      if (args->out.empty()) throw CLI::RequiredError("--out");
    }
    exitCode = runAnalyze(*args);
  });
}

}  // namespace stepgraph::cli
