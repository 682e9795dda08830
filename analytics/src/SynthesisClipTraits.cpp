// What synthesis asks of a candidate clip (SynthesisClipProvider.h: ClipTraits), measured on its
// prepared take.
#include <algorithm>
#include <cmath>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

namespace {

bool endsWithOtherFootStrike(const ClipSource& source, const StepClip& clip) {
  const auto& other = clip.foot == Foot::Left ? source.rightContact : source.leftContact;
  const int n = static_cast<int>(other.size());
  if (n == 0) return true;  // no contacts to check against
  // 64-bit: a table's end_frame may be as large as an int holds (endFrame + 2 overflowed).
  const long long last = std::min<long long>(n - 1, static_cast<long long>(clip.endFrame) + 2);
  for (long long f = std::max(1LL, static_cast<long long>(clip.endFrame) - 2); f <= last; ++f) {
    if (other[static_cast<size_t>(f)] && !other[static_cast<size_t>(f - 1)]) return true;
  }
  return false;
}

// The last step onto a landing also belongs to stairs_up, but its next strike lands on the same
// level while the pelvis still rises onto it: chaining it with another step leaves the pelvis
// 0.2 m too high or drops it at the seam, so synthesis prefers real flight steps on stairs.
bool climbsWithItsAction(const ClipSource& source, const StepClip& clip) {
  constexpr double kMinRiseM = 0.08;
  const double riseM = source.supportAt(clip.endFrame) - source.supportAt(clip.startFrame);
  if (clip.action == "stairs_up") return riseM >= kMinRiseM;
  if (clip.action == "stairs_down") return riseM <= -kMinRiseM;
  return true;
}

double wrapDeg(double rad) {
  return std::remainder(rad, 2.0 * M_PI) * kRadToDeg;
}

bool contact(const std::vector<unsigned char>& flags, int f) {
  return f >= 0 && f < static_cast<int>(flags.size()) && flags[static_cast<size_t>(f)];
}

}  // namespace

ClipTraits measureClipTraits(const ClipSource& source, const StepClip& clip) {
  ClipTraits t;
  t.gaitStep = endsWithOtherFootStrike(source, clip);
  t.climbs = climbsWithItsAction(source, clip);
  const Motion& motion = source.motion;
  const GroundAxes axes(motion.upAxis());
  const Facing facing(motion.skeleton());
  const std::vector<int> pelvis = pelvisChain(motion);
  const int last = motion.frameCount() - 1;
  const int start = std::clamp(clip.startFrame, 0, last);
  const int end = std::clamp(clip.endFrame, start, last);
  const double mean = facing.meanOver(motion, start, end);

  Eigen::Vector3d p0, p1;
  Eigen::Quaterniond q;
  chainPose(motion, start, pelvis, p0, q);
  chainPose(motion, end, pelvis, p1, q);
  const Eigen::Vector3d d = p1 - p0;
  if (std::hypot(d[axes.forward], d[axes.lateral]) >= 0.05)
    t.travelVsFacingDeg = wrapDeg(std::atan2(d[axes.lateral], d[axes.forward]) - mean);

  // The turn: the next step's mean facing (a window as long as this step), or at the take's end
  // the previous one's. Per step the pelvis yaws to and fro by 5-10 degrees, but over a whole
  // step its mean stays put in a straight walk.
  const int length = std::max(1, end - start);
  if (end + length / 2 <= last) {
    t.turnDeg = wrapDeg(facing.meanOver(motion, end, end + length) - mean);
  } else if (start - length / 2 >= 0) {
    t.turnDeg = wrapDeg(mean - facing.meanOver(motion, start - length, start));
  }

  if (const auto legs = findLegChains(motion.skeleton())) {
    const double legM = 0.5 * (legs->left.lengthM + legs->right.lengthM);
    const Eigen::Quaterniond unyaw = yawRotation(-mean, axes);
    for (int e = 0; e < 2; ++e) {
      const int f = e == 0 ? start : end;
      const Pose pose = computePose(motion, f);
      Eigen::Vector3d pelvisM;
      chainPose(motion, f, pelvis, pelvisM, q);
      for (int side = 0; side < 2; ++side) {
        const int ankle = side == 0 ? legs->left.ankle : legs->right.ankle;
        const Eigen::Vector3d rel = unyaw * (pose.positionsM[static_cast<size_t>(ankle)] - pelvisM);
        t.feet[e][side][0] = rel[axes.forward] / legM;
        t.feet[e][side][1] = rel[axes.lateral] / legM;
      }
    }
  }
  const auto& own = clip.foot == Foot::Left ? source.leftContact : source.rightContact;
  const auto& other = clip.foot == Foot::Left ? source.rightContact : source.leftContact;
  t.trailingDownAtStart = contact(other, start);
  t.stanceDownAtEnd = contact(own, end);

  // The longest flight inside the step, and its gravity.
  int bestFirst = -1, bestLength = 0;
  for (int f = start + 1; f < end;) {
    if (contact(source.leftContact, f) || contact(source.rightContact, f)) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < end && !contact(source.leftContact, g + 1) &&
           !contact(source.rightContact, g + 1))
      ++g;
    if (g - f + 1 > bestLength) {
      bestLength = g - f + 1;
      bestFirst = f;
    }
    f = g + 1;
  }
  t.flightFrames = bestLength;
  if (bestLength * motion.frameTimeS() >= QualityOptions{}.minFlightFitS - 1e-9) {
    std::vector<double> heights;
    for (int f = bestFirst; f < bestFirst + bestLength; ++f) {
      chainPose(motion, f, pelvis, p0, q);
      heights.push_back(p0[axes.up]);
    }
    if (const auto g = fitFlightGravityMps2(heights, motion.frameTimeS())) t.flightGravityMps2 = *g;
  }
  return t;
}

}  // namespace stepgraph
