#include "stepgraph/analytics/SynthesisAcceptance.h"

#include <cmath>
#include <cstdio>

namespace stepgraph {

namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

AcceptanceCheck flights(const MotionQuality& q, const AcceptanceThresholds& t) {
  AcceptanceCheck c{"flights", true, "", ""};
  c.limit = format("every fitted flight falls at %.1f-%.1f m/s^2", t.flightGravityMinMps2,
                   t.flightGravityMaxMps2);
  int fitted = 0;
  for (const FlightQuality& f : q.flights) {
    if (!f.gravityMps2) continue;
    ++fitted;
    if (*f.gravityMps2 < t.flightGravityMinMps2 || *f.gravityMps2 > t.flightGravityMaxMps2)
      c.met = false;
  }
  if (fitted == 0) {
    c.measured = q.flights.empty() ? "no flight"
                                   : format("%.0f flight(s), none long enough to fit",
                                            static_cast<double>(q.flights.size()));
  } else {
    c.measured = format("%.0f fitted flight(s) fall at %.1f-%.1f m/s^2", fitted,
                        *q.minFlightGravityMps2(), *q.maxFlightGravityMps2());
  }
  return c;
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
    c.limit = format(
        "at rest: the root under %.2f m/s over the %.1f s at that end, both feet "
        "down, at the asked %.2f m/s",
        t.restEndMaxSpeedMps, w.windowS, asked);
    c.measured =
        format("root at %.2f m/s (fastest frame %.2f m/s)", w.meanSpeedMps, w.maxSpeedMps) +
        (w.bothFeetDown ? ", both feet down" : ", not both feet down");
    if (still && !speed)
      c.measured += format("; a rest is still, so %.2f m/s cannot be met at rest", asked);
    return c;
  }
  // A moving end: the first (last) intended step's achieved speed.
  if (q.steps.empty()) {
    c.met = false;
    c.measured = "no steps to measure";
    c.limit =
        format("the step at that end within %.2f m/s of %.2f m/s", t.movingEndToleranceMps, asked);
    return c;
  }
  const StepSpeedQuality& s = atStart ? q.steps.front() : q.steps.back();
  c.met = std::abs(s.achievedMps - asked) <= t.movingEndToleranceMps;
  c.limit =
      format("the step at that end within %.2f m/s of %.2f m/s", t.movingEndToleranceMps, asked);
  c.measured = format("step %.0f reaches %.2f m/s", static_cast<double>(s.index), s.achievedMps) +
               (s.redetected ? "" : " (over its frames: no re-detected step matches it)");
  return c;
}

}  // namespace

std::vector<AcceptanceCheck> checkAcceptance(const MotionQuality& q, const QualityExpectations& e,
                                             const AcceptanceThresholds& t) {
  std::vector<AcceptanceCheck> out;
  out.push_back(flights(q, t));
  out.push_back({"heading_drift", q.headingDriftDeg <= t.maxHeadingDriftDeg,
                 format("the pelvis heading drifts %.1f deg (the path turns %.1f deg)",
                        q.headingDriftDeg, q.pathTurnDeg),
                 format("at most %.0f deg", t.maxHeadingDriftDeg)});
  out.push_back(
      {"facing_vs_travel", q.maxFacingVsTravelDeg <= t.maxFacingVsTravelDeg,
       format("the pelvis faces up to %.1f deg away from its travel", q.maxFacingVsTravelDeg),
       format("at most %.0f deg", t.maxFacingVsTravelDeg)});
  AcceptanceCheck seams{"seams", q.maxSeamAccelerationRatio <= t.maxSeamAccelerationRatio, "",
                        format("every seam at most %.2f x the interior's 99th percentile",
                               t.maxSeamAccelerationRatio)};
  seams.measured = q.seams.empty()
                       ? std::string("no seam")
                       : format("roughest seam %.2f x the interior's 99th percentile (%.0f m/s^2)",
                                q.maxSeamAccelerationRatio, q.interiorAccelerationP99Mps2);
  out.push_back(seams);
  if (e.vFromMps) out.push_back(end(q, e, t, true));
  if (e.vToMps) out.push_back(end(q, e, t, false));
  const double share = q.lock.plantedFrames > 0
                           ? static_cast<double>(q.lock.missedFrames) / q.lock.plantedFrames
                           : 0.0;
  out.push_back({"foot_lock", share <= t.maxLockMissShare,
                 format("%.0f of %.0f planted frames missed (%.1f %%)",
                        static_cast<double>(q.lock.missedFrames),
                        static_cast<double>(q.lock.plantedFrames), 100.0 * share),
                 format("at most %.0f %% of the planted frames", 100.0 * t.maxLockMissShare)});
  return out;
}

bool accepted(const std::vector<AcceptanceCheck>& checks) {
  for (const AcceptanceCheck& c : checks)
    if (!c.met) return false;
  return true;
}

}  // namespace stepgraph
