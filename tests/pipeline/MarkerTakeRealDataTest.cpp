// Marker takes on the lab files of ../shared/c3d (fail, not skip, under STEPGRAPH_REQUIRE_DATA=1):
// every gait file loads as a marker take through the preset its labels choose, upright in the
// model whatever its lab's vertical (BTS is Y-up), and its steps are found; where the lab
// marked gait events, the detector's strikes are within 20 ms median and 40 ms at most of them
// (#20.4), at the lab's rate and at the analysis' 60 fps; the event clock's origin is absolute
// frame 1 (checked on the data); and stance and double support from the lab's events and from
// the detector are compared (docs/gait.md, "Lab events").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/pipeline/TakeContacts.h"

namespace stepgraph::pipeline {
namespace {

TakeContacts analysed(const std::string& file, bool resample = true) {
  AnalysisOptions options;
  options.resample = resample;
  const auto path = test::c3dDir() / file;
  return takeContacts(fileTakeSource(path, options), options);
}

struct GaitFile {
  const char* file;
  const char* preset;
  Axis up;
  const char* participant;
};

TEST(MarkerTakeRealData, EveryGaitFileIsAMarkerTakeWithSteps) {
  STEPGRAPH_REQUIRE_C3D();
  const GaitFile files[] = {
      {"ezc3d/Qualisys.c3d", "Qualisys", Axis::Z, "ezc3d"},
      {"ezc3d/BTS.c3d", "BTS", Axis::Y, "ezc3d"},
      {"opensim/test_walking.c3d", "OpenSim", Axis::Z, "Treadmill"},
      {"opensim/walking2.c3d", "OpenSim", Axis::Z, "Treadmill"},
      {"opensim/walking5.c3d", "OpenSim", Axis::Z, "Treadmill"},
      {"omcs/exampleOverground.c3d", "Plug-in Gait", Axis::Z, "BObv"},
      {"cmu/07/07_01.c3d", "CMU", Axis::Z, "liu"},
      {"cmu/07/07_12.c3d", "CMU", Axis::Z, "liu"},
  };
  for (const GaitFile& g : files) {
    SCOPED_TRACE(g.file);
    const TakeContacts t = analysed(g.file);
    ASSERT_FALSE(t.analysis.failed) << t.analysis.error;
    const MotionSource& source = t.input.motion.source();
    ASSERT_TRUE(source.markers);
    EXPECT_TRUE(t.analysis.markerTake);
    EXPECT_EQ(source.markers->preset, g.preset);
    EXPECT_EQ(source.fileUp.axis, g.up);
    EXPECT_FALSE(source.fileUp.negative);
    EXPECT_EQ(source.upChoice, "detected");
    EXPECT_EQ(t.input.source.participant, g.participant);
    // Walking: steps of alternating feet at a walking speed.
    int walking = 0;
    for (const Step& s : t.analysis.steps.steps) {
      walking += s.actionClass == ActionClass::Walk && s.foot != s.endFoot;
    }
    EXPECT_GE(walking, 2) << t.analysis.steps.steps.size() << " steps";
  }
}

struct Offsets {
  std::vector<double> strikesMs, offsMs;
};

Offsets labOffsets(bool resample) {
  Offsets out;
  for (const char* file : {"ezc3d/Qualisys.c3d", "omcs/exampleOverground.c3d"}) {
    const TakeContacts t = analysed(file, resample);
    EXPECT_FALSE(t.analysis.failed) << t.analysis.error;
    const EventComparison& c = t.analysis.labEvents;
    EXPECT_EQ(c.all.matched, c.all.events) << file << ": every lab event has a detected one";
    std::cout << "  " << file << (resample ? " (60 fps)" : " (lab rate)") << ":";
    for (const EventOffset& e : c.events) {
      if (!e.matched) continue;
      (e.kind == GaitEventKind::FootStrike ? out.strikesMs : out.offsMs).push_back(e.offsetMs);
      std::cout << " " << e.label << " " << (e.offsetMs > 0 ? "+" : "") << e.offsetMs;
    }
    std::cout << " ms\n";
  }
  return out;
}

double medianAbs(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(MarkerTakeRealData, StrikesWithinTheBoundsOfTheLabsEvents) {
  STEPGRAPH_REQUIRE_C3D();
  for (const bool resample : {false, true}) {
    const Offsets o = labOffsets(resample);
    ASSERT_EQ(o.strikesMs.size(), 7u);  // Qualisys 4, OMCS 3
    ASSERT_EQ(o.offsMs.size(), 5u);     // Qualisys 3, OMCS 2
    std::cout << "  strikes: median |offset| " << medianAbs(o.strikesMs) << " ms, max "
              << maxAbs(o.strikesMs) << " ms; foot offs: median " << medianAbs(o.offsMs)
              << " ms, max " << maxAbs(o.offsMs) << " ms\n";
    EXPECT_LE(medianAbs(o.strikesMs), 20.0);
    EXPECT_LE(maxAbs(o.strikesMs), 40.0);
    // Contact ends: the toe markers leave the floor before the lab's toe-off (Qualisys' toe
    // point is the metatarsal heads, 25-30 ms early); within a stance's 10 %.
    EXPECT_LE(maxAbs(o.offsMs), 60.0);
  }
}

// "An event at time t falls on absolute frame round(t x rate) + 1" (../shared/c3d/README.md),
// checked on the data: with that origin every lab event of the Qualisys file (first stored
// frame 705) lies in its frames and meets a detected event of its foot; counted from the first
// stored frame instead, none would lie in the take at all.
TEST(MarkerTakeRealData, EventTimesCountFromAbsoluteFrameOne) {
  STEPGRAPH_REQUIRE_C3D();
  const MarkerTake take = io::readC3d(test::c3dDir() / "ezc3d/Qualisys.c3d");
  ASSERT_EQ(take.firstFileFrame(), 705);
  int inTakeFromFrame1 = 0, inTakeFromFirstStored = 0;
  for (const TakeEvent& e : take.events) {
    const double stored1 = e.timeS * take.rateHz() + 1 - take.firstFileFrame();
    const double storedFirst = e.timeS * take.rateHz();
    inTakeFromFrame1 += stored1 >= 0 && stored1 < take.frameCount();
    inTakeFromFirstStored += storedFirst >= 0 && storedFirst < take.frameCount();
  }
  EXPECT_EQ(inTakeFromFrame1, 7);
  EXPECT_EQ(inTakeFromFirstStored, 0);
  const TakeContacts t = analysed("ezc3d/Qualisys.c3d", false);
  EXPECT_EQ(t.analysis.labEvents.all.matched, 7);
}

// Stance (a foot's strike to its foot off) and double support (a strike to the other foot's
// next foot off) from the lab's events and from the detector's matched events: what the gait
// table's stance and double support carry of the detector's timing (docs/gait.md).
TEST(MarkerTakeRealData, StanceAndDoubleSupportFromLabEventsAndFromTheDetector) {
  STEPGRAPH_REQUIRE_C3D();
  std::vector<double> stanceDiffMs, supportDiffMs;
  for (const char* file : {"ezc3d/Qualisys.c3d", "omcs/exampleOverground.c3d"}) {
    const TakeContacts t = analysed(file, false);
    const std::vector<EventOffset>& ev = t.analysis.labEvents.events;
    for (size_t i = 0; i < ev.size(); ++i) {
      if (ev[i].kind != GaitEventKind::FootStrike || !ev[i].matched) continue;
      for (size_t j = i + 1; j < ev.size(); ++j) {
        if (ev[j].kind != GaitEventKind::FootOff || !ev[j].matched) continue;
        const bool same = ev[j].foot == ev[i].foot;
        const double lab = ev[j].eventS - ev[i].eventS;
        const double det = ev[j].detectedS - ev[i].detectedS;
        // The first foot off after a strike is the other foot's (double support); the foot's
        // own comes later (stance).
        if (same) {
          stanceDiffMs.push_back(1000.0 * (det - lab));
          std::cout << "  " << file << " stance " << footName(ev[i].foot) << ": lab "
                    << 1000.0 * lab << " ms, detector " << 1000.0 * det << " ms\n";
          break;
        }
        if (supportDiffMs.size() < 100) {
          supportDiffMs.push_back(1000.0 * (det - lab));
          std::cout << "  " << file << " double support after " << footName(ev[i].foot)
                    << " strike: lab " << 1000.0 * lab << " ms, detector " << 1000.0 * det
                    << " ms\n";
        }
      }
    }
  }
  ASSERT_GE(stanceDiffMs.size(), 2u);
  ASSERT_GE(supportDiffMs.size(), 4u);
  // Each difference is a foot off's offset less a strike's: within their bounds' sum, and the
  // double support is never lost (a late strike used to remove it).
  EXPECT_LE(maxAbs(stanceDiffMs), 40.0);
  EXPECT_LE(maxAbs(supportDiffMs), 40.0);
}

}  // namespace
}  // namespace stepgraph::pipeline
