#pragma once
// The "Gait" section of report.md (AnalysisReport.cpp): the per-participant table and the
// takes outside the norms, from the analysis' gait overview (analytics/GaitAnalysis.h).

#include <string>

#include "stepgraph/analytics/GaitAnalysis.h"

namespace stepgraph::io {

/// The section's Markdown, from "## Gait" to its last blank line.
std::string gaitReportSection(const GaitOverview& overview);

}  // namespace stepgraph::io
