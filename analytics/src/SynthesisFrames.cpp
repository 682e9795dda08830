#include "stepgraph/analytics/SynthesisFrames.h"

#include <algorithm>
#include <cmath>

namespace stepgraph {

GroundAxes::GroundAxes(Axis upAxis)
    : up(static_cast<int>(upAxis)),
      forward((static_cast<int>(upAxis) + 1) % 3),
      lateral((static_cast<int>(upAxis) + 2) % 3) {}

double headingRad(const Eigen::Quaterniond& orientation, const GroundAxes& axes) {
  Eigen::Vector3d f = orientation * Eigen::Vector3d::Unit(axes.forward);
  if (std::hypot(f[axes.forward], f[axes.lateral]) < 0.2) {
    // Forward axis nearly vertical: use the lateral axis, a quarter turn behind.
    const Eigen::Vector3d l = orientation * Eigen::Vector3d::Unit(axes.lateral);
    return std::atan2(l[axes.lateral], l[axes.forward]) - 0.5 * M_PI;
  }
  return std::atan2(f[axes.lateral], f[axes.forward]);
}

Eigen::Quaterniond yawRotation(double yawRad, const GroundAxes& axes) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yawRad, Eigen::Vector3d::Unit(axes.up)));
}

std::vector<int> pelvisChain(const Motion& motion) {
  std::vector<int> chain{0};
  if (motion.jointCount() < 2 || motion.frameCount() < 2) return chain;
  auto range = [&motion](int joint) {
    Eigen::Vector3d lo = motion.localTranslationM(0, joint), hi = lo;
    for (int f = 1; f < motion.frameCount(); ++f) {
      lo = lo.cwiseMin(motion.localTranslationM(f, joint));
      hi = hi.cwiseMax(motion.localTranslationM(f, joint));
    }
    return (hi - lo).maxCoeff();
  };
  constexpr double kStillM = 1e-3;
  if (range(0) > kStillM) return chain;
  for (int child : motion.skeleton().children(0)) {
    const auto& channels = motion.skeleton().joint(child).channels;
    const bool positional =
        std::any_of(channels.begin(), channels.end(), [](Channel c) { return !isRotation(c); });
    if (positional && range(child) > kStillM) return {0, child};
  }
  return chain;
}

void chainPose(const Motion& motion, int frame, const std::vector<int>& chain,
               Eigen::Vector3d& positionM, Eigen::Quaterniond& orientation) {
  positionM = motion.localTranslationM(frame, chain[0]);
  orientation = motion.localRotation(frame, chain[0]);
  for (size_t i = 1; i < chain.size(); ++i) {
    positionM += orientation * motion.localTranslationM(frame, chain[i]);
    orientation = orientation * motion.localRotation(frame, chain[i]);
  }
}

namespace {

std::vector<int> pathFromRoot(const Skeleton& skeleton, int joint) {
  std::vector<int> path;
  for (int j = joint; j >= 0; j = skeleton.joint(j).parent) path.insert(path.begin(), j);
  return path;
}

Eigen::Vector3d positionAlong(const Motion& motion, int frame, const std::vector<int>& path) {
  Eigen::Vector3d p = motion.localTranslationM(frame, path[0]);
  Eigen::Quaterniond q = motion.localRotation(frame, path[0]);
  for (size_t i = 1; i < path.size(); ++i) {
    p += q * motion.localTranslationM(frame, path[i]);
    q = q * motion.localRotation(frame, path[i]);
  }
  return p;
}

}  // namespace

Facing::Facing(const Skeleton& skeleton) {
  if (const auto legs = findLegChains(skeleton)) {
    leftPath_ = pathFromRoot(skeleton, legs->left.hip);
    rightPath_ = pathFromRoot(skeleton, legs->right.hip);
  }
}

double Facing::at(const Motion& motion, int frame) const {
  const GroundAxes axes(motion.upAxis());
  if (leftPath_.empty()) return headingRad(motion.localRotation(frame, 0), axes);
  const Eigen::Vector3d forward =
      (positionAlong(motion, frame, leftPath_) - positionAlong(motion, frame, rightPath_))
          .cross(Eigen::Vector3d::Unit(axes.up));
  return std::atan2(forward[axes.lateral], forward[axes.forward]);
}

double Facing::meanOver(const Motion& motion, int first, int last) const {
  const int n = motion.frameCount();
  first = std::clamp(first, 0, n - 1);
  last = std::clamp(last, first, n - 1);
  double s = 0.0, c = 0.0;
  for (int f = first; f <= last; ++f) {
    const double a = at(motion, f);
    s += std::sin(a);
    c += std::cos(a);
  }
  return std::atan2(s, c);
}

std::string skeletonSignature(const Skeleton& skeleton) {
  std::string s;
  for (const Joint& joint : skeleton.joints()) {
    s += joint.name;
    s += '/';
  }
  return s;
}

bool skeletonsCompatible(const Skeleton& a, const Skeleton& b) {
  if (a.jointCount() != b.jointCount()) return false;
  const double minCos = std::cos(35.0 * M_PI / 180.0);
  for (int j = 0; j < a.jointCount(); ++j) {
    if (a.joint(j).name != b.joint(j).name || a.joint(j).parent != b.joint(j).parent) return false;
    const Eigen::Vector3d& oa = a.joint(j).restOffsetM;
    const Eigen::Vector3d& ob = b.joint(j).restOffsetM;
    if (oa.norm() < 0.01 || ob.norm() < 0.01) continue;
    if (oa.normalized().dot(ob.normalized()) < minCos) return false;
  }
  return true;
}

}  // namespace stepgraph
