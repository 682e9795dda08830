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
    collectBelow(skeleton, leg.ankle, leg.footPoints);
    leg.lengthM =
        skeleton.joint(leg.knee).restOffsetM.norm() + skeleton.joint(leg.ankle).restOffsetM.norm();
    if (leg.lengthM <= 1e-6) return std::nullopt;
  }
  return legs;
}

IkResult solveTwoBoneIk(Motion& motion, int frame, const Pose& pose, const LegChain& leg,
                        const Eigen::Vector3d& ankleTargetM, Eigen::Vector3d& bendAxisLocal) {
  const auto at = [](int j) { return static_cast<size_t>(j); };
  const Eigen::Vector3d& hip = pose.positionsM[at(leg.hip)];
  const Eigen::Vector3d& knee = pose.positionsM[at(leg.knee)];
  const Eigen::Vector3d& ankle = pose.positionsM[at(leg.ankle)];
  const Eigen::Quaterniond& hipWorld = pose.orientations[at(leg.hip)];
  const Eigen::Quaterniond& kneeWorld = pose.orientations[at(leg.knee)];
  const Eigen::Quaterniond& ankleWorld = pose.orientations[at(leg.ankle)];
  const int hipParent = motion.skeleton().joint(leg.hip).parent;
  const Eigen::Quaterniond parentWorld =
      hipParent >= 0 ? pose.orientations[at(hipParent)] : Eigen::Quaterniond::Identity();

  const Eigen::Vector3d thigh = knee - hip;    // hip -> knee
  const Eigen::Vector3d shank = ankle - knee;  // knee -> ankle
  const double l1 = thigh.norm(), l2 = shank.norm();
  IkResult result;
  if (l1 < 1e-9 || l2 < 1e-9) {
    result.reached = false;
    result.residualM = (ankle - ankleTargetM).norm();
    return result;
  }
  const Eigen::Vector3d toTarget = ankleTargetM - hip;
  const double wanted = toTarget.norm();
  // Keep a hair away from full extension and full fold: the solution is singular there.
  const double reachMin = std::abs(l1 - l2) + 1e-6;
  const double reachMax = (l1 + l2) * (1.0 - 1e-6);
  const double d = std::clamp(wanted, reachMin, reachMax);
  result.reached = wanted <= reachMax + 1e-9 && wanted >= reachMin - 1e-9;

  // Knee: interior angle between knee->hip and knee->ankle, from the law of cosines.
  const Eigen::Vector3d u = -thigh / l1, v = shank / l2;
  const double current = std::acos(std::clamp(u.dot(v), -1.0, 1.0));
  const double desired =
      std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2.0 * l1 * l2), -1.0, 1.0));
  Eigen::Vector3d axis = u.cross(v);
  if (axis.norm() > 1e-3) {
    axis.normalize();
    bendAxisLocal = kneeWorld.conjugate() * axis;  // remember the bend plane for straight legs
  } else {
    axis = (kneeWorld * bendAxisLocal).normalized();
  }
  // Rotating the shank about u x v by +delta opens the interior angle.
  const Eigen::Quaterniond kneeTurn(Eigen::AngleAxisd(desired - current, axis));
  const Eigen::Vector3d ankleBent = knee + kneeTurn * shank;
  // Hip: the shortest swing taking the bent leg's ankle onto the target direction.
  Eigen::Quaterniond hipTurn = Eigen::Quaterniond::Identity();
  if (toTarget.norm() > 1e-9 && (ankleBent - hip).norm() > 1e-9) {
    hipTurn = Eigen::Quaterniond::FromTwoVectors(ankleBent - hip, toTarget);
  }

  const Eigen::Quaterniond hipWorldNew = hipTurn * hipWorld;
  const Eigen::Quaterniond kneeWorldNew = hipTurn * kneeTurn * kneeWorld;
  motion.localRotation(frame, leg.hip) = (parentWorld.conjugate() * hipWorldNew).normalized();
  motion.localRotation(frame, leg.knee) = (hipWorldNew.conjugate() * kneeWorldNew).normalized();
  motion.localRotation(frame, leg.ankle) = (kneeWorldNew.conjugate() * ankleWorld).normalized();

  const Eigen::Vector3d ankleNew = hip + hipTurn * (ankleBent - hip);
  result.residualM = (ankleNew - ankleTargetM).norm();
  return result;
}

}  // namespace stepgraph
