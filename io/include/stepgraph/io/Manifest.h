#pragma once
// Manifests: a TSV of takes with a header.
//
// Columns (by header name, any order, unknown columns ignored):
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
//   up            optional  the file's up axis: x, y, z, -x, -y, -z (or +x ...); empty or
//                           "auto": detected from the data (UpAxis.h)
// Blank lines and lines starting with '#' are ignored. Malformed rows are reported with
// file:line and skipped; one bad row never loses the rest.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"

namespace stepgraph::io {

/// A take (or manifest row) that could not be read, and why.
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
  std::optional<UpDirection> up;
  std::string id;  ///< unique take id: `file`, or file@rep<repetition>/@first-last for repeats

  /// The take this row names, its path resolved against the manifest's folder `root`.
  TakeSource takeSource(const std::filesystem::path& root) const;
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

}  // namespace stepgraph::io
