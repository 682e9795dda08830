#pragma once
// Motion files <-> the analytics model: BVH (read and write) and CMU/Acclaim ASF+AMC (read).
//
// Loaded motions are in metres and seconds, in the file's axes turned so that its up axis is +Y
// (detected from the data or given: LoadOptions::up; source().fileUp records the file's, and
// the BVH writer turns the motion back into it).
// Bad input throws ParseError naming the file, the line and what was expected.
//
// source() of a loaded motion records: path, format ("bvh" / "asf/amc" / "asf"), unitScaleM
// (metres per file unit), unitsGuess ("cmu", "cm", "m", "inch", "mm" or "override"),
// fileFrameCount, fileFrameOffset (= skipFrames), anomalies (detected on the full motion
// before skipping; frame numbers are file frames), warnings (the anomalies still in the loaded
// frames among them) and notes (the anomalies whose frames were skipped: handled).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/MarkerSets.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

struct LoadOptions {
  double frameTimeS = 0.0;             ///< > 0 overrides the file's (AMC has none: default 1/120 s)
  double unitScaleM = 0.0;             ///< > 0 overrides the detected unit (metres per file unit)
  int skipFrames = 0;                  ///< leading file frames to drop (after anomaly detection)
  std::filesystem::path skeletonPath;  ///< AMC only: the .asf (default: the .asf in the folder)
  /// The file's up axis; absent: detected from the data (detectUpAxis, UpAxis.h), +Y when the
  /// data does not tell. The motion is turned so that it is +Y (source().fileUp records it).
  std::optional<UpDirection> up;
  /// C3D only: the markers of the root and the feet (empty: from the preset the labels choose).
  MarkerSetNames markers;
};

/// Largest unit scale override: a kilometre per file unit. Beyond it (with file values up to
/// limits().valueMagnitude) positions and speeds would stop being finite.
constexpr double kMaxUnitScaleM = 1000.0;

/// AMC frame time when neither the file nor the options give one (CMU captures at 120 Hz).
constexpr double kDefaultAmcFrameTimeS = 1.0 / 120.0;

/// Whether `path` names a take a dataset folder or a session opens as a motion (.bvh, .amc, .c3d in
/// any case), rather than a manifest or a folder. The one answer to "is this a motion file?":
/// folder listing, the studio's inputs and its annotations lookup all ask here.
bool isTakeFile(const std::filesystem::path& path);

/// Loads by extension: .bvh; .amc (skeleton from options.skeletonPath or findAsfForAmc);
/// .asf alone gives the skeleton as a one-frame rest-pose motion; .c3d gives the marker skeleton
/// of its root and feet markers (MarkerMotion.h; source().markers holds the preset, events and
/// gaps), or a ParseError listing the labels found when no marker set fits.
Motion loadMotion(const std::filesystem::path& path, const LoadOptions& options = {});

/// Reads a BVH file piece by piece (1 MiB at a time): the frames go straight into the motion's
/// compact storage and the file's text is never held whole (a long capture's peak memory is its
/// motion). Reads, refuses and reports exactly as readBvhText of the file's text does.
Motion readBvh(const std::filesystem::path& path, const LoadOptions& options = {});
/// The same in pieces of `pieceBytes` (at most 1 MiB): tests cut the text everywhere.
Motion readBvh(const std::filesystem::path& path, const LoadOptions& options,
               std::size_t pieceBytes);
/// Parses BVH text held in memory; `displayName` is used in errors and source().path.
Motion readBvhText(std::string_view text, const std::string& displayName,
                   const LoadOptions& options = {});

Motion readAsfAmc(const std::filesystem::path& asf, const std::filesystem::path& amc,
                  const LoadOptions& options = {});
/// In-memory ASF + AMC. Errors in the ASF text name `asfName` (default: displayName with the
/// extension replaced by .asf), errors in the AMC text name `displayName`.
Motion readAsfAmcText(std::string_view asfText, std::string_view amcText,
                      const std::string& displayName, const LoadOptions& options = {},
                      const std::string& asfName = {});
/// An ASF skeleton alone, as a one-frame motion in the rest pose.
Motion readAsf(const std::filesystem::path& asf, const LoadOptions& options = {});
Motion readAsfText(std::string_view asfText, const std::string& displayName,
                   const LoadOptions& options = {});

/// Drops the first `count` frames of a loaded motion, as LoadOptions::skipFrames does on load,
/// and reports the anomalies in them as handled: their warnings, and the advice to skip them,
/// leave source().warnings, and source().notes gains "file frame 0 skipped: synthetic T-pose
/// at frame 0" (`how`, e.g. "automatically (no skip_frames given)", after "skipped").
/// count <= 0 drops nothing; throws std::invalid_argument when count >= frameCount().
void skipLeadingFrames(Motion& motion, int count, const std::string& how = {});

/// The files loadMotion(path, options) reads: the file itself, and for an .amc its .asf
/// skeleton when one can be found. For commands that must not overwrite their inputs.
std::vector<std::filesystem::path> motionFiles(const std::filesystem::path& path,
                                               const LoadOptions& options = {});

/// The skeleton of an AMC file: the only .asf in its folder, or, when there are several, the
/// one whose stem prefixes the AMC's name (longest wins: "127.asf" for "127_04.amc").
/// Throws ParseError(amc, 0, ...) when none fits.
std::filesystem::path findAsfForAmc(const std::filesystem::path& amc);

struct BvhWriteOptions {
  double unitScaleM = 0.0;  ///< metres per written unit; 0: motion.source().unitScaleM
  int precision = 10;       ///< significant digits of every number
};

/// BVH text of any motion (also one read from ASF/AMC). The root gets 6 channels; other joints
/// 3 rotation channels in their own order when they had 3 (ZYX otherwise), plus 3 position
/// channels when they had any or their translation is not the rest offset. End sites become
/// "End Site" blocks, in the axes of the motion's file (source().fileUp: a Z-up file read and
/// written comes back Z-up). Re-reading gives the same world positions (to the written
/// precision).
std::string bvhToString(const Motion& motion, const BvhWriteOptions& options = {});
/// Writes bvhToString atomically.
void writeBvh(const Motion& motion, const std::filesystem::path& path,
              const BvhWriteOptions& options = {});

}  // namespace stepgraph::io
