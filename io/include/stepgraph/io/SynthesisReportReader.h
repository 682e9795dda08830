#pragma once
// Reads what the charts draw of a synthesis report (schema "stepgraph.synthesis/1", written by
// SynthesisReport.h): the requested, achieved and linear speeds per aligned step. Strict like
// io's other JSON readers (JsonRead.h: syntax, UTF-8, duplicate keys, numbers beyond double, the
// depth and size limits) and fuzzed (tests/fuzz/fuzz_synthesis_report.cpp). The studio's and the
// renderer's glue call it and hand the struct to the views, which read no file format.

#include <filesystem>
#include <string>
#include <string_view>

#include "stepgraph/analytics/SynthesisOverlay.h"

namespace stepgraph::io {

/// Parses a report. A step without achieved_mps / wanted_mps / linear_mps (null: not measured)
/// leaves that profile shorter; a report with no usable step is an error. Throws ParseError
/// naming `file`, the line where it can, and what was expected.
SynthesisOverlay synthesisOverlayFromJson(std::string_view text, const std::string& file);
/// The same from a file (io::readFileText: regular files within the size limit).
SynthesisOverlay readSynthesisOverlay(const std::filesystem::path& path);

}  // namespace stepgraph::io
