#pragma once
// The lab's gait events against the contact detector: per Foot Strike / Foot Off the lab marked
// (MarkerTake events, classified by classifyEvent), the detector's nearest strike (a contact's
// first frame) or contact end (the first frame after a contact) of the same foot, and the
// offset between them in milliseconds and in the file's frames (detected - lab: positive =
// the detector is late).
//
// Clocks. An event's time counts from the file's absolute frame 1 (C3D: an event at t falls on
// frame round(t * rate) + 1, whatever the first stored frame is; checked on the shared files,
// docs/c3d.md); a detected event is an analysis frame, whose time counts from the loaded
// motion's frame 0 (SourceFrames). Both are put on the loaded motion's clock:
//   event time = t - (c3dFirstFrame - 1 + loaded frame 0's stored index) * file frame time,
//   detected time = analysis frame * analysis frame time.
// A strike at frame 0 (a contact the take's first frame cuts) and an end at the last frame are
// not detected events: they are left out, so a lab event there is unmatched.

#include <string>
#include <vector>

#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/SourceFrames.h"

namespace stepgraph {

/// A lab event within this time of a detected event of its foot and kind is matched to it:
/// half of the shortest walking step, so that a strike is never matched to the next one.
inline constexpr double kEventMatchS = 0.2;

struct EventOffset {
  std::string label;  ///< as the lab wrote it ("Foot Strike", "LHS")
  Foot foot = Foot::Left;
  GaitEventKind kind = GaitEventKind::FootStrike;
  int fileFrame = 0;    ///< the event's frame in the file's numbering
  double eventS = 0.0;  ///< on the loaded motion's clock
  bool inTake = true;   ///< within the analysed frames (else not compared)
  bool matched = false;
  double detectedS = 0.0;     ///< the matched detected event's time, same clock
  double offsetMs = 0.0;      ///< detected - lab
  double offsetFrames = 0.0;  ///< the same in the file's frames
};

/// Median and maximum of |offset| (ms) over the matched events of one kind (or all).
struct EventOffsetSummary {
  int events = 0;  ///< lab events of this kind in the analysed frames
  int matched = 0;
  double medianAbsMs = 0.0, maxAbsMs = 0.0;
  double medianMs = 0.0;  ///< signed: the detector's bias (positive = late)
  double medianAbsFrames = 0.0, maxAbsFrames = 0.0;
};

struct EventComparison {
  double fileFrameTimeS = 0.0;
  double analysisFrameTimeS = 0.0;
  std::vector<EventOffset> events;  ///< every gait event the file holds, in time order
  EventOffsetSummary strikes, offs, all;
  bool empty() const { return events.empty(); }
};

/// Compares the foot strikes and foot offs of `markers` (other events are skipped) with
/// `contacts` (analysis frames of the motion `frames` maps).
EventComparison compareLabEvents(const MarkerSource& markers, const FootContacts& contacts,
                                 const SourceFrames& frames);

/// The summary of events (of one kind, or all), from one take or several.
EventOffsetSummary summarizeEventOffsets(const std::vector<const EventOffset*>& offsets);

}  // namespace stepgraph
