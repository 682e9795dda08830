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
  int toeTip = -1;              ///< the end site at the end of the toe's chain, -1 when none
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

/// Why a target was not reached.
enum class IkMiss : unsigned char {
  None,
  BeyondSourceFlexion,  ///< the knee would have to straighten beyond its flexion before the IK
  BeyondLegLength,      ///< further than the straight leg reaches
  TooClose,             ///< closer to the hip than the folded leg
};
const char* ikMissName(IkMiss why);  ///< "", "beyond the clip's knee flexion", ...

struct IkResult {
  bool reached = true;     ///< false: the target was out of reach (the leg goes towards it)
  double residualM = 0.0;  ///< ankle-to-target distance after solving
  IkMiss why = IkMiss::None;
};

/// Moves the ankle of `leg` to `ankleTargetM` (world) at `frame` by rewriting the local
/// rotations of hip and knee analytically, keeping the knee's bend plane: the plane through hip,
/// knee and ankle turns only as far as it must to hold the target (about the hip, so the thigh's
/// twist is kept), the knee bends about that plane's normal only, and the ankle's local rotation
/// is rewritten so the foot keeps its world orientation. The knee never straightens beyond its
/// flexion in `pose` (the blended clips' own at this frame): a target further away than that is
/// a miss (IkMiss::BeyondSourceFlexion), the ankle going as far as that flexion allows.
/// `bendAxisLocal` is the knee's bend axis in the knee's local frame, used when the leg is
/// straight (the bend plane is then undefined); it is updated whenever the knee is bent.
/// `footTurn` (world) turns the foot with the ankle: the foot's new world orientation is
/// footTurn times its orientation in `pose` (the foot lock rolls a foot over its ball).
IkResult solveTwoBoneIk(Motion& motion, int frame, const Pose& pose, const LegChain& leg,
                        const Eigen::Vector3d& ankleTargetM, Eigen::Vector3d& bendAxisLocal,
                        const Eigen::Quaterniond& footTurn = Eigen::Quaterniond::Identity());

}  // namespace stepgraph
