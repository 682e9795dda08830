#pragma once
// What a contact edit in the studio does to a take's annotation (docs/annotations.md). The
// studio shows one copy of a take (the original or its mirrored copy) with its contacts in
// analysis frames, as the analysis made them (detected, or set by an edit); the annotation
// counts the original's feet in source file frames. These functions turn "drag this contact's
// end", "add a contact on these frames" and "remove this contact" into the annotation that says
// so, without Qt (tested on their own).
//
// The rules keep the file free of contradictions and nothing reappearing behind the analyst's
// back: an interval set over frames other edits of that foot touch replaces those edits; a
// contact an edit had set, once moved or removed, leaves the detected contacts it had replaced
// removed (explicit remove_at_frame edits) unless the new interval covers them again.

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Annotations.h"

namespace stepgraph::studio {

/// The foot of the original take (what the annotation names) for a foot of the copy shown.
Foot annotatedFoot(const TakeAnalysis& shown, Foot foot);

/// The edit that set a contact of the copy shown, or nullptr when it is a detected contact.
const AppliedContactEdit* setEditOf(const TakeAnalysis& shown, Foot foot,
                                    const ContactInterval& contact);

/// A contact of `foot` on analysis frames [first, last] of the copy shown.
TakeAnnotation withContactAdded(TakeAnnotation annotation, const TakeAnalysis& shown, Foot foot,
                                int first, int last);
/// The shown contact `before` now on analysis frames [first, last] (an end dragged).
TakeAnnotation withContactResized(TakeAnnotation annotation, const TakeAnalysis& shown, Foot foot,
                                  const ContactInterval& before, int first, int last);
/// The shown contact gone.
TakeAnnotation withContactRemoved(TakeAnnotation annotation, const TakeAnalysis& shown, Foot foot,
                                  const ContactInterval& contact);

/// Whether the annotation says nothing (its take's entry can go).
bool annotationEmpty(const TakeAnnotation& annotation);

}  // namespace stepgraph::studio
