// report.md's "Lab events against detection" section (LabEventsReport.h).
#include "LabEventsReport.h"

#include <sstream>

#include "stepgraph/analytics/Text.h"

namespace stepgraph::io {

namespace {

std::string summaryText(const char* what, const EventOffsetSummary& s) {
  if (s.events == 0) return std::string("no ") + what;
  std::string out = std::string(what) + ": ";
  if (s.matched == 0) return out + "none of " + std::to_string(s.events) + " matched";
  out += "median |offset| " + fixedText(s.medianAbsMs, 1) + " ms, max " + fixedText(s.maxAbsMs, 1) +
         " ms, median " + (s.medianMs > 0 ? "+" : "") + fixedText(s.medianMs, 1) + " ms (" +
         std::to_string(s.matched) + " of " + std::to_string(s.events) + " matched)";
  return out;
}

std::string cell(std::string s) {
  for (char& c : s) {
    if (c == '|') c = '/';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

}  // namespace

std::string labEventsSummaryText(const EventOffsetSummary& strikes,
                                 const EventOffsetSummary& offs) {
  return summaryText("strikes", strikes) + "; " + summaryText("foot offs", offs);
}

std::string labEventsReportSection(const AnalysisResult& result) {
  std::vector<const TakeAnalysis*> markerTakes;
  for (const TakeAnalysis& t : result.takes) {
    if (!t.take.mirrored && t.markerTake) markerTakes.push_back(&t);
  }
  if (markerTakes.empty()) return {};
  std::ostringstream md;
  md << "## Lab events against detection\n\n"
     << markerTakes.size() << " marker take" << (markerTakes.size() == 1 ? "" : "s")
     << " (C3D): analysed like any take and in the graphs, but they give no synthesis clips "
        "(a marker take has no skeleton to animate). Where a file holds the lab's gait events, "
        "each Foot Strike and Foot Off is set against the detector's strike (first contact "
        "frame) or contact end (first frame off) of the same foot within "
     << fixedText(1000.0 * kEventMatchS, 0)
     << " ms; offset = detected - lab (positive: the detector is late), in ms and in the "
        "file's frames. Detected events are quantised to the analysis frame rate.\n\n";
  std::vector<const EventOffset*> strikes, offs;
  md << "| take | marker set | events | strikes: median / max ms | foot offs: median / max ms "
        "| unmatched |\n|---|---|---:|---:|---:|---:|\n";
  for (const TakeAnalysis* t : markerTakes) {
    const EventComparison& c = t->labEvents;
    int unmatched = 0;
    for (const EventOffset& e : c.events) {
      if (!e.inTake) continue;
      (e.kind == GaitEventKind::FootStrike ? strikes : offs).push_back(&e);
      unmatched += e.matched ? 0 : 1;
    }
    auto pair = [](const EventOffsetSummary& s) {
      return s.matched == 0 ? std::string("-")
                            : fixedText(s.medianAbsMs, 1) + " / " + fixedText(s.maxAbsMs, 1);
    };
    md << "| " << cell(t->take.name()) << " | " << cell(t->markerSet) << " | " << c.all.events
       << " | " << pair(c.strikes) << " | " << pair(c.offs) << " | " << unmatched << " |\n";
  }
  md << "\nOverall: "
     << labEventsSummaryText(summarizeEventOffsets(strikes), summarizeEventOffsets(offs))
     << ".\n\n";
  return md.str();
}

}  // namespace stepgraph::io
