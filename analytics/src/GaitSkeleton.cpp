// Skeleton takes to the gait input (GaitSkeleton.h).
#include "stepgraph/analytics/GaitSkeleton.h"

#include <algorithm>
#include <stdexcept>

#include "stepgraph/analytics/IkLeg.h"

namespace stepgraph {

namespace {

// World positions of the rest pose (every rotation the identity): parents come first.
std::vector<Eigen::Vector3d> restPositions(const Skeleton& skeleton) {
  std::vector<Eigen::Vector3d> out(static_cast<size_t>(skeleton.jointCount()),
                                   Eigen::Vector3d::Zero());
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const Joint& joint = skeleton.joint(j);
    out[static_cast<size_t>(j)] =
        (joint.parent >= 0 ? out[static_cast<size_t>(joint.parent)] : Eigen::Vector3d::Zero()) +
        joint.restOffsetM;
  }
  return out;
}

}  // namespace

double skeletonLegLengthM(const Skeleton& skeleton, Axis upAxis) {
  const std::optional<LegChains> legs = findLegChains(skeleton);
  if (!legs) return 0.0;
  const int up = static_cast<int>(upAxis);
  const std::vector<Eigen::Vector3d> rest = restPositions(skeleton);
  double sum = 0.0;
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    const LegChain& leg = (*legs)[foot];
    const double ankleUp = rest[static_cast<size_t>(leg.ankle)][up];
    double lowest = ankleUp;
    for (int p : leg.footPoints) lowest = std::min(lowest, rest[static_cast<size_t>(p)][up]);
    sum += leg.lengthM + (ankleUp - lowest);
  }
  return 0.5 * sum;
}

std::vector<GaitFrameRange> anomalyGaps(const std::vector<Anomaly>& anomalies,
                                        const SourceFrames& frames) {
  std::vector<GaitFrameRange> gaps;
  if (frames.analysisFrameCount <= 0) return gaps;
  for (const Anomaly& a : anomalies) {
    // A teleport into frame f spoils frames f - 1 and f; a T-pose its own frame.
    const int first = a.kind == Anomaly::Kind::RootTeleport ? a.frame - 1 : a.frame;
    const int last = a.frame;
    if (!frames.holdsFileFrame(first) && !frames.holdsFileFrame(last)) continue;
    const int from = frames.toAnalysis(std::max(first - 1, frames.firstFileFrame));
    const int to = frames.toAnalysis(std::min(last + 1, frames.lastFileFrame()));
    gaps.push_back({std::min(from, to), std::max(from, to)});
  }
  return gaps;
}

GaitInput skeletonGaitInput(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                            const TakeSteps& steps, std::vector<GaitFrameRange> gaps) {
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  if (positions.size() != static_cast<size_t>(frames) * static_cast<size_t>(joints)) {
    throw std::invalid_argument("skeleton gait: positions do not match the motion's frames");
  }
  const FootContacts& c = steps.contacts;
  for (int j : {c.leftAnkle, c.leftToe, c.rightAnkle, c.rightToe, steps.rootJoint}) {
    if (j < 0 || j >= joints) {
      throw std::invalid_argument("skeleton gait: the steps name a joint the motion lacks");
    }
  }
  GaitInput in;
  in.frameTimeS = motion.frameTimeS();
  in.frameCount = frames;
  in.upAxis = motion.upAxis();
  in.leftContacts = c.leftIntervals;
  in.rightContacts = c.rightIntervals;
  in.gaps = std::move(gaps);
  for (const ContactInterval& b : c.brushes) in.brushes.push_back({b.first, b.last});
  in.legLengthM = skeletonLegLengthM(motion.skeleton(), motion.upAxis());
  auto at = [&](int frame, int joint) -> const Eigen::Vector3d& {
    return positions[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
                     static_cast<size_t>(joint)];
  };
  in.leftFootM.reserve(static_cast<size_t>(frames));
  in.rightFootM.reserve(static_cast<size_t>(frames));
  in.rootM.reserve(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    in.leftFootM.push_back(0.5 * (at(f, c.leftAnkle) + at(f, c.leftToe)));
    in.rightFootM.push_back(0.5 * (at(f, c.rightAnkle) + at(f, c.rightToe)));
    in.rootM.push_back(at(f, steps.rootJoint));
  }
  for (const Step& s : steps.steps) {
    GaitStepSpan span;
    span.index = s.index;
    span.startFrame = s.startFrame;
    span.endFrame = s.endFrame;
    span.foot = s.foot;
    span.endFoot = s.endFoot;
    span.fromRest = s.fromRest;
    span.toRest = s.toRest;
    span.bilateralStart = s.bilateralStrike;
    span.bilateralEnd = s.bilateralEnd;
    in.steps.push_back(span);
  }
  return in;
}

TakeGait skeletonTakeGait(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                          const TakeSteps& steps, std::vector<GaitFrameRange> gaps) {
  return computeGait(skeletonGaitInput(motion, positions, steps, std::move(gaps)));
}

}  // namespace stepgraph
