// Lab events against detected contacts (LabEvents.h) on constructed contacts: the clocks (time 0
// is absolute frame 1, the loaded frame 0 somewhere after it), the sign and units of the
// offsets, matching within kEventMatchS, events outside the take, and contacts the take cuts.

#include <gtest/gtest.h>

#include "stepgraph/analytics/LabEvents.h"

namespace stepgraph {
namespace {

TakeEvent event(const char* label, EventSide side, GaitEventKind kind, double timeS, int rate) {
  TakeEvent e;
  e.label = label;
  e.side = side;
  e.kind = kind;
  e.timeS = timeS;
  e.fileFrame = static_cast<int>(std::lround(timeS * rate)) + 1;
  return e;
}

TEST(LabEvents, OffsetsOnOneClockFromAbsoluteFrameOne) {
  // A 200 Hz file whose first stored frame is 705 (Qualisys), loaded from stored frame 10 on,
  // analysed at 100 Hz: analysis frame a is at a * 0.01 s after stored frame 10, which is
  // absolute frame 715, at (715 - 1) / 200 = 3.57 s on the events' clock.
  MarkerSource m;
  m.c3dFirstFrame = 705;
  m.events = {event("LHS", EventSide::Left, GaitEventKind::FootStrike, 3.60, 200),
              event("LTO", EventSide::Left, GaitEventKind::FootOff, 4.20, 200),
              event("RHS", EventSide::Right, GaitEventKind::FootStrike, 4.00, 200),
              event("RHS", EventSide::Right, GaitEventKind::FootStrike, 9.00, 200),  // after
              event("X", EventSide::None, GaitEventKind::Other, 3.7, 200)};
  SourceFrames frames;
  frames.firstFileFrame = 10;
  frames.loadedFrameCount = 300;  // 1.495 s
  frames.fileFrameTimeS = 0.005;
  frames.analysisFrameCount = 150;
  frames.analysisFrameTimeS = 0.01;
  FootContacts contacts;
  // Left strike at 3.60 s = 0.03 s on the loaded clock: detected at frame 5 (0.05 s), 20 ms late;
  // its contact ends at frame 62 (first frame off 63 = 0.63 s = 4.20 s): on time.
  contacts.leftIntervals = {{5, 62, 0.0}};
  // Right: a contact cut by the take's start (no strike), then one striking at 0.40 s = 3.97 s,
  // 30 ms early for the lab's 4.00 s.
  contacts.rightIntervals = {{0, 20, 0.0}, {40, 149, 0.0}};
  const EventComparison c = compareLabEvents(m, contacts, frames);
  ASSERT_EQ(c.events.size(), 4u);  // the unclassified event is no gait event
  EXPECT_TRUE(c.events[0].matched);
  EXPECT_NEAR(c.events[0].eventS, 0.03, 1e-9);
  EXPECT_NEAR(c.events[0].offsetMs, 20.0, 1e-6);
  EXPECT_NEAR(c.events[0].offsetFrames, 4.0, 1e-6);  // 200 Hz frames
  EXPECT_EQ(c.events[1].label, "RHS");
  EXPECT_NEAR(c.events[1].offsetMs, -30.0, 1e-6);
  EXPECT_EQ(c.events[2].kind, GaitEventKind::FootOff);
  EXPECT_NEAR(c.events[2].offsetMs, 0.0, 1e-6);
  EXPECT_FALSE(c.events[3].inTake);
  EXPECT_EQ(c.strikes.events, 2);
  EXPECT_EQ(c.strikes.matched, 2);
  EXPECT_NEAR(c.strikes.medianAbsMs, 25.0, 1e-6);
  EXPECT_NEAR(c.strikes.maxAbsMs, 30.0, 1e-6);
  EXPECT_NEAR(c.strikes.medianMs, -5.0, 1e-6);
  EXPECT_EQ(c.all.events, 3);
}

TEST(LabEvents, AStrikeTheTakeCutsOrOneTooFarIsNotMatched) {
  MarkerSource m;
  m.c3dFirstFrame = 1;
  m.events = {event("Foot Strike", EventSide::Right, GaitEventKind::FootStrike, 0.0, 100),
              event("Foot Strike", EventSide::Left, GaitEventKind::FootStrike, 0.5, 100)};
  SourceFrames frames;
  frames.loadedFrameCount = 100;
  frames.fileFrameTimeS = 0.01;
  frames.analysisFrameCount = 100;
  frames.analysisFrameTimeS = 0.01;
  FootContacts contacts;
  contacts.rightIntervals = {{0, 30, 0.0}};  // running at frame 0: no strike seen
  contacts.leftIntervals = {{75, 99, 0.0}};  // 250 ms after the lab's strike
  const EventComparison c = compareLabEvents(m, contacts, frames);
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_TRUE(c.events[0].inTake);
  EXPECT_FALSE(c.events[0].matched);
  EXPECT_FALSE(c.events[1].matched);
  EXPECT_EQ(c.strikes.events, 2);
  EXPECT_EQ(c.strikes.matched, 0);
}

}  // namespace
}  // namespace stepgraph
