// The independent quality measure (MotionQuality.h) on constructed motions whose answer is known:
// a flight that falls at g (and one played too fast), a pop at a seam it must catch, a constant
// and a turning heading, a sideways walk, a stop that holds still, a foot that slides.
#include <gtest/gtest.h>

#include <cmath>

#include "SynthFixtures.h"
#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/SynthesisAcceptance.h"

namespace stepgraph {
namespace {

// A run whose flights are long enough to fit (0.2 s) and whose pelvis height over every flight
// (and the frame either side, so the detector's frame of slack at a strike or a toe-off stays on
// the arc) is a parabola falling at `gravityMps2`.
test::ConstructedTake ballisticRun(double gravityMps2) {
  test::GaitSpec spec = test::runSpec(3.6);
  spec.stepS = 0.4;
  spec.dutyFactor = 0.25;
  spec.steps = 8;
  test::ConstructedTake take = test::makeGait(spec);
  Motion& m = take.source.motion;
  const auto& left = take.source.leftContact;
  const auto& right = take.source.rightContact;
  const int frames = m.frameCount();
  const double dt = m.frameTimeS();
  for (int f = 1; f < frames;) {
    if (left[static_cast<size_t>(f)] || right[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < frames && !left[static_cast<size_t>(g + 1)] &&
           !right[static_cast<size_t>(g + 1)])
      ++g;
    const int a = std::max(0, f - 1), b = std::min(frames - 1, g + 1);
    const double ya = m.localTranslationM(a, 0).y(), yb = m.localTranslationM(b, 0).y();
    const double span = (b - a) * dt;
    for (int k = a; k <= b; ++k) {
      const double t = (k - a) * dt;
      Eigen::Vector3d root = m.localTranslationM(k, 0);
      root.y() = ya + (yb - ya) * t / span + 0.5 * gravityMps2 * t * (span - t);
      m.setLocalTranslationM(k, 0, root);
    }
    f = g + 1;
  }
  return take;
}

TEST(MotionQuality, FitsTheGravityOfAParabola) {
  std::vector<double> h;
  for (int i = 0; i < 9; ++i) {
    const double t = i / 60.0;
    h.push_back(1.0 + 0.7 * t - 0.5 * 9.81 * t * t);
  }
  double rms = 1.0;
  const auto g = fitFlightGravityMps2(h, 1.0 / 60.0, &rms);
  ASSERT_TRUE(g);
  EXPECT_NEAR(*g, 9.81, 1e-9);
  EXPECT_LT(rms, 1e-12);
  EXPECT_FALSE(fitFlightGravityMps2({1.0, 2.0}, 1.0 / 60.0));
}

TEST(MotionQuality, ABallisticFlightFallsAtGAndATimeCompressedOneDoesNot) {
  for (const double gravity : {9.81, 16.0}) {
    SCOPED_TRACE(gravity);
    const Motion& m = ballisticRun(gravity).source.motion;
    const MotionQuality q = measureMotionQuality(m, {});
    ASSERT_GE(q.flights.size(), 6u);
    int fitted = 0;
    for (const FlightQuality& f : q.flights) {
      if (!f.gravityMps2 || f.firstFrame == 0 || f.lastFrame == m.frameCount() - 1) continue;
      ++fitted;
      EXPECT_NEAR(*f.gravityMps2, gravity, 0.05 * gravity) << f.firstFrame << ".." << f.lastFrame;
      // 0.2 s of flight, give or take the detector's frame of slack at either end.
      EXPECT_GE(f.durationS, 0.18);
      EXPECT_LE(f.durationS, 0.27);
    }
    EXPECT_GE(fitted, 6);
    const auto checks = checkAcceptance(q, {});
    ASSERT_EQ(checks.front().key, "flights");
    EXPECT_EQ(checks.front().met, gravity < 12.5) << checks.front().measured;
  }
}

TEST(MotionQuality, ConstantHeadingIsStraightAndFacesItsTravel) {
  test::GaitSpec spec = test::walkSpec(1.3);
  spec.headingRad = 30.0 * kDegToRad;
  spec.steps = 10;
  const MotionQuality q = measureMotionQuality(test::makeGait(spec).source.motion, {});
  EXPECT_LT(q.headingDriftDeg, 0.5);
  EXPECT_LT(q.pathTurnDeg, 0.5);
  EXPECT_LT(q.maxFacingVsTravelDeg, 0.5);
}

TEST(MotionQuality, ATurnAndASidewaysWalkAreSeen) {
  test::GaitSpec spec = test::walkSpec(1.3);
  spec.steps = 10;
  // Turning: the whole body yaws by 40 degrees over the motion, about the pelvis's path start.
  {
    Motion m = test::makeGait(spec).source.motion;
    const int frames = m.frameCount();
    for (int f = 0; f < frames; ++f) {
      const Eigen::Quaterniond yaw(
          Eigen::AngleAxisd(40.0 * kDegToRad * f / (frames - 1), Eigen::Vector3d::UnitY()));
      m.setLocalTranslationM(f, 0, yaw * m.localTranslationM(f, 0));
      m.setLocalRotation(f, 0, yaw * m.localRotation(f, 0));
    }
    const MotionQuality q = measureMotionQuality(m, {});
    EXPECT_NEAR(q.headingDriftDeg, 40.0 * (frames - 1 - 60.0) / (frames - 1), 4.0);
    EXPECT_GT(q.pathTurnDeg, 30.0);
  }
  // Sideways: the body faces 90 degrees away from where the pelvis travels.
  {
    Motion m = test::makeGait(spec).source.motion;
    const Eigen::Quaterniond quarter(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()));
    for (int f = 0; f < m.frameCount(); ++f)
      m.setLocalRotation(f, 0, quarter * m.localRotation(f, 0));
    const MotionQuality q = measureMotionQuality(m, {});
    EXPECT_NEAR(q.maxFacingVsTravelDeg, 90.0, 2.0);
    EXPECT_LT(q.headingDriftDeg, 0.5);
    const auto checks = checkAcceptance(q, {});
    for (const AcceptanceCheck& c : checks)
      if (c.key == "facing_vs_travel") {
        EXPECT_FALSE(c.met);
      }
  }
}

TEST(MotionQuality, APopAtASeamIsCaughtAndAPlainFrameIsNot) {
  test::GaitSpec spec = test::walkSpec(1.3);
  spec.steps = 10;
  const test::ConstructedTake take = test::makeGait(spec);
  const int seam = take.strikeFrames[5];
  Motion m = take.source.motion;
  // From the seam on, the spine is bent forward by 8 degrees more: the head jumps by 6 cm there.
  const int spine = m.skeleton().find("Spine");
  ASSERT_GE(spine, 0);
  const Eigen::Quaterniond bend(Eigen::AngleAxisd(8.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  for (int f = seam; f < m.frameCount(); ++f)
    m.setLocalRotation(f, spine, bend * m.localRotation(f, spine));
  QualityExpectations at;
  at.seamFrames = {seam};
  const MotionQuality popped = measureMotionQuality(m, at);
  ASSERT_EQ(popped.seams.size(), 1u);
  EXPECT_GT(popped.seams[0].accelerationRatio, 1.3)
      << popped.seams[0].joint << " " << popped.seams[0].accelerationMps2 << " vs "
      << popped.interiorAccelerationP99Mps2;
  EXPECT_EQ(popped.seams[0].joint, "Head");
  EXPECT_GT(popped.seams[0].jerkRatio, 1.3);
  // The same frame of the untouched motion is no rougher than the motion itself.
  const MotionQuality smooth = measureMotionQuality(take.source.motion, at);
  ASSERT_EQ(smooth.seams.size(), 1u);
  EXPECT_LE(smooth.seams[0].accelerationRatio, 1.3);
}

TEST(MotionQuality, AStopThatHoldsStillEndsAtRestWithBothFeetDown) {
  test::GaitSpec spec = test::walkSpec(1.2);
  spec.steps = 8;
  const test::ConstructedTake take = test::makeGait(spec);
  // Cut at the last frame of double support, then hold that pose for 0.5 s.
  int cut = -1;
  for (int f = take.source.motion.frameCount() - 20; f > 0; --f) {
    if (take.source.leftContact[static_cast<size_t>(f)] &&
        take.source.rightContact[static_cast<size_t>(f)]) {
      cut = f;
      break;
    }
  }
  ASSERT_GT(cut, 60);
  Motion m(take.source.motion.skeleton(), take.source.motion.frameTimeS(), 0);
  for (int f = 0; f <= cut; ++f) m.appendFrameFrom(take.source.motion, f);
  for (int f = 0; f < 30; ++f) m.appendFrameFrom(take.source.motion, cut);
  QualityExpectations e;
  e.vToMps = 0.0;
  e.restAtEnd = true;
  e.vFromMps = 1.2;
  e.steps.push_back({take.strikeFrames[1], take.strikeFrames[2], 1.2});
  const MotionQuality q = measureMotionQuality(m, e);
  EXPECT_LT(q.end.maxSpeedMps, 1e-9);
  EXPECT_TRUE(q.end.bothFeetDown);
  EXPECT_NEAR(q.start.meanSpeedMps, 1.2, 0.05);
  EXPECT_FALSE(q.start.bothFeetDown);
  ASSERT_EQ(q.steps.size(), 1u);
  EXPECT_TRUE(q.steps[0].redetected);
  EXPECT_NEAR(q.steps[0].achievedMps, 1.2, 0.05);
  for (const AcceptanceCheck& c : checkAcceptance(q, e)) {
    if (c.key == "start" || c.key == "end") {
      EXPECT_TRUE(c.met) << c.key << ": " << c.measured;
    }
  }
  // Asked to end at 0.6 m/s "at rest": the motion is still, so that velocity is not met, and the
  // check says why.
  e.vToMps = 0.6;
  for (const AcceptanceCheck& c : checkAcceptance(q, e)) {
    if (c.key != "end") continue;
    EXPECT_FALSE(c.met);
    EXPECT_NE(c.measured.find("cannot be met at rest"), std::string::npos) << c.measured;
  }
}

TEST(MotionQuality, KneesAndAPlantedFootThatSlides) {
  test::GaitSpec spec = test::walkSpec(1.3);
  spec.steps = 8;
  const test::ConstructedTake take = test::makeGait(spec);
  const Motion& m = take.source.motion;
  QualityExpectations e;
  for (Foot foot : {Foot::Left, Foot::Right}) {
    for (const PlantSpan& s :
         plantSpans(foot == Foot::Left ? take.source.leftContact : take.source.rightContact, foot))
      e.plantedSpans.push_back(s);
  }
  const MotionQuality planted = measureMotionQuality(m, e);
  EXPECT_GT(planted.lock.plantedFrames, 100);
  EXPECT_EQ(planted.lock.missedFrames, 0) << planted.lock.maxDeviationCm;
  EXPECT_GT(planted.minKneeFlexionDeg(), 1.0);
  EXPECT_LT(planted.leftKnee.maxFlexionDeg, 120.0);
  EXPECT_NEAR(kneeFlexionDeg({0, 1, 0}, {0, 0.5, 0}, {0, 0, 0}), 0.0, 1e-9);
  EXPECT_NEAR(kneeFlexionDeg({0, 1, 0}, {0, 0.5, 0}, {0, 0.5, 0.5}), 90.0, 1e-9);
  // Claiming the left foot planted through a whole swing: those frames are misses.
  QualityExpectations wrong = e;
  wrong.plantedSpans = {{Foot::Left, take.strikeFrames[2], take.strikeFrames[4]}};
  const MotionQuality sliding = measureMotionQuality(m, wrong);
  EXPECT_GT(sliding.lock.missedFrames, 10);
  EXPECT_GT(sliding.lock.maxDeviationCm, 50.0);
}

}  // namespace
}  // namespace stepgraph
