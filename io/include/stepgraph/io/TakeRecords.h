#pragma once
// The per-take records of a dataset analysis (takes.bin of an `analyze --shard` folder,
// docs/sharding.md): for each planned take a shard ran, its source as loading recorded it (or
// why it failed to load), its analysed copies as analyzeTakeCopies leaves them (the per-frame
// height signals dropped, as the streaming analysis drops them) and the clip traits of their
// steps. `stepgraph merge` assembles the records of all shards exactly as a one-process
// `analyze` assembles its own, so every field the assembly or an output reads is stored.
//
// Binary, little-endian, every double stored bit for bit (NaN included): the merged graphs are
// computed from the same doubles, in the same order, as a one-process run's. Layout: magic
// "SGTAKES1", format version (u32), record count (u32), the records, then the FNV-1a checksum
// (u64) of every byte before it. A changed field layout changes kTakeRecordsVersion.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/ClipDatabase.h"
#include "stepgraph/io/Manifest.h"

namespace stepgraph::io {

inline constexpr std::uint32_t kTakeRecordsVersion = 1;
inline constexpr const char* kTakeRecordsFileName = "takes.bin";

/// One planned take of a dataset analysis, as its task left it.
struct TakeRecord {
  int job = 0;                             ///< the take's index in the dataset's plan
  std::string id;                          ///< its id as planned (TakeSource::id)
  std::optional<TakeSource> source;        ///< set when it loaded (as loading recorded it)
  std::optional<LoadFailure> failure;      ///< set when it did not load or analyse: why
  std::vector<TakeAnalysis> copies;        ///< the take, then its mirrored copy
  std::vector<ClipPreference> candidates;  ///< its steps' clip traits (stepPreferences)
};

std::string encodeTakeRecords(const std::vector<TakeRecord>& records);

/// Reads what encodeTakeRecords wrote. Every malformed byte is a ParseError naming `file`, the
/// byte offset and what was expected: a damaged file (checksum), a record whose indices do not
/// fit its own steps, phases, frames or copies, a job index outside [0, plannedTakes).
std::vector<TakeRecord> decodeTakeRecords(std::string_view bytes, const std::string& file,
                                          int plannedTakes);

}  // namespace stepgraph::io
