#include <gtest/gtest.h>

#include <cmath>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/Units.h"

namespace stepgraph {
namespace {

// A two-bone chain: root at (1, 2, 3), child 1 m along +Y, end site 0.5 m along +X.
Motion chain(const AxisOrder& order, const Eigen::Vector3d& rootAngles,
             const Eigen::Vector3d& childAngles) {
  Skeleton s;
  s.addJoint({"root", -1, Eigen::Vector3d::Zero(), {}, false});
  s.addJoint({"child", 0, Eigen::Vector3d(0, 1, 0), {}, false});
  s.addJoint({"child_end", 1, Eigen::Vector3d(0.5, 0, 0), {}, true});
  Motion m(s, 1.0 / 60.0, 1);
  m.setLocalTranslationM(0, 0, Eigen::Vector3d(1, 2, 3));
  m.setLocalRotation(0, 0, eulerToQuaternion(order, rootAngles));
  m.setLocalRotation(0, 1, eulerToQuaternion(order, childAngles));
  return m;
}

TEST(Kinematics, NinetyDegreeRotationsByHand) {
  // Root rotates 90 deg about Z: the child offset +Y maps to -X.
  // Child rotates 90 deg about Y: its end offset +X maps to -Z (locally), then root Z: -Z.
  const Motion m = chain({2, 1, 0}, {M_PI / 2, 0, 0}, {0, M_PI / 2, 0});
  const Pose p = computePose(m, 0);
  EXPECT_TRUE(p.positionsM[1].isApprox(Eigen::Vector3d(0, 2, 3), 1e-6));
  EXPECT_TRUE(p.positionsM[2].isApprox(Eigen::Vector3d(0, 2, 2.5), 1e-6));
}

TEST(Kinematics, SixOrdersMatchClosedForm) {
  const AxisOrder orders[] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const Eigen::Vector3d a(0.4, -0.9, 0.25), b(-0.3, 0.6, 1.2);
  for (const AxisOrder& order : orders) {
    const Motion m = chain(order, a, b);
    // Closed form: R = Ri(a0) Rj(a1) Rk(a2) as Eigen AngleAxis products.
    auto closed = [&](const Eigen::Vector3d& e) {
      return Eigen::Matrix3d(Eigen::AngleAxisd(e[0], Eigen::Vector3d::Unit(order[0])) *
                             Eigen::AngleAxisd(e[1], Eigen::Vector3d::Unit(order[1])) *
                             Eigen::AngleAxisd(e[2], Eigen::Vector3d::Unit(order[2])));
    };
    const Eigen::Vector3d child = Eigen::Vector3d(1, 2, 3) + closed(a) * Eigen::Vector3d(0, 1, 0);
    const Eigen::Vector3d end = child + closed(a) * closed(b) * Eigen::Vector3d(0.5, 0, 0);
    const Pose p = computePose(m, 0);
    EXPECT_TRUE(p.positionsM[1].isApprox(child, 1e-6));
    EXPECT_TRUE(p.positionsM[2].isApprox(end, 1e-6));
    const auto all = computeAllPositions(m);
    EXPECT_TRUE(all[2].isApprox(end, 1e-6));
  }
}

TEST(Units, GuessesCommonUnitsFromHeight) {
  EXPECT_EQ(guessUnit(1.75).name, "m");
  EXPECT_EQ(guessUnit(170.0).name, "cm");
  EXPECT_EQ(guessUnit(30.5).name, "cmu");  // CMU: about 30 units of 0.05644 m
  EXPECT_EQ(guessUnit(68.0).name, "inch");
  EXPECT_EQ(guessUnit(1650.0).name, "mm");
  EXPECT_NEAR(guessUnit(30.0).unitScaleM, 0.0254 / 0.45, 1e-12);
}

}  // namespace
}  // namespace stepgraph
