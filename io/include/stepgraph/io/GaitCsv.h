#pragma once
// gait.csv: the spatiotemporal gait parameters of an analysis (analytics/GaitAnalysis.h,
// docs/gait.md), one row per step of every analysed take (mirrored copies and excluded takes
// left out), one summary row per take and one per participant and action. Units are in the
// column names. Columns:
//   row                 step, take or participant
//   take, participant, action   the take id (empty on participant rows), its participant and
//                       labels ("walk", "stand>walk")
//   step, foot, leading_foot, start_frame, end_frame, start_s, end_s, partial
//                       step rows: the step's index (as in steps.csv), stance and leading foot,
//                       analysis frames and seconds, and why it is left out of the means
//                       ("take_start+rest"; empty for a complete step)
//   step_length_m ... pelvis_speed_mps   the 15 measures (GaitSummary.h's order): the step's
//                       value, or the mean over the complete steps on summary rows
//   steps, complete_steps, then <measure>_sd and <measure>_cv_pct for every measure
//   leg_length_m, froude, dimensionless_speed, step_length_per_leg_length
//   si_step_length_pct, si_step_time_pct, si_stance_pct   symmetry indices (right vs left)
//   frame_time_s        the analysis frame time (the coarsest, on participant rows)
//   takes               summary rows: the takes pooled
//   flags               take rows: the plausibility flags, "; "-separated
// A value that was not measured is an empty field. Numbers have 6 decimals.

#include <array>
#include <string>
#include <vector>

#include "stepgraph/analytics/GaitAnalysis.h"

namespace stepgraph::io {

/// The header line of gait.csv (no line end).
const std::string& gaitCsvHeader();

/// The file's text for an overview of an analysis (gaitOverview(result)).
std::string gaitCsv(const GaitOverview& overview);

/// One row as read back. Text fields as written; numbers NaN (counts -1) where empty.
struct GaitCsvRow {
  int line = 0;     ///< 1-based line of the file where the row starts
  std::string row;  ///< step, take or participant
  std::string take, participant, action;
  int step = -1;
  std::string foot, leadingFoot;
  int startFrame = -1, endFrame = -1;
  double startS = kGaitNaN, endS = kGaitNaN;
  std::string partial;
  std::array<double, kGaitMeasureCount> values{};
  int steps = -1, completeSteps = -1;
  std::array<double, kGaitMeasureCount> sd{}, cvPct{};
  double legLengthM = kGaitNaN, froude = kGaitNaN, dimensionlessSpeed = kGaitNaN;
  double stepLengthPerLegLength = kGaitNaN;
  double siStepLengthPct = kGaitNaN, siStepTimePct = kGaitNaN, siStancePct = kGaitNaN;
  double frameTimeS = kGaitNaN;
  int takes = -1;
  std::string flags;

  double value(GaitMeasure m) const { return values[static_cast<size_t>(m)]; }
};

/// Reads gait.csv text (`display` names the file in errors). Throws ParseError with the line
/// and what was expected: a header that is not gaitCsvHeader(), a row with another field
/// count, an unknown row kind, a field that is not a number where one is expected, an
/// unterminated quote.
std::vector<GaitCsvRow> readGaitCsv(const std::string& text, const std::string& display);

}  // namespace stepgraph::io
