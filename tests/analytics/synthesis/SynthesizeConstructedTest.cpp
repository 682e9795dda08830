// End-to-end synthesis on constructed takes: a walk-to-run whose seams must be continuous,
// whose planted feet must not slide, and which must follow the requested profile.
#include <gtest/gtest.h>

#include <cmath>

#include "SynthFixtures.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisFrames.h"
#include "stepgraph/analytics/SynthesisSteps.h"

namespace stepgraph {
namespace {

SynthesisRequest walkToRun(double from, double to, ProfileKind profile = ProfileKind::Endpoint) {
  SynthesisRequest r;
  r.origin = "walk";
  r.target = "run";
  r.vFromMps = from;
  r.vToMps = to;
  r.profile = profile;
  return r;
}

void expectSmoothAndPlanted(const SynthesisResult& result) {
  const Motion& m = result.motion;
  ASSERT_GT(m.frameCount(), 10);
  EXPECT_TRUE(result.metrics.finite);
  for (int f = 0; f < m.frameCount(); ++f) {
    for (int j = 0; j < m.jointCount(); ++j) {
      ASSERT_TRUE(m.localTranslationM(f, j).allFinite()) << "frame " << f;
      ASSERT_TRUE(m.localRotation(f, j).coeffs().allFinite()) << "frame " << f;
    }
  }
  // Continuous root: no frame-to-frame jump beyond what the fastest step's speed allows.
  double fastest = 0.0;
  for (const auto& s : result.steps) fastest = std::max(fastest, s.plan.wantedMps);
  const double limitM = 1.25 * fastest * m.frameTimeS() + 0.01;
  EXPECT_LT(result.metrics.maxRootStepM, limitM);
  const std::vector<int> pelvis = pelvisChain(m);
  for (int seam : result.seamFrames) {
    for (int f = seam - 4; f <= seam + 4; ++f) {
      const Eigen::Vector3d a = computePose(m, f - 1).positionsM[0];
      const Eigen::Vector3d b = computePose(m, f).positionsM[0];
      EXPECT_LT((b - a).norm(), limitM) << "root jump at frame " << f << " near seam " << seam;
    }
  }
  // Planted feet: no contact slides more than 2 cm.
  ASSERT_FALSE(result.metrics.contacts.empty());
  for (const ContactSlide& c : result.metrics.contacts) {
    EXPECT_LT(c.slideCm, 2.0) << footName(c.foot) << " contact " << c.firstFrame << ".."
                              << c.lastFrame;
  }
  // Seams fall on strikes: the foot that starts the next step is held from where it settles,
  // within 0.1 s of the seam (the contacts a synthesis reports are the frames its feet are held).
  for (size_t k = 1; k < result.steps.size(); ++k) {
    const int seam = result.seamFrames[k - 1];
    const auto& flags =
        result.steps[k].plan.foot == Foot::Left ? result.leftContact : result.rightContact;
    bool planted = false;
    for (int f = seam; f <= seam + 6 && f < static_cast<int>(flags.size()); ++f)
      planted = planted || flags[static_cast<size_t>(f)];
    EXPECT_TRUE(planted) << "no foot planted after seam " << seam;
  }
}

TEST(SynthesizeConstructed, WalkToRunIsContinuousPlantedAndOnProfile) {
  MemoryClipProvider provider;
  const LookupTable table = test::constructedWalkRunTable(provider);
  const SynthesisResult result = synthesize(table, walkToRun(1.3, 3.6), provider);
  ASSERT_EQ(result.steps.size(), 5u);
  EXPECT_EQ(result.seamFrames.size(), 4u);
  expectSmoothAndPlanted(result);
  for (const SynthesizedStep& step : result.steps) {
    double weights = 0.0;
    for (const SynthesizedClip& c : step.clips) weights += c.weight;
    EXPECT_NEAR(weights, 1.0, 1e-12);
    // Achieved on the stitched, foot-locked motion (the seam blends move it a little).
    EXPECT_NEAR(step.achievedMps, step.plan.wantedMps, 0.08 * step.plan.wantedMps)
        << "step " << step.plan.step;
  }
  EXPECT_DOUBLE_EQ(result.steps.front().plan.wantedMps, 1.3);
  EXPECT_DOUBLE_EQ(result.steps.back().plan.wantedMps, 3.6);
  // Every step reaches its speed: clips enclose every wanted velocity here.
  for (const SynthesizedStep& step : result.steps) {
    EXPECT_TRUE(step.plan.ranking.reaches) << "step " << step.plan.step;
    EXPECT_TRUE(step.note.empty()) << step.note;
  }
  // The seams are no rougher than the steps themselves, measured as written (MotionQuality).
  const MotionQuality q = measureMotionQuality(result.motion, synthesisExpectations(result));
  EXPECT_LE(q.maxSeamAccelerationRatio, 1.3);
  EXPECT_LT(q.headingDriftDeg, 2.0);
  EXPECT_LT(result.metrics.penetrationMaxCm, 1.0);
}

TEST(SynthesizeConstructed, SeamsAlignHeadingAcrossTakesFacingElsewhere) {
  // The run takes head along +X, the walks along +Z: the synthesised path must stay straight.
  MemoryClipProvider provider;
  LookupTable table = test::constructedWalkRunTable(provider);
  for (double v : {2.4, 3.0, 3.6, 4.2}) {
    test::GaitSpec spec = test::runSpec(v);
    spec.headingRad = 0.5 * M_PI;
    char id[32];
    std::snprintf(id, sizeof id, "run_%.2f", v);
    provider.add({id}, test::makeGait(spec).source);
  }
  const SynthesisResult result = synthesize(table, walkToRun(1.3, 3.6), provider);
  expectSmoothAndPlanted(result);
  const Motion& m = result.motion;
  const Eigen::Vector3d end = m.rootTranslationM(m.frameCount() - 1);
  EXPECT_GT(end.z(), 2.0);
  EXPECT_LT(std::abs(end.x()), 0.05) << "the path turned: heading not aligned at a seam";
}

TEST(SynthesizeConstructed, FootLockIsWhatKeepsFeetPlanted) {
  // Asking for speeds the clips do not have forces root scaling; without the lock the feet
  // would slide, with it they do not.
  MemoryClipProvider provider;
  const LookupTable table = test::constructedWalkRunTable(provider, {1.0, 1.9}, {2.4, 4.2});
  const SynthesisResult locked = synthesize(table, walkToRun(1.3, 3.6), provider);
  EXPECT_GT(locked.maxSlideBeforeIkCm, 2.0);
  EXPECT_LT(locked.metrics.maxSlideCm, 2.0);
  SynthesisOptions noLock;
  noLock.lockFeet = false;
  const SynthesisResult loose = synthesize(table, walkToRun(1.3, 3.6), provider, noLock);
  EXPECT_GT(loose.metrics.maxSlideCm, 2.0);
}

TEST(SynthesizeConstructed, ProfilesGiveTheirVelocities) {
  MemoryClipProvider provider;
  const LookupTable table = test::constructedWalkRunTable(provider);
  for (ProfileKind kind : {ProfileKind::Endpoint, ProfileKind::Literal, ProfileKind::Linear}) {
    const SynthesisResult r = synthesize(table, walkToRun(1.2, 3.4, kind), provider);
    ASSERT_EQ(r.steps.size(), r.profile.speedsMps.size());
    for (size_t s = 0; s < r.steps.size(); ++s) {
      EXPECT_DOUBLE_EQ(r.steps[s].plan.wantedMps, r.profile.speedsMps[s]);
    }
    EXPECT_LT(r.metrics.velocityMaxErrorMps, 0.3) << profileKindName(kind);
  }
}

TEST(SynthesizeConstructed, MissingSourceIsAClearError) {
  MemoryClipProvider provider;
  LookupTable table = test::constructedWalkRunTable(provider);
  MemoryClipProvider empty;
  try {
    synthesize(table, walkToRun(1.3, 3.6), empty);
    FAIL() << "expected a clip-source error";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.kind(), SynthesisError::Kind::ClipSource);
    EXPECT_NE(std::string(e.what()).find("take '"), std::string::npos) << e.what();
  }
}

TEST(SynthesizeConstructed, AClipBeyondItsTakeIsAClearErrorNotARead) {
  // A table that does not match its takes (edited, or hostile): its clips end a million frames
  // past the takes' last frame. Synthesis must refuse before it reads a frame of them.
  MemoryClipProvider provider;
  LookupTable table = test::constructedWalkRunTable(provider);
  for (StepClip& clip : table.clips) clip.endFrame += 1'000'000;
  try {
    synthesize(table, walkToRun(1.3, 3.6), provider);
    FAIL() << "expected a clip-source error";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.kind(), SynthesisError::Kind::ClipSource);
    EXPECT_NE(std::string(e.what()).find("outside its"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("re-run stepgraph analyze"), std::string::npos)
        << e.what();
  }
}

TEST(SynthesizeConstructed, ExportSkeletonMakesEveryJointFullyAnimated) {
  Skeleton s = test::bipedSkeleton();
  s.joint(2).channels = {Channel::Xrotation};  // a one-axis knee (CMU ASF style)
  s.joint(0).channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  const Skeleton out = exportSkeleton(s);
  EXPECT_EQ(out.joint(0).channels.size(), 6u);
  EXPECT_EQ(out.joint(0).channels[0], Channel::Xposition);
  ASSERT_EQ(out.joint(2).channels.size(), 3u);
  EXPECT_EQ(out.joint(2).channels[0], Channel::Xrotation);  // the original channel stays first
  for (const Joint& j : out.joints()) {
    if (j.isEndSite) {
      EXPECT_TRUE(j.channels.empty());
    }
  }
}

}  // namespace
}  // namespace stepgraph
