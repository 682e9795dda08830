#pragma once
// `stepgraph inspect FILE.c3d`: what a lab capture holds (processor, storage, points and which
// are markers, frames, rates, first frame, units, events, analog channels, subjects), for the
// inspect command's human and JSON reports.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace stepgraph::cli {

struct C3dInspectOptions {
  double unitScaleM = 0.0;  ///< --unit-scale: metres per file unit of the markers
  std::vector<int> frames;  ///< --frame: C3D frame numbers (the file's own numbering)
};

/// Reads `file` and fills the report `out` (its "file" already set). Frames that do not exist
/// add to `errors` (--contacts, --events and --gait are the inspect command's, on the analysed
/// take); a file that cannot be read throws (ParseError).
void describeC3d(const std::string& file, const C3dInspectOptions& options,
                 nlohmann::ordered_json& out, std::vector<std::string>& errors);
/// The human report of describeC3d's JSON.
void printC3dHuman(const nlohmann::ordered_json& report, std::ostream& out);

}  // namespace stepgraph::cli
