// Blending on hand-made clips: the corrected weight, the choice of the two enclosing clips or a
// single time-scaled one, the common contact-to-contact duration, slerped rotations and the
// root speed scaled to the wanted velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "SynthFixtures.h"
#include "stepgraph/analytics/BlendStep.h"
#include "stepgraph/analytics/SynthesisClipSelection.h"

namespace stepgraph {
namespace {

StepClip clip(const std::string& take, const std::string& action, Foot foot, double v) {
  StepClip c;
  c.take = {take};
  c.action = action;
  c.foot = foot;
  c.startFrame = 10;
  c.endFrame = 40;
  c.speedMps = v;
  return c;
}

TEST(SynthesisBlend, WeightIsCorrected) {
  // w on clip i with w v_i + (1 - w) v_j = v_want.
  EXPECT_DOUBLE_EQ(blendWeight(1.5, 2.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(blendWeight(2.0, 2.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(blendWeight(1.0, 2.0, 1.0), 0.0);
  const double w = blendWeight(1.3, 1.6, 1.2);
  EXPECT_NEAR(w * 1.6 + (1.0 - w) * 1.2, 1.3, 1e-12);
  EXPECT_DOUBLE_EQ(blendWeight(1.0, 1.4, 1.4), 1.0);
}

TEST(SynthesisBlend, SelectsTheNearestEnclosingPairOfTheActionAndFoot) {
  const std::vector<StepClip> clips = {
      clip("a", "walk", Foot::Left, 1.0), clip("b", "walk", Foot::Left, 1.2),
      clip("c", "walk", Foot::Left, 1.6), clip("d", "walk", Foot::Right, 1.3),
      clip("e", "run", Foot::Left, 1.35), clip("f", "walk", Foot::Left, 2.0)};
  const auto choice = selectClips(clips, "walk", Foot::Left, 1.3);
  ASSERT_TRUE(choice.has_value());
  EXPECT_TRUE(choice->enclosed);
  // 1.2 (b) is nearer than 1.6 (c): b is clip i.
  EXPECT_EQ(choice->primary, 1);
  EXPECT_EQ(choice->secondary, 2);
  EXPECT_NEAR(choice->weight, (1.3 - 1.6) / (1.2 - 1.6), 1e-12);
  EXPECT_NEAR(choice->weight * 1.2 + (1 - choice->weight) * 1.6, 1.3, 1e-12);
  EXPECT_DOUBLE_EQ(choice->timeScale, 1.0);
}

TEST(SynthesisBlend, OutsideTheClipsUsesTheNearestTimeScaled) {
  const std::vector<StepClip> clips = {clip("a", "walk", Foot::Left, 1.0),
                                       clip("b", "walk", Foot::Left, 1.2)};
  auto choice = selectClips(clips, "walk", Foot::Left, 1.5);
  ASSERT_TRUE(choice.has_value());
  EXPECT_FALSE(choice->enclosed);
  EXPECT_TRUE(choice->single());
  EXPECT_EQ(choice->primary, 1);
  EXPECT_NEAR(choice->timeScale, 1.25, 1e-12);
  choice = selectClips(clips, "walk", Foot::Left, 3.0);
  EXPECT_NEAR(choice->timeScale, 1.5, 1e-12);  // capped: the rest comes from root scaling
  EXPECT_FALSE(selectClips(clips, "walk", Foot::Right, 1.0).has_value());
  ClipSelectionOptions onlyA;
  onlyA.accept = [](const StepClip& c) { return c.take.id == "a"; };
  EXPECT_EQ(selectClips(clips, "walk", Foot::Left, 1.1, onlyA)->primary, 0);
}

// Two hand-made clips: a single hinge joint swinging at different amplitudes, root moving at
// constant speed. Clip A: 30 frames at 1.0 m/s; clip B: 20 frames at 2.0 m/s.
ClipSource handMade(double speedMps, int frames, double amplitudeRad) {
  Skeleton s;
  Joint root;
  root.name = "Hips";
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  s.addJoint(root);
  Joint limb;
  limb.name = "Limb";
  limb.parent = 0;
  limb.restOffsetM = {0, -0.5, 0};
  limb.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  s.addJoint(limb);
  ClipSource src;
  const int total = frames + 21;  // 10 frames either side of the clip, plus one
  src.motion = Motion(s, 1.0 / 60.0, total);
  for (int f = 0; f < total; ++f) {
    const double u = static_cast<double>(f - 10) / frames;
    src.motion.localTranslationM(f, 0) = {0.0, 0.9, speedMps * f / 60.0};
    src.motion.localRotation(f, 1) =
        Eigen::Quaterniond(Eigen::AngleAxisd(amplitudeRad * u, Eigen::Vector3d::UnitX()));
  }
  src.leftContact.assign(static_cast<size_t>(total), 0);
  src.rightContact.assign(static_cast<size_t>(total), 0);
  return src;
}

TEST(SynthesisBlend, BlendsTimeWarpedClipsAndHitsTheWantedSpeed) {
  const ClipSource a = handMade(1.0, 30, 0.6);
  const ClipSource b = handMade(2.0, 20, 0.2);
  StepClip ca = clip("a", "walk", Foot::Left, 1.0);
  ca.startFrame = 10;
  ca.endFrame = 40;
  StepClip cb = clip("b", "walk", Foot::Left, 2.0);
  cb.startFrame = 10;
  cb.endFrame = 30;
  const double want = 1.25;
  const double w = blendWeight(want, 1.0, 2.0);  // 0.75 on A
  BlendOptions options;
  options.wantedMps = want;
  options.pre = 3;
  options.post = 3;
  const StepSegment seg = blendStep({{&a, &ca, w, 1.0}, {&b, &cb, 1.0 - w, 1.0}},
                                    a.motion.skeleton(), {0}, Axis::Y, options);
  // Common duration: w * 30 + (1 - w) * 20 frames, contact to contact.
  EXPECT_EQ(seg.frames, static_cast<int>(std::lround(w * 30 + (1 - w) * 20)));
  EXPECT_EQ(seg.motion.frameCount(), 3 + seg.frames + 3 + 1);
  // Displacements blend linearly (0.5 m and 0.667 m per step), durations too: the blend's
  // own speed is their ratio, not the weighted mean speed. Root scaling closes the gap exactly.
  const double distanceM = w * 0.5 + (1 - w) * 2.0 * 20.0 / 60.0;
  EXPECT_NEAR(seg.sourceMps, distanceM / (seg.frames / 60.0), 1e-9);
  EXPECT_GT(std::abs(seg.sourceMps - want), 0.05);  // so the scaling below is doing work
  EXPECT_NEAR(seg.achievedMps, want, 1e-9);
  // Rotations: at normalised time u both clips' hinge angles are amplitude * u; the blend is
  // their slerp, i.e. (w * 0.6 + (1 - w) * 0.2) * u about the same axis.
  for (int local : {0, seg.frames / 2, seg.frames}) {
    const double u = static_cast<double>(local) / seg.frames;
    const Eigen::AngleAxisd aa(seg.motion.localRotation(seg.frame(local), 1));
    EXPECT_NEAR(std::abs(aa.angle()), (w * 0.6 + (1 - w) * 0.2) * u, 1e-6) << "u = " << u;
  }
  // The step's ground frame: pelvis at the origin at the strike, height over the support.
  const Eigen::Vector3d& start = seg.motion.localTranslationM(seg.frame(0), 0);
  EXPECT_NEAR(start.x(), 0.0, 1e-12);
  EXPECT_NEAR(start.z(), 0.0, 1e-12);
  EXPECT_NEAR(start.y(), 0.9, 1e-12);
  // Frames before the strike come from the takes' own earlier frames (moving backwards).
  EXPECT_LT(seg.motion.localTranslationM(0, 0).z(), -0.01);
}

TEST(SynthesisBlend, SingleClipIsTimeScaled) {
  const ClipSource a = handMade(1.0, 30, 0.6);
  StepClip ca = clip("a", "walk", Foot::Left, 1.0);
  BlendOptions options;
  options.timeScale = 1.5;
  options.wantedMps = 1.5;
  const StepSegment seg =
      blendStep({{&a, &ca, 1.0, 1.0}}, a.motion.skeleton(), {0}, Axis::Y, options);
  EXPECT_EQ(seg.frames, 20);
  // Playing 1.5x faster already gives 1.5 m/s: no root scaling needed.
  EXPECT_NEAR(seg.sourceMps, 1.5, 1e-9);
  EXPECT_NEAR(seg.speedScale, 1.0, 1e-9);
}

TEST(SynthesisBlend, RejectsClipsOutsideTheirTake) {
  const ClipSource a = handMade(1.0, 30, 0.6);
  StepClip bad = clip("a", "walk", Foot::Left, 1.0);
  bad.endFrame = 500;
  EXPECT_THROW(blendStep({{&a, &bad, 1.0, 1.0}}, a.motion.skeleton(), {0}, Axis::Y, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace stepgraph
