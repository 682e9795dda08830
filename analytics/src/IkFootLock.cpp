#include "stepgraph/analytics/IkFootLock.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

// FK along the path from the root to the leg's ankle only: all the IK reads (the hip's parent,
// hip, knee, ankle). Fills those entries of `pose`, sized for the whole skeleton.
void legPose(const Motion& motion, int frame, const std::vector<int>& path, Pose& pose) {
  const size_t n = static_cast<size_t>(motion.jointCount());
  if (pose.positionsM.size() != n) {
    pose.positionsM.assign(n, Eigen::Vector3d::Zero());
    pose.orientations.assign(n, Eigen::Quaterniond::Identity());
  }
  for (size_t i = 0; i < path.size(); ++i) {
    const int j = path[i];
    const auto uj = static_cast<size_t>(j);
    if (i == 0) {
      pose.positionsM[uj] = motion.localTranslationM(frame, j);
      pose.orientations[uj] = motion.localRotation(frame, j);
    } else {
      const auto up = static_cast<size_t>(path[i - 1]);
      pose.positionsM[uj] =
          pose.positionsM[up] + pose.orientations[up] * motion.localTranslationM(frame, j);
      pose.orientations[uj] = pose.orientations[up] * motion.localRotation(frame, j);
    }
  }
}

std::vector<int> pathToRoot(const Skeleton& skeleton, int joint) {
  std::vector<int> path;
  for (int j = joint; j >= 0; j = skeleton.joint(j).parent) path.insert(path.begin(), j);
  return path;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

std::vector<PlantSpan> plantSpans(const std::vector<unsigned char>& contact, Foot foot) {
  std::vector<PlantSpan> out;
  const int n = static_cast<int>(contact.size());
  for (int f = 0; f < n;) {
    if (!contact[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < n && contact[static_cast<size_t>(g + 1)]) ++g;
    out.push_back({foot, f, g});
    f = g + 1;
  }
  return out;
}

std::vector<int> contactPivots(const std::vector<Eigen::Vector3d>& positions, int jointCount,
                               const LegChain& leg, const PlantSpan& interval, int upAxis) {
  const int length = interval.lastFrame - interval.firstFrame + 1;
  std::vector<int> pivots(static_cast<size_t>(std::max(length, 0)), 0);
  if (leg.toe < 0 || length <= 0) return pivots;
  auto height = [&](int frame, int joint) {
    return positions[static_cast<size_t>(frame) * static_cast<size_t>(jointCount) +
                     static_cast<size_t>(joint)][upAxis];
  };
  double ankleMin = std::numeric_limits<double>::max(), toeMin = ankleMin;
  for (int f = interval.firstFrame; f <= interval.lastFrame; ++f) {
    ankleMin = std::min(ankleMin, height(f, leg.ankle));
    toeMin = std::min(toeMin, height(f, leg.toe));
  }
  for (int f = interval.firstFrame; f <= interval.lastFrame; ++f) {
    const double heelLift = height(f, leg.ankle) - ankleMin;
    const double toeLift = height(f, leg.toe) - toeMin;
    // A 1 cm margin: a flat foot (both near their lowest) keeps the ankle, so
    // noise cannot flip the pivot back and forth; a real heel-off lifts the heel by several cm.
    pivots[static_cast<size_t>(f - interval.firstFrame)] = heelLift > toeLift + 0.01 ? 1 : 0;
  }
  return pivots;
}

FootLockReport lockFeet(Motion& motion, const LegChains& legs,
                        const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options) {
  return lockFeet(motion, computeAllPositions(motion), legs, leftContact, rightContact, options);
}

FootLockReport lockFeet(Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                        const LegChains& legs, const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options) {
  FootLockReport report;
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  if (frames == 0) return report;
  const int up = static_cast<int>(motion.upAxis());
  const int releaseFrames =
      std::max(1, static_cast<int>(std::lround(options.releaseS / motion.frameTimeS())));
  // Positions before any change: the two legs are independent (IK touches hip, knee and ankle
  // of one leg), so one FK pass serves both.
  auto position = [&](int frame, int joint) -> const Eigen::Vector3d& {
    return positions[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
                     static_cast<size_t>(joint)];
  };
  auto horizontal = [up](Eigen::Vector3d v) {
    v[up] = 0.0;
    return v;
  };

  // Horizontal ankle correction per frame and foot: zero outside contacts and releases.
  for (Foot foot : {Foot::Left, Foot::Right}) {
    const LegChain& leg = legs[foot];
    const auto& flags = foot == Foot::Left ? leftContact : rightContact;
    if (static_cast<int>(flags.size()) != frames) continue;
    std::vector<Eigen::Vector3d> correction(static_cast<size_t>(frames), Eigen::Vector3d::Zero());
    std::vector<unsigned char> active(static_cast<size_t>(frames), 0);
    const auto intervals = plantSpans(flags, foot);
    report.contacts += static_cast<int>(intervals.size());
    Eigen::Vector3d carried = Eigen::Vector3d::Zero();  // correction still fading from before
    int lastEnd = -1;
    for (const PlantSpan& interval : intervals) {
      // Whatever is still fading in carries into the new contact, keeping the foot continuous.
      if (lastEnd >= 0 && interval.firstFrame - lastEnd < releaseFrames) {
        carried = correction[static_cast<size_t>(std::max(lastEnd, interval.firstFrame - 1))];
      } else {
        carried.setZero();
      }
      const std::vector<int> pivots = contactPivots(positions, joints, leg, interval, up);
      Eigen::Vector3d c = carried;
      int pivotJoint = -1;
      Eigen::Vector3d lockM = Eigen::Vector3d::Zero();
      for (int f = interval.firstFrame; f <= interval.lastFrame; ++f) {
        const int p = pivots[static_cast<size_t>(f - interval.firstFrame)] ? leg.toe : leg.ankle;
        if (p != pivotJoint) {
          // New pivot: hold it where it was on the previous, corrected frame (the foot is rigid,
          // so the handover from heel to toe does not move it); on the first frame, where it is.
          const int from = (pivotJoint < 0) ? f : f - 1;
          pivotJoint = p;
          lockM = horizontal(position(from, p)) + c;
        }
        c = lockM - horizontal(position(f, p));
        correction[static_cast<size_t>(f)] = c;
        active[static_cast<size_t>(f)] = 1;
      }
      // Release: fade the last correction out after the contact.
      const int end = interval.lastFrame;
      for (int k = 1; k <= releaseFrames && end + k < frames; ++k) {
        const size_t f = static_cast<size_t>(end + k);
        if (flags[f]) break;
        correction[f] = c * (1.0 - smoothstep(static_cast<double>(k) / releaseFrames));
        active[f] = 1;
      }
      lastEnd = end;
    }

    Pose pose;
    Eigen::Vector3d bendAxis = Eigen::Vector3d::UnitX();
    const std::vector<int> path = pathToRoot(motion.skeleton(), leg.ankle);
    for (int f = 0; f < frames; ++f) {
      if (!active[static_cast<size_t>(f)]) continue;
      legPose(motion, f, path, pose);
      const Eigen::Vector3d target =
          pose.positionsM[static_cast<size_t>(leg.ankle)] + correction[static_cast<size_t>(f)];
      const IkResult r = solveTwoBoneIk(motion, f, pose, leg, target, bendAxis);
      if (!r.reached) ++report.unreachedFrames;
      report.maxResidualCm = std::max(report.maxResidualCm, 100.0 * r.residualM);
    }
  }
  return report;
}

}  // namespace stepgraph
