#pragma once
// The clip database (analytics/ClipDatabase.h) between the analysis and the synthesis: baked
// from an analysis, written beside its lookup table, and opened for a table. Synthesis only
// ever reads clips through these providers: `stepgraph synth` from the clips.bin it reads, the
// studio and `stepgraph evaluate` from the takes they hold in memory. None of them re-reads or
// re-analyses a capture.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisInput.h"
#include "stepgraph/analytics/ClipDatabase.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"

namespace stepgraph::pipeline {

/// One take baked from its analysed copies (the take and its mirrored copy, as
/// analyzeTakeCopies returns them) and its prepared motion.
BakedTake bakeTake(Motion prepared, const std::vector<const TakeAnalysis*>& copies);

/// The preferences (clip traits) of every step of the baked take's copies, measured as
/// bakePreferences measures a table's clips, so that the take's motion can go once its task is
/// done: clipPreferencesFor then picks the table's clips among them. Excluded copies have none.
std::vector<ClipPreference> stepPreferences(const BakedTake& take,
                                            const std::vector<const TakeAnalysis*>& copies,
                                            Axis lateralAxis);
/// One preference per clip of `table`, in table order, from the candidates stepPreferences
/// gave (a clip without a candidate gets none, as bakePreferences gives a clip outside its
/// take none).
std::vector<ClipPreference> clipPreferencesFor(const LookupTable& table,
                                               std::vector<ClipPreference> candidates);

/// The takes `result`'s clips index, baked from takes in memory (prepared as the analysis
/// prepared them, contacts as the analysis found them).
BakedClips bakeClips(const std::vector<TakeInput>& takes, const AnalysisResult& result,
                     const AnalysisOptions& options);

/// A provider over takes in memory that bakes each take on first use (studio, evaluate).
/// `takes` and `result` must outlive it.
std::unique_ptr<ClipProvider> memoryClipProvider(const std::vector<TakeInput>& takes,
                                                 const AnalysisResult& result,
                                                 const AnalysisOptions& options);

/// The clip database of the table read from `tablePath` (clips.bin beside it), checked
/// against the table: the file the table names must exist, be the one the table records
/// (digest) and hold the table's clips (table digest). Anything else throws SynthesisError
/// (Kind::ClipSource) saying what is wrong and how to rebuild it.
/// `setFolder`: the folder the table was read from (io::readLookupTable), where its set's
/// clips.bin is; empty: the set the table's path names now (io::outputSetFolderOf).
std::unique_ptr<ClipProvider> openClipDatabase(const std::filesystem::path& tablePath,
                                               const LookupTable& table,
                                               const std::filesystem::path& setFolder = {});

}  // namespace stepgraph::pipeline
