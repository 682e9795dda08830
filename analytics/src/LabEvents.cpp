// The lab's gait events against the detector's contacts (LabEvents.h).

#include "stepgraph/analytics/LabEvents.h"

#include <algorithm>
#include <cmath>

namespace stepgraph {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

EventOffsetSummary summarizeEventOffsets(const std::vector<const EventOffset*>& offsets) {
  EventOffsetSummary s;
  std::vector<double> absMs, signedMs, absFrames;
  for (const EventOffset* e : offsets) {
    if (!e->inTake) continue;
    ++s.events;
    if (!e->matched) continue;
    ++s.matched;
    absMs.push_back(std::abs(e->offsetMs));
    signedMs.push_back(e->offsetMs);
    absFrames.push_back(std::abs(e->offsetFrames));
  }
  if (s.matched == 0) return s;
  s.medianAbsMs = median(absMs);
  s.maxAbsMs = *std::max_element(absMs.begin(), absMs.end());
  s.medianMs = median(signedMs);
  s.medianAbsFrames = median(absFrames);
  s.maxAbsFrames = *std::max_element(absFrames.begin(), absFrames.end());
  return s;
}

EventComparison compareLabEvents(const MarkerSource& markers, const FootContacts& contacts,
                                 const SourceFrames& frames) {
  EventComparison out;
  out.fileFrameTimeS = frames.fileFrameTimeS;
  out.analysisFrameTimeS = frames.analysisFrameTimeS;
  const double fileDt = frames.fileFrameTimeS;
  const double dt = frames.analysisFrameTimeS;
  const int analysisFrames = frames.analysisFrameCount;
  // The loaded motion's frame 0 on the events' clock (time 0 = absolute frame 1).
  const double zeroS = (markers.c3dFirstFrame - 1 + frames.firstFileFrame) * fileDt;
  const double lastS = (frames.loadedFrameCount - 1) * fileDt;
  for (const TakeEvent& e : markers.events) {
    if (e.kind == GaitEventKind::Other || e.side == EventSide::None) continue;
    EventOffset o;
    o.label = e.label;
    o.foot = e.side == EventSide::Left ? Foot::Left : Foot::Right;
    o.kind = e.kind;
    o.fileFrame = e.fileFrame;
    o.eventS = e.timeS - zeroS;
    o.inTake = o.eventS >= -0.5 * fileDt && o.eventS <= lastS + 0.5 * fileDt;
    if (o.inTake && dt > 0.0) {
      double best = kEventMatchS + 1.0;
      for (const ContactInterval& c : contacts.intervals(o.foot)) {
        int frame = 0;
        if (o.kind == GaitEventKind::FootStrike) {
          if (c.first <= 0) continue;  // cut by the take's start: no strike seen
          frame = c.first;
        } else {
          if (c.last + 1 >= analysisFrames) continue;  // cut by the take's end
          frame = c.last + 1;
        }
        const double t = frame * dt;
        if (std::abs(t - o.eventS) < std::abs(best)) best = t - o.eventS;
      }
      if (std::abs(best) <= kEventMatchS) {
        o.matched = true;
        o.detectedS = o.eventS + best;
        o.offsetMs = 1000.0 * best;
        o.offsetFrames = fileDt > 0.0 ? best / fileDt : 0.0;
      }
    }
    out.events.push_back(o);
  }
  std::sort(out.events.begin(), out.events.end(),
            [](const EventOffset& a, const EventOffset& b) { return a.eventS < b.eventS; });
  std::vector<const EventOffset*> strikes, offs, all;
  for (const EventOffset& o : out.events) {
    (o.kind == GaitEventKind::FootStrike ? strikes : offs).push_back(&o);
    all.push_back(&o);
  }
  out.strikes = summarizeEventOffsets(strikes);
  out.offs = summarizeEventOffsets(offs);
  out.all = summarizeEventOffsets(all);
  return out;
}

}  // namespace stepgraph
