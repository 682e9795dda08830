// stepgraph merge DIR... --out OUT [--json]
// Assembles the N shard folders of one `stepgraph analyze --shard I/N` run (docs/sharding.md)
// into the output set a one-process analyze of the same dataset writes (lookup.json, steps.csv,
// graphs.csv, gait.csv, report.md, clips.bin; outputs.json last), through the same writer.
// Exit codes as analyze's: 0 written, 1 folders that are not the N shards of one run (missing,
// given twice, of another dataset or config), a damaged file, nothing measured, an annotation
// error or a failed write (nothing is written then), 2 usage errors.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "AnalysisOutcome.h"
#include "Commands.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/pipeline/Shard.h"

namespace stepgraph::cli {

namespace {

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out;
  bool json = false;
};

int runMerge(const MergeArgs& args) {
  std::vector<std::filesystem::path> dirs(args.shards.begin(), args.shards.end());
  pipeline::MergedShards merged;
  try {
    merged = pipeline::mergeShards(dirs);
  } catch (const pipeline::ShardError& e) {
    std::cerr << "stepgraph merge: " << e.what() << "; nothing written\n";
    return 1;
  } catch (const io::ParseError& e) {
    std::cerr << "stepgraph merge: " << e.what() << "; nothing written\n";
    return 1;
  } catch (const io::OutputError& e) {
    // The merged clip spool (a full disk in TMPDIR).
    std::cerr << "stepgraph merge: cannot write the outputs: " << e.what() << "; nothing written\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "stepgraph merge: " << e.what() << "; nothing written\n";
    return 1;
  }
  // What the shards read and the shard folders themselves: no output may replace them.
  io::ProtectedInputs inputs;
  pipeline::protectDataset(inputs, merged.run.load, merged.how.input);
  inputs.addFile(merged.how.configPath)
      .addFile(merged.how.annotationsFile)
      .addTakes(merged.run.result.table.provenance.takes);
  // The shard folders' files by name: an --out on a shard folder would switch its set away.
  for (const std::filesystem::path& dir : dirs) {
    inputs.addFile(dir);
    for (const char* name :
         {io::kShardManifestFileName, io::kTakeRecordsFileName, io::kClipDatabaseFileName})
      inputs.addFile(dir / name);
  }
  return finishAnalysis(
      {"merge", merged.how.input, args.out, args.json, merged.context.analysisSeconds}, merged.run,
      merged.context, inputs);
}

}  // namespace

void addMergeCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand(
      "merge", "Assemble the shard folders of `analyze --shard I/N` into analyze's output set");
  cmd->add_option("shards", args->shards,
                  "The N shard folders (any order), e.g. out/shard-0 out/shard-1 out/shard-2")
      ->required();
  cmd->add_option("--out,-o", args->out,
                  "Output folder (lookup.json, steps.csv, graphs.csv, gait.csv, report.md, "
                  "clips.bin: what a one-process analyze writes)")
      ->required();
  cmd->add_flag("--json", args->json, "Print analyze's JSON summary on stdout");
  cmd->callback([args, &exitCode] { exitCode = runMerge(*args); });
}

}  // namespace stepgraph::cli
