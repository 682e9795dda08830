#pragma once
// C3D files (the lab format of Vicon, Qualisys, Motion Analysis, Codamotion, BTS, Optotrak)
// into a MarkerTake, read from the C3D format description published by c3d.org.
//
// What is read (docs/c3d.md has the whole coverage, and what is refused and why):
//   * Intel, DEC (VAX floats) and SGI/MIPS (big-endian) files; int16 and float storage;
//   * 3D points with their residuals: a negative residual is an invalid sample, 0 a valid one
//     (Vicon Nexus writes 0 for every valid sample); a marker at exactly (0, 0, 0) is absent;
//   * the parameter section record by record, surviving the quirks of real writers (a swapped
//     offset, a missing description length byte, groups without records or sharing a name,
//     zero dimensions); POINT:USED, FRAMES and DATA_START unsigned;
//   * labels past 255 points (POINT:LABELS2, ...), subject prefixes ("liu:LHEE"), model outputs
//     (POINT:ANGLES, FORCES, MOMENTS, POWERS, ...) told apart from markers;
//   * long trials (POINT:FRAMES as a float, POINT:LONG_FRAMES, TRIAL:ACTUAL_START_FIELD /
//     ACTUAL_END_FIELD), never more frames than the file holds, first frames other than 1;
//   * units (mm, cm, m, inch; missing or implausible ones guessed from the markers' spread);
//   * events from the EVENT group and the header's 18 old events;
//   * analog channels, converted ((raw - OFFSET) x SCALE x GEN_SCALE) or only described.
// Positions stay in the file's axes. Every count is checked against the file's size and the
// limits of analytics/Limits.h before anything is allocated; bad input is a ParseError naming
// the file and the byte offset ("walk.c3d: at byte 1536: ...").

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/MarkerTake.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

struct C3dReadOptions {
  /// > 0: metres per file unit of the markers, overriding the file's POINT:UNITS.
  double unitScaleM = 0.0;
  /// Convert the analog samples (else the channels are described, their samples skipped).
  bool readAnalog = true;
};

/// What the file is, beyond the take it holds: for `stepgraph inspect` and the tests.
struct C3dFileInfo {
  std::string processor;    ///< "Intel", "DEC" or "SGI/MIPS"
  std::string storage;      ///< "int16" or "float"
  double pointScale = 0.0;  ///< POINT:SCALE (negative: float storage)
  int parameterBlock = 0;   ///< first block of the parameter section
  int dataStartBlock = 0;   ///< first block of the data
  int declaredFrames = 0;   ///< the frame count the file declares
  int heldFrames = 0;       ///< frames its bytes hold
  int headerEvents = 0;     ///< of the take's events, those from the header
  int analogValuesPerFrame = 0;
  std::vector<std::string> groups;  ///< group names, in file order
};

struct C3dFile {
  MarkerTake take;
  C3dFileInfo info;
};

/// Reads a C3D file (through io::readFileText: regular files within the size limit). Throws
/// ParseError; a file without 3D points (force plates only) is refused with a message that
/// says what it holds.
C3dFile readC3dFile(const std::filesystem::path& path, const C3dReadOptions& options = {});
/// The same on bytes held in memory; `displayName` names them in errors and source().path.
C3dFile readC3dBytes(std::string_view bytes, const std::string& displayName,
                     const C3dReadOptions& options = {});
/// The take alone.
MarkerTake readC3d(const std::filesystem::path& path, const C3dReadOptions& options = {});

/// Whether `path` names a C3D file (by extension, case-insensitive).
bool isC3dPath(const std::filesystem::path& path);

}  // namespace stepgraph::io
