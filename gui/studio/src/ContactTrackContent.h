#pragma once
// What the contact track under the 3D view shows for one copy of a take (ContactTrack.h), in
// analysis frames: the contacts the analysis used and which of them annotations made.
// Widget-free, so the controller can build it.

#include <optional>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/SourceFrames.h"

namespace stepgraph::studio {

struct ContactTrackContent {
  std::vector<ContactInterval> left, right;                ///< the contacts analysed
  std::vector<ContactInterval> editedLeft, editedRight;    ///< of those, the ones an edit set
  std::vector<ContactInterval> removedLeft, removedRight;  ///< detected, removed by an edit
  int frameCount = 0;
  std::optional<SourceFrames> sourceFrames;  ///< for file frames in tooltips
};

/// The track's content for an analysed take (or its mirrored copy).
ContactTrackContent contactTrackContent(const TakeAnalysis& take);

}  // namespace stepgraph::studio
