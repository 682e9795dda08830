// Two-bone leg IK and foot locking on the constructed biped.
#include <gtest/gtest.h>

#include <cmath>

#include "SynthFixtures.h"
#include "stepgraph/analytics/IkFootLock.h"
#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MetricsSynthesis.h"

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

TEST(SynthesisIk, TwoBoneReachesTheTargetAndKeepsTheFootOrientation) {
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  Motion& m = take.source.motion;
  const LegChain leg = findLegChains(m.skeleton())->left;
  for (int frame : {5, 20, 37}) {
    const Pose before = computePose(m, frame);
    const Eigen::Vector3d target =
        before.positionsM[static_cast<size_t>(leg.ankle)] + Eigen::Vector3d(0.03, 0.02, -0.06);
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    const IkResult r = solveTwoBoneIk(m, frame, before, leg, target, axis);
    EXPECT_TRUE(r.reached);
    const Pose after = computePose(m, frame);
    EXPECT_LT((after.positionsM[static_cast<size_t>(leg.ankle)] - target).norm(), 1e-9);
    EXPECT_LT(r.residualM, 1e-9);
    // Bone lengths and the hip are untouched; the foot's world orientation is kept.
    EXPECT_LT((after.positionsM[static_cast<size_t>(leg.hip)] -
               before.positionsM[static_cast<size_t>(leg.hip)])
                  .norm(),
              1e-12);
    EXPECT_NEAR(after.orientations[static_cast<size_t>(leg.ankle)].angularDistance(
                    before.orientations[static_cast<size_t>(leg.ankle)]),
                0.0, 1e-9);
    // Pelvis and the other leg are untouched.
    const LegChain other = findLegChains(m.skeleton())->right;
    EXPECT_LT((after.positionsM[static_cast<size_t>(other.ankle)] -
               before.positionsM[static_cast<size_t>(other.ankle)])
                  .norm(),
              1e-12);
  }
}

TEST(SynthesisIk, UnreachableTargetStretchesTowardsIt) {
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  Motion& m = take.source.motion;
  const LegChain leg = findLegChains(m.skeleton())->left;
  const Pose before = computePose(m, 10);
  const Eigen::Vector3d hip = before.positionsM[static_cast<size_t>(leg.hip)];
  const Eigen::Vector3d target = hip + Eigen::Vector3d(0.0, -1.5, 0.2);
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const IkResult r = solveTwoBoneIk(m, 10, before, leg, target, axis);
  EXPECT_FALSE(r.reached);
  const Pose after = computePose(m, 10);
  const Eigen::Vector3d ankle = after.positionsM[static_cast<size_t>(leg.ankle)];
  EXPECT_NEAR((ankle - hip).norm(), 0.9, 1e-4);  // fully stretched
  EXPECT_GT((ankle - hip).normalized().dot((target - hip).normalized()), 0.9999);
}

TEST(SynthesisIk, FootLockRemovesInjectedSliding) {
  // Drag the whole body sideways at 0.15 m/s: planted feet slide by ~9 cm per stance (sideways,
  // so the IK has to leave the sagittal plane; the leg stays within reach).
  test::ConstructedTake take = test::makeGait(test::walkSpec(1.3));
  Motion& m = take.source.motion;
  for (int f = 0; f < m.frameCount(); ++f) m.localTranslationM(f, 0).x() += 0.15 * f / 60.0;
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
  const FootLockReport report = lockFeet(m, legs, left, right);
  EXPECT_EQ(report.unreachedFrames, 0);
  EXPECT_LT(report.maxResidualCm, 1e-4);
  for (const ContactSlide& c : measureContactSlides(m, legs, left, right)) {
    EXPECT_LT(c.slideCm, 0.01) << footName(c.foot) << " contact at " << c.firstFrame;
  }
}

}  // namespace
}  // namespace stepgraph
