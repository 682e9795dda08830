#include "AnnotationEditing.h"

#include <algorithm>

namespace stepgraph::studio {

namespace {

Foot other(Foot f) {
  return f == Foot::Left ? Foot::Right : Foot::Left;
}

bool overlaps(int a0, int a1, int b0, int b1) {
  return a0 <= b1 && b0 <= a1;
}

// The file frame inside an analysis contact that a removal names: the middle of the file
// frames that map into it (so that it still holds after a one-frame change of the detector).
int removalFrame(const SourceFrames& frames, const ContactInterval& c) {
  int first = 0, last = 0;
  frames.toFileRange(c.first, c.last, first, last);
  return first <= last ? (first + last) / 2 : frames.toFile(c.first);
}

ContactEdit removal(Foot foot, int fileFrame) {
  ContactEdit e;
  e.kind = ContactEdit::Kind::Remove;
  e.foot = foot;
  e.atFrame = fileFrame;
  return e;
}

// Drops the set edit `applied` came from, and removes the detected contacts it had replaced
// unless [keepFirst, keepLast] (analysis frames; empty when first > last) covers them.
void dropSetEdit(TakeAnnotation& a, const TakeAnalysis& shown, const AppliedContactEdit& applied,
                 int keepFirst, int keepLast) {
  const ContactEdit& e = applied.edit;
  const auto it = std::remove_if(a.contacts.begin(), a.contacts.end(), [&](const ContactEdit& c) {
    return c.kind == ContactEdit::Kind::Set && c.foot == e.foot && c.onFrame == e.onFrame &&
           c.offFrame == e.offFrame;
  });
  if (it == a.contacts.end()) return;  // already dropped
  a.contacts.erase(it, a.contacts.end());
  for (const ContactInterval& detected : applied.replaced) {
    if (keepFirst <= keepLast && overlaps(detected.first, detected.last, keepFirst, keepLast))
      continue;
    a.contacts.push_back(removal(e.foot, removalFrame(shown.sourceFrames, detected)));
  }
}

// Sets [first, last] (analysis frames) for `foot` of the copy shown, replacing the edits of
// that foot it touches.
TakeAnnotation withSet(TakeAnnotation a, const TakeAnalysis& shown, Foot foot, int first,
                       int last) {
  if (first > last) std::swap(first, last);
  const Foot annotated = annotatedFoot(shown, foot);
  ContactEdit set;
  set.kind = ContactEdit::Kind::Set;
  set.foot = annotated;
  set.onFrame = shown.sourceFrames.toFile(first);
  set.offFrame = shown.sourceFrames.toFile(last);
  // Other set edits this interval overlaps are replaced by it (and what they replaced stays
  // replaced, unless this one covers it).
  for (const AppliedContactEdit& applied : shown.contactEdits) {
    if (applied.edit.kind != ContactEdit::Kind::Set || applied.foot != foot) continue;
    if (overlaps(applied.firstFrame, applied.lastFrame, first, last))
      dropSetEdit(a, shown, applied, first, last);
  }
  // A removal inside the new interval would contradict it: the interval replaces that contact.
  a.contacts.erase(
      std::remove_if(a.contacts.begin(), a.contacts.end(),
                     [&](const ContactEdit& c) {
                       return c.foot == annotated &&
                              ((c.kind == ContactEdit::Kind::Remove && c.atFrame >= set.onFrame &&
                                c.atFrame <= set.offFrame) ||
                               (c.kind == ContactEdit::Kind::Set &&
                                overlaps(c.onFrame, c.offFrame, set.onFrame, set.offFrame)));
                     }),
      a.contacts.end());
  a.contacts.push_back(set);
  return a;
}

}  // namespace

Foot annotatedFoot(const TakeAnalysis& shown, Foot foot) {
  return shown.take.mirrored ? other(foot) : foot;
}

const AppliedContactEdit* setEditOf(const TakeAnalysis& shown, Foot foot,
                                    const ContactInterval& contact) {
  for (const AppliedContactEdit& applied : shown.contactEdits) {
    if (applied.edit.kind == ContactEdit::Kind::Set && applied.foot == foot &&
        applied.firstFrame == contact.first && applied.lastFrame == contact.last)
      return &applied;
  }
  return nullptr;
}

TakeAnnotation withContactAdded(TakeAnnotation annotation, const TakeAnalysis& shown, Foot foot,
                                int first, int last) {
  return withSet(std::move(annotation), shown, foot, first, last);
}

TakeAnnotation withContactResized(TakeAnnotation annotation, const TakeAnalysis& shown, Foot foot,
                                  const ContactInterval& before, int first, int last) {
  if (first > last) std::swap(first, last);
  if (const AppliedContactEdit* applied = setEditOf(shown, foot, before))
    dropSetEdit(annotation, shown, *applied, first, last);
  // A detected contact is replaced by the new interval, which overlaps it (one end moved).
  return withSet(std::move(annotation), shown, foot, first, last);
}

TakeAnnotation withContactRemoved(TakeAnnotation annotation, const TakeAnalysis& shown, Foot foot,
                                  const ContactInterval& contact) {
  if (const AppliedContactEdit* applied = setEditOf(shown, foot, contact)) {
    dropSetEdit(annotation, shown, *applied, 1, 0);
    return annotation;
  }
  annotation.contacts.push_back(
      removal(annotatedFoot(shown, foot), removalFrame(shown.sourceFrames, contact)));
  return annotation;
}

bool annotationEmpty(const TakeAnnotation& annotation) {
  return !annotation.excludeReason && annotation.contacts.empty() && !annotation.labels &&
         annotation.note.empty();
}

}  // namespace stepgraph::studio
