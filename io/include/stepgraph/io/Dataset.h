#pragma once
// Datasets: a manifest of takes (TSV with a header) or a folder of motion files.
//
// Manifest columns (by header name, any order, unknown columns ignored):
//   file          required  path relative to the manifest's folder
//   actions       required  phases joined by '>' (walk>run, run>stop>run); rows whose actions
//                           is "skeleton" or "doc" are not takes and are ignored
//   participant   optional  ("subject" is accepted as a synonym; participant wins)
//   frame_time_s  optional  overrides the file's frame time
//   skip_frames   optional  leading file frames to drop; when absent, leading anomaly frames
//                           (synthetic T-pose, root teleports) are skipped automatically
//   unit_scale_m  optional  metres per file unit (overrides the detected unit)
//   first_frame, last_frame optional  file frame range to keep (0-based, inclusive)
//   repetition    optional  free text (take number within a participant's session)
// Blank lines and lines starting with '#' are ignored. Malformed rows are reported with
// file:line and skipped; one bad row or take never loses the rest.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisInput.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

struct LoadFailure {
  std::string file;  ///< the take's path (or the manifest for a malformed row)
  std::string message;
  int line = 0;  ///< manifest line, 0 when none
  /// "file:line: message" or "file: message".
  std::string text() const;
};

struct ManifestRow {
  int line = 0;
  std::string file;
  std::vector<std::string> actions;
  std::string participant;
  std::optional<double> frameTimeS;
  std::optional<int> skipFrames;
  std::optional<double> unitScaleM;
  std::optional<int> firstFrame, lastFrame;
  std::string repetition;
  std::string id;  ///< unique take id: `file`, or file@rep<repetition>/@first-last for repeats
};

struct Manifest {
  std::vector<ManifestRow> rows;
  std::vector<LoadFailure> errors;  ///< malformed rows (file = the manifest, with its line)
  int ignoredRows = 0;              ///< skeleton and doc rows
};

/// Parses manifest text. Throws ParseError when the whole manifest is unusable (empty, no
/// header, a required column missing, a duplicated column); row problems go to `errors`.
Manifest parseManifest(std::string_view text, const std::string& displayName);

/// Splits and validates an actions cell ("walk>run"); throws std::invalid_argument with a
/// message saying what was expected.
std::vector<std::string> parseActions(std::string_view cell);

struct DatasetOptions {
  int threads = 0;  ///< parallel loads; 0 = hardware concurrency
  /// Called after each take (done, total), serialised, from the loading threads.
  std::function<void(int done, int total)> progress;
};

struct DatasetLoad {
  std::vector<TakeInput> takes;       ///< in manifest (or sorted path) order
  std::vector<LoadFailure> failures;  ///< malformed rows and takes that failed to load
  std::filesystem::path root;         ///< the folder `file` values are relative to
  std::filesystem::path manifest;     ///< empty when a folder without a manifest was loaded
  int ignoredRows = 0;
};

/// Loads a manifest (a .tsv file, or a folder holding MANIFEST.tsv) or, for a folder without
/// one, every .bvh and .amc below it (actions then come from per-step classification; the
/// participant is the file's folder). Throws ParseError only when nothing can be read at all
/// (missing path, unusable manifest header).
DatasetLoad loadDataset(const std::filesystem::path& manifestOrFolder,
                        const DatasetOptions& options = {});

/// Loading and analysis fused: each take is loaded and analysed (with its mirrored copy) in
/// one task, and its motion dropped, so memory does not grow with the motions. Same result as
/// analyze(loadDataset(...).takes, ...); load.takes stays empty. Throws like loadDataset, and
/// std::invalid_argument for inconsistent options.
struct DatasetAnalysis {
  DatasetLoad load;     ///< root, manifest, failures, ignored rows (no takes)
  int loadedTakes = 0;  ///< takes loaded (= result.table.provenance.takes.size())
  AnalysisResult result;
};
DatasetAnalysis analyzeDataset(const std::filesystem::path& manifestOrFolder,
                               const AnalysisOptions& analysis, const DatasetOptions& options = {});

/// Loads one take as loadDataset does (overrides, skipped frames, frame range) from its
/// source; a relative source.path is resolved against `baseDir`. The result equals the
/// TakeInput::motion the analysis saw. Throws ParseError.
Motion loadTakeMotion(const TakeSource& source, const std::filesystem::path& baseDir = {});

/// source.path of a lookup table's take, resolved against the table's folder when relative.
std::filesystem::path resolveTakePath(const std::filesystem::path& tablePath,
                                      const TakeSource& source);

}  // namespace stepgraph::io
