// The readers on the real takes of ../shared/mocap (skipped with a message where absent) and on
// the bundled samples.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "IoTestUtil.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Units.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

// A joint whose parent is the root and that has its own position channels is a second root
// (Bandai's Hips under joint_Root): its distance to the parent is the capture's trajectory,
// not a bone.
bool isBone(const Skeleton& skeleton, int joint) {
  const Joint& j = skeleton.joint(joint);
  if (j.parent < 0) return false;
  bool positions = false;
  for (Channel c : j.channels) positions = positions || !isRotation(c);
  return !(positions && skeleton.joint(j.parent).parent < 0);
}

// Every shared take is +Y up, and the detector says so with a wide margin (the figures go to
// docs/compatibility.md); turned to Z-up, each is found Z-up.
TEST(RealData, EveryTakeIsDetectedPlusYUpAndTurnedOnesAreFoundTurned) {
  STEPGRAPH_REQUIRE_MOCAP();
  double lowestCos = 1.0, highestRunnerUp = -1.0;
  for (const auto& take : stepgraph::test::manifestTakes()) {
    SCOPED_TRACE(take.file);
    const Motion m = loadMotion(stepgraph::test::mocapDir() / take.file);
    EXPECT_EQ(m.source().fileUp, UpDirection{});
    EXPECT_EQ(m.source().upChoice, "detected");
    const UpAxisEstimate e = detectUpAxis(upAxisTracks(m));
    EXPECT_TRUE(e.sure) << e.reason;
    lowestCos = std::min(lowestCos, e.extensionCos);
    highestRunnerUp = std::max(highestRunnerUp, e.runnerUpCos);
    Motion turned = m;
    turned.source().fileUp = UpDirection{Axis::Z, false};
    const Motion zUp = inFileAxes(turned);
    const UpAxisEstimate z = detectUpAxis(upAxisTracks(zUp));
    EXPECT_TRUE(z.sure);
    EXPECT_EQ(upDirectionName(z.up), "+Z");
  }
  std::printf("shared takes: lowest extension cosine %.3f, highest runner-up %.3f\n", lowestCos,
              highestRunnerUp);
}

TEST(RealData, EveryManifestTakeLoadsWithTheManifestFrameCountAndRigidBones) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto takes = stepgraph::test::manifestTakes();
  ASSERT_GE(takes.size(), 79u);
  for (const auto& take : takes) {
    SCOPED_TRACE(take.file);
    Motion m;
    try {
      m = loadMotion(stepgraph::test::mocapDir() / take.file);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(m.frameCount(), take.frames);
    EXPECT_EQ(m.source().fileFrameCount, take.frames);
    EXPECT_NEAR(m.frameTimeS(), take.frameTimeS, 1e-6);
    // Unit detection: a person 1.2-2.0 m tall in every take.
    const double heightM = restHeightM(m);
    EXPECT_GT(heightM, 0.9);
    EXPECT_LT(heightM, 2.2);
    if (take.file.rfind("bandai", 0) == 0 || take.file.rfind("accad", 0) == 0) {
      EXPECT_EQ(m.source().unitsGuess, "cm");
    } else {
      EXPECT_EQ(m.source().unitsGuess, "cmu");
      EXPECT_DOUBLE_EQ(m.source().unitScaleM, kCmuUnitM);
    }
    // Bone lengths stay constant across frames.
    const auto positions = computeAllPositions(m);
    const int n = m.jointCount();
    double worst = 0.0;
    std::string worstJoint;
    for (int j = 0; j < n; ++j) {
      if (!isBone(m.skeleton(), j)) continue;
      const int p = m.skeleton().joint(j).parent;
      const double rest =
          (positions[static_cast<size_t>(j)] - positions[static_cast<size_t>(p)]).norm();
      for (int f = 1; f < m.frameCount(); ++f) {
        const size_t base = static_cast<size_t>(f) * static_cast<size_t>(n);
        const double length =
            (positions[base + static_cast<size_t>(j)] - positions[base + static_cast<size_t>(p)])
                .norm();
        if (std::abs(length - rest) > worst) {
          worst = std::abs(length - rest);
          worstJoint = m.skeleton().joint(j).name;
        }
      }
    }
    EXPECT_LT(worst, 1e-6) << "bone ending at " << worstJoint << " changes length";
  }
}

TEST(RealData, CmuBvhTakesReportTheirSyntheticTPose) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Motion m = loadMotion(stepgraph::test::mocapDir() / "cmu_bvh/09/09_01.bvh");
  ASSERT_FALSE(m.source().anomalies.empty());
  EXPECT_EQ(m.source().anomalies.front().kind, Anomaly::Kind::TPoseFrame);
  EXPECT_EQ(m.source().anomalies.front().frame, 0);
  bool suggested = false;
  for (const auto& w : m.source().warnings) {
    suggested = suggested || w.find("--skip-frames 1") != std::string::npos;
  }
  EXPECT_TRUE(suggested);
  EXPECT_EQ(m.frameCount(), 149);  // reported, not dropped

  // 07_12 also has a bad frame 1 (root at the origin).
  const Motion bad = loadMotion(stepgraph::test::mocapDir() / "cmu_bvh/07/07_12.bvh");
  bool teleport = false;
  for (const auto& a : bad.source().anomalies)
    teleport = teleport || a.kind == Anomaly::Kind::RootTeleport;
  EXPECT_TRUE(teleport);

  LoadOptions skip;
  skip.skipFrames = 1;
  const Motion skipped = loadMotion(stepgraph::test::mocapDir() / "cmu_bvh/09/09_01.bvh", skip);
  EXPECT_EQ(skipped.frameCount(), 148);
  EXPECT_EQ(skipped.source().fileFrameOffset, 1);
  EXPECT_EQ(skipped.source().fileFrameCount, 149);
  EXPECT_EQ(skipped.source().anomalies.front().frame, 0);  // file frame numbers
  EXPECT_TRUE(skipped.rootTranslationM(0).isApprox(m.rootTranslationM(1), 1e-15));
  // Skipped, the T-pose is handled: a note, no warning (nor advice to skip it).
  for (const auto& w : skipped.source().warnings) {
    EXPECT_EQ(w.find("T-pose"), std::string::npos) << w;
    EXPECT_EQ(w.find("--skip-frames"), std::string::npos) << w;
  }
  EXPECT_EQ(skipped.source().notes,
            std::vector<std::string>{"file frame 0 skipped: synthetic T-pose at frame 0"});
  EXPECT_TRUE(m.source().notes.empty());  // nothing skipped: nothing handled

  // Skipping too little leaves what is still there, and still advises.
  const Motion badOnce = loadMotion(stepgraph::test::mocapDir() / "cmu_bvh/07/07_12.bvh", skip);
  bool advised = false;
  for (const auto& w : badOnce.source().warnings)
    advised = advised || w.find("consider --skip-frames 2") != std::string::npos;
  EXPECT_TRUE(advised);
}

TEST(RealData, SkipLeadingFramesAfterLoadingReportsTheAnomalyAsHandled) {
  STEPGRAPH_REQUIRE_MOCAP();
  Motion m = loadMotion(stepgraph::test::mocapDir() / "cmu_bvh/09/09_01.bvh");
  const size_t readerWarnings = m.source().warnings.size() - 2;  // T-pose and the advice
  skipLeadingFrames(m, 1, "automatically");
  EXPECT_EQ(m.frameCount(), 148);
  EXPECT_EQ(m.source().fileFrameOffset, 1);
  EXPECT_EQ(m.source().warnings.size(), readerWarnings);
  EXPECT_EQ(
      m.source().notes,
      std::vector<std::string>{"file frame 0 skipped automatically: synthetic T-pose at frame 0"});
  // Frames without anomalies leave no note.
  skipLeadingFrames(m, 3);
  EXPECT_EQ(m.source().notes.size(), 1u);
  EXPECT_EQ(m.source().fileFrameOffset, 4);
}

TEST(RealData, AmcAndBvhOfTake0901AgreeAfterTheTPoseFrame) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto dir = stepgraph::test::mocapDir();
  const Motion amc = loadMotion(dir / "cmu_asfamc/09/09_01.amc");
  const Motion bvh = loadMotion(dir / "cmu_bvh/09/09_01.bvh");
  ASSERT_EQ(amc.frameCount(), 148);
  ASSERT_EQ(bvh.frameCount(), 149);
  double worstRoot = 0.0;
  for (int f = 0; f < amc.frameCount(); ++f) {
    worstRoot = std::max(worstRoot, (amc.rootTranslationM(f) - bvh.rootTranslationM(f + 1)).norm());
  }
  EXPECT_LT(worstRoot, 1e-3);
  // The joints agree too (same skeleton under other names): an independent check of the
  // Acclaim rotation conventions (C * M * C^-1, dof order) against the BVH conversion.
  const auto pa = computeAllPositions(amc);
  const auto pb = computeAllPositions(bvh);
  const std::pair<const char*, const char*> same[] = {
      {"lfemur", "LeftUpLeg"},  {"ltibia", "LeftLeg"},  {"lfoot", "LeftFoot"},
      {"ltoes", "LeftToeBase"}, {"rtibia", "RightLeg"}, {"rtoes_End", "RightToeBase_End"},
      {"upperback", "Spine"},   {"thorax", "Spine1"}};
  for (const auto& [asfName, bvhName] : same) {
    const int a = amc.skeleton().find(asfName);
    const int b = bvh.skeleton().find(bvhName);
    ASSERT_GE(a, 0) << asfName;
    ASSERT_GE(b, 0) << bvhName;
    double worst = 0.0;
    for (int f = 0; f < amc.frameCount(); ++f) {
      worst = std::max(worst, (pa[static_cast<size_t>(f * amc.jointCount() + a)] -
                               pb[static_cast<size_t>((f + 1) * bvh.jointCount() + b)])
                                  .norm());
    }
    EXPECT_LT(worst, 1e-3) << asfName << " vs " << bvhName;
  }
}

}  // namespace
}  // namespace stepgraph::io
