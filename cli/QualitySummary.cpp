#include "QualitySummary.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "stepgraph/analytics/SynthesisAcceptance.h"

namespace stepgraph::cli {

namespace {

std::string endLine(const char* name, const EndQuality& e) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: root %.2f m/s over %.1f s (fastest frame %.2f m/s), %s", name,
                e.meanSpeedMps, e.windowS, e.maxSpeedMps,
                e.bothFeetDown ? "both feet down" : "not both feet down");
  return buf;
}

}  // namespace

void printQualitySummary(const MotionQuality& q, const QualityExpectations& e,
                         const std::string& source, std::ostream& out) {
  char line[512];
  out << "  quality of " << source << " (read back, contacts re-detected):\n";
  if (q.flights.empty()) {
    out << "    flights: none\n";
  } else {
    double shortest = 1e9, longest = 0.0;
    int fitted = 0;
    for (const FlightQuality& f : q.flights) {
      shortest = std::min(shortest, f.durationS);
      longest = std::max(longest, f.durationS);
      fitted += f.gravityMps2 ? 1 : 0;
    }
    std::snprintf(line, sizeof line, "    flights: %zu of %.2f-%.2f s", q.flights.size(), shortest,
                  longest);
    out << line;
    if (fitted > 0) {
      std::snprintf(line, sizeof line, ", %d fitted: gravity %.1f-%.1f m/s^2", fitted,
                    *q.minFlightGravityMps2(), *q.maxFlightGravityMps2());
      out << line;
    }
    out << "\n";
  }
  std::snprintf(line, sizeof line,
                "    heading: pelvis drifts %.1f deg, path turns %.1f deg, pelvis faces up to %.1f "
                "deg from its travel\n"
                "    seams: roughest %.2f x the interior's 99th percentile of joint acceleration "
                "(%.0f m/s^2), jerk %.2f x\n"
                "    knees: flexion %.1f-%.1f deg, %.1f deg at least while planted\n"
                "    foot lock: %d of %d planted frames missed (largest miss %.2f cm)\n"
                "    skating: mean %.2f cm, max %.2f cm per re-detected contact (%zu contacts)\n",
                q.headingDriftDeg, q.pathTurnDeg, q.maxFacingVsTravelDeg,
                q.maxSeamAccelerationRatio, q.interiorAccelerationP99Mps2, q.maxSeamJerkRatio,
                q.minKneeFlexionDeg(),
                std::max(q.leftKnee.maxFlexionDeg, q.rightKnee.maxFlexionDeg),
                q.minPlantedKneeFlexionDeg(), q.lock.missedFrames, q.lock.plantedFrames,
                q.lock.maxDeviationCm, q.meanSkatingCm, q.maxSkatingCm, q.skating.size());
  out << line;
  if (!q.steps.empty()) {
    out << "    steps, wanted > achieved m/s:";
    for (const StepSpeedQuality& s : q.steps) {
      std::snprintf(line, sizeof line, " %.2f>%.2f%s", s.wantedMps, s.achievedMps,
                    s.redetected ? "" : "*");
      out << line;
    }
    out << (std::any_of(q.steps.begin(), q.steps.end(),
                        [](const StepSpeedQuality& s) { return !s.redetected; })
                ? "  (* no re-detected step: over its frames)\n"
                : "\n");
  }
  out << "    " << endLine("start", q.start) << "\n    " << endLine("end", q.end) << "\n";
  for (const AcceptanceCheck& c : checkAcceptance(q, e)) {
    out << "    " << (c.met ? "met      " : "NOT MET  ") << c.key << ": " << c.measured;
    if (!c.met) out << " (must: " << c.limit << ")";
    out << "\n";
  }
  for (const std::string& w : q.warnings) out << "    note: " << w << "\n";
}

}  // namespace stepgraph::cli
