#include "stepgraph/analytics/Kinematics.h"

#include <algorithm>
#include <limits>

namespace stepgraph {

namespace {

// Joint j of a pose from its parent's, which must be composed already (parents come before
// their children in a skeleton). computePose and computePoseOf share it so that a chain gives
// the very values of the whole pose.
inline void composeJoint(const Motion& motion, const Skeleton& skeleton, int frame, int j,
                         Pose& out) {
  const int parent = skeleton.joint(j).parent;
  const Eigen::Vector3d& t = motion.localTranslationM(frame, j);
  const Eigen::Quaterniond& r = motion.localRotation(frame, j);
  const auto uj = static_cast<size_t>(j);
  if (parent < 0) {
    out.positionsM[uj] = t;
    out.orientations[uj] = r;
  } else {
    const auto up = static_cast<size_t>(parent);
    out.positionsM[uj] = out.positionsM[up] + out.orientations[up] * t;
    out.orientations[uj] = out.orientations[up] * r;
  }
}

}  // namespace

void computePose(const Motion& motion, int frame, Pose& out) {
  const int n = motion.jointCount();
  out.positionsM.resize(static_cast<size_t>(n));
  out.orientations.resize(static_cast<size_t>(n));
  const Skeleton& skeleton = motion.skeleton();
  for (int j = 0; j < n; ++j) composeJoint(motion, skeleton, frame, j, out);
}

Pose computePose(const Motion& motion, int frame) {
  Pose pose;
  computePose(motion, frame, pose);
  return pose;
}

std::vector<int> jointChains(const Skeleton& skeleton, const std::vector<int>& targets) {
  const int n = skeleton.jointCount();
  std::vector<char> needed(static_cast<size_t>(n), 0);
  for (int j : targets) {
    // Walk up until a joint already marked: every chain is marked once.
    while (j >= 0 && j < n && !needed[static_cast<size_t>(j)]) {
      needed[static_cast<size_t>(j)] = 1;
      j = skeleton.joint(j).parent;
    }
  }
  std::vector<int> joints;
  for (int j = 0; j < n; ++j) {
    if (needed[static_cast<size_t>(j)]) joints.push_back(j);
  }
  return joints;
}

void computePoseOf(const Motion& motion, int frame, const std::vector<int>& joints, Pose& out) {
  const auto n = static_cast<size_t>(motion.jointCount());
  out.positionsM.resize(n);
  out.orientations.resize(n);
  const Skeleton& skeleton = motion.skeleton();
  for (const int j : joints) composeJoint(motion, skeleton, frame, j, out);
}

std::vector<Eigen::Vector3d> computeAllPositions(const Motion& motion) {
  const int n = motion.jointCount();
  const int frames = motion.frameCount();
  std::vector<Eigen::Vector3d> positions(static_cast<size_t>(n) * static_cast<size_t>(frames));
  std::vector<Eigen::Matrix3d> world(static_cast<size_t>(n));
  std::vector<int> parents(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) parents[static_cast<size_t>(j)] = motion.skeleton().joint(j).parent;

  for (int f = 0; f < frames; ++f) {
    Eigen::Vector3d* p = positions.data() + static_cast<size_t>(f) * static_cast<size_t>(n);
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<size_t>(j);
      const int parent = parents[uj];
      const Eigen::Matrix3d local = motion.localRotation(f, j).toRotationMatrix();
      const Eigen::Vector3d& t = motion.localTranslationM(f, j);
      if (parent < 0) {
        p[j] = t;
        world[uj] = local;
      } else {
        const auto up = static_cast<size_t>(parent);
        p[j] = p[parent] + world[up] * t;
        world[uj] = world[up] * local;
      }
    }
  }
  return positions;
}

double restHeightUnits(const Skeleton& skeleton, int upAxis) {
  const int n = skeleton.jointCount();
  if (n == 0) return 0.0;
  std::vector<Eigen::Vector3d> rest(static_cast<size_t>(n));
  double lo = std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::lowest();
  for (int j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joint(j);
    rest[static_cast<size_t>(j)] =
        joint.parent < 0
            ? Eigen::Vector3d::Zero()
            : Eigen::Vector3d(rest[static_cast<size_t>(joint.parent)] + joint.restOffsetM);
    lo = std::min(lo, rest[static_cast<size_t>(j)][upAxis]);
    hi = std::max(hi, rest[static_cast<size_t>(j)][upAxis]);
  }
  return hi - lo;
}

double restHeightM(const Motion& motion) {
  return restHeightUnits(motion.skeleton(), static_cast<int>(motion.upAxis()));
}

}  // namespace stepgraph
