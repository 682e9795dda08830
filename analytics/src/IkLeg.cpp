#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace stepgraph {

namespace {

// -1 unknown, 0 left, 1 right.
int sideOf(const std::string& name) {
  const std::string n = toLower(name);
  if (n.find("left") != std::string::npos) return 0;
  if (n.find("right") != std::string::npos) return 1;
  for (const char* sep : {"_", ".", " ", "-"}) {
    if (endsWith(n, std::string(sep) + "l")) return 0;
    if (endsWith(n, std::string(sep) + "r")) return 1;
    if (n.rfind(std::string("l") + sep, 0) == 0) return 0;
    if (n.rfind(std::string("r") + sep, 0) == 0) return 1;
  }
  // CMU ASF: "lfoot" / "rfoot".
  if (n.size() > 1 && n[0] == 'l') return 0;
  if (n.size() > 1 && n[0] == 'r') return 1;
  return -1;
}

bool isFootName(const std::string& name) {
  const std::string n = toLower(name);
  return (n.find("foot") != std::string::npos || n.find("ankle") != std::string::npos) &&
         n.find("toe") == std::string::npos && n.find("end") == std::string::npos;
}

int depth(const Skeleton& skeleton, int joint) {
  int d = 0;
  for (int j = skeleton.joint(joint).parent; j >= 0; j = skeleton.joint(j).parent) ++d;
  return d;
}

void collectBelow(const Skeleton& skeleton, int joint, std::vector<int>& out) {
  out.push_back(joint);
  for (int c : skeleton.children(joint)) collectBelow(skeleton, c, out);
}

}  // namespace

std::optional<LegChains> findLegChains(const Skeleton& skeleton) {
  int best[2] = {-1, -1};
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const Joint& joint = skeleton.joint(j);
    if (joint.isEndSite || !isFootName(joint.name)) continue;
    const int side = sideOf(joint.name);
    if (side < 0) continue;
    // The shallowest foot-named joint of a side is the ankle ("LeftFoot" before "LeftFootMid").
    if (best[side] < 0 || depth(skeleton, j) < depth(skeleton, best[side])) best[side] = j;
  }
  LegChains legs;
  for (int side = 0; side < 2; ++side) {
    if (best[side] < 0) return std::nullopt;
    LegChain& leg = side == 0 ? legs.left : legs.right;
    leg.ankle = best[side];
    leg.knee = skeleton.joint(leg.ankle).parent;
    if (leg.knee <= 0) return std::nullopt;
    leg.hip = skeleton.joint(leg.knee).parent;
    if (leg.hip < 0) return std::nullopt;
    for (int c : skeleton.children(leg.ankle)) {
      if (!skeleton.joint(c).isEndSite) {
        leg.toe = c;
        break;
      }
    }
    for (int j = leg.toe; j >= 0 && leg.toeTip < 0;) {
      const std::vector<int> children = skeleton.children(j);
      if (children.empty()) break;
      j = children.front();
      if (skeleton.joint(j).isEndSite) leg.toeTip = j;
    }
    collectBelow(skeleton, leg.ankle, leg.footPoints);
    leg.lengthM =
        skeleton.joint(leg.knee).restOffsetM.norm() + skeleton.joint(leg.ankle).restOffsetM.norm();
    if (leg.lengthM <= 1e-6) return std::nullopt;
  }
  return legs;
}

const char* ikMissName(IkMiss why) {
  switch (why) {
    case IkMiss::None:
      return "";
    case IkMiss::BeyondSourceFlexion:
      return "the knee would straighten beyond the clips' own flexion";
    case IkMiss::BeyondLegLength:
      return "beyond the straight leg's reach";
    case IkMiss::TooClose:
      return "closer to the hip than the folded leg";
  }
  return "";
}

namespace {

// The rotation taking the orthonormal frame (a, b, a x b) onto (a2, b2, a2 x b2).
Eigen::Quaterniond frameRotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& a2, const Eigen::Vector3d& b2) {
  Eigen::Matrix3d from, to;
  from << a, b, a.cross(b);
  to << a2, b2, a2.cross(b2);
  return Eigen::Quaterniond(Eigen::Matrix3d(to * from.transpose())).normalized();
}

Eigen::Vector3d orthogonalTo(const Eigen::Vector3d& v, const Eigen::Vector3d& unit) {
  return v - v.dot(unit) * unit;
}

}  // namespace

IkResult solveTwoBoneIk(Motion& motion, int frame, const Pose& pose, const LegChain& leg,
                        const Eigen::Vector3d& ankleTargetM, Eigen::Vector3d& bendAxisLocal,
                        const Eigen::Quaterniond& footTurn) {
  const auto at = [](int j) { return static_cast<size_t>(j); };
  const Eigen::Vector3d& hip = pose.positionsM[at(leg.hip)];
  const Eigen::Vector3d& knee = pose.positionsM[at(leg.knee)];
  const Eigen::Vector3d& ankle = pose.positionsM[at(leg.ankle)];
  const Eigen::Quaterniond& hipWorld = pose.orientations[at(leg.hip)];
  const Eigen::Quaterniond& kneeWorld = pose.orientations[at(leg.knee)];
  const Eigen::Quaterniond ankleWorld = footTurn * pose.orientations[at(leg.ankle)];
  const int hipParent = motion.skeleton().joint(leg.hip).parent;
  const Eigen::Quaterniond parentWorld =
      hipParent >= 0 ? pose.orientations[at(hipParent)] : Eigen::Quaterniond::Identity();

  const Eigen::Vector3d thigh = knee - hip;    // hip -> knee
  const Eigen::Vector3d shank = ankle - knee;  // knee -> ankle
  const double l1 = thigh.norm(), l2 = shank.norm();
  IkResult result;
  const Eigen::Vector3d toTarget = ankleTargetM - hip;
  const double wanted = toTarget.norm();
  if (l1 < 1e-9 || l2 < 1e-9 || wanted < 1e-9) {
    result.reached = false;
    result.why = IkMiss::TooClose;
    result.residualM = (ankle - ankleTargetM).norm();
    return result;
  }
  // The bend plane's normal: from the pose where the knee is bent, else the remembered axis.
  Eigen::Vector3d normal = thigh.cross(shank);
  if (normal.norm() > 1e-4 * l1 * l2) {
    normal.normalize();
    bendAxisLocal = kneeWorld.conjugate() * normal;
  } else {
    normal = (kneeWorld * bendAxisLocal).normalized();
  }
  const Eigen::Vector3d thighUnit = thigh / l1;
  normal = orthogonalTo(normal, thighUnit);
  if (normal.norm() < 1e-9) return result;  // degenerate: leave the leg as it is
  normal.normalize();

  // Reach: never straighter than the knee is before the IK (nor fully straight, nor folded).
  const double sourceReach = (ankle - hip).norm();
  const double reachMax = std::min((l1 + l2) * (1.0 - 1e-6), sourceReach + 1e-9);
  const double reachMin = std::abs(l1 - l2) + 1e-6;
  const double d = std::clamp(wanted, reachMin, reachMax);
  if (wanted > reachMax + 1e-6) {
    result.reached = false;
    result.why =
        wanted > (l1 + l2) * (1.0 - 1e-6) ? IkMiss::BeyondLegLength : IkMiss::BeyondSourceFlexion;
  } else if (wanted < reachMin - 1e-6) {
    result.reached = false;
    result.why = IkMiss::TooClose;
  }

  // The new plane: the old one turned about the hip just enough to contain the target.
  const Eigen::Vector3d e = toTarget / wanted;
  Eigen::Vector3d normal2 = orthogonalTo(normal, e);
  if (normal2.norm() < 1e-9) normal2 = orthogonalTo(thighUnit.cross(e), e);
  if (normal2.norm() < 1e-9) return result;
  normal2.normalize();
  const Eigen::Vector3d pole = e.cross(normal2);  // the side of the line the knee points to
  const double along = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
  const double out = std::sqrt(std::max(0.0, l1 * l1 - along * along));
  const Eigen::Vector3d knee2 = hip + along * e + out * pole;
  const Eigen::Vector3d ankle2 = hip + d * e;

  // Hip: the thigh onto its new direction and the plane's normal onto the new normal (the
  // thigh's twist about itself kept). Knee: a turn about the new normal only (a hinge).
  const Eigen::Quaterniond hipTurn =
      frameRotation(thighUnit, normal, (knee2 - hip).normalized(), normal2);
  const Eigen::Vector3d shankTurned = (hipTurn * shank).normalized();
  const Eigen::Vector3d shank2 = (ankle2 - knee2).normalized();
  const double angle = std::atan2(normal2.dot(shankTurned.cross(shank2)), shankTurned.dot(shank2));
  const Eigen::Quaterniond kneeTurn(Eigen::AngleAxisd(angle, normal2));

  const Eigen::Quaterniond hipWorldNew = hipTurn * hipWorld;
  const Eigen::Quaterniond kneeWorldNew = kneeTurn * hipTurn * kneeWorld;
  motion.setLocalRotation(frame, leg.hip, (parentWorld.conjugate() * hipWorldNew).normalized());
  motion.setLocalRotation(frame, leg.knee, (hipWorldNew.conjugate() * kneeWorldNew).normalized());
  motion.setLocalRotation(frame, leg.ankle, (kneeWorldNew.conjugate() * ankleWorld).normalized());
  result.residualM = (ankle2 - ankleTargetM).norm();
  return result;
}

}  // namespace stepgraph
