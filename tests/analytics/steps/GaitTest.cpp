// Gait parameters on constructed walks and runs with known step length, width and timing:
// contacts and tracks built directly (exact), and procedural skeleton motions through the real
// step detector (lengths exact to the millimetre, times within the detector's frames).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ProceduralGait.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Gait.h"
#include "stepgraph/analytics/GaitAnalysis.h"
#include "stepgraph/analytics/GaitNorms.h"
#include "stepgraph/analytics/GaitSkeleton.h"
#include "stepgraph/analytics/GaitSummary.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kExact = 1e-9;

// Footprints placed by `footprint(k)` for strikes k = 0..strikes-1 (even k left, odd right),
// strike k at frame firstStrike + k * stepFrames, each contact stanceFrames long; one more
// contact before the first strike (the right foot, cut by frame 0). The foot swings on a
// straight line between its footprints, lifted; the root follows `root(frame)`.
struct Footprints {
  double frameTimeS = 1.0 / 60.0;
  int stepFrames = 33;
  int stanceFrames = 40;
  int firstStrike = 20;
  int strikes = 8;
  int tailFrames = 10;  ///< frames after the last strike
  std::function<Eigen::Vector3d(int k)> footprint;
  std::function<Eigen::Vector3d(int frame)> root;
};

GaitInput buildInput(const Footprints& spec) {
  GaitInput in;
  in.frameTimeS = spec.frameTimeS;
  in.frameCount = spec.firstStrike + (spec.strikes - 1) * spec.stepFrames + spec.tailFrames + 1;
  in.upAxis = Axis::Y;
  const int n = in.frameCount;
  struct Plant {
    int first, last;
    Eigen::Vector3d at;
  };
  std::vector<Plant> plants[2];
  for (int k = -1; k < spec.strikes; ++k) {
    const int strike = spec.firstStrike + k * spec.stepFrames;
    const int first = std::max(0, strike);
    const int last = std::min(n - 1, strike + spec.stanceFrames - 1);
    const int foot = (k % 2 == 0) ? 0 : 1;  // k = -1 is odd: right
    plants[foot].push_back({first, last, spec.footprint(k)});
    (foot == 0 ? in.leftContacts : in.rightContacts).push_back({first, last, 0.0});
  }
  for (int foot = 0; foot < 2; ++foot) {
    auto& track = foot == 0 ? in.leftFootM : in.rightFootM;
    track.resize(static_cast<size_t>(n));
    const auto& p = plants[foot];
    for (int f = 0; f < n; ++f) {
      Eigen::Vector3d pos = p.front().at;
      for (size_t i = 0; i < p.size(); ++i) {
        if (f >= p[i].first && f <= p[i].last) {
          pos = p[i].at;
          break;
        }
        if (i + 1 < p.size() && f > p[i].last && f < p[i + 1].first) {
          const double s = static_cast<double>(f - p[i].last) / (p[i + 1].first - p[i].last);
          pos = p[i].at + s * (p[i + 1].at - p[i].at);
          pos.y() += 0.1 * std::sin(kPi * s);
          break;
        }
        if (f > p[i].last) pos = p[i].at;
      }
      track[static_cast<size_t>(f)] = pos;
    }
  }
  for (int f = 0; f < n; ++f) in.rootM.push_back(spec.root(f));
  in.steps = strikeToStrikeSteps(in);
  return in;
}

// A straight walk at `headingRad` from the lab's +Z (about +Y), starting at `origin`.
Footprints straightWalk(double stepLengthM, double halfWidthM, double headingRad = 0.0,
                        Eigen::Vector3d origin = Eigen::Vector3d::Zero(), int stepFrames = 33,
                        int stanceFrames = 40) {
  Footprints spec;
  spec.stepFrames = stepFrames;
  spec.stanceFrames = stanceFrames;
  const Eigen::Vector3d forward =
      Eigen::AngleAxisd(headingRad, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d left = Eigen::Vector3d::UnitY().cross(forward);
  spec.footprint = [=](int k) {
    const double side = (k % 2 == 0) ? 1.0 : -1.0;
    return Eigen::Vector3d(origin + forward * (k * stepLengthM) + left * (side * halfWidthM) +
                           Eigen::Vector3d(0.0, 0.05, 0.0));
  };
  const double speed = stepLengthM / (spec.stepFrames * spec.frameTimeS);
  spec.root = [=](int f) {
    const double t = (f - spec.firstStrike) * spec.frameTimeS;
    return Eigen::Vector3d(origin + forward * (speed * t + 0.3) + Eigen::Vector3d(0, 0.95, 0));
  };
  return spec;
}

TEST(Gait, AStraightWalkReproducesItsStepLengthWidthAndTimingExactly) {
  const Footprints spec = straightWalk(0.7, 0.08, 0.0);
  const TakeGait gait = computeGait(buildInput(spec));
  ASSERT_EQ(gait.steps.size(), 7u);  // 8 strikes
  const double dt = spec.frameTimeS;
  int complete = 0;
  for (const GaitStep& s : gait.steps) {
    SCOPED_TRACE("step " + std::to_string(s.index));
    if (s.index == 0) {
      // Its leading (right) foot's previous contact is cut by frame 0: no stride to measure.
      EXPECT_EQ(s.partial, kGaitTakeStart);
      continue;
    }
    ASSERT_TRUE(s.complete()) << gaitPartialText(s.partial);
    ++complete;
    EXPECT_EQ(s.leadingFoot, s.index % 2 == 0 ? Foot::Right : Foot::Left);
    EXPECT_NEAR(s.stepLengthM, 0.7, kExact);
    EXPECT_NEAR(s.stepWidthM, 0.16, kExact);
    EXPECT_NEAR(s.stepTimeS, 33 * dt, kExact);
    EXPECT_NEAR(s.cadenceStepsPerMin, 60.0 / (33 * dt), kExact);
    EXPECT_NEAR(s.strideTimeS, 66 * dt, kExact);
    EXPECT_NEAR(s.strideLengthM, 1.4, kExact);
    EXPECT_NEAR(s.stanceS, 40 * dt, kExact);
    EXPECT_NEAR(s.swingS, 26 * dt, kExact);
    // Two overlaps of 40 - 33 = 7 frames per cycle.
    EXPECT_NEAR(s.doubleSupportS, 14 * dt, kExact);
    EXPECT_NEAR(s.stancePct, 100.0 * 40 / 66, kExact);
    EXPECT_NEAR(s.swingPct, 100.0 * 26 / 66, kExact);
    EXPECT_NEAR(s.doubleSupportPct, 100.0 * 14 / 66, kExact);
    EXPECT_NEAR(s.flightS, 0.0, kExact);
    EXPECT_NEAR(s.speedMps, 0.7 / (33 * dt), kExact);
    EXPECT_TRUE(std::isnan(s.pelvisSpeedMps));
  }
  EXPECT_EQ(complete, 6);
}

TEST(Gait, TheMeasuresDoNotDependOnTheLabsAxes) {
  // The same walk heading 37 degrees off the lab's axes from elsewhere in the room: the
  // walking direction is the stride's own, so nothing changes.
  const TakeGait a = computeGait(buildInput(straightWalk(0.65, 0.09, 0.0)));
  const TakeGait b =
      computeGait(buildInput(straightWalk(0.65, 0.09, 37.0 * kPi / 180.0, {3.0, 0.0, -2.0})));
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].partial, b.steps[i].partial);
    for (const GaitMeasureInfo& m : gaitMeasures()) {
      const double x = gaitValue(a.steps[i], m.measure);
      const double y = gaitValue(b.steps[i], m.measure);
      if (std::isnan(x)) {
        EXPECT_TRUE(std::isnan(y)) << m.key;
      } else {
        EXPECT_NEAR(x, y, kExact) << m.key << " step " << i;
      }
    }
  }
}

TEST(Gait, ACurvedWalkMeasuresAlongEachStridesOwnDirection) {
  // Footprints on two circles about the origin, the left foot outside (radius R + h), the
  // right inside, a step every `delta` radians, walking counterclockwise seen from above.
  const double radiusM = 2.0, halfM = 0.08, delta = 0.3;
  Footprints spec;
  spec.footprint = [=](int k) {
    const double r = (k % 2 == 0) ? radiusM + halfM : radiusM - halfM;
    return Eigen::Vector3d(r * std::cos(k * delta), 0.05, r * std::sin(k * delta));
  };
  const double omega = delta / (spec.stepFrames * spec.frameTimeS);
  spec.root = [=](int f) {
    const double a = omega * (f - spec.firstStrike) * spec.frameTimeS;
    return Eigen::Vector3d(radiusM * std::cos(a), 0.95, radiusM * std::sin(a));
  };
  const TakeGait gait = computeGait(buildInput(spec));
  // Against the chord of the leading foot's stride (tangent to the path at the stance foot):
  // length = r_lead sin(delta), width = r_stance - r_lead cos(delta) for the outer (left)
  // stance foot, r_lead cos(delta) - r_stance for the inner.
  const double outer = radiusM + halfM, inner = radiusM - halfM;
  for (const GaitStep& s : gait.steps) {
    if (!s.complete()) continue;
    SCOPED_TRACE("step " + std::to_string(s.index));
    const bool leftStance = s.foot == Foot::Left;
    const double lead = leftStance ? inner : outer;
    EXPECT_NEAR(s.stepLengthM, lead * std::sin(delta), kExact);
    EXPECT_NEAR(s.stepWidthM,
                leftStance ? outer - inner * std::cos(delta) : outer * std::cos(delta) - inner,
                kExact);
    EXPECT_NEAR(s.strideLengthM, 2.0 * lead * std::sin(delta), kExact);
    // The root's path is an arc: R delta per step.
    EXPECT_NEAR(s.speedMps,
                radiusM * 2.0 * std::sin(0.5 * omega * spec.frameTimeS) / spec.frameTimeS, kExact);
  }
}

TEST(Gait, ARunHasFlightAndNoDoubleSupport) {
  // A step every 0.35 s, stance 0.233 s.
  const Footprints spec = straightWalk(1.2, 0.05, 0.0, Eigen::Vector3d::Zero(), 21, 14);
  const TakeGait gait = computeGait(buildInput(spec));
  const double dt = spec.frameTimeS;
  int complete = 0;
  for (const GaitStep& s : gait.steps) {
    if (!s.complete()) continue;
    ++complete;
    EXPECT_NEAR(s.flightS, 7 * dt, kExact);
    EXPECT_NEAR(s.doubleSupportS, 0.0, kExact);
    EXPECT_NEAR(s.stancePct, 100.0 * 14 / 42, kExact);
    EXPECT_NEAR(s.stepLengthM, 1.2, kExact);
    EXPECT_NEAR(s.cadenceStepsPerMin, 60.0 / (21 * dt), kExact);
  }
  EXPECT_EQ(complete, 6);
  const GaitSummary summary = summarizeGait(gait);
  EXPECT_EQ(summary.stepsWithFlight, 6);
  // A foot brushing the floor for two frames of a flight: not flying then, as the detector
  // counts it.
  GaitInput brushed = buildInput(spec);
  const int flightStart = brushed.steps[3].startFrame + 14;
  brushed.brushes.push_back({flightStart + 2, flightStart + 3});
  EXPECT_NEAR(computeGait(brushed).steps[3].flightS, 5 * dt, kExact);
  EXPECT_TRUE(checkGaitNorms(summary, GaitRegime::Run).empty());
  // As a walk it is far out (no double support, stance a third of the cycle), and at 3.4 m/s
  // past the walk-run transition its speed explains none of it.
  const std::vector<GaitFlag> walk = checkGaitNorms(summary, GaitRegime::Walk);
  ASSERT_EQ(walk.size(), 4u);
  for (const GaitFlag& f : walk) EXPECT_FALSE(f.explainedBySpeed) << f.message;
}

TEST(Gait, RestGapsHopsAndTheTakesEndsArePartial) {
  Footprints spec = straightWalk(0.7, 0.08, 0.0);
  spec.tailFrames = 1;  // the last contact is cut two frames after its strike
  GaitInput in = buildInput(spec);
  in.gaps.push_back({100, 101});  // inside step 2's stride (strikes at 53, 86, 119)
  in.steps[4].fromRest = true;
  in.steps[3].endFoot = in.steps[3].foot;  // as if a hop
  const TakeGait gait = computeGait(in);
  ASSERT_EQ(gait.steps.size(), 7u);
  EXPECT_EQ(gait.steps[0].partial, kGaitTakeStart);
  EXPECT_TRUE(gait.steps[1].complete());  // its stride, frames 20-86, ends before the gap
  EXPECT_EQ(gait.steps[2].partial, kGaitGap);
  EXPECT_TRUE(gait.steps[3].partial & kGaitNotAlternating);
  EXPECT_EQ(gait.steps[4].partial, kGaitRest);
  EXPECT_TRUE(gait.steps[5].complete());
  EXPECT_EQ(gait.steps[6].partial, kGaitTakeEnd);
  EXPECT_EQ(gaitPartialText(kGaitTakeStart | kGaitRest), "rest+take_start");
  // Only the complete steps count.
  const GaitSummary s = summarizeGait(gait);
  EXPECT_EQ(s.steps, 7);
  EXPECT_EQ(s.completeSteps, 2);
  EXPECT_EQ(s.stat(GaitMeasure::StepLength).count, 2);
}

TEST(Gait, SummaryStatisticsSymmetryAndFroude) {
  // Left steps 0.75 m, right steps 0.65 m: the right foot lands 0.65 m ahead of the left.
  Footprints spec;
  spec.footprint = [](int k) {
    const double along = 0.7 * k + (k % 2 == 0 ? 0.0 : -0.05);  // right footprints 5 cm back
    return Eigen::Vector3d((k % 2 == 0) ? 0.08 : -0.08, 0.05, along);
  };
  spec.root = [&spec](int f) {
    return Eigen::Vector3d(0, 0.95, 0.7 * (f - spec.firstStrike) / spec.stepFrames);
  };
  GaitInput in = buildInput(spec);
  in.legLengthM = 0.9;
  const TakeGait gait = computeGait(in);
  const GaitSummary s = summarizeGait(gait);
  ASSERT_EQ(s.completeSteps, 6);
  const GaitStat& length = s.stat(GaitMeasure::StepLength);
  EXPECT_EQ(length.count, 6);
  EXPECT_NEAR(length.mean, 0.70, kExact);
  // Three of 0.75 and three of 0.65: sample sd = sqrt(6 * 0.05^2 / 5).
  EXPECT_NEAR(length.sd, std::sqrt(6 * 0.0025 / 5), kExact);
  EXPECT_NEAR(length.cvPct, 100.0 * std::sqrt(6 * 0.0025 / 5) / 0.7, kExact);
  EXPECT_NEAR(s.stepLength.leftMean, 0.75, kExact);
  EXPECT_NEAR(s.stepLength.rightMean, 0.65, kExact);
  EXPECT_EQ(s.stepLength.leftCount, 3);
  EXPECT_NEAR(s.stepLength.indexPct, 100.0 * (0.65 - 0.75) / 0.70, kExact);
  EXPECT_NEAR(s.stepTime.indexPct, 0.0, kExact);
  EXPECT_NEAR(s.stance.indexPct, 0.0, kExact);
  const double v = 0.7 / (spec.stepFrames * spec.frameTimeS);
  EXPECT_NEAR(s.stat(GaitMeasure::Speed).mean, v, 1e-9);
  EXPECT_NEAR(s.froude, v * v / (kStandardGravityMps2 * 0.9), 1e-9);
  EXPECT_NEAR(s.dimensionlessSpeed, v / std::sqrt(kStandardGravityMps2 * 0.9), 1e-9);
  EXPECT_NEAR(s.stepLengthPerLegLength, 0.7 / 0.9, 1e-9);
  // A statistic of one value has no spread.
  const GaitStat one = gaitStat({2.0});
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.mean, 2.0);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.cvPct));
}

TEST(Gait, WalkingNormsFlagTheMeasureThatIsOutAndByHowMuch) {
  // A slow walk: 0.5 m steps every 0.75 s (80 steps/min, 0.67 m/s).
  // Stance 58 / 90 = 64 % and double support 2 * 13 / 90 = 29 % of the cycle: within.
  const Footprints spec = straightWalk(0.5, 0.08, 0.0, Eigen::Vector3d::Zero(), 45, 58);
  const GaitSummary s = summarizeGait(computeGait(buildInput(spec)));
  const std::vector<GaitFlag> flags = checkGaitNorms(s, GaitRegime::Walk);
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[0].measure, "cadence_steps_per_min");
  EXPECT_NEAR(flags[0].value, 80.0, kExact);
  EXPECT_EQ(flags[0].message, "cadence 80.0 steps/min, 20.0 below the normal 100-130 steps/min");
  // At 0.67 m/s, slower than self-selected walking: a low cadence and short steps are what the
  // speed predicts.
  EXPECT_TRUE(flags[0].explainedBySpeed);
  EXPECT_TRUE(flags[1].explainedBySpeed);
  EXPECT_EQ(gaitContextText(s, GaitRegime::Walk),
            "mean speed 0.67 m/s, 6 complete steps; slower than self-selected walking");
  EXPECT_EQ(gaitFlagText(flags[0]), flags[0].message + " (as expected at this speed)");
  EXPECT_EQ(flags[1].measure, "step_length_m");
  EXPECT_NE(flags[1].message.find("step length 0.50 m, 0.10 below the normal 0.60-0.80 m"),
            std::string::npos)
      << flags[1].message;
  // Nothing complete: one flag that says so.
  GaitSummary none;
  none.steps = 3;
  const std::vector<GaitFlag> empty = checkGaitNorms(none, GaitRegime::Walk);
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(empty[0].measure, "complete_steps");
}

TEST(Gait, ABriskWalkIsOutOfTheNormsAsItsSpeedPredictsAndASlowOneWithShortStanceIsNot) {
  // 0.85 m steps every 0.45 s (1.89 m/s, brisk but short of running), stance 29 of 54 frames
  // of the cycle: cadence (133) and step length high, stance (54 %) and double support (7 %)
  // low, all as the speed predicts.
  const GaitSummary brisk = summarizeGait(
      computeGait(buildInput(straightWalk(0.85, 0.08, 0.0, Eigen::Vector3d::Zero(), 27, 29))));
  const std::vector<GaitFlag> briskFlags = checkGaitNorms(brisk, GaitRegime::Walk);
  ASSERT_EQ(briskFlags.size(), 4u);
  for (const GaitFlag& f : briskFlags) EXPECT_TRUE(f.explainedBySpeed) << f.message;
  // 0.55 m steps every 0.5 s (1.1 m/s, slow) with a stance of only 0.52 s: the short steps are
  // what the speed predicts, the short stance (52 %) and double support (3 %) are not.
  const GaitSummary odd = summarizeGait(
      computeGait(buildInput(straightWalk(0.55, 0.08, 0.0, Eigen::Vector3d::Zero(), 30, 31))));
  const std::vector<GaitFlag> oddFlags = checkGaitNorms(odd, GaitRegime::Walk);
  ASSERT_EQ(oddFlags.size(), 3u);
  EXPECT_EQ(oddFlags[0].measure, "step_length_m");
  EXPECT_TRUE(oddFlags[0].explainedBySpeed);
  EXPECT_EQ(oddFlags[1].measure, "stance_pct");
  EXPECT_FALSE(oddFlags[1].explainedBySpeed);
  EXPECT_EQ(oddFlags[2].measure, "double_support_pct");
  EXPECT_FALSE(oddFlags[2].explainedBySpeed);
}

TEST(Gait, RunningNormsAllowOneFrameOfOverlapAtEachStrike) {
  // One frame of overlap at each strike: within the allowance.
  GaitSummary s = summarizeGait(
      computeGait(buildInput(straightWalk(1.0, 0.05, 0.0, Eigen::Vector3d::Zero(), 20, 21))));
  EXPECT_NEAR(s.stat(GaitMeasure::DoubleSupportPct).mean, 100.0 * 2 / 40, kExact);
  std::vector<GaitFlag> flags = checkGaitNorms(s, GaitRegime::Run);
  ASSERT_EQ(flags.size(), 1u);  // no flight, though
  EXPECT_EQ(flags[0].measure, "flight_s");
  // Four frames of overlap: a double support.
  s = summarizeGait(
      computeGait(buildInput(straightWalk(1.0, 0.05, 0.0, Eigen::Vector3d::Zero(), 20, 24))));
  flags = checkGaitNorms(s, GaitRegime::Run);
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[0].measure, "double_support_pct");
  EXPECT_NE(flags[0].message.find("double support 20.0% of the cycle in a run"), std::string::npos)
      << flags[0].message;
}

TEST(Gait, StrikeToStrikeStepsFromTheContactsAlone) {
  GaitInput in = buildInput(straightWalk(0.7, 0.08, 0.0));
  // Strikes at 20, 53, ...: the contact cut by frame 0 is no strike.
  ASSERT_EQ(in.steps.size(), 7u);
  EXPECT_EQ(in.steps[0].startFrame, 20);
  EXPECT_EQ(in.steps[0].endFrame, 53);
  EXPECT_EQ(in.steps[0].foot, Foot::Left);
  EXPECT_EQ(in.steps[0].endFoot, Foot::Right);
  // The right foot landing 5 frames after the left (under 0.15 s): one two-footed strike.
  in.rightContacts[0].last = 20;
  in.rightContacts[1].first = 25;
  const std::vector<GaitStepSpan> steps = strikeToStrikeSteps(in);
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_EQ(steps[0].startFrame, 20);
  EXPECT_TRUE(steps[0].bilateralStart);
  EXPECT_EQ(steps[0].endFrame, 86);
  in.steps = steps;
  EXPECT_TRUE(computeGait(in).steps[0].partial & kGaitNotAlternating);
}

TEST(Gait, BadInputIsRefusedWithWhatIsWrong) {
  GaitInput in = buildInput(straightWalk(0.7, 0.08, 0.0));
  GaitInput shortTrack = in;
  shortTrack.rootM.pop_back();
  EXPECT_THROW(computeGait(shortTrack), std::invalid_argument);
  GaitInput overlapping = in;
  overlapping.leftContacts[1].first = overlapping.leftContacts[0].last;
  try {
    computeGait(overlapping);
    FAIL() << "overlapping contacts accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("left contacts[1]"), std::string::npos) << e.what();
  }
  GaitInput badStep = in;
  badStep.steps[0].endFrame = in.frameCount;
  EXPECT_THROW(computeGait(badStep), std::invalid_argument);
  GaitInput badTime = in;
  badTime.frameTimeS = 0.0;
  EXPECT_THROW(computeGait(badTime), std::invalid_argument);
  GaitInput notFinite = in;
  notFinite.leftFootM[5].x() = std::nan("");
  EXPECT_THROW(computeGait(notFinite), std::invalid_argument);
}

// --- through the real step detector ---

// Procedural skeleton gaits (ProceduralGait.h) have known plants. Their contact points are the
// ankle-toe midpoints of the flat feet, so lengths and widths are exact (to 1 mm: the median of
// the flat frames). Times are checked against the plants' own frames: the detector finds each
// contact's first and last frame within one frame of the plant's (how close depends on its
// thresholds, which are being retuned), so a time between two contact boundaries is within two
// frames, and the double support (two overlaps per cycle) within four.
constexpr double kBoundaryFrames = 1.0;

TakeGait detectedGait(const test::Gait& g) {
  const std::vector<Eigen::Vector3d> positions = computeAllPositions(g.motion);
  const TakeSteps steps = detectSteps(g.motion, positions, StepConfig{});
  return skeletonTakeGait(g.motion, positions, steps);
}

// The plant of `foot` whose first frame is nearest `frame`.
const test::Plant& plantAt(const test::Gait& g, Foot foot, int frame) {
  const auto& plants = foot == Foot::Left ? g.spec.left : g.spec.right;
  const test::Plant* best = &plants.front();
  for (const test::Plant& p : plants) {
    if (std::abs(p.first - frame) < std::abs(best->first - frame)) best = &p;
  }
  return *best;
}

// What the plants say the step's measures are, in frames.
struct PlantedStep {
  int stepFrames, strideFrames, stanceFrames, flightFrames, doubleFrames;
};
PlantedStep planted(const test::Gait& g, const GaitStep& s) {
  const test::Plant& a = plantAt(g, s.foot, s.startFrame);
  const test::Plant& b = plantAt(g, s.leadingFoot, s.endFrame);
  const auto& lead = s.leadingFoot == Foot::Left ? g.spec.left : g.spec.right;
  const test::Plant& c = *(&b - 1);
  EXPECT_GT(&b, lead.data());
  PlantedStep out;
  out.stepFrames = b.first - a.first;
  out.strideFrames = b.first - c.first;
  out.stanceFrames = c.last - c.first + 1;
  out.flightFrames = std::max(0, b.first - std::max(a.last, c.last) - 1);
  // Both feet down in [c.first, b.first): c with the other foot's plants.
  out.doubleFrames = 0;
  const auto& other = s.foot == Foot::Left ? g.spec.left : g.spec.right;
  for (int f = c.first; f < b.first; ++f) {
    bool down = false;
    for (const test::Plant& p : other) down = down || (f >= p.first && f <= p.last);
    out.doubleFrames += down && f <= c.last;
  }
  return out;
}

void expectPlanted(const test::Gait& g, const GaitStep& s, double dt) {
  const PlantedStep p = planted(g, s);
  const double two = (2.0 * kBoundaryFrames + 0.5) * dt;
  EXPECT_NEAR(s.stepTimeS, p.stepFrames * dt, two);
  EXPECT_NEAR(s.strideTimeS, p.strideFrames * dt, two);
  EXPECT_NEAR(s.stanceS, p.stanceFrames * dt, two);
  EXPECT_NEAR(s.flightS, p.flightFrames * dt, two);
  EXPECT_NEAR(s.doubleSupportS, p.doubleFrames * dt, (4.0 * kBoundaryFrames + 0.5) * dt);
}

TEST(GaitDetected, AProceduralWalkThroughTheDetector) {
  test::LocomotionParams p;  // 1.4 m/s, a step every 0.55 s, stance 0.68 s, feet 0.2 m apart
  const test::Gait g = test::makeLocomotion(p);
  const TakeGait gait = detectedGait(g);
  const double dt = 1.0 / p.fps;
  int complete = 0;
  for (const GaitStep& s : gait.steps) {
    if (!s.complete()) continue;
    ++complete;
    SCOPED_TRACE("step " + std::to_string(s.index));
    EXPECT_NEAR(s.stepLengthM, p.speedMps * p.stepS, 1e-3);
    EXPECT_NEAR(s.stepWidthM, 2.0 * p.halfWidthM, 1e-3);
    EXPECT_NEAR(s.strideLengthM, 2.0 * p.speedMps * p.stepS, 1e-3);
    // The root moves at a constant horizontal speed, whatever the step's frames.
    EXPECT_NEAR(s.speedMps, p.speedMps, 1e-9);
    expectPlanted(g, s, dt);
    EXPECT_EQ(s.flightS, 0.0);
  }
  // 8 steps; the first has no stride before it.
  EXPECT_GE(complete, 6);
  const GaitSummary summary = summarizeGait(gait);
  EXPECT_NEAR(summary.stat(GaitMeasure::Cadence).mean, 60.0 / p.stepS, 60.0 / p.stepS * 0.02);
  EXPECT_TRUE(checkGaitNorms(summary, GaitRegime::Walk).empty());
}

TEST(GaitDetected, AProceduralRunThroughTheDetector) {
  test::LocomotionParams p;
  p.speedMps = 3.5;
  p.stepS = 0.35;
  p.stanceS = 0.22;
  p.swingLiftM = 0.2;
  const test::Gait g = test::makeLocomotion(p);
  const TakeGait gait = detectedGait(g);
  const double dt = 1.0 / p.fps;
  int complete = 0;
  for (const GaitStep& s : gait.steps) {
    if (!s.complete()) continue;
    ++complete;
    SCOPED_TRACE("step " + std::to_string(s.index));
    EXPECT_NEAR(s.stepLengthM, p.speedMps * p.stepS, 1e-3);
    EXPECT_NEAR(s.stepWidthM, 2.0 * p.halfWidthM, 1e-3);
    expectPlanted(g, s, dt);
    EXPECT_GT(s.flightS, 0.0);
    EXPECT_EQ(s.doubleSupportS, 0.0);
  }
  EXPECT_GE(complete, 6);
  EXPECT_TRUE(checkGaitNorms(summarizeGait(gait), GaitRegime::Run).empty());
}

TEST(GaitDetected, TheMirroredCopyIsTheSameGaitWithTheSidesSwapped) {
  test::LocomotionParams p;
  p.halfWidthM = 0.12;
  TakeInput in;
  in.source.id = "procedural";
  in.source.actions = {"walk"};
  in.motion = test::makeLocomotion(p).motion;
  AnalysisOptions options;
  const std::vector<TakeAnalysis> copies = analyzeTakeCopies(in, 0, options);
  ASSERT_EQ(copies.size(), 2u);
  const TakeGait& a = copies[0].gait;
  const TakeGait& b = copies[1].gait;
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_NE(a.steps[i].leadingFoot, b.steps[i].leadingFoot);
    EXPECT_EQ(a.steps[i].partial, b.steps[i].partial);
    if (!a.steps[i].complete()) continue;
    EXPECT_NEAR(a.steps[i].stepLengthM, b.steps[i].stepLengthM, 1e-9);
    // Width stays positive: each foot on its own side, in both copies.
    EXPECT_NEAR(a.steps[i].stepWidthM, 0.24, 1e-3);
    EXPECT_NEAR(b.steps[i].stepWidthM, 0.24, 1e-3);
    EXPECT_NEAR(a.steps[i].stancePct, b.steps[i].stancePct, 1e-9);
  }
}

TEST(GaitDetected, AnomaliesInTheAnalysedFramesMakeTheirStepsPartial) {
  test::LocomotionParams p;
  TakeInput in;
  in.source.id = "procedural";
  in.source.actions = {"walk"};
  in.motion = test::makeLocomotion(p).motion;
  // A root teleport into frame 120, inside the loaded frames (nothing skipped).
  in.motion.source().anomalies.push_back({Anomaly::Kind::RootTeleport, 120, "teleport"});
  AnalysisOptions options;
  options.mirror = false;
  const TakeAnalysis t = analyzeTakeCopies(in, 0, options).front();
  ASSERT_FALSE(t.failed) << t.error;
  int gapped = 0;
  for (const GaitStep& s : t.gait.steps) {
    const bool touches = s.startFrame - 70 <= 121 && s.endFrame >= 118;  // stride ~ 2 steps
    if (s.partial & kGaitGap) {
      ++gapped;
      EXPECT_TRUE(touches) << s.index;
    }
  }
  EXPECT_GE(gapped, 1);
}

TEST(GaitSkeleton, LegLengthIsTheHipToSoleHeightOfAStraightLeg) {
  Skeleton sk;
  auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.restOffsetM = offset;
    return sk.addJoint(j);
  };
  const int hips = add("Hips", -1, {0, 0, 0});
  for (const std::string side : {"Left", "Right"}) {
    const double x = side == "Left" ? 0.1 : -0.1;
    const int upLeg = add(side + "UpLeg", hips, {x, -0.05, 0});
    const int leg = add(side + "Leg", upLeg, {0, -0.45, 0});
    const int foot = add(side + "Foot", leg, {0, -0.42, 0});
    const int toe = add(side + "ToeBase", foot, {0, -0.06, 0.12});
    Joint end;
    end.name = side + "ToeBase_End";
    end.parent = toe;
    end.restOffsetM = {0, -0.02, 0.05};
    end.isEndSite = true;
    sk.addJoint(end);
  }
  // Thigh 0.45 + shank 0.42 + ankle 0.08 above the toe's end site.
  EXPECT_NEAR(skeletonLegLengthM(sk, Axis::Y), 0.95, 1e-12);
  // Without knees (feet straight under the hips) there is no leg chain.
  const test::Gait g = test::makeLocomotion({});
  EXPECT_EQ(skeletonLegLengthM(g.motion.skeleton(), Axis::Y), 0.0);
}

}  // namespace
}  // namespace stepgraph
