#pragma once
// Legs for foot locking: the hip-knee-ankle chain found by name, and an analytic two-bone IK.
// The chain is ankle = a joint named like a foot ("LeftFoot", "lfoot", "Foot_L"), knee = its
// parent, hip = the knee's parent; that holds for CMU ASF, CMU BVH and Bandai skeletons.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

struct LegChain {
  int hip = -1, knee = -1, ankle = -1;
  int toe = -1;                 ///< first non-end-site child of the ankle, -1 when none
  std::vector<int> footPoints;  ///< the ankle and every joint below it (toes, end sites)
  double lengthM = 0.0;         ///< thigh + shank rest length
};

struct LegChains {
  LegChain left, right;
  const LegChain& operator[](Foot foot) const { return foot == Foot::Left ? left : right; }
};

/// Finds both legs by name; nullopt when the skeleton has no recognisable pair of feet with two
/// parents each.
std::optional<LegChains> findLegChains(const Skeleton& skeleton);

struct IkResult {
  bool reached = true;     ///< false: the target was out of reach (leg stretched towards it)
  double residualM = 0.0;  ///< ankle-to-target distance after solving
};

/// Moves the ankle of `leg` to `ankleTargetM` (world) at `frame` by rewriting the local
/// rotations of hip and knee analytically (law of cosines for the knee, then the shortest swing
/// of the hip); the ankle's local rotation is rewritten so the foot keeps its world orientation.
/// `pose` is the frame's FK pose before the change. `bendAxisLocal` is the knee's bend axis in
/// the knee's local frame, used when the leg is straight (the bend plane is then undefined); it
/// is updated from the pose whenever the knee is visibly bent.
IkResult solveTwoBoneIk(Motion& motion, int frame, const Pose& pose, const LegChain& leg,
                        const Eigen::Vector3d& ankleTargetM, Eigen::Vector3d& bendAxisLocal);

}  // namespace stepgraph
