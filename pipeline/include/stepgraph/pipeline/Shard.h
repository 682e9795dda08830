#pragma once
// A dataset analysed as N independent jobs (docs/sharding.md). Each take's analysis is
// independent of the others and the table is assembled from per-take records, so
// `analyze --shard I/N` analyses only the takes whose plan index is I modulo N and writes a
// shard folder (shard.json, takes.bin: the records, clips.bin: the takes' clip blocks) as one
// output set; `stepgraph merge` checks that its folders are the N shards of one run and
// assembles their records, in plan order, into the DatasetAnalysis a one-process analyze gives,
// which writeAnalysisOutputs then writes as analyze writes it.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ShardManifest.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {

/// Which share of the takes a run analyses: plan index % count == index.
struct ShardSpec {
  int index = 0;  ///< 0-based, as a Slurm array's task ids (--array=0-(N-1))
  int count = 1;
  bool holds(int job) const { return job % count == index; }
};
/// "I/N" with 0 <= I < N. Throws std::invalid_argument saying what was expected.
ShardSpec parseShardSpec(std::string_view text);

/// Shards that do not make one run (missing, given twice, of another corpus or config), or a
/// folder that is no shard: the message names the folder(s).
class ShardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a shard was run, beyond its analysis options: what the merged report and provenance
/// name as a one-process analyze would.
struct ShardRun {
  std::string input;                      ///< the dataset argument, as given
  std::string configPath;                 ///< --config as given; empty: none
  std::filesystem::path annotationsFile;  ///< the annotations read; empty: none
  std::optional<UpDirection> up;          ///< --up
};

/// The fingerprint of a run (io::ShardManifest::fingerprint): the dataset's plan (each planned
/// take's id, path, size and modification time, the manifest's bytes), the analysis options
/// (threads aside: they do not change results), the annotations' SHA-256 and --up. Throws like
/// planDataset.
std::string shardFingerprint(const std::filesystem::path& manifestOrFolder,
                             const AnalysisOptions& analysis, const ShardRun& run);

struct ShardAnalysis {
  DatasetTakes takes;
  io::ShardManifest manifest;
};
/// Analyses the shard's takes (analyzeDatasetTakes) and describes them. Throws like
/// analyzeDataset.
ShardAnalysis analyzeShard(const std::filesystem::path& manifestOrFolder, const ShardSpec& shard,
                           const AnalysisOptions& analysis, const ShardRun& run,
                           const DatasetOptions& options = {});
/// Writes the shard folder as one set (io::writeFileSet): shard.json, takes.bin, clips.bin
/// (every analysed take's block, copied from the spool). None may replace one of `inputs`.
/// Throws io::OutputError.
void writeShard(const std::filesystem::path& dir, const ShardAnalysis& shard,
                const io::InputList& inputs = {});

struct MergedShards {
  DatasetAnalysis run;                    ///< as analyzeDataset gives it for the whole dataset
  io::ReportContext context;              ///< the shards' input, config, failures; their time
  AnalysisOptions options;                ///< as the shards ran
  ShardRun how;                           ///< as the shards recorded it
  std::vector<io::ShardManifest> shards;  ///< in shard order
};
/// Reads the N shard folders of one run (any order) and assembles them. Throws ShardError for
/// folders that are not the N shards of one run, io::ParseError for a damaged file (naming it).
MergedShards mergeShards(const std::vector<std::filesystem::path>& dirs);

}  // namespace stepgraph::pipeline
