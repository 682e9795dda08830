#pragma once
// What the contact track under the 3D view shows for one copy of a take (ContactTrack.h), in
// analysis frames: the contacts the analysis used and which of them annotations made.
// Widget-free, so the controller can build it.

#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/SourceFrames.h"

namespace stepgraph::studio {

/// A gait event the lab marked (C3D's EVENT group), where it falls on the track.
struct LabEventTick {
  int frame = 0;      ///< analysis frame (the stored frame nearest the event's time)
  int fileFrame = 0;  ///< the frame as the C3D file numbers it
  double timeS = 0.0;
  EventSide side = EventSide::None;  ///< the copy's side (a mirrored copy's events swap sides)
  GaitEventKind kind = GaitEventKind::Other;
  std::string label;  ///< as the lab wrote it ("Foot Strike", "LHS")
};

struct ContactTrackContent {
  std::vector<ContactInterval> left, right;                ///< the contacts analysed
  std::vector<ContactInterval> editedLeft, editedRight;    ///< of those, the ones an edit set
  std::vector<ContactInterval> removedLeft, removedRight;  ///< detected, removed by an edit
  int frameCount = 0;
  std::optional<SourceFrames> sourceFrames;  ///< for file frames in tooltips
  /// A marker take's lab events inside the analysed frames, in time order.
  std::vector<LabEventTick> events;
  int eventsOutside = 0;  ///< events the file holds outside the analysed (cropped) frames
};

/// The track's content for an analysed take (or its mirrored copy); `markers` (the motion's
/// MarkerSource, null for a skeleton take) gives the lab events.
ContactTrackContent contactTrackContent(const TakeAnalysis& take,
                                        const MarkerSource* markers = nullptr);

/// The lab events of `markers` on the analysis frames of `frames`; events outside them are
/// counted in `outside`. A mirrored copy's events change sides, as its feet do.
std::vector<LabEventTick> labEventTicks(const MarkerSource& markers, const SourceFrames& frames,
                                        bool mirrored, int* outside = nullptr);

}  // namespace stepgraph::studio
