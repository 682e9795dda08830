// Inertialized seams on hand-made steps: the output switches to the new step at once, keeps the
// old step's pose and velocity at the seam, and the offset decays; the spring itself.
#include <gtest/gtest.h>

#include <cmath>

#include "ConstructedSkeleton.h"
#include "stepgraph/analytics/BlendStep.h"
#include "stepgraph/analytics/StitchSteps.h"

namespace stepgraph {
namespace {

// A root moving at 1 m/s and a hinge swinging from 0 to `amplitudeRad` over the step's 30 frames,
// planted throughout; 10 frames of the take either side of the step.
ClipSource hinge(double amplitudeRad, double heightM) {
  const Skeleton s = test::hipsAndLimb();
  ClipSource src;
  src.motion = Motion(s, 1.0 / 60.0, 51);
  for (int f = 0; f < 51; ++f) {
    src.motion.setLocalTranslationM(f, 0, Eigen::Vector3d{0.0, heightM, f / 60.0});
    src.motion.setLocalRotation(f, 1,
                                Eigen::Quaterniond(Eigen::AngleAxisd(amplitudeRad * (f - 10) / 30.0,
                                                                     Eigen::Vector3d::UnitX())));
  }
  src.leftContact.assign(51, 1);
  src.rightContact.assign(51, 0);
  return src;
}

double hingeAngle(const Motion& m, int f) {
  const Eigen::AngleAxisd aa(m.localRotation(f, 1));
  return aa.angle() * (aa.axis().x() < 0.0 ? -1.0 : 1.0);
}

TEST(SynthesisStitch, ASeamKeepsPoseAndVelocityAndTheOffsetDecays) {
  const ClipSource a = hinge(0.6, 0.90), b = hinge(-0.3, 0.86);
  StepClip clip;
  clip.take = {"t"};
  clip.startFrame = 10;
  clip.endFrame = 40;
  clip.speedMps = 1.0;
  BlendOptions options;
  options.wantedMps = -1.0;
  options.pre = options.post = kSeamExtensionFrames;
  const std::vector<StepSegment> steps = {
      blendStep({{&a, &clip, 1.0, 1.0}}, a.motion.skeleton(), {0}, Axis::Y, options),
      blendStep({{&b, &clip, 1.0, 1.0}}, b.motion.skeleton(), {0}, Axis::Y, options)};
  const StitchedMotion out = stitchSteps(steps, {0});
  ASSERT_EQ(out.seamFrames.size(), 1u);
  const int s = out.seamFrames[0];
  const Motion& m = out.motion;
  // Without the offset the pose would jump by 0.6 rad at the seam (the plain steps do).
  EXPECT_NEAR(hingeAngle(out.plain, s) - hingeAngle(out.plain, s - 1), -0.6, 0.05);
  // With it: the old step's pose carries on, with its velocity (0.02 rad per frame).
  EXPECT_NEAR(hingeAngle(m, s) - hingeAngle(m, s - 1), 0.02, 0.005);
  const double jerk =
      (hingeAngle(m, s + 1) - hingeAngle(m, s)) - (hingeAngle(m, s) - hingeAngle(m, s - 1));
  // The offset's spring accelerates the joint back, by a twentieth of the pop a switch would be.
  EXPECT_LT(std::abs(jerk), 0.05 * 0.6);
  // The root height too: continuous at the seam, the new step's own after a few half-lives.
  EXPECT_NEAR(m.localTranslationM(s, 0).y(), 0.90, 0.002);
  const int later = std::min(m.frameCount() - 1, s + 24);  // four half-lives
  EXPECT_NEAR(m.localTranslationM(later, 0).y(), 0.86, 0.01 * 0.04 + 0.002);
  EXPECT_LT(std::abs(hingeAngle(m, later) - hingeAngle(out.plain, later)), 0.1 * 0.6);
  // Placed end to end: the root travels on without a gap.
  EXPECT_NEAR(m.localTranslationM(s, 0).z() - m.localTranslationM(s - 1, 0).z(), 1.0 / 60.0, 1e-3);
}

TEST(SynthesisStitch, TheOffsetSpringIsCriticallyDampedAndSettles) {
  double x = 1.0, v = 0.0, previous = 1.0;
  for (int f = 0; f < 60; ++f) {
    decayOffset(x, v, 0.1, 1.0 / 60.0);
    EXPECT_LE(x, previous + 1e-12) << "frame " << f;  // no overshoot, no bounce
    EXPECT_GE(x, 0.0);
    previous = x;
  }
  EXPECT_LT(x, 0.01);
  // A velocity offset alone moves the output a little and then settles: v0 / (y e) at most.
  x = 0.0, v = 1.0;
  double peak = 0.0;
  for (int f = 0; f < 60; ++f) {
    decayOffset(x, v, 0.1, 1.0 / 60.0);
    peak = std::max(peak, x);
  }
  const double y = 2.0 * std::log(2.0) / 0.1;
  EXPECT_NEAR(peak, 1.0 / (y * std::exp(1.0)), 0.002);
  EXPECT_LT(std::abs(x), 0.001);
  EXPECT_THROW(validateStitchOptions({0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace stepgraph
