#include "stepgraph/analytics/SynthesisAcceptance.h"

#include <cmath>
#include <string>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

AcceptanceCheck flights(const MotionQuality& q, const AcceptanceThresholds& t) {
  AcceptanceCheck c{"flights", true, "", ""};
  c.limit = "every fitted flight falls at " + fixedText(t.flightGravityMinMps2, 1) + "-" +
            fixedText(t.flightGravityMaxMps2, 1) + " m/s^2";
  int fitted = 0;
  for (const FlightQuality& f : q.flights) {
    if (!f.gravityMps2) continue;
    ++fitted;
    if (*f.gravityMps2 < t.flightGravityMinMps2 || *f.gravityMps2 > t.flightGravityMaxMps2)
      c.met = false;
  }
  if (fitted == 0) {
    c.measured = q.flights.empty()
                     ? "no flight"
                     : std::to_string(q.flights.size()) + " flight(s), none long enough to fit";
  } else {
    c.measured = std::to_string(fitted) + " fitted flight(s) fall at " +
                 fixedText(*q.minFlightGravityMps2(), 1) + "-" +
                 fixedText(*q.maxFlightGravityMps2(), 1) + " m/s^2";
  }
  return c;
}

std::string movingEndLimit(const AcceptanceThresholds& t, double askedMps) {
  return "the step at that end within " + fixedText(t.movingEndToleranceMps, 2) + " m/s of " +
         fixedText(askedMps, 2) + " m/s";
}

AcceptanceCheck end(const MotionQuality& q, const QualityExpectations& e,
                    const AcceptanceThresholds& t, bool atStart) {
  AcceptanceCheck c{atStart ? "start" : "end", true, "", ""};
  const double asked = atStart ? *e.vFromMps : *e.vToMps;
  const bool rest = atStart ? e.restAtStart : e.restAtEnd;
  const EndQuality& w = atStart ? q.start : q.end;
  if (rest) {
    const bool still = w.maxSpeedMps < t.restEndMaxSpeedMps && w.bothFeetDown;
    const bool speed = std::abs(w.meanSpeedMps - asked) <= t.movingEndToleranceMps;
    c.met = still && speed;
    c.limit = "at rest: the root under " + fixedText(t.restEndMaxSpeedMps, 2) + " m/s over the " +
              fixedText(w.windowS, 1) + " s at that end, both feet down, at the asked " +
              fixedText(asked, 2) + " m/s";
    c.measured = "root at " + fixedText(w.meanSpeedMps, 2) + " m/s (fastest frame " +
                 fixedText(w.maxSpeedMps, 2) + " m/s)" +
                 (w.bothFeetDown ? ", both feet down" : ", not both feet down");
    if (still && !speed)
      c.measured += "; a rest is still, so " + fixedText(asked, 2) + " m/s cannot be met at rest";
    return c;
  }
  // A moving end: the first (last) intended step's achieved speed.
  if (q.steps.empty()) {
    c.met = false;
    c.measured = "no steps to measure";
    c.limit = movingEndLimit(t, asked);
    return c;
  }
  const StepSpeedQuality& s = atStart ? q.steps.front() : q.steps.back();
  c.met = std::abs(s.achievedMps - asked) <= t.movingEndToleranceMps;
  c.limit = movingEndLimit(t, asked);
  c.measured = "step " + std::to_string(s.index) + " reaches " + fixedText(s.achievedMps, 2) +
               " m/s" + (s.redetected ? "" : " (over its frames: no re-detected step matches it)");
  return c;
}

}  // namespace

std::vector<AcceptanceCheck> checkAcceptance(const MotionQuality& q, const QualityExpectations& e,
                                             const AcceptanceThresholds& t) {
  std::vector<AcceptanceCheck> out;
  out.push_back(flights(q, t));
  out.push_back({"heading_drift", q.headingDriftDeg <= t.maxHeadingDriftDeg,
                 "the pelvis heading drifts " + fixedText(q.headingDriftDeg, 1) +
                     " deg (the path turns " + fixedText(q.pathTurnDeg, 1) + " deg)",
                 "at most " + fixedText(t.maxHeadingDriftDeg, 0) + " deg"});
  out.push_back({"facing_vs_travel", q.maxFacingVsTravelDeg <= t.maxFacingVsTravelDeg,
                 "the pelvis faces up to " + fixedText(q.maxFacingVsTravelDeg, 1) +
                     " deg away from its travel",
                 "at most " + fixedText(t.maxFacingVsTravelDeg, 0) + " deg"});
  AcceptanceCheck seams{"seams", q.maxSeamAccelerationRatio <= t.maxSeamAccelerationRatio, "",
                        "every seam at most " + fixedText(t.maxSeamAccelerationRatio, 2) +
                            " x the interior's 99th percentile"};
  seams.measured = q.seams.empty() ? std::string("no seam")
                                   : "roughest seam " + fixedText(q.maxSeamAccelerationRatio, 2) +
                                         " x the interior's 99th percentile (" +
                                         fixedText(q.interiorAccelerationP99Mps2, 0) + " m/s^2)";
  out.push_back(seams);
  if (e.vFromMps) out.push_back(end(q, e, t, true));
  if (e.vToMps) out.push_back(end(q, e, t, false));
  const double share = q.lock.plantedFrames > 0
                           ? static_cast<double>(q.lock.missedFrames) / q.lock.plantedFrames
                           : 0.0;
  out.push_back(
      {"foot_lock", share <= t.maxLockMissShare,
       fixedText(q.lock.missedFrames, 0) + " of " + fixedText(q.lock.plantedFrames, 0) +
           " planted frames missed (" + fixedText(100.0 * share, 1) + " %)",
       "at most " + fixedText(100.0 * t.maxLockMissShare, 0) + " % of the planted frames"});
  return out;
}

bool accepted(const std::vector<AcceptanceCheck>& checks) {
  for (const AcceptanceCheck& c : checks)
    if (!c.met) return false;
  return true;
}

}  // namespace stepgraph
