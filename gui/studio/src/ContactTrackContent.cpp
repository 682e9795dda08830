#include "ContactTrackContent.h"

#include <algorithm>

namespace stepgraph::studio {

std::vector<LabEventTick> labEventTicks(const MarkerSource& markers, const SourceFrames& frames,
                                        bool mirrored, int* outside) {
  std::vector<LabEventTick> ticks;
  int out = 0;
  for (const TakeEvent& e : markers.events) {
    const int stored = markers.storedFrame(e);
    if (!frames.holdsFileFrame(stored)) {
      ++out;
      continue;
    }
    LabEventTick t;
    t.frame = frames.toAnalysis(stored);
    t.fileFrame = e.fileFrame;
    t.timeS = e.timeS;
    t.side = e.side;
    if (mirrored && e.side != EventSide::None)
      t.side = e.side == EventSide::Left ? EventSide::Right : EventSide::Left;
    t.kind = e.kind;
    t.label = e.label;
    ticks.push_back(std::move(t));
  }
  std::stable_sort(ticks.begin(), ticks.end(),
                   [](const LabEventTick& a, const LabEventTick& b) { return a.frame < b.frame; });
  if (outside) *outside = out;
  return ticks;
}

ContactTrackContent contactTrackContent(const TakeAnalysis& take, const MarkerSource* markers) {
  ContactTrackContent c;
  c.left = take.steps.contacts.leftIntervals;
  c.right = take.steps.contacts.rightIntervals;
  c.frameCount = take.frameCount;
  c.sourceFrames = take.sourceFrames;
  for (const AppliedContactEdit& e : take.contactEdits) {
    const bool left = e.foot == Foot::Left;
    if (e.edit.kind == ContactEdit::Kind::Set) {
      (left ? c.editedLeft : c.editedRight).push_back({e.firstFrame, e.lastFrame, 0.0});
    } else {
      for (const ContactInterval& r : e.replaced)
        (left ? c.removedLeft : c.removedRight).push_back(r);
    }
  }
  if (markers) {
    c.events = labEventTicks(*markers, take.sourceFrames, take.take.mirrored, &c.eventsOutside);
  }
  return c;
}

}  // namespace stepgraph::studio
