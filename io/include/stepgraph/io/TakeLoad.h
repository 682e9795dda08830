#pragma once
// Loading one take as its source says: the one way a take's motion is read, shared by dataset
// loading, the studio and the tests, so that every stage sees the motion the analysis saw.

#include <filesystem>

#include "stepgraph/analytics/AnalysisInput.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/MarkerSets.h"

namespace stepgraph::io {

/// Reads the take's file with its overrides (frame time, unit scale), drops its leading frames
/// (source.skipFrames; absent: leading anomaly frames such as a synthetic T-pose, and the count
/// is recorded in the result's source) and crops its frame range. A relative source.path is
/// resolved against `baseDir`. The notes say what loading decided. Throws ParseError naming the
/// file (and std::exception for I/O errors).
///
/// A marker take (.c3d) is read through `markers` (MarkerSets.h: empty names = the preset its
/// labels choose). Its participant is the subject the file names (a subject prefix or the
/// SUBJECTS group) when the source gives none or only the folder-name fallback of a file listed
/// without a manifest; a manifest's participant (or subject) column wins.
TakeInput loadTake(TakeSource source, const std::filesystem::path& baseDir = {},
                   const MarkerSetNames& markers = {});

/// source.path of a lookup table's take, resolved against the table's folder when relative.
std::filesystem::path resolveTakePath(const std::filesystem::path& tablePath,
                                      const TakeSource& source);

}  // namespace stepgraph::io
