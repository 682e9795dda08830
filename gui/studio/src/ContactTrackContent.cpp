#include "ContactTrackContent.h"

namespace stepgraph::studio {

ContactTrackContent contactTrackContent(const TakeAnalysis& take) {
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
  return c;
}

}  // namespace stepgraph::studio
