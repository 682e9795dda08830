#pragma once
// Ground-plane frames used by blending and stitching: the heading (yaw about the up axis) of a
// joint, the pelvis joint that actually carries a take's trajectory, and its position.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Rotation.h"

namespace stepgraph {

/// Indices of the horizontal axes for an up axis: {forward reference, lateral}. For +Y up:
/// {Z, X}, so a yaw of theta turns +Z towards +X.
struct GroundAxes {
  int up = 1, forward = 2, lateral = 0;
  explicit GroundAxes(Axis upAxis = Axis::Y);
};

/// Heading of an orientation: the yaw (radians) of its forward reference axis projected onto the
/// ground plane (falls back to the lateral axis when the forward one points up).
double headingRad(const Eigen::Quaterniond& orientation, const GroundAxes& axes);
Eigen::Quaterniond yawRotation(double yawRad, const GroundAxes& axes);

/// The joint that carries the take's trajectory: joint 0, unless joint 0 stays put and a child
/// with position channels moves (Bandai: joint_Root stays at zero, Hips moves). Returned as the
/// chain from joint 0 down to it.
std::vector<int> pelvisChain(const Motion& motion);

/// World position and orientation of the chain's last joint (FK along the chain only).
void chainPose(const Motion& motion, int frame, const std::vector<int>& chain,
               Eigen::Vector3d& positionM, Eigen::Quaterniond& orientation);

/// The pelvis's facing on the ground, from the hip line (perpendicular to the right-to-left hip
/// vector: skeleton conventions do not matter), or, without legs, from joint 0's forward axis.
class Facing {
 public:
  explicit Facing(const Skeleton& skeleton);
  /// Radians, GroundAxes' yaw.
  double at(const Motion& motion, int frame) const;
  /// Circular mean over frames [first, last] (clamped to the motion): the pelvis's yaw swing of
  /// a step averages out.
  double meanOver(const Motion& motion, int first, int last) const;

 private:
  std::vector<int> leftPath_, rightPath_;  ///< joint 0 down to each hip; empty without legs
};

/// "name/name/...": the joint layout by name.
std::string skeletonSignature(const Skeleton& skeleton);

/// Whether joint rotations of one skeleton mean the same on the other: the same joints by name
/// and order, and every bone (rest offset over 1 cm) pointing the same way within 35 degrees.
/// Other subjects of one database pass; a mirrored copy passes when the skeleton's joint
/// frames are world-aligned (CMU), and fails when they are bone-aligned (Bandai: mirroring
/// reflects "along the bone" offsets, so mirrored and original rotations are in different
/// conventions and must not be blended).
bool skeletonsCompatible(const Skeleton& a, const Skeleton& b);

}  // namespace stepgraph
