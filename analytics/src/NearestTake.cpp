#include "stepgraph/analytics/NearestTake.h"

#include <algorithm>
#include <climits>

namespace stepgraph {

namespace {

template <typename T>
std::vector<T> slice(const std::vector<T>& values, int first, int last) {
  if (values.empty()) return values;
  return std::vector<T>(values.begin() + first, values.begin() + last + 1);
}

std::vector<ContactInterval> cropIntervals(const std::vector<ContactInterval>& intervals, int first,
                                           int last) {
  std::vector<ContactInterval> out;
  for (ContactInterval interval : intervals) {
    if (interval.last < first || interval.first > last) continue;
    interval.first = std::max(interval.first, first) - first;
    interval.last = std::min(interval.last, last) - first;
    out.push_back(interval);
  }
  return out;
}

/// The alignment of `take` in the graph the synthesis followed, and the sign of its aligned
/// indices there: a derived graph reads its measured graph's takes backwards (as
/// chooseStepWindow does), so the real take then plays the measured direction.
const TakeAlignment* findAlignment(const LookupTable& table, const SynthesisResult& result,
                                   int& sign) {
  const TransitionGraph* graph = table.findGraph(result.request.origin, result.request.target);
  if (!graph) return nullptr;
  sign = 1;
  if (graph->takes.empty() && graph->derived) {
    const size_t at = graph->derivedFrom.find('>');
    if (at == std::string::npos) return nullptr;
    graph = table.findGraph(graph->derivedFrom.substr(0, at), graph->derivedFrom.substr(at + 1));
    if (!graph) return nullptr;
    sign = -1;
  }
  for (const TakeAlignment& a : graph->takes) {
    if (result.window.nearestTake && a.take == *result.window.nearestTake) return &a;
  }
  return nullptr;
}

}  // namespace

FootContacts cropContacts(const FootContacts& contacts, int first, int last) {
  FootContacts out = contacts;
  out.left = slice(contacts.left, first, last);
  out.right = slice(contacts.right, first, last);
  if (contacts.supportHeightM.size() == contacts.left.size())
    out.supportHeightM = slice(contacts.supportHeightM, first, last);
  else
    out.supportHeightM.clear();
  out.leftIntervals = cropIntervals(contacts.leftIntervals, first, last);
  out.rightIntervals = cropIntervals(contacts.rightIntervals, first, last);
  return out;
}

std::optional<NearestTakeClip> nearestTakeClip(const LookupTable& table,
                                               const SynthesisResult& result,
                                               const TakeAnalysis* analysis,
                                               std::shared_ptr<const Motion> real) {
  if (!result.window.nearestTake || !analysis || analysis->take != *result.window.nearestTake)
    return std::nullopt;
  if (!real || real->frameCount() == 0) return std::nullopt;
  NearestTakeClip clip;
  clip.take = analysis->take;
  clip.motion = real;
  clip.lastFrame = real->frameCount() - 1;
  if (!analysis->failed) clip.contacts = analysis->steps.contacts;

  int sign = 1;
  const TakeAlignment* alignment = findAlignment(table, result, sign);
  if (!alignment) return clip;
  int first = INT_MAX, last = INT_MIN;
  for (const AlignedStep& step : alignment->steps) {
    const int aligned = sign * step.alignedIndex;
    if (!step.kept || aligned < result.window.firstAligned || aligned > result.window.lastAligned)
      continue;
    first = std::min(first, step.startFrame);
    // endFrame is the next strike: the step is only complete with it.
    last = std::max(last, step.endFrame);
  }
  first = std::max(first, 0);
  last = std::min(last, real->frameCount() - 1);
  if (first >= last) return clip;

  auto cropped = std::make_shared<Motion>(*real);
  cropped->cropFrames(first, last);
  clip.motion = std::move(cropped);
  if (clip.contacts && static_cast<int>(clip.contacts->left.size()) == real->frameCount() &&
      static_cast<int>(clip.contacts->right.size()) == real->frameCount()) {
    clip.contacts = cropContacts(*clip.contacts, first, last);
  } else {
    clip.contacts.reset();  // flags of another frame count cannot be cut to the window
  }
  clip.firstFrame = first;
  clip.lastFrame = last;
  clip.cropped = true;
  return clip;
}

}  // namespace stepgraph
