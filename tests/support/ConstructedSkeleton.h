#pragma once
// The hand-made skeletons of constructed clips and takes: a travelling root and hinges below it,
// with the channel layout a BVH file gives them (so what a test builds is what a reader makes).

#include <string>

#include "stepgraph/analytics/Skeleton.h"

namespace stepgraph::test {

/// A root with the BVH root's six channels (translation, then Z X Y rotation).
inline Joint travellingRoot(const std::string& name = "Hips") {
  Joint root;
  root.name = name;
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  return root;
}

/// A joint that only rotates (Z X Y), `offsetM` from its parent joint.
inline Joint rotatingJoint(const std::string& name, int parent, const Eigen::Vector3d& offsetM) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.restOffsetM = offsetM;
  j.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  return j;
}

/// Hips and one limb hanging 0.5 m below it (joint 1): the two-joint skeleton of hand-made
/// clips whose single hinge a test can read back.
inline Skeleton hipsAndLimb() {
  Skeleton s;
  s.addJoint(travellingRoot());
  s.addJoint(rotatingJoint("Limb", 0, {0, -0.5, 0}));
  return s;
}

}  // namespace stepgraph::test
