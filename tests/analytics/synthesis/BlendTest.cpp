// Blending on hand-made clips: the corrected weight, the common contact-to-contact duration
// (flights aligned and kept, contact phases time-scaled), slerped rotations and the root speed
// scaled towards the wanted velocity within the stride bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "ConstructedSkeleton.h"
#include "SynthFixtures.h"
#include "stepgraph/analytics/BlendStep.h"
#include "stepgraph/analytics/SynthesisClipSelection.h"
#include "stepgraph/analytics/SynthesisFrames.h"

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

// Two hand-made clips: a single hinge joint swinging at different amplitudes, root moving at
// constant speed. Clip A: 30 frames at 1.0 m/s; clip B: 20 frames at 2.0 m/s.
ClipSource handMade(double speedMps, int frames, double amplitudeRad) {
  const Skeleton s = test::hipsAndLimb();
  ClipSource src;
  const int total = frames + 21;  // 10 frames either side of the clip, plus one
  src.motion = Motion(s, 1.0 / 60.0, total);
  for (int f = 0; f < total; ++f) {
    const double u = static_cast<double>(f - 10) / frames;
    src.motion.setLocalTranslationM(f, 0, Eigen::Vector3d{0.0, 0.9, speedMps * f / 60.0});
    src.motion.setLocalRotation(
        f, 1, Eigen::Quaterniond(Eigen::AngleAxisd(amplitudeRad * u, Eigen::Vector3d::UnitX())));
  }
  src.leftContact.assign(static_cast<size_t>(total), 1);  // planted throughout: no flight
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

// A hand-made run step: contact for `contact` frames from the strike, then a flight of `flight`
// frames in which the root falls as a parabola at g, then the next strike.
ClipSource handMadeRun(int contact, int flight) {
  ClipSource src = handMade(3.0, contact + flight, 0.4);
  const int total = src.motion.frameCount();
  for (int f = 0; f < total; ++f) {
    const int local = f - 10;
    const bool flying = local > contact && local < contact + flight;
    src.leftContact[static_cast<size_t>(f)] = flying ? 0 : 1;
    if (flying) {
      const double t = (local - contact) / 60.0, span = flight / 60.0;
      Eigen::Vector3d root = src.motion.localTranslationM(f, 0);
      root.y() = 0.9 + 0.5 * 9.81 * t * (span - t);
      src.motion.setLocalTranslationM(f, 0, root);
    }
  }
  return src;
}

TEST(SynthesisBlend, AFlightKeepsItsDurationAndFallAndOnlyContactIsTimeScaled) {
  const ClipSource a = handMadeRun(12, 10);
  const ClipSource b = handMadeRun(14, 8);
  StepClip ca = clip("a", "run", Foot::Left, 3.0);
  ca.endFrame = 10 + 22;
  StepClip cb = clip("b", "run", Foot::Left, 3.0);
  cb.endFrame = 10 + 22;
  EXPECT_DOUBLE_EQ(clipPhases(a, ca).flightEnd - clipPhases(a, ca).flightStart, 9.0);
  BlendOptions options;
  options.timeScale = 1.25;  // faster contact: the flight must not speed up with it
  options.wantedMps = -1.0;
  options.pre = options.post = 2;
  const StepSegment single =
      blendStep({{&a, &ca, 1.0, 1.0}}, a.motion.skeleton(), {0}, Axis::Y, options);
  EXPECT_NEAR(single.flightS, 9.0 / 60.0, 1e-12);
  // Contact 13 frames / 1.25 + flight 9 frames.
  EXPECT_EQ(single.frames, static_cast<int>(std::lround(13.0 / 1.25 + 9.0)));
  // The root over the flight still falls at g: the flight plays at its own rate.
  int flightFrames = 0;
  std::vector<double> heights;
  for (int f = single.pre; f <= single.pre + single.frames; ++f) {
    if (single.leftContact[static_cast<size_t>(f)]) continue;
    ++flightFrames;
    heights.push_back(single.motion.localTranslationM(f, 0).y());
  }
  EXPECT_NEAR(flightFrames, 9, 1);
  // (A parabola's second difference is exact: g dt^2 between three frames of the arc.)
  ASSERT_GE(heights.size(), 5u);
  const size_t mid = heights.size() / 2;
  EXPECT_NEAR((2.0 * heights[mid] - heights[mid - 1] - heights[mid + 1]) * 3600.0, 9.81, 0.3);
  // Two clips whose flights differ: the blend flies for the weighted mean of the two.
  const StepSegment blend = blendStep({{&a, &ca, 0.75, 1.0}, {&b, &cb, 0.25, 1.0}},
                                      a.motion.skeleton(), {0}, Axis::Y, options);
  const double flightB = clipPhases(b, cb).flightEnd - clipPhases(b, cb).flightStart;
  EXPECT_NEAR(blend.flightS, (0.75 * 9.0 + 0.25 * flightB) / 60.0, 1e-12);
  const StepTiming timing = stepTiming({{&a, &ca, 1.0, 1.0}}, 1.25);
  EXPECT_NEAR(timing.flightS, 9.0 / 60.0, 1e-12);
  EXPECT_NEAR(timing.contactS, 13.0 / 60.0 / 1.25, 1e-12);
}

TEST(SynthesisBlend, TheStrideScaleStaysWithinItsBounds) {
  const ClipSource a = handMade(1.0, 30, 0.6);
  StepClip ca = clip("a", "walk", Foot::Left, 1.0);
  BlendOptions options;
  options.wantedMps = 2.0;  // twice the clip's speed: the stride may give 15 %, no more
  const StepSegment seg =
      blendStep({{&a, &ca, 1.0, 1.0}}, a.motion.skeleton(), {0}, Axis::Y, options);
  EXPECT_NEAR(seg.speedScale, 1.15, 1e-12);
  EXPECT_NEAR(seg.achievedMps, 1.15, 1e-9);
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
