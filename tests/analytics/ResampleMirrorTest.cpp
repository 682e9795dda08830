#include <gtest/gtest.h>

#include <cmath>

#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Mirror.h"
#include "stepgraph/analytics/Resample.h"
#include "stepgraph/analytics/Rotation.h"

namespace stepgraph {
namespace {

Skeleton legs(const std::string& left, const std::string& right) {
  Skeleton s;
  s.addJoint({"Hips", -1, Eigen::Vector3d::Zero(), {}, false});
  s.addJoint({left, 0, Eigen::Vector3d(0.1, -0.05, 0), {}, false});
  s.addJoint({left + "_end", 1, Eigen::Vector3d(0, -0.9, 0.02), {}, true});
  s.addJoint({right, 0, Eigen::Vector3d(-0.12, -0.05, 0), {}, false});
  s.addJoint({right + "_end", 3, Eigen::Vector3d(0, -0.88, 0), {}, true});
  return s;
}

TEST(Mirror, NameRules) {
  Skeleton s;
  s.addJoint({"root", -1, {}, {}, false});
  for (const char* n : {"lfemur", "rfemur", "LHipJoint", "RHipJoint", "lowerback"}) {
    s.addJoint({n, 0, {}, {}, false});
  }
  EXPECT_EQ(mirrorName("LeftUpLeg", s), "RightUpLeg");
  EXPECT_EQ(mirrorName("RightFoot", s), "LeftFoot");
  EXPECT_EQ(mirrorName("Foot_L", s), "Foot_R");
  EXPECT_EQ(mirrorName("L_Hand", s), "R_Hand");
  EXPECT_EQ(mirrorName("hand.r", s), "hand.l");
  EXPECT_EQ(mirrorName("left_knee", s), "right_knee");
  EXPECT_EQ(mirrorName("lfemur", s), "rfemur");
  EXPECT_EQ(mirrorName("LHipJoint", s), "RHipJoint");
  EXPECT_EQ(mirrorName("lowerback", s), "lowerback");  // no "rowerback": no side
  EXPECT_EQ(mirrorName("root", s), "root");
}

TEST(Mirror, WorldPositionsAreReflectedTwins) {
  Motion m(legs("LeftUpLeg", "RightUpLeg"), 1.0 / 30, 2);
  for (int f = 0; f < 2; ++f) {
    m.setLocalTranslationM(f, 0, Eigen::Vector3d(0.3 * f, 0.95, 0.2));
    m.setLocalRotation(f, 0, eulerToQuaternion({2, 0, 1}, {0.2, 0.1 * f, -0.4}));
    m.setLocalRotation(f, 1, eulerToQuaternion({2, 0, 1}, {0.5, -0.3, 0.1}));
    m.setLocalRotation(f, 3, eulerToQuaternion({2, 0, 1}, {-0.2, 0.6, 0.3}));
  }
  const Motion mirrored = mirror(m, Axis::X);
  const std::vector<int> twin = mirrorMap(m.skeleton());
  EXPECT_EQ(twin[1], 3);
  EXPECT_EQ(twin[2], 4);
  for (int f = 0; f < 2; ++f) {
    const Pose a = computePose(m, f), b = computePose(mirrored, f);
    for (int j = 0; j < m.jointCount(); ++j) {
      Eigen::Vector3d expected = a.positionsM[static_cast<size_t>(twin[static_cast<size_t>(j)])];
      expected.x() = -expected.x();
      EXPECT_TRUE(b.positionsM[static_cast<size_t>(j)].isApprox(expected, 1e-12)) << j;
    }
  }
  // Mirroring twice is the identity.
  const Motion twice = mirror(mirrored, Axis::X);
  const Pose a = computePose(m, 1), c = computePose(twice, 1);
  for (size_t j = 0; j < a.positionsM.size(); ++j) {
    EXPECT_TRUE(a.positionsM[j].isApprox(c.positionsM[j], 1e-12));
  }
}

TEST(Resample, HalvesRateWithSlerpAndLerp) {
  Skeleton s;
  s.addJoint({"root", -1, {}, {}, false});
  Motion m(s, 1.0 / 120.0, 121);  // one second
  for (int f = 0; f <= 120; ++f) {
    m.setLocalTranslationM(f, 0, Eigen::Vector3d(f / 120.0 * 2.0, 1.0, 0.0));
    m.setLocalRotation(f, 0, axisRotation(1, f / 120.0 * M_PI / 2));
  }
  const Motion r = resample(m, 1.0 / 60.0);
  ASSERT_EQ(r.frameCount(), 61);
  EXPECT_DOUBLE_EQ(r.frameTimeS(), 1.0 / 60.0);
  EXPECT_NEAR(r.rootTranslationM(30).x(), 1.0, 1e-12);
  EXPECT_LT(r.localRotation(30, 0).angularDistance(axisRotation(1, M_PI / 4)), 1e-6);
  // A rate that does not divide: 120 -> 50 fps keeps the duration.
  const Motion odd = resample(m, 1.0 / 50.0);
  EXPECT_EQ(odd.frameCount(), 51);
  EXPECT_NEAR(odd.rootTranslationM(25).x(), 1.0, 1e-12);
}

TEST(Anomalies, FindsTPoseAndTeleport) {
  Skeleton s;
  s.addJoint({"root", -1, {}, {}, false});
  s.addJoint({"a", 0, Eigen::Vector3d(0, 1, 0), {}, false});
  Motion m(s, 1.0 / 120.0, 50);
  for (int f = 0; f < 50; ++f) {
    m.setLocalTranslationM(f, 0, Eigen::Vector3d(0.01 * f, 1, 0));
    m.setLocalRotation(f, 1, axisRotation(0, 0.6 + 0.001 * f));
  }
  m.setLocalRotation(0, 1, Eigen::Quaterniond::Identity());  // synthetic rest pose
  m.setLocalTranslationM(30, 0, Eigen::Vector3d::Zero());    // teleport to the origin
  const auto anomalies = detectAnomalies(m);
  ASSERT_GE(anomalies.size(), 3u);
  EXPECT_EQ(anomalies[0].kind, Anomaly::Kind::TPoseFrame);
  EXPECT_EQ(anomalies[0].frame, 0);
  EXPECT_EQ(anomalies[1].kind, Anomaly::Kind::RootTeleport);
  EXPECT_EQ(anomalies[1].frame, 30);
  EXPECT_EQ(suggestedSkipFrames(anomalies), 1);
}

}  // namespace
}  // namespace stepgraph
