#pragma once
// The lookup table as one JSON document, schema "stepgraph.lookup/2": every graph with its take
// alignments, the per-action velocity bounds, the step-clip index and the provenance.
// Reading validates the whole document (types, ranges, consistency) and rejects a corrupted
// table with a ParseError naming the file, the line (syntax errors) or the JSON path
// (e.g. "graphs[2].points[0].mean_mps") and what was expected. Format: docs/lookup-table.md.

#include <filesystem>
#include <string>
#include <string_view>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

inline constexpr const char* kLookupSchema = "stepgraph.lookup/2";

/// Serialises the table (doubles round-trip exactly).
std::string lookupTableToJson(const LookupTable& table);
/// Parses and validates; `displayName` names the source in errors.
LookupTable lookupTableFromJson(std::string_view text, const std::string& displayName);

/// The text writeLookupTable writes to `tablePath`: take paths rewritten relative to its folder
/// when possible.
std::string lookupTableToJson(const LookupTable& table, const std::filesystem::path& tablePath);
/// Writes atomically. Take paths are rewritten relative to the table's folder when possible.
void writeLookupTable(const LookupTable& table, const std::filesystem::path& path);
/// Reads and validates; take paths are left as stored (relative ones resolve against `path`'s
/// folder: resolveTakePath). In an `analyze` output folder, DIR/lookup.json names the current
/// set: the table is read from that set and must match its manifest (checkOutputSetMember);
/// `setFolder` (optional) receives the folder it was read from, where the rest of the same set
/// is (its clips.bin: pipeline::openClipDatabase).
LookupTable readLookupTable(const std::filesystem::path& path,
                            std::filesystem::path* setFolder = nullptr);
/// The table file a user means: `path` itself, or path/lookup.json when it is a folder (the
/// output folder of `stepgraph analyze`). Throws std::runtime_error naming the folder when it
/// holds no lookup.json.
std::filesystem::path lookupTableFile(const std::filesystem::path& path);

}  // namespace stepgraph::io
