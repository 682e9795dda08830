#pragma once
// An analyst's contact edits (Annotations.h), applied after contact detection and before steps:
//   - remove_at_frame deletes the detected contact of that foot holding the frame; its frames
//     then count as the foot in the air (the analyst says it never planted);
//   - on_frame/off_frame sets a contact of that foot on those frames and replaces every
//     detected contact of that foot it overlaps.
// Removals apply first, to the contacts as detected, then the set intervals: so an edit always
// refers to what `inspect --contacts` printed, whatever order the file lists the edits in.
// Frames are source file frames (SourceFrames); the mirrored copy gets each edit on the other
// foot (its left and right tracks are swapped). An edit that matches nothing, or lies outside
// the analysed frames, is an AnnotationError, never a silent no-op.

#include <vector>

#include "stepgraph/analytics/Annotations.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SourceFrames.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph {

/// What one edit did to one copy of a take.
struct AppliedContactEdit {
  ContactEdit edit;        ///< as annotated (file frames, the annotated foot)
  Foot foot = Foot::Left;  ///< the foot in this copy (the other one in the mirrored copy)
  /// Analysis frames of the contact set (Set) or of the contact removed (Remove), inclusive.
  int firstFrame = 0;
  int lastFrame = -1;
  /// The detected contacts it replaced (Set; may be none) or the one it removed (Remove).
  std::vector<ContactInterval> replaced;
  /// The detected steps it changed (as detection without the edits made them) and the steps of
  /// the edited detection that replace them (indices into the edited steps).
  std::vector<Step> stepsBefore;
  std::vector<int> stepsAfter;
};

struct ContactEditResult {
  std::vector<AppliedContactEdit> applied;  ///< in the order of `edits` (failed ones left out)
  std::vector<AnnotationError> errors;
  int detectedStepCount = 0;  ///< steps detection made without the edits
};

/// The load frame map of a prepared motion: `loaded` as io::loadTake returned it (skipped and
/// cropped, not resampled), `prepared` as prepareMotion made it.
SourceFrames sourceFramesOf(const Motion& loaded, const Motion& prepared);

/// Applies the edits to detected contacts in place (intervals, per-frame flags, levels and the
/// support level). `mirrored`: the contacts are of the mirrored copy (feet swapped).
ContactEditResult applyContactEdits(FootContacts& contacts, const std::vector<ContactEdit>& edits,
                                    const SourceFrames& frames, bool mirrored);

/// Sets Step::edited on the steps of `edited` whose boundaries detection without the edits did
/// not produce, and fills every applied edit's stepsBefore and stepsAfter with the steps around
/// what it changed.
void markEditedSteps(const std::vector<Step>& detected, std::vector<Step>& edited,
                     std::vector<AppliedContactEdit>& applied);

/// Steps with the edits applied: detection, the edits, then steps from the edited contacts
/// (Step::edited marks the steps the edits changed). Without edits, detectSteps().
struct EditedSteps {
  TakeSteps steps;
  ContactEditResult edits;
};
EditedSteps detectStepsWithEdits(const Motion& prepared, const StepConfig& config,
                                 const std::vector<ContactEdit>& edits, const SourceFrames& frames,
                                 bool mirrored);

}  // namespace stepgraph
