// How a motion stores its frames (Motion.h): rotations and the translations below the root in
// floats, the root's translation in doubles. The precision this keeps is measured here on a long
// constructed walk, against the same arithmetic in doubles, with the tolerances docs/method.md
// states ("How motion is stored").
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Rotation.h"

namespace stepgraph {
namespace {

Skeleton rootAndLeg() {
  Skeleton s;
  s.addJoint({"Hips", -1, Eigen::Vector3d(0, 0.95, 0), {}, false});
  s.addJoint({"LeftUpLeg", 0, Eigen::Vector3d(0.09, -0.05, 0), {}, false});
  s.addJoint({"LeftLeg", 1, Eigen::Vector3d(0, -0.42, 0), {}, false});
  s.addJoint({"LeftFoot", 2, Eigen::Vector3d(0, -0.42, 0), {}, false});
  return s;
}

// One frame of a walk along +Z at 1.4 m/s: the root far from the origin late in the take, the
// legs swinging through a 1.1 s cycle.
struct WalkFrame {
  std::vector<Eigen::Vector3d> translations;
  std::vector<Eigen::Quaterniond> rotations;
};

WalkFrame walkFrame(const Skeleton& s, int f, double frameTimeS) {
  const double t = f * frameTimeS;
  const double phase = 2.0 * M_PI * t / 1.1;
  WalkFrame w;
  for (int j = 0; j < s.jointCount(); ++j) w.translations.push_back(s.joint(j).restOffsetM);
  w.translations[0] = Eigen::Vector3d(0.0, 0.95 + 0.02 * std::cos(2 * phase), 1.4 * t);
  w.rotations = {axisRotation(1, 0.05 * std::sin(phase)), axisRotation(0, -0.44 * std::sin(phase)),
                 axisRotation(0, 0.9 * std::max(0.0, -std::sin(phase))),
                 axisRotation(0, 0.17 * std::cos(phase))};
  return w;
}

// An hour at 120 Hz (432,001 frames, 5 km of walking): the root is kept exactly, every other
// value to a float's precision, and what the analysis computes from them (world positions,
// speeds) to within a micrometre of the double arithmetic.
TEST(MotionStorage, ALongWalkKeepsTheRootExactAndEverythingElseWithinAMicrometre) {
  const Skeleton s = rootAndLeg();
  const double dt = 1.0 / 120.0;
  const int frames = 3600 * 120 + 1;
  Motion m(s, dt, 0);
  m.reserveFrames(frames);
  for (int f = 0; f < frames; ++f) {
    const WalkFrame w = walkFrame(s, f, dt);
    m.appendFrame(w.translations.data(), w.rotations.data());
  }
  ASSERT_EQ(m.frameCount(), frames);
  // 28 bytes per joint and frame, 24 for the root: 3.3 times less than 56 + 56 in doubles.
  EXPECT_LE(m.frameBytes(), static_cast<size_t>(frames) * (4 * 28 + 24) + 64);

  double worstFootM = 0.0, worstSpeedMps = 0.0, worstAngleRad = 0.0;
  Eigen::Vector3d previousRoot = Eigen::Vector3d::Zero();
  for (int f = 0; f < frames; f += 7) {
    const WalkFrame w = walkFrame(s, f, dt);
    // The root: the very doubles given, 5 km out.
    ASSERT_EQ(m.rootTranslationM(f), w.translations[0]) << f;
    ASSERT_EQ(m.localTranslationM(f, 0), w.translations[0]) << f;
    for (int j = 0; j < s.jointCount(); ++j) {
      const Eigen::Quaterniond q = m.localRotation(f, j);
      worstAngleRad =
          std::max(worstAngleRad, q.angularDistance(w.rotations[static_cast<size_t>(j)]));
    }
    // World positions (forward kinematics) against the same chain in doubles.
    Eigen::Vector3d p = w.translations[0];
    Eigen::Quaterniond q = w.rotations[0];
    for (int j = 1; j < s.jointCount(); ++j) {
      p += q * w.translations[static_cast<size_t>(j)];
      q = q * w.rotations[static_cast<size_t>(j)];
    }
    const std::vector<Eigen::Vector3d> world = computePose(m, f).positionsM;
    worstFootM = std::max(worstFootM, (world[3] - p).norm());
    if (f > 0) {
      // Speeds over 7 frames: from the stored root, as the analysis takes them.
      const double v = (m.rootTranslationM(f) - previousRoot).norm() / (7 * dt);
      const double exact =
          (w.translations[0] - walkFrame(s, f - 7, dt).translations[0]).norm() / (7 * dt);
      worstSpeedMps = std::max(worstSpeedMps, std::abs(v - exact));
    }
    previousRoot = m.rootTranslationM(f);
  }
  EXPECT_LT(worstAngleRad, 1e-6);  // 0.00006 degrees
  EXPECT_LT(worstFootM, 1e-6);     // a micrometre, 5 km from the origin
  EXPECT_LT(worstSpeedMps, 1e-9);
  const Eigen::Vector3d end = m.rootTranslationM(frames - 1);
  EXPECT_NEAR(end.z(), 1.4 * 3600.0, 1e-9);

  // What a float root would have cost there: a float's step at 5 km is 0.49 mm, 4 % of the
  // 11.7 mm one frame travels: speeds from frame to frame would be off by that much.
  const double z = end.z();
  const double floatStepM = std::nextafter(static_cast<float>(z), 1e9f) - static_cast<float>(z);
  EXPECT_GT(floatStepM / (1.4 * dt), 0.04);
}

TEST(MotionStorage, FramesAppendCropAndCopyInPlace) {
  const Skeleton s = rootAndLeg();
  const double dt = 1.0 / 60.0;
  Motion m(s, dt, 0);
  for (int f = 0; f < 10; ++f) {
    const WalkFrame w = walkFrame(s, f, dt);
    m.appendFrame(w.translations.data(), w.rotations.data());
  }
  // Built at rest: the rest offsets and no rotation, in every frame.
  const Motion rest(s, dt, 3);
  EXPECT_EQ(rest.frameCount(), 3);
  EXPECT_EQ(rest.source().fileFrameCount, 3);
  EXPECT_TRUE(rest.localTranslationM(2, 3).isApprox(s.joint(3).restOffsetM, 1e-7));
  EXPECT_EQ(rest.localRotation(2, 1).coeffs(), Eigen::Quaterniond::Identity().coeffs());

  Motion cropped = m;
  cropped.cropFrames(3, 6);
  ASSERT_EQ(cropped.frameCount(), 4);
  Motion copied(s, dt, 0);
  for (int f = 3; f <= 6; ++f) copied.appendFrameFrom(m, f);
  for (int f = 0; f < 4; ++f) {
    for (int j = 0; j < s.jointCount(); ++j) {
      EXPECT_EQ(cropped.localTranslationM(f, j), m.localTranslationM(f + 3, j));
      EXPECT_EQ(cropped.localRotation(f, j).coeffs(), m.localRotation(f + 3, j).coeffs());
      EXPECT_EQ(copied.localTranslationM(f, j), m.localTranslationM(f + 3, j));
      EXPECT_EQ(copied.localRotation(f, j).coeffs(), m.localRotation(f + 3, j).coeffs());
    }
  }
  // A setter writes what the getter returns (the root in doubles, the rest in floats).
  m.setLocalTranslationM(4, 0, Eigen::Vector3d(1e4 + 1e-9, 0.9, -3.0));
  EXPECT_EQ(m.localTranslationM(4, 0), Eigen::Vector3d(1e4 + 1e-9, 0.9, -3.0));
  m.setLocalTranslationM(4, 2, Eigen::Vector3d(0.25, -0.5, 0.125));  // exact in a float
  EXPECT_EQ(m.localTranslationM(4, 2), Eigen::Vector3d(0.25, -0.5, 0.125));
}

}  // namespace
}  // namespace stepgraph
