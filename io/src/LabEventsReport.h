#pragma once
// report.md's "Lab events against detection" section (AnalysisReport.cpp): for every marker take
// whose file holds gait events, each Foot Strike / Foot Off against the detector's
// (analytics/LabEvents.h), per take and overall median and maximum offset.

#include <string>

#include "stepgraph/analytics/Analysis.h"

namespace stepgraph::io {

/// The section's Markdown, from "## Lab events against detection" to its last blank line;
/// empty when no take is a marker take.
std::string labEventsReportSection(const AnalysisResult& result);

/// "strikes: median 8.3 ms, max 16.7 ms (4 of 4 matched); foot offs: ..." for one summary pair.
std::string labEventsSummaryText(const EventOffsetSummary& strikes, const EventOffsetSummary& offs);

}  // namespace stepgraph::io
