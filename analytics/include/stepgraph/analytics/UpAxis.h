#pragma once
// Which way is up in a capture, and the turn between a file's axes and the model's.
//
// Files come Y-up (most BVH, CMU, Bandai Namco), Z-up (Blender, MakeHuman, 3ds Max, many
// video-to-BVH tools) and now and then -Y up (camera frames) or X-up. The analysis measures
// heights, floors, contacts and ground speeds along one up axis, so the up axis is found from
// the data (detectUpAxis: the body extends along it and the feet's floor is flat across it) or
// given (--up, a manifest's `up` column), and a loaded motion is turned into the model's axes,
// where up is +Y (toModelAxes); writers turn it back (toFileAxes).
//
// The turn is a signed permutation of the axes with determinant +1 (a proper rotation, so left
// stays left): world positions, rest offsets and translations have their components permuted
// and negated, and every rotation is conjugated (its quaternion keeps w and permutes x, y, z the
// same way). No arithmetic is done, so the turn and its inverse are exact: a Z-up file read and
// written back gives the file's own numbers.
//
// The detector works on point tracks (a root or pelvis, the feet, the head or another high
// point), not on a skeleton, so marker data (C3D) can use it as it is; upAxisTracks() builds
// the tracks of a skeleton motion.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

/// "+X", "-Y", "+Z", ...
std::string upDirectionName(const UpDirection& up);
/// Reads "x", "+y", "-Z", "Y" (any case, an optional sign); nullopt for anything else.
std::optional<UpDirection> parseUpDirection(std::string_view text);

/// Vector in a file whose up is `fileUp` -> the same vector in the model's axes (up = +Y).
Eigen::Vector3d toModelAxes(const Eigen::Vector3d& v, const UpDirection& fileUp);
/// The inverse of toModelAxes.
Eigen::Vector3d toFileAxes(const Eigen::Vector3d& v, const UpDirection& fileUp);

/// Turns a motion read in its file's axes (up = `fileUp`) into the model's axes: rest offsets,
/// translations and rotations of every joint. Sets source().fileUp and upAxis() = Y. Exact.
void turnToModelAxes(Motion& motion, const UpDirection& fileUp);
/// Turns a motion back into the axes of its file (source().fileUp), for writers; the result's
/// fileUp is +Y (nothing left to turn). Exact.
Motion inFileAxes(const Motion& motion);

/// Point tracks a detector can judge: per frame (all non-empty tracks the same length), in any
/// unit and any axes.
struct UpAxisTracks {
  std::vector<Eigen::Vector3d> root;       ///< the pelvis (or the root that carries it)
  std::vector<Eigen::Vector3d> leftFoot;   ///< ankle (or heel, or a foot marker)
  std::vector<Eigen::Vector3d> rightFoot;  ///< may be empty when there is one foot
  std::vector<Eigen::Vector3d> top;        ///< the head or another high point; may be empty
};

struct UpAxisEstimate {
  UpDirection up;     ///< +Y when not sure
  bool sure = false;  ///< false: the data did not tell (lying, no feet, too few frames)
  /// Median cosine between the body's extension (feet to head, or feet to pelvis) and `up`:
  /// about 1 for someone upright.
  double extensionCos = 0.0;
  /// Of the second-best axis: an upright body is well under 0.5 on every other axis.
  double runnerUpCos = 0.0;
  /// Spread (10-90 %) of the lower foot's height along `up` over the body's extension: small
  /// when the floor is flat across `up` (stairs raise it).
  double floorSpread = 0.0;
  std::string reason;  ///< one sentence for messages
};

/// The up axis of a capture: the signed axis along which the body extends from the feet to the
/// head (or the pelvis), frame by frame (the median over frames), confirmed by the feet's floor
/// being flat across it. Not sure (and +Y) when no axis holds a clear majority of the
/// extension, or there are no feet.
UpAxisEstimate detectUpAxis(const UpAxisTracks& tracks);

/// The tracks of a skeleton motion, in its current axes: the feet by name (findFootJoints:
/// ankles), the head by name (else none), the pelvis (pelvisChain), over at most `maxFrames`
/// frames spread evenly. Feet left empty when the skeleton has none by name.
UpAxisTracks upAxisTracks(const Motion& motion, int maxFrames = 240);

}  // namespace stepgraph
