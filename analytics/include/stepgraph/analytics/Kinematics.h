#pragma once
// Forward kinematics: world positions and orientations of every joint (end sites included).
// World = the file's own axes, in metres. Up axis: Motion::upAxis() (+Y for all bundled data).

#include <Eigen/Geometry>
#include <vector>

#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

struct Pose {
  std::vector<Eigen::Vector3d> positionsM;       ///< per joint, world
  std::vector<Eigen::Quaterniond> orientations;  ///< per joint, world
};

/// World pose of one frame. Reuses `out`'s storage.
void computePose(const Motion& motion, int frame, Pose& out);
Pose computePose(const Motion& motion, int frame);

/// The joints whose world pose `targets` depend on: each target (indices < 0 are ignored) and
/// its ancestors, parents first. For computePoseOf.
std::vector<int> jointChains(const Skeleton& skeleton, const std::vector<int>& targets);

/// World pose of `joints` only (a parents-first list that holds every listed joint's parent,
/// as jointChains gives): the very values computePose gives those joints, at the cost of the
/// few chains a caller needs (the feet, the head) instead of the whole skeleton. `out` is sized
/// for every joint; the entries of joints not listed are left as they were.
void computePoseOf(const Motion& motion, int frame, const std::vector<int>& joints, Pose& out);

/// World positions of all joints for all frames, frame-major: [frame * jointCount + joint].
/// The workhorse of the analytics; uses rotation matrices for speed.
std::vector<Eigen::Vector3d> computeAllPositions(const Motion& motion);

/// Height of the rest pose along the up axis (highest minus lowest joint), metres.
double restHeightM(const Motion& motion);
/// Height of the rest pose of a skeleton in its own units (for unit detection).
double restHeightUnits(const Skeleton& skeleton, int upAxis = 1);

}  // namespace stepgraph
