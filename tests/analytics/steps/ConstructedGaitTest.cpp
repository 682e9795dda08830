// Contacts and steps on procedural gaits whose strikes are known exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <cmath>
#include <sstream>

#include "ProceduralGait.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph {
namespace {

using test::Gait;
using test::KnownStrike;

std::string describe(const TakeSteps& t) {
  std::ostringstream out;
  out << t.steps.size() << " steps, cadence " << t.cadenceStepsPerS << "\n";
  for (const Step& s : t.steps) {
    out << "  #" << s.index << " " << footName(s.foot) << ">" << footName(s.endFoot) << " "
        << s.startFrame << "-" << s.endFrame << " v=" << s.speedMps << " len=" << s.lengthM
        << " ds=" << s.doubleSupportRatio << " flight=" << s.flightS << " rise=" << s.rootRiseM
        << " support=" << s.supportRiseM << " apex=" << s.rootApexRiseM << " "
        << actionClassName(s.actionClass) << (s.bilateralStrike ? " bilateral" : "") << "\n";
  }
  for (const std::string& w : t.warnings) out << "  warning: " << w << "\n";
  return out.str();
}

// The steps between strikes: every step but a leading step from rest and a trailing step to
// rest (a constructed gait that starts or ends standing has them; RestTest checks them).
std::vector<Step> strikeSteps(const TakeSteps& t) {
  std::vector<Step> out;
  for (const Step& s : t.steps) {
    if (!s.isRest()) out.push_back(s);
  }
  return out;
}

// Steps between strikes must be exactly the consecutive pairs of known strikes, within one
// frame; rest steps may only lead or trail them.
void expectStepsMatchStrikes(const TakeSteps& t, const std::vector<KnownStrike>& strikes) {
  const std::vector<Step> steps = strikeSteps(t);
  ASSERT_EQ(steps.size(), strikes.size() - 1) << describe(t);
  for (size_t i = 0; i < t.steps.size(); ++i) {
    const Step& s = t.steps[i];
    EXPECT_EQ(s.index, static_cast<int>(i));
    if (s.fromRest) {
      EXPECT_EQ(i, 0u) << "a step from rest inside the gait\n" << describe(t);
    }
    if (s.toRest) {
      EXPECT_EQ(i + 1, t.steps.size()) << "a step to rest inside\n" << describe(t);
    }
  }
  for (size_t i = 0; i + 1 < strikes.size(); ++i) {
    const Step& s = steps[i];
    EXPECT_EQ(s.foot, strikes[i].foot) << "step " << i << "\n" << describe(t);
    EXPECT_EQ(s.endFoot, strikes[i + 1].foot) << "step " << i;
    EXPECT_LE(std::abs(s.startFrame - strikes[i].frame), 1) << "step " << i << "\n" << describe(t);
    EXPECT_LE(std::abs(s.endFrame - strikes[i + 1].frame), 1) << "step " << i;
  }
}

void expectTimesConsistent(const TakeSteps& t, double frameTimeS) {
  for (const Step& s : t.steps) {
    EXPECT_NEAR(s.startS, s.startFrame * frameTimeS, 1e-9);
    EXPECT_NEAR(s.endS, s.endFrame * frameTimeS, 1e-9);
    EXPECT_NEAR(s.durationS, s.endS - s.startS, 1e-9);
  }
}

class WalkerAtFrameRate : public ::testing::TestWithParam<double> {};

TEST_P(WalkerAtFrameRate, FindsEveryStrikeAndMeasuresTheSteps) {
  test::LocomotionParams p;
  p.fps = GetParam();
  p.speedMps = 1.4;
  p.stepS = 0.55;
  p.stanceS = 0.68;  // double support: 0.13 s per step
  p.steps = 9;
  const Gait gait = makeLocomotion(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  expectStepsMatchStrikes(t, gait.strikes);
  expectTimesConsistent(t, 1.0 / p.fps);
  const double dt = 1.0 / p.fps;
  const double stepLengthM = std::hypot(p.speedMps * p.stepS, 2.0 * p.halfWidthM);
  for (const Step& s : t.steps) {
    EXPECT_NEAR(s.speedMps, p.speedMps, 0.01 * p.speedMps);
    EXPECT_NEAR(s.strikeSpeedMps, p.speedMps, 0.02 * p.speedMps);
    EXPECT_NEAR(s.durationS, p.stepS, 1.5 * dt);
    EXPECT_NEAR(s.lengthM, stepLengthM, 0.02);
    EXPECT_FALSE(s.flight);
    EXPECT_EQ(s.flightS, 0.0);
    // 0.13 s of double support in 0.55 s (0.24); rounding the plants to frames and the
    // contact edges may move it by two frames.
    EXPECT_NEAR(s.doubleSupportRatio, (p.stanceS - p.stepS) / p.stepS, 2.0 * dt / p.stepS);
    EXPECT_NEAR(s.rootRiseM, 0.0, 0.005);
    EXPECT_NEAR(s.supportRiseM, 0.0, 0.01);
    EXPECT_FALSE(s.bilateralStrike);
    EXPECT_EQ(s.actionClass, ActionClass::Walk);
  }
  EXPECT_NEAR(t.cadenceStepsPerS, 1.0 / p.stepS, 0.05);
  EXPECT_EQ(t.rootJoint, 0);
  EXPECT_TRUE(t.warnings.empty());
}

INSTANTIATE_TEST_SUITE_P(Fps, WalkerAtFrameRate, ::testing::Values(30.0, 60.0, 120.0));

TEST(ConstructedGait, WalkerContactsMatchThePlantsAndUseTheToeAtHeelOff) {
  test::LocomotionParams p;
  const Gait gait = makeLocomotion(p);
  const FootContacts c = detectContacts(gait.motion);
  const int frames = gait.motion.frameCount();
  // Every planted frame well inside a plant is in contact, including the heel-off frames
  // (ankle rising, toe planted); mid-swing frames never are.
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    const auto& plants = foot == Foot::Left ? gait.spec.left : gait.spec.right;
    const auto& flags = c.flags(foot);
    for (size_t i = 0; i < plants.size(); ++i) {
      const test::Plant& plant = plants[i];
      for (int f = std::max(0, plant.first + 1); f <= std::min(frames - 1, plant.last - 1); ++f) {
        EXPECT_EQ(flags[static_cast<size_t>(f)], 1) << footName(foot) << " frame " << f;
      }
      if (i + 1 < plants.size()) {
        const int mid = (plant.last + plants[i + 1].first) / 2;
        if (mid >= 0 && mid < frames) {
          EXPECT_EQ(flags[static_cast<size_t>(mid)], 0) << mid;
        }
      }
    }
  }
  // Flat floor: the toe's planted height (0.02 m) and a flat support level.
  EXPECT_NEAR(c.floorHeightM, 0.02, 0.005);
  for (const double h : c.supportHeightM) EXPECT_NEAR(h, c.floorHeightM, 0.01);
  // Toe-only contacts end at toe-off too; ankle-only contacts end at heel-off, earlier.
  StepConfig ankleOnly;
  ankleOnly.contact.joints = ContactJoints::AnkleOnly;
  const FootContacts a = detectContacts(gait.motion, ankleOnly.contact);
  const test::Plant& plant = gait.spec.left[3];
  const int heelOff = plant.last - static_cast<int>(std::lround(gait.spec.heelOffS * p.fps));
  EXPECT_EQ(c.left[static_cast<size_t>(plant.last - 1)], 1);
  EXPECT_EQ(a.left[static_cast<size_t>(plant.last - 1)], 0);
  EXPECT_EQ(a.left[static_cast<size_t>(heelOff - 2)], 1);
}

TEST(ConstructedGait, RunnerHasFlightAndNoDoubleSupport) {
  test::LocomotionParams p;
  p.speedMps = 3.6;
  p.stepS = 0.34;
  p.stanceS = 0.2;  // flight 0.14 s per step
  p.steps = 10;
  p.reachM = 0.25;
  p.bobM = 0.04;
  p.swingLiftM = 0.2;
  const Gait gait = makeLocomotion(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  expectStepsMatchStrikes(t, gait.strikes);
  const double dt = 1.0 / p.fps;
  for (const Step& s : t.steps) {
    EXPECT_NEAR(s.speedMps, p.speedMps, 0.01 * p.speedMps);
    EXPECT_TRUE(s.flight);
    // The central difference blurs each contact edge by a frame; plants round to frames.
    EXPECT_NEAR(s.flightS, p.stepS - p.stanceS, 3.0 * dt);
    EXPECT_EQ(s.doubleSupportRatio, 0.0);
    EXPECT_EQ(s.actionClass, ActionClass::Run);
  }
  EXPECT_NEAR(t.cadenceStepsPerS, 1.0 / p.stepS, 0.1);
}

TEST(ConstructedGait, JoggerIsToldFromRunnerBySpeed) {
  test::LocomotionParams p;
  p.speedMps = 2.5;
  p.stepS = 0.36;
  p.stanceS = 0.26;
  p.steps = 8;
  p.swingLiftM = 0.18;
  const Gait gait = makeLocomotion(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  expectStepsMatchStrikes(t, gait.strikes);
  for (const Step& s : t.steps) {
    EXPECT_TRUE(s.flight);
    EXPECT_EQ(s.actionClass, ActionClass::Jog);
  }
}

TEST(ConstructedGait, TwoFootedJumpsAreBilateralStrikesWithLongFlight) {
  test::JumpParams p;
  p.jumps = 4;
  p.forwardM = 0.4;
  const Gait gait = makeJumps(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  // The feet stand still between jumps (0.5 s on the ground): each jump leaves rest, and each
  // landing settles to rest. So the steps alternate: a standing jump from rest to its two-footed
  // landing (classified by its flight: jump), then a step to rest.
  std::vector<Step> jumps;
  for (const Step& s : t.steps) {
    if (s.actionClass == ActionClass::Jump) {
      jumps.push_back(s);
      EXPECT_TRUE(s.fromRest) << s.index;
    } else {
      EXPECT_TRUE(s.toRest) << s.index;
      EXPECT_EQ(s.actionClass, ActionClass::Stand) << s.index;
    }
  }
  ASSERT_EQ(jumps.size(), gait.strikes.size());
  for (size_t i = 0; i < jumps.size(); ++i) {
    const Step& s = jumps[i];
    if (i > 0) {
      EXPECT_GT(s.startFrame, gait.strikes[i - 1].frame);
    }
    EXPECT_LE(std::abs(s.endFrame - gait.strikes[i].frame), 1);
    EXPECT_TRUE(s.bilateralEnd);
    EXPECT_TRUE(s.flight);
    EXPECT_NEAR(s.flightS, p.flightS, 3.0 / p.fps);
    EXPECT_NEAR(s.rootApexRiseM, p.heightM, 0.01);
  }
  // The feet hang still for a moment at each apex: never a contact (nor a new support level).
  const double cycle = p.groundS + p.flightS;
  for (int k = 0; k < p.jumps; ++k) {
    const int apex =
        static_cast<int>(std::lround((k * cycle + p.groundS + 0.5 * p.flightS) * p.fps));
    EXPECT_EQ(t.contacts.left[static_cast<size_t>(apex)], 0) << apex;
    EXPECT_EQ(t.contacts.right[static_cast<size_t>(apex)], 0) << apex;
  }
  for (const double h : t.contacts.supportHeightM) EXPECT_NEAR(h, t.contacts.floorHeightM, 0.01);
}

TEST(ConstructedGait, InPlaceJumpsAreJumpsToo) {
  test::JumpParams p;
  p.jumps = 3;
  p.forwardM = 0.0;
  p.flightS = 0.4;
  p.heightM = 0.2;
  const Gait gait = makeJumps(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  // One jump per landing, each a standing jump (from rest): the jumper lands on the frame the
  // feet reach the floor and stands still for the ground phase (0.47 s, the root going nowhere),
  // which is a rest, reached by a step to rest (stand) as in the real jump takes (CMU 01_01:
  // jump, stand, jump, ...). Before the heel point the strikes were found a frame late, on
  // the rest's first frame, and the rest did not split the step.
  std::vector<const Step*> jumps;
  for (const Step& s : t.steps) {
    EXPECT_LT(s.speedMps, 0.05);
    if (s.actionClass == ActionClass::Jump) {
      EXPECT_TRUE(s.fromRest);
      EXPECT_TRUE(s.flight);
      jumps.push_back(&s);
    } else {
      EXPECT_EQ(s.actionClass, ActionClass::Stand);
      EXPECT_TRUE(s.toRest);
    }
  }
  ASSERT_EQ(jumps.size(), 3u);
  for (size_t i = 0; i < jumps.size(); ++i)
    EXPECT_LE(std::abs(jumps[i]->endFrame - gait.strikes[i].frame), 1);
}

TEST(ConstructedGait, HopsOnOneFootAreSameFootSteps) {
  test::HopParams p;
  const Gait gait = makeHops(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  expectStepsMatchStrikes(t, gait.strikes);
  // The first hop leaves standing on both feet: a standing hop, from rest (its stance foot is
  // not one foot), classified by its flight.
  ASSERT_FALSE(t.steps.empty());
  EXPECT_TRUE(t.steps.front().fromRest);
  EXPECT_EQ(t.steps.front().actionClass, ActionClass::Jump);
  for (const Step& s : strikeSteps(t)) {
    EXPECT_EQ(s.foot, Foot::Left);
    EXPECT_EQ(s.endFoot, Foot::Left);
    EXPECT_TRUE(s.flight);
    EXPECT_EQ(s.doubleSupportRatio, 0.0);
    EXPECT_EQ(s.actionClass, ActionClass::Jump);
  }
  // The held-up right foot stands still in the air during each ground phase: not a contact.
  const int held = static_cast<int>(std::lround(0.5 * p.fps));
  for (int f = held; f < gait.motion.frameCount(); ++f) {
    EXPECT_EQ(t.contacts.right[static_cast<size_t>(f)], 0) << f;
  }
}

TEST(ConstructedGait, StairsUpRaiseTheSupportLevelStepByStep) {
  test::StairParams p;
  const Gait gait = makeStairs(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  expectStepsMatchStrikes(t, gait.strikes);
  // Standing at the foot of the stairs first: a step from rest, classified stand.
  ASSERT_FALSE(t.steps.empty());
  EXPECT_TRUE(t.steps.front().fromRest);
  EXPECT_EQ(t.steps.front().actionClass, ActionClass::Stand);
  // Each step starts by placing a foot one stair above the other foot: one riser per step.
  // (The closing strike, the trailing foot joining on the top stair, ends the last step.)
  const std::vector<Step> climb = strikeSteps(t);
  ASSERT_EQ(climb.size(), static_cast<size_t>(p.stairs));
  for (int i = 0; i < p.stairs; ++i) {
    const Step& s = climb[static_cast<size_t>(i)];
    EXPECT_NEAR(s.supportRiseM, p.riseM, 0.01) << i;
    EXPECT_NEAR(s.rootRiseM, p.riseM, 0.005) << i;
    EXPECT_NEAR(s.strikeLevelM, p.riseM * (i + 1), 0.01) << i;
    EXPECT_EQ(s.actionClass, ActionClass::StairsUp) << i;
  }
  // Support level: the floor at the start, the top stair at the end.
  EXPECT_NEAR(t.contacts.supportHeightM.front(), t.contacts.floorHeightM, 0.01);
  EXPECT_NEAR(t.contacts.supportHeightM.back(), t.contacts.floorHeightM + p.stairs * p.riseM, 0.01);
  // Every stance on a stair is a contact (a detector using the global floor alone misses them).
  for (const test::Plant& plant : gait.spec.right) {
    for (int f = std::max(0, plant.first + 1); f < std::min(plant.last, gait.motion.frameCount());
         ++f) {
      EXPECT_EQ(t.contacts.right[static_cast<size_t>(f)], 1) << f;
    }
  }
}

TEST(ConstructedGait, StairsDownLowerTheSupportLevel) {
  test::StairParams p;
  p.down = true;
  const Gait gait = makeStairs(p);
  const TakeSteps t = detectSteps(gait.motion);
  SCOPED_TRACE(describe(t));
  expectStepsMatchStrikes(t, gait.strikes);
  const std::vector<Step> descent = strikeSteps(t);
  ASSERT_EQ(descent.size(), static_cast<size_t>(p.stairs));
  for (int i = 0; i < p.stairs; ++i) {
    const Step& s = descent[static_cast<size_t>(i)];
    EXPECT_NEAR(s.supportRiseM, -p.riseM, 0.01) << i;
    EXPECT_NEAR(s.rootRiseM, -p.riseM, 0.005) << i;
    EXPECT_EQ(s.actionClass, ActionClass::StairsDown) << i;
  }
  // Starting on the top stair, both feet still together: that level is a support at once.
  EXPECT_NEAR(t.contacts.supportHeightM.front(), t.contacts.floorHeightM + p.stairs * p.riseM,
              0.01);
  EXPECT_EQ(t.contacts.left.front(), 1);
  EXPECT_EQ(t.contacts.right.front(), 1);
}

TEST(ConstructedGait, FootHeldStillInTheAirIsNotAContact) {
  // Balancing on the right foot: the left lifts to 0.3 m and is held still for 1.5 s.
  test::GaitSpec spec;
  spec.frameTimeS = 1.0 / 60.0;
  spec.frames = 240;
  spec.rootM = [](double) { return Eigen::Vector3d(0.0, 0.95, 0.0); };
  spec.right.push_back({-10, 300, {-0.1, 0.08, 0.0}});
  spec.left.push_back({-10, 59, {0.1, 0.08, 0.0}});
  spec.left.push_back({78, 168, {0.1, 0.38, 0.1}});  // held, not planted
  spec.left.push_back({192, 300, {0.1, 0.08, 0.0}});
  const Motion motion = test::buildGait(spec);
  const TakeSteps t = detectSteps(motion);
  SCOPED_TRACE(describe(t));
  for (int f = 70; f < 185; ++f) EXPECT_EQ(t.contacts.left[static_cast<size_t>(f)], 0) << f;
  for (int f = 0; f < 55; ++f) EXPECT_EQ(t.contacts.left[static_cast<size_t>(f)], 1) << f;
  for (int f = 194; f < 240; ++f) EXPECT_EQ(t.contacts.left[static_cast<size_t>(f)], 1) << f;
  for (int f = 0; f < 240; ++f) EXPECT_EQ(t.contacts.right[static_cast<size_t>(f)], 1) << f;
  for (const double h : t.contacts.supportHeightM) EXPECT_NEAR(h, t.contacts.floorHeightM, 0.01);
  // One strike (the left foot coming down) makes no step.
  EXPECT_TRUE(t.steps.empty());
  EXPECT_EQ(t.cadenceStepsPerS, 0.0);
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_NE(t.warnings.back().find("no steps"), std::string::npos);
}

// Standing for a second, then walking off: the first step starts at the onset of motion (the
// root leaves rest just before the left foot lifts at frame 60), with the right as its stance
// foot, and ends at the left strike; then strike to strike. Without rest (no stretch can be
// long enough) there is no step from rest.
TEST(ConstructedGait, WalkingOffFromStandingStartsWithAStepFromRest) {
  test::GaitSpec spec;
  spec.frameTimeS = 1.0 / 60.0;
  spec.frames = 200;
  // Still until the lift-off at frame 60, then 0.9 m/s along +Z.
  spec.rootM = [](double t) { return Eigen::Vector3d(0.0, 0.95, 0.9 * std::max(0.0, t - 1.0)); };
  spec.left.push_back({-10, 59, {0.1, 0.08, 0.0}});
  spec.left.push_back({90, 140, {0.1, 0.08, 0.55}});
  spec.right.push_back({-10, 100, {-0.1, 0.08, 0.0}});
  spec.right.push_back({130, 300, {-0.1, 0.08, 1.0}});
  const Motion motion = test::buildGait(spec);
  const TakeSteps t = detectSteps(motion);
  SCOPED_TRACE(describe(t));
  ASSERT_GE(t.steps.size(), 2u);
  const Step& first = t.steps.front();
  EXPECT_TRUE(first.fromRest);
  // The root starts at frame 60 (0.9 m/s): it has travelled 5 cm across the 0.25 s rest window
  // from about frame 55 on.
  EXPECT_GE(first.startFrame, 50) << "the onset of motion";
  EXPECT_LE(first.startFrame, 60) << "no later than the left foot's lift-off";
  EXPECT_NEAR(first.endFrame, 90, 3) << "the left strike";
  EXPECT_EQ(first.foot, Foot::Right) << "the stance foot";
  EXPECT_EQ(first.endFoot, Foot::Left);
  EXPECT_FALSE(t.steps[1].fromRest);
  EXPECT_NEAR(t.steps[1].startFrame, 90, 3);

  StepConfig off;
  off.rest.minS = 10.0;  // no rest can last that long in a 3.3 s take
  const TakeSteps without = detectSteps(motion, off);
  ASSERT_FALSE(without.steps.empty());
  EXPECT_FALSE(without.steps.front().fromRest);
  EXPECT_EQ(without.steps.size() + 1, t.steps.size());
}

// Standing, two steps, and standing again: the walk comes to rest while the trailing (right)
// foot's strike closes it. The take ends at rest, so the last step runs from that strike to
// the first frame of rest and is slower than the steps before it; it is classified stand.
TEST(ConstructedGait, WalkingIntoAStopEndsWithAStepToRest) {
  test::GaitSpec spec;
  spec.frameTimeS = 1.0 / 60.0;
  spec.frames = 220;
  // Leaves rest at 1.0 s, peaks at 0.87 m/s, and is still again from 2.4 s (frame 144) on.
  spec.rootM = [](double t) {
    const double u = std::clamp((t - 1.0) / 1.4, 0.0, 1.0);
    return Eigen::Vector3d(0.0, 0.95, 0.775 * 0.5 * (1.0 - std::cos(M_PI * u)));
  };
  spec.left.push_back({-10, 59, {0.1, 0.08, 0.0}});
  spec.left.push_back({90, 300, {0.1, 0.08, 0.55}});
  spec.right.push_back({-10, 100, {-0.1, 0.08, 0.0}});
  spec.right.push_back({130, 300, {-0.1, 0.08, 1.0}});
  const Motion motion = test::buildGait(spec);
  const TakeSteps t = detectSteps(motion);
  SCOPED_TRACE(describe(t));
  ASSERT_EQ(t.steps.size(), 3u);
  EXPECT_TRUE(t.steps[0].fromRest);
  EXPECT_FALSE(t.steps[1].isRest());
  const Step& last = t.steps[2];
  EXPECT_TRUE(last.toRest);
  EXPECT_NEAR(last.startFrame, 130, 2) << "the closing strike";
  // Rest: the root still, within 5 cm over 0.25 s, from about frame 144 - 0.125 s on.
  EXPECT_GE(last.endFrame, 125 + 9);
  EXPECT_LE(last.endFrame, 146);
  EXPECT_LT(last.speedMps, t.steps[1].speedMps);
  EXPECT_EQ(last.actionClass, ActionClass::Stand);
  ASSERT_EQ(t.rests.size(), 2u);
  EXPECT_EQ(t.rests.front().first, 0);
  EXPECT_EQ(t.rests.back().last, spec.frames - 1);
  // Every step, rest steps too, lasts at least the shortest human step.
  for (const Step& step : t.steps) EXPECT_GE(step.durationS, 0.15 - 1e-9);
}

// Strikes of the two feet 0.12 s apart (a quick stop's two-footed plant) are one two-footed
// strike: no step is shorter than 0.15 s, the shortest human step.
TEST(ConstructedGait, StrikesCloserThanTheShortestStepMerge) {
  test::GaitSpec spec;
  spec.frameTimeS = 1.0 / 60.0;
  spec.frames = 200;
  spec.rootM = [](double t) { return Eigen::Vector3d(0.0, 0.95, 0.9 * t); };
  spec.left.push_back({-10, 20, {0.1, 0.08, 0.0}});
  spec.right.push_back({-10, 5, {-0.1, 0.08, 0.0}});
  spec.right.push_back({35, 55, {-0.1, 0.08, 0.6}});
  spec.left.push_back({80, 300, {0.1, 0.08, 1.2}});
  spec.right.push_back({82, 300, {-0.1, 0.08, 1.25}});  // detected 7 frames (0.117 s) later
  const Motion motion = test::buildGait(spec);
  const TakeSteps t = detectSteps(motion);
  SCOPED_TRACE(describe(t));
  ASSERT_FALSE(t.steps.empty());
  ASSERT_FALSE(t.contacts.rightIntervals.empty());
  const int rightStrike = t.contacts.rightIntervals.back().first;
  const int leftStrike = t.contacts.leftIntervals.back().first;
  ASSERT_GE(rightStrike - leftStrike, 6) << "the construction: strikes 0.1-0.15 s apart";
  ASSERT_LT(rightStrike - leftStrike, 9);
  bool merged = false;
  for (const Step& s : t.steps) {
    EXPECT_GE(s.durationS, 0.15 - 1e-9);
    EXPECT_NE(s.startFrame, rightStrike);
    EXPECT_NE(s.endFrame, rightStrike);
    merged = merged || (s.endFrame == leftStrike && s.bilateralEnd);
  }
  EXPECT_TRUE(merged) << "the two strikes are one two-footed strike";
}

TEST(ConstructedGait, StandingStillHasContactsButNoSteps) {
  test::GaitSpec spec;
  spec.frames = 180;
  spec.rootM = [](double t) { return Eigen::Vector3d(0.0, 0.95 + 0.005 * std::sin(t), 0.0); };
  spec.left.push_back({-10, 400, {0.1, 0.08, 0.0}});
  spec.right.push_back({-10, 400, {-0.1, 0.08, 0.0}});
  const TakeSteps t = detectSteps(test::buildGait(spec));
  EXPECT_TRUE(t.steps.empty());
  ASSERT_EQ(t.contacts.leftIntervals.size(), 1u);
  EXPECT_EQ(t.contacts.leftIntervals[0].first, 0);
  EXPECT_EQ(t.contacts.leftIntervals[0].last, 179);
}

TEST(ConstructedGait, BandaiStyleRootContainerAndNamesWork) {
  // Bandai Namco files: a static joint_Root above Hips, and Foot_L/Toes_L names.
  test::LocomotionParams p;
  Gait gait = makeLocomotion(p);
  test::GaitSpec spec = gait.spec;
  spec.names = {"Hips", "Foot_L", "Toes_L", "Foot_R", "Toes_R"};
  const Motion inner = test::buildGait(spec);
  Skeleton skeleton;
  Joint container;
  container.name = "joint_Root";
  skeleton.addJoint(container);
  for (const Joint& j : inner.skeleton().joints()) {
    Joint copy = j;
    copy.parent = j.parent + 1;
    skeleton.addJoint(copy);
  }
  Motion motion(skeleton, inner.frameTimeS(), inner.frameCount());
  for (int f = 0; f < inner.frameCount(); ++f) {
    motion.setLocalTranslationM(f, 0, Eigen::Vector3d::Zero());
    for (int j = 0; j < inner.jointCount(); ++j) {
      motion.setLocalTranslationM(f, j + 1, inner.localTranslationM(f, j));
    }
  }
  const TakeSteps t = detectSteps(motion);
  EXPECT_EQ(t.rootJoint, 1);
  EXPECT_EQ(motion.skeleton().joint(t.contacts.leftToe).name, "Toes_L");
  expectStepsMatchStrikes(t, gait.strikes);
  for (const Step& s : t.steps) EXPECT_NEAR(s.speedMps, p.speedMps, 0.01 * p.speedMps);
}

TEST(ConstructedGait, MissingFeetIsAClearError) {
  Skeleton s;
  Joint root;
  root.name = "Hips";
  s.addJoint(root);
  const Motion motion(s, 1.0 / 60.0, 10);
  try {
    detectSteps(motion);
    FAIL() << "expected FootJointError";
  } catch (const FootJointError& e) {
    EXPECT_NE(std::string(e.what()).find("left ankle"), std::string::npos) << e.what();
  }
}

TEST(ConstructedGait, ConfigOverridesChangeTheResult) {
  test::LocomotionParams p;
  const Gait gait = makeLocomotion(p);
  StepConfig config;
  // A minimum contact longer than any stance leaves only the contacts cut by the take's ends.
  setStepConfigValue(config, "contact.min_contact_s", "1.5");
  const TakeSteps t = detectSteps(gait.motion, config);
  EXPECT_TRUE(t.steps.empty());
  // A walk-speed limit under the walker's speed turns its steps into jogs.
  StepConfig fast;
  setStepConfigValue(fast, "classes.walk_max_speed_mps", "1.2");
  setStepConfigValue(fast, "classes.jog_min_speed_mps", "1.0");
  for (const Step& s : detectSteps(gait.motion, fast).steps) {
    EXPECT_EQ(s.actionClass, ActionClass::Jog);
  }
}

}  // namespace
}  // namespace stepgraph
