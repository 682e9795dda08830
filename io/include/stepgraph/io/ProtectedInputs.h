#pragma once
// The inputs no output of a command may replace: one list, built the same way by every command
// that writes (analyze, synth, evaluate, render) and by the studio's export, so that none of
// them forgets one (the studio's copy once left out the annotations file). It holds the files
// read by path, the identities recorded for a table's takes (a table moved away from its data
// still names them), and the takes' paths as the dataset names them (an output found to be one
// of its motion files, wherever the dataset lies now, is refused).
//
//   io::ProtectedInputs inputs;
//   inputs.addFile(manifest);
//   inputs.addTakes(result.table.provenance.takes);
//   io::refuseOverwritingInputs({{"--out", out}}, inputs.list());

#include <filesystem>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/Manifest.h"

namespace stepgraph::io {

class ProtectedInputs {
 public:
  /// A file read as it is: a manifest, a config, an annotations file, an overlay, a table.
  /// Empty paths are ignored.
  ProtectedInputs& addFile(const std::filesystem::path& file);
  /// A motion file and what loadMotion reads with it (an AMC's ASF skeleton).
  ProtectedInputs& addMotion(const std::filesystem::path& file);
  /// Takes: their motion files (relative paths resolved against `base`, e.g. a table's folder),
  /// the identities recorded when they were loaded (TakeSource::fileIds), and their paths as
  /// the dataset names them.
  ProtectedInputs& addTakes(const std::vector<TakeSource>& takes,
                            const std::filesystem::path& base = {});
  /// A lookup table read from `tablePath`: the table, its clip database (in `setFolder`, where
  /// it was read from, or beside the table) and every take it names.
  ProtectedInputs& addTable(const std::filesystem::path& tablePath, const LookupTable& table,
                            const std::filesystem::path& setFolder = {});
  /// Files that failed to load: still files of the dataset.
  ProtectedInputs& addFailures(const std::vector<LoadFailure>& failures);

  const InputList& list() const { return list_; }

 private:
  InputList list_;
};

/// The identities (device and inode, FileIdentity::text) of the files a take is read from (the
/// motion, an AMC's ASF), for TakeSource::fileIds: recorded by loadTake.
std::vector<std::string> takeFileIds(const std::filesystem::path& motion);

}  // namespace stepgraph::io
