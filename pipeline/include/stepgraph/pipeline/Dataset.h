#pragma once
// Datasets: a manifest of takes (io/Manifest.h) or a folder of motion files, loaded (and
// analysed) on all cores. One bad row or take never loses the rest: failures are collected.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisInput.h"
#include "stepgraph/analytics/ClipDatabase.h"
#include "stepgraph/analytics/MarkerSets.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/Manifest.h"
#include "stepgraph/io/ProtectedInputs.h"
#include "stepgraph/io/TakeRecords.h"

namespace stepgraph::pipeline {

struct DatasetOptions {
  int threads = 0;  ///< parallel loads; 0 = hardware concurrency
  /// Called after each take (done, total), serialised, from the loading threads.
  std::function<void(int done, int total)> progress;
  /// analyzeDataset: bake the clip database (each take encoded and spooled to a temporary
  /// file by its own task, DatasetAnalysis::clipSpool).
  bool bakeClips = true;
  /// The up axis of every take whose manifest row gives none (folder mode: of every take);
  /// absent: detected from each take's data (UpAxis.h). `analyze --up`.
  std::optional<UpDirection> up;
  /// loadDataset: the markers of marker takes' roots and feet (analyzeDataset reads its
  /// analysis options' steps.markers instead).
  MarkerSetNames markers;
};

struct DatasetLoad {
  std::vector<TakeInput> takes;           ///< in manifest (or sorted path) order
  std::vector<io::LoadFailure> failures;  ///< malformed rows and takes that failed to load
  std::filesystem::path root;             ///< the folder `file` values are relative to
  std::filesystem::path manifest;         ///< empty when a folder without a manifest was loaded
  int ignoredRows = 0;
};

/// Loads a manifest (a .tsv file, or a folder holding MANIFEST.tsv) or, for a folder without
/// one, every .bvh and .amc below it (actions then come from per-step classification; the
/// participant is the file's folder), and every .c3d as a load failure (markers are not
/// analysed yet). Each take through io::loadTake. Throws io::ParseError
/// only when nothing can be read at all (missing path, unusable manifest header), and
/// LimitError("memory_bytes") when the takes do not fit the run's memory (io/Memory.h: checked
/// before each take, so the run stops with that message instead of std::bad_alloc).
DatasetLoad loadDataset(const std::filesystem::path& manifestOrFolder,
                        const DatasetOptions& options = {});

/// What loadDataset would load, without loading anything: each take's source (path resolved)
/// and manifest line (0 in folder mode), and in `load` the root, manifest, malformed rows and
/// ignored rows (no takes). Throws like loadDataset.
struct DatasetPlan {
  DatasetLoad load;
  std::vector<TakeSource> takes;
  std::vector<int> lines;
};
DatasetPlan planDataset(const std::filesystem::path& manifestOrFolder);

/// The take of the dataset whose file is `file` (the same file, however the paths spell it),
/// as planDataset plans it: its id and load options. nullopt when no row names the file.
/// Throws like planDataset.
std::optional<TakeSource> findDatasetTake(const std::filesystem::path& manifestOrFolder,
                                          const std::filesystem::path& file);

/// Loading and analysis fused: each take is loaded and analysed (with its mirrored copy) in
/// one task, baked into the clip database's spool, and its motion dropped, so memory does not
/// grow with the motions; io::OutputError when the spool cannot be written (a full disk: the
/// run stops, nothing is written). The takes' contacts keep their flags and intervals, not the
/// per-frame height signals (FootContacts::leftHeightM, rightHeightM, supportHeightM: empty). Same
/// result as analyze(loadDataset(...).takes, ...); load.takes stays empty. Throws like loadDataset
/// (the memory is checked before each take and before it is analysed), and std::invalid_argument
/// for inconsistent options. With analysis.annotations, annotated takes the dataset does not have
/// are added to result.annotationErrors (before the edits' own).
struct DatasetAnalysis {
  DatasetLoad load;     ///< root, manifest, failures, ignored rows (no takes)
  int loadedTakes = 0;  ///< takes loaded (= result.table.provenance.takes.size())
  AnalysisResult result;
  /// The clip database of result.table: its preferences (one per table clip) and lateral
  /// axis; its takes are in clipSpool (encoded as each take's task baked it, every analysed
  /// take; writeAnalysisOutputs copies those the table's clips index), not in clips.takes.
  /// Both empty without bakeClips.
  BakedClips clips;
  std::shared_ptr<io::ClipDatabaseSpool> clipSpool;
};
/// Adds what a dataset was read from to the inputs no output may replace: its manifest (or
/// folder), every take loaded (with an AMC's ASF), every file that failed to load.
void protectDataset(io::ProtectedInputs& inputs, const DatasetLoad& dataset,
                    const std::filesystem::path& manifestOrFolder);

DatasetAnalysis analyzeDataset(const std::filesystem::path& manifestOrFolder,
                               const AnalysisOptions& analysis, const DatasetOptions& options = {});

/// analyzeDataset's two halves, for runs that analyse a dataset's takes apart (the shards of
/// pipeline/Shard.h): the takes analysed as its tasks analyse them, before the table is
/// assembled ...
struct DatasetTakes {
  DatasetLoad load;              ///< root, manifest, malformed rows, ignored rows (no takes)
  std::vector<std::string> ids;  ///< every planned take's id, in plan order (all shards')
  /// The takes analysed (loaded, or failed with the reason), in plan order.
  std::vector<io::TakeRecord> records;
  /// Every analysed take's clip block (options.bakeClips), as analyzeDataset spools them.
  std::shared_ptr<io::ClipDatabaseSpool> clipSpool;
};
/// ... (only the plan indices `select` accepts, all without it; throws like analyzeDataset) ...
DatasetTakes analyzeDatasetTakes(const std::filesystem::path& manifestOrFolder,
                                 const AnalysisOptions& analysis,
                                 const DatasetOptions& options = {},
                                 const std::function<bool(int job)>& select = {});
/// ... and the assembly of all of them: records in plan order (sorted here) give exactly the
/// DatasetAnalysis analyzeDataset gives. The clip preferences are measured when `takes` has a
/// spool.
DatasetAnalysis assembleDataset(DatasetTakes takes, const AnalysisOptions& analysis);

}  // namespace stepgraph::pipeline
