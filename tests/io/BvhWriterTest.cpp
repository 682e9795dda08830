// BVH writer: round trips (BVH and ASF/AMC input, real and constructed) and atomic output.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "IoTestUtil.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

// Writes, re-reads with automatic unit detection, and returns the worst joint distance.
double roundTripErrorM(const Motion& motion, Motion* reread = nullptr) {
  const std::string text = bvhToString(motion);
  const Motion back = readBvhText(text, "roundtrip.bvh");
  EXPECT_EQ(back.frameCount(), motion.frameCount());
  EXPECT_DOUBLE_EQ(back.source().unitScaleM, motion.source().unitScaleM);
  EXPECT_NEAR(back.frameTimeS(), motion.frameTimeS(), 1e-12);
  if (reread) *reread = back;
  return test::maxJointDistanceM(motion, back);
}

std::filesystem::path sample(const std::string& relative) {
  return stepgraph::test::mocapDir() / relative;
}

TEST(BvhWriter, RoundTripOfBvhInput) {
  const auto path = stepgraph::test::sourceDir() / "tests/data/bvh/mixed_orders.bvh";
  const Motion m = readBvh(path);
  Motion back;
  EXPECT_LT(roundTripErrorM(m, &back), 1e-6);
  // Joints keep their own rotation order; joints with position channels keep 6 channels.
  const auto& foot = back.skeleton().joint(back.skeleton().find("mixamorig:LeftFoot"));
  EXPECT_EQ(foot.channels.size(), 6u);
  const auto& head = back.skeleton().joint(back.skeleton().find("Head"));
  EXPECT_EQ(head.channels,
            (std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
  EXPECT_TRUE(back.skeleton().joint(back.skeleton().find("Head_End")).isEndSite);
}

TEST(BvhWriter, RoundTripOfSharedCmuBvh) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Motion m = readBvh(sample("cmu_bvh/09/09_01.bvh"));
  EXPECT_LT(roundTripErrorM(m), 1e-6);
}

TEST(BvhWriter, RoundTripOfAsfAmcInput) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const char* take : {"cmu_asfamc/09/09_01.amc", "cmu_asfamc/127/127_04.amc"}) {
    SCOPED_TRACE(take);
    const Motion m = loadMotion(sample(take));
    Motion back;
    EXPECT_LT(roundTripErrorM(m, &back), 1e-6);
    ASSERT_EQ(back.jointCount(), m.jointCount());
    // Same joint order, ASF leaf end sites as BVH End Sites, root with 6 channels.
    for (int j = 0; j < m.jointCount(); ++j) {
      EXPECT_EQ(back.skeleton().joint(j).name, m.skeleton().joint(j).name);
      EXPECT_EQ(back.skeleton().joint(j).isEndSite, m.skeleton().joint(j).isEndSite);
    }
    EXPECT_EQ(back.skeleton().joint(0).channels.size(), 6u);
  }
}

TEST(BvhWriter, RoundTripOfTinyAsfAmcWithOneAndTwoDofBones) {
  const auto dir = stepgraph::test::sourceDir() / "tests/data/asfamc";
  const Motion m = readAsfAmc(dir / "tiny.asf", dir / "tiny_01.amc");
  Motion back;
  EXPECT_LT(roundTripErrorM(m, &back), 1e-6);
  // ltibia had one rotation dof: written with 3 rotation channels in ZYX order.
  EXPECT_EQ(back.skeleton().joint(back.skeleton().find("ltibia")).channels,
            (std::vector<Channel>{Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}));
}

TEST(BvhWriter, RoundTripOfRealTakesIncludingSixChannelJoints) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto dir = stepgraph::test::mocapDir();
  for (const char* take : {"bandai_namco_CC-BY-NC/dataset-2/dataset-2_walk_normal_001.bvh",
                           "cmu_bvh/07/07_12.bvh", "cmu_asfamc/14/14_21.amc"}) {
    SCOPED_TRACE(take);
    EXPECT_LT(roundTripErrorM(loadMotion(dir / take)), 1e-6);
  }
}

TEST(BvhWriter, TranslationsOffTheRestOffsetGetPositionChannels) {
  // A constructed motion: the child's translation moves although it has no position channels.
  Skeleton s;
  s.addJoint({"root", -1, Eigen::Vector3d::Zero(), {}, false});
  s.addJoint({"arm", 0, Eigen::Vector3d(0, 1.6, 0), {}, false});
  s.addJoint({"arm_End", 1, Eigen::Vector3d(0.5, 0, 0), {}, true});
  Motion m(s, 0.01, 4);
  for (int f = 0; f < 4; ++f) {
    m.setLocalTranslationM(f, 0, Eigen::Vector3d(0.1 * f, 0.9, 0));
    m.setLocalTranslationM(f, 1, Eigen::Vector3d(0, 1.6 + 0.01 * f, 0));
    // Angles near gimbal lock of ZYX (pitch about Y close to 90 degrees).
    m.setLocalRotation(
        f, 0, eulerToQuaternion({2, 1, 0}, Eigen::Vector3d(0.3, M_PI / 2 - 1e-9 * f, 0.2)));
    m.setLocalRotation(f, 1, eulerToQuaternion({0, 1, 2}, Eigen::Vector3d(0.1 * f, -0.4, 2.9)));
  }
  m.source().unitScaleM = 1.0;
  Motion back;
  EXPECT_LT(roundTripErrorM(m, &back), 1e-6);
  EXPECT_EQ(back.skeleton().joint(1).channels.size(), 6u);
}

TEST(BvhWriter, WritesInTheRequestedUnit) {
  const Motion m = readBvh(stepgraph::test::sourceDir() / "tests/data/bvh/mixed_orders.bvh");
  BvhWriteOptions options;
  options.unitScaleM = 1.0;  // metres instead of the file's centimetres
  const std::string text = bvhToString(m, options);
  EXPECT_NE(text.find("OFFSET 0.1 -0.05 0"), std::string::npos) << text.substr(0, 300);
  const Motion back = readBvhText(text, "m.bvh");
  EXPECT_EQ(back.source().unitsGuess, "m");
  EXPECT_LT(test::maxJointDistanceM(m, back), 1e-6);
}

TEST(BvhWriter, WriteBvhIsAtomicAndReplacesTheOldFile) {
  const auto dir = stepgraph::test::tempDir();
  const auto path = dir / "out/take.bvh";
  const Motion m = readBvh(stepgraph::test::sourceDir() / "tests/data/bvh/mixed_orders.bvh");
  writeFileAtomic(path, "old content");
  writeBvh(m, path);
  EXPECT_EQ(readFileText(path), bvhToString(m));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary file left behind
}

TEST(AtomicFile, FailureLeavesTheOldFileAndNoTemporary) {
  const auto dir = stepgraph::test::tempDir();
  writeFileAtomic(dir / "keep.txt", "old");
  // The target is a folder: rename fails, the temporary must be cleaned up.
  std::filesystem::create_directories(dir / "target.txt/inner");
  EXPECT_THROW(writeFileAtomic(dir / "target.txt", "new"), std::runtime_error);
  EXPECT_EQ(readFileText(dir / "keep.txt"), "old");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);  // keep.txt and the folder
  // A folder that cannot be created.
  EXPECT_THROW(writeFileAtomic(dir / "keep.txt/sub/file", "x"), std::runtime_error);
}

}  // namespace
}  // namespace stepgraph::io
