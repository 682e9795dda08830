// report.md's "Gait" section (GaitReport.h).
#include "GaitReport.h"

#include <cmath>
#include <set>
#include <sstream>

#include "stepgraph/analytics/Text.h"

namespace stepgraph::io {

namespace {

std::string cellText(std::string s) {
  for (char& c : s) {
    if (c == '|') c = '/';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// "mean ± sd" (the sd left out when there is one value); "-" when not measured.
std::string meanSd(const GaitStat& st, int digits) {
  if (st.count == 0 || !std::isfinite(st.mean)) return "-";
  std::string out = fixedText(st.mean, digits);
  if (std::isfinite(st.sd)) out += " ± " + fixedText(st.sd, digits);
  return out;
}

std::string value(double v, int digits) {
  return std::isfinite(v) ? fixedText(v, digits) : "-";
}

std::string normsText() {
  std::string out;
  for (const GaitNorm& n : walkingNorms()) {
    const GaitMeasureInfo& m = gaitMeasureInfo(n.measure);
    const bool pct = std::string(m.unit).rfind('%', 0) == 0;
    const int digits = n.measure == GaitMeasure::StepLength ? 2 : 0;
    out += (out.empty() ? "" : ", ") + std::string(m.label) + " " + fixedText(n.low, digits) + "-" +
           fixedText(n.high, digits) + (pct ? " % of the cycle" : " " + std::string(m.unit));
  }
  return out;
}

}  // namespace

std::string gaitReportSection(const GaitOverview& overview) {
  std::ostringstream md;
  md << "## Gait\n\n";
  std::set<double> rates;
  bool legs = false;
  for (const GaitTakeReport& t : overview.takes) {
    if (t.take->gait.frameTimeS > 0.0) rates.insert(1.0 / t.take->gait.frameTimeS);
    legs = legs || t.summary.legLengthM > 0.0;
  }
  std::string rateText;
  for (double r : rates) rateText += (rateText.empty() ? "" : ", ") + fixedText(r, 1);
  md << "Spatiotemporal parameters of the complete steps (definitions and sources: "
        "docs/gait.md; every step and take in `gait.csv`). Steps cut by the take's ends, from "
        "or to rest, next to frames with unknown contacts, or not alternating are partial and "
        "left out. Measured on the analysis frames ("
     << (rateText.empty() ? "none" : rateText + " fps")
     << "): times are whole frames. Lengths are metres in the ground plane, along and across "
        "each stride's own line of progression; step width is positive with each foot on its "
        "own side. Speed is the root's; "
     << (legs ? "Froude = v² / (g L) with L the leg length of the skeleton (hip joint centre to "
                "sole)."
              : "no leg length is known, so no Froude number.")
     << " Symmetry indices (SI) are 100 (right - left) / mean of both, over the steps each "
        "foot leads.\n\n";

  md << "### Per participant\n\nSteady takes of one action (walk, run, jog), pooled: mean ± "
        "SD over their complete steps.\n\n";
  if (overview.participants.empty()) {
    md << "No steady take of walk, run or jog.\n\n";
  } else {
    md << "| participant | action | takes | steps | cadence steps/min | step length m | step "
          "width m | stance % | double support % | flight s | speed m/s | Froude | SI step "
          "length % | SI step time % | SI stance % | flagged (to check) |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const GaitParticipantReport& p : overview.participants) {
      const GaitSummary& s = p.summary;
      md << "| " << cellText(p.participant.empty() ? "(none)" : p.participant) << " | "
         << cellText(p.action) << " | " << s.takes << " | " << s.completeSteps << " | "
         << meanSd(s.stat(GaitMeasure::Cadence), 1) << " | "
         << meanSd(s.stat(GaitMeasure::StepLength), 2) << " | "
         << meanSd(s.stat(GaitMeasure::StepWidth), 2) << " | "
         << meanSd(s.stat(GaitMeasure::StancePct), 1) << " | "
         << meanSd(s.stat(GaitMeasure::DoubleSupportPct), 1) << " | "
         << meanSd(s.stat(GaitMeasure::Flight), 3) << " | " << meanSd(s.stat(GaitMeasure::Speed), 2)
         << " | " << value(s.froude, 2) << " | " << value(s.stepLength.indexPct, 1) << " | "
         << value(s.stepTime.indexPct, 1) << " | " << value(s.stance.indexPct, 1) << " | "
         << p.flaggedTakes << " |\n";
    }
    md << "\n";
  }

  md << "### Takes outside the norms\n\nAdult walking at self-selected speed ("
     << fixedText(kSelfSelectedWalkMinMps, 1) << "-" << fixedText(kSelfSelectedWalkMaxMps, 1)
     << " m/s): " << normsText()
     << "; running: no double support (one frame at each strike allowed) and a flight phase "
        "in at least half the steps (docs/gait.md, \"Norms\"). Only steady takes are checked. "
        "A walk slower (faster) than self-selected walking is expected to have a lower (higher) "
        "cadence and step length and a higher (lower) stance and double support: such flags "
        "say so and do not make a take one to check.\n\n";
  auto line = [&](const GaitTakeReport& t) {
    const GaitRegime regime = gaitRegimeOf(t.action).value_or(GaitRegime::Walk);
    md << "- **" << cellText(t.take->take.name()) << "** (" << cellText(t.action) << "; "
       << cellText(gaitContextText(t.summary, regime)) << "): ";
    for (size_t i = 0; i < t.flags.size(); ++i)
      md << (i ? "; " : "") << cellText(gaitFlagText(t.flags[i]));
    md << "\n";
  };
  int toCheck = 0, explained = 0;
  for (const GaitTakeReport& t : overview.takes) {
    if (t.needsCheck())
      ++toCheck;
    else if (!t.flags.empty())
      ++explained;
  }
  md << "#### To check\n\n";
  for (const GaitTakeReport& t : overview.takes) {
    if (t.needsCheck()) line(t);
  }
  if (toCheck == 0)
    md << "Every steady take is within the norms, or out only as its speed predicts.\n";
  md << "\n#### Outside the norms as their speed predicts\n\n";
  for (const GaitTakeReport& t : overview.takes) {
    if (!t.flags.empty() && !t.needsCheck()) line(t);
  }
  if (explained == 0) md << "None.\n";
  md << "\n";
  return md.str();
}

}  // namespace stepgraph::io
