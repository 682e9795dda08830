#pragma once
// What a command writes and what it must not overwrite. Every command that writes (analyze,
// synth, evaluate, render, the studio's exports) names what it read here, kind by kind, and
// refuses an output that would replace any of it (a take named report.md, --out on the data,
// a report over the table): one list, built the same way everywhere (docs/reliability.md).
// And the one writer of an analysis' output set (lookup.json, the CSVs, report.md, clips.bin).

#include <filesystem>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/ClipDatabase.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ProtectedInputs.h"

namespace stepgraph::pipeline {

struct DatasetAnalysis;
struct DatasetLoad;
class Session;

/// The files a command read, which none of its outputs may replace: the pipeline's builder on
/// top of the one list, io::ProtectedInputs (paths, the takes' recorded identities, their
/// paths as the dataset names them), for what the pipeline knows (datasets, sessions).
class ProtectedInputs {
 public:
  /// A file or folder named on the command line (the dataset argument, --config,
  /// --annotations, --overlay); an empty path is none.
  ProtectedInputs& file(const std::filesystem::path& path);
  /// A take's files: the motion file, and an .amc's .asf skeleton.
  ProtectedInputs& take(const TakeSource& source);
  /// A dataset as loaded or planned: its manifest, `takes` (each take's files) and the files
  /// that failed to load.
  ProtectedInputs& dataset(const DatasetLoad& load, const std::vector<TakeSource>& takes);
  /// A lookup table read from `tablePath`: the table, the clip database of its set (in
  /// `setFolder`, where it was read from, or beside the table) and the takes it names.
  ProtectedInputs& table(const std::filesystem::path& tablePath, const LookupTable& table,
                         const std::filesystem::path& setFolder = {});
  /// A session: what was opened, the manifests it read, its takes and the files that failed.
  ProtectedInputs& session(const Session& session);

  const io::InputList& list() const { return inputs_.list(); }
  /// Throws io::OutputError when one of `outputs` is one of the inputs (the same file, however
  /// spelled) or two outputs are the same file; empty outputs are ignored.
  void refuse(const std::vector<io::NamedPath>& outputs) const;

 private:
  io::ProtectedInputs inputs_;
};

/// What `stepgraph analyze --out DIR` writes, as one set (io::writeFileSet: every file staged
/// before any is renamed, DIR/outputs.json last): lookup.json naming the clip database
/// (result.table.clipDatabase is set), steps.csv, graphs.csv, gait.csv, report.md and
/// clips.bin (the baked `clips`). A failure leaves the previous set complete and unchanged. No
/// file of the set may replace one of `inputs`. Throws io::OutputError.
void writeAnalysisOutputs(const std::filesystem::path& dir, AnalysisResult& result,
                          const BakedClips& clips, const io::ReportContext& context,
                          const io::InputList& inputs = {});
/// The same for a dataset analysed by analyzeDataset: clips.bin copied from its spool
/// (run.clipSpool) in pieces, or from run.clips when it has none.
void writeAnalysisOutputs(const std::filesystem::path& dir, DatasetAnalysis& run,
                          const io::ReportContext& context, const io::InputList& inputs = {});

}  // namespace stepgraph::pipeline
