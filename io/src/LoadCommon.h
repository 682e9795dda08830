#pragma once
// Internal: what every motion reader does after parsing (units, anomalies, skipping).

#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Motion.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io::detail {

struct UnitChoice {
  double unitScaleM = 1.0;
  std::string name;     ///< unitsGuess
  std::string warning;  ///< empty unless something looks off
};

/// Picks metres per file unit from the skeleton height in file units (guessUnit), or the
/// override in options. `preferredScaleM` > 0 (e.g. from ASF :units) wins over the guess when
/// it gives a plausible human height.
UnitChoice chooseUnit(double heightUnits, const LoadOptions& options, double preferredScaleM = 0.0,
                      const std::string& preferredName = {});

/// Extent of one frame's pose along `axis` (in whatever units the motion is in).
double poseHeight(const Motion& motion, int frame, Axis axis);

/// How a motion read in its file's units and axes is to be taken: its up axis and its unit.
struct AxesAndUnit {
  UpDirection up;                     ///< the file's up axis
  std::string upChoice;               ///< MotionSource::upChoice
  std::vector<std::string> warnings;  ///< an up axis the data does not confirm, an odd height
  std::vector<std::string> notes;     ///< a detected up axis other than +Y
  UnitChoice unit;
};

/// The up axis (options.up, else detectUpAxis on the data) and then the unit, from the standing
/// height along that axis: the taller of the rest pose and the first frame's pose (some rigs'
/// rest poses do not stand). `fileUnits` is the motion as read, unscaled and unturned.
AxesAndUnit chooseAxesAndUnit(const Motion& fileUnits, const LoadOptions& options,
                              double preferredScaleM = 0.0, const std::string& preferredName = {});

/// Applies a choice to a motion read in file units and axes: scales its rest offsets and
/// translations by the unit (exactly the product of each value read with the scale; `scale`
/// false: the reader scaled them itself), turns it into the model's axes (turnToModelAxes), and
/// records the unit, the up axis and the messages in source().
void applyAxesAndUnit(Motion& motion, const AxesAndUnit& choice, bool scale = true);

/// Guards memory against hostile input: a motion of `frames` x `joints` must fit limits()
/// (frames, joints, motion_bytes) and may take at most 64 bytes of model per byte of input
/// text (real files need well under 20) plus 64 MiB. Throws ParseError(file, line, ...)
/// otherwise, before anything is allocated.
void checkMotionSize(const std::string& file, int line, long long frames, long long joints,
                     size_t inputBytes);

/// Refuses a line longer than limits().lineBytes (line ends as in TextScan.h: \n, \r\n, \r),
/// naming its number. Costs one memchr pass (real files are far below the limit).
/// `text` starting at line `firstLine` (a piece of a file read in pieces, cut after a line end).
void checkLineLengths(std::string_view text, const std::string& file, int firstLine = 1);

/// Refuses a skeleton of more than limits().joints joints or deeper than limits().depth.
void checkSkeletonSize(const std::string& file, int line, long long joints, long long depth);

/// Refuses overrides no motion can have: a unit scale or a frame time that is not a finite
/// number >= 0 (0 means "not overridden"; a frame time override must also fit the limits).
void checkLoadOptions(const LoadOptions& options, const std::string& file);

/// Refuses a frame time outside limits() [min_frame_time_s, max_frame_time_s]; `what` says
/// where it came from ("'Frame Time: 50000'", "--frame-time 1e-7").
void checkFrameTime(const std::string& file, int line, double frameTimeS, const std::string& what);

/// The warnings the anomalies of `source` call for at its first file frame: the message of
/// each one still in the loaded frames, and a --skip-frames suggestion while leading ones are.
std::vector<std::string> anomalyWarnings(const MotionSource& source);

/// After frames before source.fileFrameOffset were dropped (they started at
/// `previousFirstFileFrame`): the warnings of anomalies now gone leave, and a note names the
/// skipped frames and what was wrong with them, `how` qualifying it ("automatically (...)").
void noteDroppedFrames(MotionSource& source, int previousFirstFileFrame, const std::string& how);

/// Detects anomalies on the full motion, records them as warnings (and a --skip-frames
/// suggestion) in source(), then drops options.skipFrames leading frames (skipLeadingFrames).
/// Throws ParseError(file, 0, ...) when asked to skip every frame.
void finishLoad(Motion& motion, const LoadOptions& options, const std::string& file);

}  // namespace stepgraph::io::detail
