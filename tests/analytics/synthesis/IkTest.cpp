// Two-bone leg IK and foot locking on the constructed biped: targets reached, the knee's bend
// plane kept, the knee never straighter than before, misses that say why.
#include <gtest/gtest.h>

#include <cmath>

#include "SynthFixtures.h"
#include "stepgraph/analytics/IkFootLock.h"
#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MetricsSynthesis.h"
#include "stepgraph/analytics/MotionQuality.h"

namespace stepgraph {
namespace {

TEST(SynthesisIk, FindsLegChainsByName) {
  const auto legs = findLegChains(test::bipedSkeleton());
  ASSERT_TRUE(legs.has_value());
  const Skeleton s = test::bipedSkeleton();
  EXPECT_EQ(s.joint(legs->left.ankle).name, "LeftFoot");
  EXPECT_EQ(s.joint(legs->left.knee).name, "LeftLeg");
  EXPECT_EQ(s.joint(legs->left.hip).name, "LeftUpLeg");
  EXPECT_EQ(s.joint(legs->right.toe).name, "RightToeBase");
  EXPECT_NEAR(legs->left.lengthM, 0.9, 1e-12);
  EXPECT_EQ(legs->left.footPoints.size(), 3u);  // ankle, toe, toe end site
}

TEST(SynthesisIk, FindsCmuAsfAndBandaiNames) {
  for (const auto& names : std::vector<std::vector<std::string>>{
           {"lfemur", "ltibia", "lfoot", "rfemur", "rtibia", "rfoot"},
           {"UpperLeg_L", "LowerLeg_L", "Foot_L", "UpperLeg_R", "LowerLeg_R", "Foot_R"}}) {
    Skeleton s;
    Joint root;
    root.name = "root";
    s.addJoint(root);
    for (int side = 0; side < 2; ++side) {
      int parent = 0;
      for (int k = 0; k < 3; ++k) {
        Joint j;
        j.name = names[static_cast<size_t>(side * 3 + k)];
        j.parent = parent;
        j.restOffsetM = {0, k == 0 ? 0.0 : -0.4, 0};
        parent = s.addJoint(j);
      }
    }
    const auto legs = findLegChains(s);
    ASSERT_TRUE(legs.has_value()) << names[0];
    EXPECT_EQ(s.joint(legs->left.ankle).name, names[2]);
    EXPECT_EQ(s.joint(legs->right.hip).name, names[3]);
  }
}

const Eigen::Vector3d& at(const Pose& pose, int joint) {
  return pose.positionsM[static_cast<size_t>(joint)];
}

Eigen::Vector3d bendNormal(const Pose& pose, const LegChain& leg) {
  return (at(pose, leg.knee) - at(pose, leg.hip))
      .cross(at(pose, leg.ankle) - at(pose, leg.knee))
      .normalized();
}

TEST(SynthesisIk, TwoBoneReachesTheTargetAndKeepsTheFootOrientation) {
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  Motion& m = take.source.motion;
  const LegChain leg = findLegChains(m.skeleton())->left;
  for (int frame : {5, 20, 37}) {
    const Pose before = computePose(m, frame);
    // Nearer the hip than the ankle is (the knee bends further) and 2 cm out of the leg's plane.
    const Eigen::Vector3d target = at(before, leg.hip) +
                                   0.97 * (at(before, leg.ankle) - at(before, leg.hip)) +
                                   Eigen::Vector3d(0.02, 0.0, 0.0);
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    const IkResult r = solveTwoBoneIk(m, frame, before, leg, target, axis);
    EXPECT_TRUE(r.reached) << ikMissName(r.why);
    const Pose after = computePose(m, frame);
    EXPECT_LT((at(after, leg.ankle) - target).norm(), 1e-6);
    EXPECT_LT(r.residualM, 1e-9);
    // Bone lengths and the hip are untouched; the foot's world orientation is kept.
    EXPECT_LT((at(after, leg.hip) - at(before, leg.hip)).norm(), 1e-12);
    EXPECT_NEAR(after.orientations[static_cast<size_t>(leg.ankle)].angularDistance(
                    before.orientations[static_cast<size_t>(leg.ankle)]),
                0.0, 1e-6);
    // Pelvis and the other leg are untouched.
    const LegChain other = findLegChains(m.skeleton())->right;
    EXPECT_LT((at(after, other.ankle) - at(before, other.ankle)).norm(), 1e-12);
  }
}

TEST(SynthesisIk, KeepsTheBendPlaneAndNeverStraightensTheKnee) {
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  const LegChain leg = findLegChains(take.source.motion.skeleton())->left;
  const int frame = 20;
  const Pose before = computePose(take.source.motion, frame);
  const double flexion =
      kneeFlexionDeg(at(before, leg.hip), at(before, leg.knee), at(before, leg.ankle));
  ASSERT_GT(flexion, 2.0);
  // In the leg's own plane, nearer: the knee bends further about the same axis.
  {
    Motion m = take.source.motion;
    const Eigen::Vector3d target =
        at(before, leg.hip) + 0.95 * (at(before, leg.ankle) - at(before, leg.hip));
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    ASSERT_TRUE(solveTwoBoneIk(m, frame, before, leg, target, axis).reached);
    const Pose after = computePose(m, frame);
    EXPECT_GT(bendNormal(after, leg).dot(bendNormal(before, leg)), 1.0 - 1e-9);
    EXPECT_GT(kneeFlexionDeg(at(after, leg.hip), at(after, leg.knee), at(after, leg.ankle)),
              flexion + 1.0);
  }
  // Further than the knee's own flexion reaches: a miss that says why, with the knee exactly as
  // bent as before and the ankle moved towards the target as far as that allows.
  {
    Motion m = take.source.motion;
    const Eigen::Vector3d target = at(before, leg.hip) +
                                   1.05 * (at(before, leg.ankle) - at(before, leg.hip)) +
                                   Eigen::Vector3d(0.0, 0.0, 0.03);
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    const IkResult r = solveTwoBoneIk(m, frame, before, leg, target, axis);
    EXPECT_FALSE(r.reached);
    EXPECT_EQ(r.why, IkMiss::BeyondSourceFlexion);
    EXPECT_GT(r.residualM, 0.01);
    const Pose after = computePose(m, frame);
    EXPECT_NEAR(kneeFlexionDeg(at(after, leg.hip), at(after, leg.knee), at(after, leg.ankle)),
                flexion, 1e-4);
    EXPECT_GT((at(after, leg.ankle) - at(after, leg.hip))
                  .normalized()
                  .dot((target - at(before, leg.hip)).normalized()),
              1.0 - 1e-9);
  }
}

TEST(SynthesisIk, BeyondTheStraightLegIsAMissAndKeepsTheKneeBent) {
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  Motion& m = take.source.motion;
  const LegChain leg = findLegChains(m.skeleton())->left;
  const Pose before = computePose(m, 10);
  const Eigen::Vector3d hip = at(before, leg.hip);
  const Eigen::Vector3d target = hip + Eigen::Vector3d(0.0, -1.5, 0.2);
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const IkResult r = solveTwoBoneIk(m, 10, before, leg, target, axis);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.why, IkMiss::BeyondLegLength);
  const Pose after = computePose(m, 10);
  const Eigen::Vector3d ankle = at(after, leg.ankle);
  // As far as the clip's own flexion reaches (not the straight leg), towards the target.
  EXPECT_NEAR((ankle - hip).norm(), (at(before, leg.ankle) - hip).norm(), 1e-6);
  EXPECT_LT((ankle - hip).norm(), 0.9 - 1e-3);
  EXPECT_GT((ankle - hip).normalized().dot((target - hip).normalized()), 0.9999);
}

TEST(SynthesisIk, FootLockRemovesInjectedSliding) {
  // Drag the whole body sideways at 0.15 m/s: planted feet slide by ~9 cm per stance (sideways,
  // so the IK has to leave the sagittal plane; the leg stays within reach).
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  Motion& m = take.source.motion;
  for (int f = 0; f < m.frameCount(); ++f)
    m.setLocalTranslationM(f, 0,
                           m.localTranslationM(f, 0) + Eigen::Vector3d(0.15 * f / 60.0, 0, 0));
  const LegChains legs = *findLegChains(m.skeleton());
  const auto& left = take.source.leftContact;
  const auto& right = take.source.rightContact;
  const auto before = measureContactSlides(m, legs, left, right);
  ASSERT_GE(before.size(), 6u);
  for (const ContactSlide& c : before) {
    if (c.lastFrame - c.firstFrame > 30) {
      EXPECT_GT(c.slideCm, 7.0);
    }
  }
  const Motion unlocked = m;
  const FootLockReport report = lockFeet(m, legs, left, right);
  EXPECT_EQ(report.unreachedFrames, 0);
  for (const ContactSlide& c : measureContactSlides(m, legs, report.held[0], report.held[1])) {
    EXPECT_LT(c.slideCm, 0.5) << footName(c.foot) << " contact at " << c.firstFrame;
  }
  // The held contacts are the given ones (the constructed feet do not slide in or pitch off).
  int given = 0, held = 0;
  for (size_t f = 0; f < left.size(); ++f) {
    given += left[f] + right[f];
    held += report.held[0][f] + report.held[1][f];
  }
  EXPECT_GT(held, 0.9 * given);
  // No knee is straighter than before the lock.
  for (int f = 0; f < m.frameCount(); ++f) {
    const Pose a = computePose(unlocked, f), b = computePose(m, f);
    for (const LegChain* leg : {&legs.left, &legs.right}) {
      EXPECT_GE(kneeFlexionDeg(at(b, leg->hip), at(b, leg->knee), at(b, leg->ankle)),
                kneeFlexionDeg(at(a, leg->hip), at(a, leg->knee), at(a, leg->ankle)) - 1e-4)
          << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace stepgraph
