// Steps on the real takes of ../shared/mocap (skipped with a message where absent): cadence,
// alternation, flight, stair rise, Bandai takes, and the phases of 127_04 and 127_05.
// Every test prints its per-take figures so that a failure can be diagnosed from the log.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "RealTakes.h"
#include "stepgraph/analytics/Phases.h"

namespace stepgraph {
namespace {

using test::loadPreparedTake;
using test::takeSummary;

struct Analysed {
  std::string file;
  TakeSteps steps;
};

// Loads and analyses takes, reporting (not hiding) a take that fails to load.
std::vector<Analysed> analyse(const std::vector<test::ManifestTake>& takes) {
  std::vector<Analysed> out;
  for (const test::ManifestTake& take : takes) {
    try {
      const Motion motion = loadPreparedTake(take.file);
      out.push_back({take.file, detectSteps(motion)});
      std::cout << takeSummary(take.file, out.back().steps) << "\n";
    } catch (const std::exception& e) {
      ADD_FAILURE() << take.file << ": " << e.what();
    }
  }
  return out;
}

TEST(RealTakes, EveryTakeOfTheManifestIsAnalysed) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto takes = test::manifestTakes();
  ASSERT_GE(takes.size(), 79u);
  const auto analysed = analyse(takes);
  EXPECT_EQ(analysed.size(), takes.size());
  for (const Analysed& a : analysed) {
    SCOPED_TRACE(a.file);
    // Every take of the corpus is locomotion or jumping: both feet touch the ground.
    EXPECT_FALSE(a.steps.contacts.leftIntervals.empty());
    EXPECT_FALSE(a.steps.contacts.rightIntervals.empty());
  }
}

// Two CMU "slow walk" takes of subject 07 really walk under 1.4 steps/s: 0.7-0.77 m steps at
// 0.95 m/s (the manifest's own speed) make 1.24-1.36 steps/s, and the autocorrelation of the
// ankle height, which knows nothing of contacts, agrees. They are held to that instead; should
// the detector ever report 1.4 or more for them, this list is wrong and the test says so.
const std::vector<std::string> kSlowerThanRangeWalks = {"cmu_bvh/07/07_04.bvh",
                                                        "cmu_bvh/07/07_05.bvh"};

TEST(RealTakes, WalkingCadenceAndAlternation) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto takes = test::takesWithActions({"walk"});
  ASSERT_GE(takes.size(), 20u);
  for (const test::ManifestTake& take : takes) {
    const Motion motion = loadPreparedTake(take.file);
    const TakeSteps t = detectSteps(motion);
    const double independent = test::autocorrelationCadence(motion, t.contacts.leftAnkle);
    std::cout << takeSummary(take.file, t) << " | autocorrelation " << independent << "/s\n";
    SCOPED_TRACE(takeSummary(take.file, t));
    ASSERT_GE(t.steps.size(), 3u);
    EXPECT_GE(test::alternationRatio(t.steps), 0.9);
    // The detector's cadence agrees with the contact-free estimate (within 10 %).
    if (independent > 0.0) {
      EXPECT_NEAR(t.cadenceStepsPerS, independent, 0.1 * independent);
    }
    const bool slower = std::find(kSlowerThanRangeWalks.begin(), kSlowerThanRangeWalks.end(),
                                  take.file) != kSlowerThanRangeWalks.end();
    if (slower) {
      EXPECT_LT(t.cadenceStepsPerS, 1.4);
      EXPECT_GT(independent, 0.0);
      continue;
    }
    EXPECT_GE(t.cadenceStepsPerS, 1.4);
    EXPECT_LE(t.cadenceStepsPerS, 2.4);
  }
}

// The per-step classes agree with the labels of steady takes: walks walk, runs and jogs have
// flight. Pooled over all steady takes, and per take with room for one odd step.
TEST(RealTakes, SteadyTakesAreClassifiedAsLabelled) {
  STEPGRAPH_REQUIRE_MOCAP();
  struct Tally {
    int agree = 0, total = 0;
  };
  Tally walk, run;
  for (const test::ManifestTake& take : test::takesWithActions({"walk", "run", "jog"})) {
    const TakeSteps t = detectSteps(loadPreparedTake(take.file));
    SCOPED_TRACE(takeSummary(take.file, t));
    const bool walking = take.actions == "walk";
    int agree = 0;
    for (const Step& s : t.steps) {
      const ActionClass c = s.actionClass;
      agree += walking ? c == ActionClass::Walk : (c == ActionClass::Run || c == ActionClass::Jog);
    }
    Tally& tally = walking ? walk : run;
    tally.agree += agree;
    tally.total += static_cast<int>(t.steps.size());
    EXPECT_GE(agree, static_cast<int>(t.steps.size()) - 1);
  }
  std::cout << "walk takes: " << walk.agree << " of " << walk.total
            << " steps walk; run/jog takes: " << run.agree << " of " << run.total
            << " steps run or jog\n";
  EXPECT_GE(walk.agree, 0.95 * walk.total);
  EXPECT_GE(run.agree, 0.95 * run.total);
}

TEST(RealTakes, RunningAndJoggingCadenceAndAlternation) {
  STEPGRAPH_REQUIRE_MOCAP();
  const auto takes = test::takesWithActions({"run", "jog"});
  ASSERT_GE(takes.size(), 20u);
  for (const Analysed& a : analyse(takes)) {
    SCOPED_TRACE(takeSummary(a.file, a.steps));
    // The CMU runs last about a second: two or three steps.
    ASSERT_GE(a.steps.steps.size(), 2u);
    EXPECT_GE(a.steps.cadenceStepsPerS, 2.2);
    EXPECT_LE(a.steps.cadenceStepsPerS, 3.6);
    EXPECT_GE(test::alternationRatio(a.steps.steps), 0.9);
    // Running has a flight phase in most steps.
    const auto flights = std::count_if(a.steps.steps.begin(), a.steps.steps.end(),
                                       [](const Step& s) { return s.flight; });
    EXPECT_GE(flights, 1);
  }
}

// The CMU takes that start standing (16_31, 16_32: stand > walk) begin with a step from rest,
// slower than their walk; those that start in motion (16_15, a steady walk) do not.
TEST(RealTakes, TakesThatStartStandingBeginWithAStepFromRest) {
  STEPGRAPH_REQUIRE_MOCAP();
  std::vector<test::ManifestTake> takes;
  for (const auto& t : test::manifestTakes()) {
    if (t.file == "cmu_asfamc/16/16_31.amc" || t.file == "cmu_asfamc/16/16_32.amc" ||
        t.file == "cmu_asfamc/16/16_15.amc") {
      takes.push_back(t);
    }
  }
  ASSERT_EQ(takes.size(), 3u);
  for (const Analysed& a : analyse(takes)) {
    SCOPED_TRACE(takeSummary(a.file, a.steps));
    ASSERT_GE(a.steps.steps.size(), 3u);
    const Step& first = a.steps.steps.front();
    if (a.file == "cmu_asfamc/16/16_15.amc") {
      EXPECT_FALSE(first.fromRest);
      continue;
    }
    EXPECT_TRUE(first.fromRest);
    EXPECT_LT(first.speedMps, 0.7);
    EXPECT_GT(a.steps.steps[2].speedMps, first.speedMps + 0.4) << "it walks off faster";
  }
}

// Rest is read from the feet and the root's travel, not a root-speed threshold: CMU 127_03 leans
// forward at up to 1.4 m/s with both feet planted before its first lift-off (1.6 s), which a
// speed rule takes for motion already. Its step from rest starts at the onset of the lean,
// before the lift-off, with both feet still down.
TEST(RealTakes, AStartLeaningForwardStillLeavesRestAtItsOnset) {
  STEPGRAPH_REQUIRE_MOCAP();
  const TakeSteps t = detectSteps(loadPreparedTake("cmu_asfamc/127/127_03.amc"));
  SCOPED_TRACE(takeSummary("127_03", t));
  ASSERT_GE(t.steps.size(), 2u);
  const Step& first = t.steps.front();
  EXPECT_TRUE(first.fromRest);
  EXPECT_EQ(first.actionClass, ActionClass::Stand);
  const auto at = static_cast<size_t>(first.startFrame);
  EXPECT_TRUE(t.contacts.left[at] && t.contacts.right[at]) << "both feet planted at the onset";
  EXPECT_LT(first.startS, 1.3) << "before the lean (the lift-off is at about 1.6 s)";
  EXPECT_GT(first.startS, 0.6);
  EXPECT_LT(first.speedMps, 1.5);
  EXPECT_GT(t.steps[1].speedMps, first.speedMps + 1.5) << "then it runs";
}

// Stops end at rest and a stop between two runs splits at it: the takes that come to rest get a
// step to rest (from the last strike to the first frame of rest), and CMU 127_17 a step to rest,
// a rest, and a step from rest, in that order.
TEST(RealTakes, StopsComeToRestAndRestartFromIt) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const char* file :
       {"cmu_asfamc/16/16_33.amc", "cmu_asfamc/16/16_34.amc", "cmu_asfamc/16/16_57.amc",
        "accad_CC-BY-3.0/Female1/Female1_C02_RunToStand.bvh",
        "accad_CC-BY-3.0/Male1/Male1_C02_RunToStand.bvh"}) {
    const TakeSteps t = detectSteps(loadPreparedTake(file));
    SCOPED_TRACE(takeSummary(file, t));
    ASSERT_GE(t.steps.size(), 3u);
    const Step& last = t.steps.back();
    EXPECT_TRUE(last.toRest);
    EXPECT_LT(last.speedMps, 0.6);
    EXPECT_LT(last.speedMps, t.steps[t.steps.size() - 2].speedMps);
    ASSERT_FALSE(t.rests.empty());
    // It ends where the rest begins (kept at least one shortest step after its strike).
    EXPECT_GE(last.endFrame, t.rests.back().first);
    EXPECT_LE(last.endFrame, std::max(t.rests.back().first, last.startFrame + 9));
  }
  const TakeSteps t = detectSteps(loadPreparedTake("cmu_asfamc/127/127_17.amc"));
  SCOPED_TRACE(takeSummary("127_17", t));
  int toRest = -1, fromRest = -1;
  for (const Step& s : t.steps) {
    if (s.toRest) toRest = s.index;
    if (s.fromRest) fromRest = s.index;
  }
  ASSERT_GE(toRest, 0);
  ASSERT_EQ(fromRest, toRest + 1);
  const Step& a = t.steps[static_cast<size_t>(toRest)];
  const Step& b = t.steps[static_cast<size_t>(fromRest)];
  EXPECT_LT(a.endFrame, b.startFrame) << "the rest lies between them";
  EXPECT_GT(t.steps.back().speedMps, 2.5) << "it runs again";
}

// Contacts need a still foot: CMU 127_05's quick stop brushes the floor with sliding feet
// (0.05 s at 0.6-1 m/s) between two real footfalls 0.42 s apart; those brushes are no strikes,
// and they are not flight either. 127_19's braking contact slides for 0.18 s under load and is
// kept.
TEST(RealTakes, BrushingFeetAreNoStrikesButBrakingSlidesAre) {
  STEPGRAPH_REQUIRE_MOCAP();
  const TakeSteps quick = detectSteps(loadPreparedTake("cmu_asfamc/127/127_05.amc"));
  SCOPED_TRACE(takeSummary("127_05", quick));
  EXPECT_GE(quick.contacts.brushes.size(), 2u);
  for (const Step& s : quick.steps) {
    EXPECT_GE(s.durationS, 0.15 - 1e-9) << s.index;
    EXPECT_LE(s.flightS, 0.28) << s.index << ": a brush is not a flight";
  }
  EXPECT_GE(quick.cadenceStepsPerS, 1.5);
  EXPECT_LE(quick.cadenceStepsPerS, 3.6);
  const TakeSteps braking = detectSteps(loadPreparedTake("cmu_asfamc/127/127_19.amc"));
  SCOPED_TRACE(takeSummary("127_19", braking));
  bool slide = false;
  for (const ContactInterval& c : braking.contacts.rightIntervals) slide = slide || c.first == 47;
  EXPECT_TRUE(slide) << "the braking slide at 0.78 s is a contact";
  EXPECT_GE(test::alternationRatio(braking.steps), 0.9);
}

// The acceptance: at least 90% of the steady walk and run takes step at a human cadence
// (walk 1.1-2.4, run 2.2-3.6 steps/s) with alternating feet.
TEST(RealTakes, SteadyTakesStepAtAHumanCadence) {
  STEPGRAPH_REQUIRE_MOCAP();
  int good = 0, total = 0;
  for (const test::ManifestTake& take : test::takesWithActions({"walk", "run", "jog"})) {
    const TakeSteps t = detectSteps(loadPreparedTake(take.file));
    const bool walking = take.actions == "walk";
    const double lo = walking ? 1.1 : 2.2, hi = walking ? 2.4 : 3.6;
    const bool ok = t.cadenceStepsPerS >= lo && t.cadenceStepsPerS <= hi &&
                    test::alternationRatio(t.steps) >= 0.9;
    if (!ok) std::cout << "outside the human range: " << takeSummary(take.file, t) << "\n";
    good += ok;
    ++total;
  }
  ASSERT_GE(total, 40);
  EXPECT_GE(good, 0.9 * total) << good << " of " << total;
}

TEST(RealTakes, JumpTakesShowAFlightPhase) {
  STEPGRAPH_REQUIRE_MOCAP();
  std::vector<test::ManifestTake> takes;
  for (const auto& t : test::manifestTakes()) {
    if (t.actions.find("jump") != std::string::npos) takes.push_back(t);
  }
  ASSERT_GE(takes.size(), 10u);
  for (const Analysed& a : analyse(takes)) {
    SCOPED_TRACE(takeSummary(a.file, a.steps));
    double longestS = 0.0;
    for (const FlightPhase& f : a.steps.flights) longestS = std::max(longestS, f.durationS);
    // Longer than any running flight (0.05-0.2 s).
    EXPECT_GE(longestS, 0.2);
  }
}

TEST(RealTakes, StairTakesRiseOneStairPerStepOnTheWayUp) {
  STEPGRAPH_REQUIRE_MOCAP();
  for (const char* file :
       {"cmu_asfamc/14/14_21.amc", "cmu_asfamc/14/14_22.amc", "cmu_asfamc/14/14_23.amc"}) {
    const Motion motion = loadPreparedTake(file);
    const TakeSteps t = detectSteps(motion);
    std::cout << takeSummary(file, t) << "\n";
    SCOPED_TRACE(takeSummary(file, t));
    std::vector<const Step*> up;
    for (const Step& s : t.steps) {
      std::cout << "    step " << s.index << " " << footName(s.foot) << " " << s.startS << "-"
                << s.endS << " s rise " << s.rootRiseM << " m support " << s.supportRiseM << " m v "
                << s.speedMps << " " << actionClassName(s.actionClass) << "\n";
      if (s.actionClass == ActionClass::StairsUp) up.push_back(&s);
    }
    // Three stairs climbed step over step: three steps up, each a riser's rise.
    EXPECT_EQ(up.size(), 3u);
    for (const Step* s : up) {
      EXPECT_GE(s->rootRiseM, 0.1) << "step " << s->index;
      EXPECT_LE(s->rootRiseM, 0.3) << "step " << s->index;
    }
    const auto down = std::count_if(t.steps.begin(), t.steps.end(), [](const Step& s) {
      return s.actionClass == ActionClass::StairsDown;
    });
    EXPECT_EQ(down, 3);
    // The phases: up first, then down.
    const PhaseSegmentation seg = segmentPhasesDetailed(t.steps, {"stairs_up", "stairs_down"});
    ASSERT_EQ(seg.phases.size(), 2u);
    for (const Step* s : up) EXPECT_LE(s->index, seg.phases[0].lastStep);
  }
}

TEST(RealTakes, BandaiTakesWork) {
  STEPGRAPH_REQUIRE_MOCAP();
  std::vector<test::ManifestTake> takes;
  for (const auto& t : test::manifestTakes()) {
    if (t.file.rfind("bandai", 0) == 0) takes.push_back(t);
  }
  if (takes.empty()) GTEST_SKIP() << "no Bandai Namco takes in the shared folder";
  for (const Analysed& a : analyse(takes)) {
    SCOPED_TRACE(takeSummary(a.file, a.steps));
    EXPECT_NE(a.steps.rootJoint, 0);  // joint_Root is a static container; Hips moves
    EXPECT_GE(a.steps.steps.size(), 2u);
  }
}

TEST(RealTakes, WalkToRunTakePhases) {
  STEPGRAPH_REQUIRE_MOCAP();
  const char* file = "cmu_asfamc/127/127_04.amc";
  const TakeSteps t = detectSteps(loadPreparedTake(file));
  std::cout << takeSummary(file, t) << "\n";
  const PhaseSegmentation seg = segmentPhasesDetailed(t.steps, {"stand", "walk", "run"});
  for (const PhaseSpan& p : seg.phases) {
    std::cout << "    " << p.action << ": steps " << p.firstStep << ".." << p.lastStep << "\n";
  }
  for (const PhaseDisagreement& d : seg.disagreements) std::cout << "    " << d.message << "\n";
  ASSERT_EQ(seg.phases.size(), 3u);
  const PhaseSpan& walk = seg.phases[1];
  const PhaseSpan& run = seg.phases[2];
  // The take walks for one step only (0 -> 1.1 m/s), then runs (to 4.5 m/s) to its end.
  ASSERT_GE(walk.stepCount(), 1);
  ASSERT_GE(run.stepCount(), 2);
  double walkMax = 0.0;
  for (int i = walk.firstStep; i <= walk.lastStep; ++i) {
    walkMax = std::max(walkMax, t.steps[static_cast<size_t>(i)].speedMps);
  }
  double runMax = 0.0;
  for (int i = run.firstStep; i <= run.lastStep; ++i) {
    runMax = std::max(runMax, t.steps[static_cast<size_t>(i)].speedMps);
  }
  EXPECT_LT(walkMax, 2.5);
  EXPECT_GT(runMax, 3.5);  // the take reaches about 4.5 m/s
  // The walk phase is mostly walking, the run phase mostly running.
  int walkSteps = 0;
  for (int i = walk.firstStep; i <= walk.lastStep; ++i) {
    walkSteps += t.steps[static_cast<size_t>(i)].actionClass == ActionClass::Walk;
  }
  EXPECT_GE(2 * walkSteps, walk.stepCount());
  int runSteps = 0;
  for (int i = run.firstStep; i <= run.lastStep; ++i) {
    const ActionClass c = t.steps[static_cast<size_t>(i)].actionClass;
    runSteps += c == ActionClass::Run || c == ActionClass::Jog;
  }
  EXPECT_GE(2 * runSteps, run.stepCount());
}

TEST(RealTakes, RunToStopTakePhases) {
  STEPGRAPH_REQUIRE_MOCAP();
  const char* file = "cmu_asfamc/127/127_05.amc";
  const TakeSteps t = detectSteps(loadPreparedTake(file));
  std::cout << takeSummary(file, t) << "\n";
  const PhaseSegmentation seg = segmentPhasesDetailed(t.steps, {"run", "stop"});
  for (const PhaseSpan& p : seg.phases) {
    std::cout << "    " << p.action << ": steps " << p.firstStep << ".." << p.lastStep << "\n";
  }
  for (const PhaseDisagreement& d : seg.disagreements) std::cout << "    " << d.message << "\n";
  ASSERT_EQ(seg.phases.size(), 2u);
  const PhaseSpan& run = seg.phases[0];
  const PhaseSpan& stop = seg.phases[1];
  ASSERT_GE(run.stepCount(), 2);
  ASSERT_GE(stop.stepCount(), 1);
  // The stop phase is slower than the run, and ends slower than it starts.
  double runMean = 0.0;
  for (int i = run.firstStep; i <= run.lastStep; ++i) {
    runMean += t.steps[static_cast<size_t>(i)].speedMps / run.stepCount();
  }
  const double stopLast = t.steps[static_cast<size_t>(stop.lastStep)].speedMps;
  EXPECT_GT(runMean, 3.0);
  EXPECT_LT(stopLast, 1.5);
}

}  // namespace
}  // namespace stepgraph
