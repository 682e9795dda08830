// Gait plausibility against published norms (GaitNorms.h; sources in docs/gait.md).
#include "stepgraph/analytics/GaitNorms.h"

#include <cmath>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

// Digits a measure is printed with in a flag.
int digitsOf(GaitMeasure measure) {
  switch (measure) {
    case GaitMeasure::StepLength:
    case GaitMeasure::StepWidth:
    case GaitMeasure::StrideLength:
    case GaitMeasure::Speed:
    case GaitMeasure::PelvisSpeed:
      return 2;
    case GaitMeasure::StepTime:
    case GaitMeasure::StrideTime:
    case GaitMeasure::Stance:
    case GaitMeasure::Swing:
    case GaitMeasure::DoubleSupport:
    case GaitMeasure::Flight:
      return 3;
    default:
      return 1;  // cadence, shares of the cycle
  }
}

std::string unitText(GaitMeasure measure) {
  const std::string unit = gaitMeasureInfo(measure).unit;
  return unit.rfind('%', 0) == 0 ? "%" : " " + unit;
}

// Walking slower than self-selected speed moves cadence and step length down (both fall with
// speed) and the stance and double-support shares up (they rise as speed falls).
bool fallsWithSpeed(GaitMeasure measure) {
  return measure == GaitMeasure::Cadence || measure == GaitMeasure::StepLength;
}

}  // namespace

std::optional<GaitRegime> gaitRegimeOf(const std::string& action) {
  if (action == "walk") return GaitRegime::Walk;
  if (action == "run" || action == "jog") return GaitRegime::Run;
  return std::nullopt;
}

const char* gaitRegimeName(GaitRegime regime) {
  return regime == GaitRegime::Walk ? "walk" : "run";
}

const std::vector<GaitNorm>& walkingNorms() {
  // docs/gait.md, "Norms": each range with the values its sources report.
  static const std::vector<GaitNorm> kNorms = {
      {GaitMeasure::Cadence, 100.0, 130.0, "Murray et al. 1964, 1970; Oberg et al. 1993"},
      {GaitMeasure::StepLength, 0.60, 0.80, "Murray et al. 1964, 1970"},
      {GaitMeasure::StancePct, 55.0, 65.0, "Perry 1992; Kirtley 2006"},
      {GaitMeasure::DoubleSupportPct, 10.0, 30.0, "Perry 1992; Kirtley 2006"},
  };
  return kNorms;
}

double runningDoubleSupportAllowancePct(double strideTimeS, double frameTimeS) {
  if (!(strideTimeS > 0.0) || !(frameTimeS > 0.0)) return 0.0;
  return 100.0 * 2.0 * frameTimeS / strideTimeS;
}

std::string gaitFlagText(const GaitFlag& flag) {
  return flag.message + (flag.explainedBySpeed ? " (as expected at this speed)" : "");
}

std::string gaitContextText(const GaitSummary& s, GaitRegime regime) {
  const double v = s.stat(GaitMeasure::Speed).mean;
  std::string out;
  if (std::isfinite(v)) out += "mean speed " + fixedText(v, 2) + " m/s, ";
  if (std::isfinite(s.froude)) out += "Froude " + fixedText(s.froude, 2) + ", ";
  out += std::to_string(s.completeSteps) + " complete step" + (s.completeSteps == 1 ? "" : "s");
  if (regime == GaitRegime::Walk && std::isfinite(v)) {
    if (v < kSelfSelectedWalkMinMps) out += "; slower than self-selected walking";
    if (v > kSelfSelectedWalkMaxMps) out += "; faster than self-selected walking";
  }
  return out;
}

std::vector<GaitFlag> checkGaitNorms(const GaitSummary& s, GaitRegime regime) {
  std::vector<GaitFlag> flags;
  if (s.completeSteps == 0) {
    GaitFlag f;
    f.measure = "complete_steps";
    f.message = "no complete step to measure (" + std::to_string(s.steps) +
                " steps, all partial: cut by the take's ends, from or to rest, or not "
                "alternating)";
    flags.push_back(f);
    return flags;
  }
  if (regime == GaitRegime::Walk) {
    const double speed = s.stat(GaitMeasure::Speed).mean;
    const bool slow = speed < kSelfSelectedWalkMinMps;
    // Faster, but still walking: below the transition, both feet down at some point.
    const bool fast = speed > kSelfSelectedWalkMaxMps && speed < kWalkRunTransitionMps &&
                      s.stat(GaitMeasure::DoubleSupportPct).mean > 0.0;
    for (const GaitNorm& n : walkingNorms()) {
      const double v = s.stat(n.measure).mean;
      if (!std::isfinite(v) || (v >= n.low && v <= n.high)) continue;
      const int digits = digitsOf(n.measure);
      const int rangeDigits = n.measure == GaitMeasure::StepLength ? 2 : 0;
      const std::string unit = unitText(n.measure);
      GaitFlag f;
      f.measure = gaitMeasureInfo(n.measure).key;
      f.value = v;
      f.low = n.low;
      f.high = n.high;
      const bool below = v < n.low;
      f.message = std::string(gaitMeasureInfo(n.measure).label) + " " + fixedText(v, digits) +
                  unit + ", " + fixedText(below ? n.low - v : v - n.high, digits) +
                  (below ? " below" : " above") + " the normal " + fixedText(n.low, rangeDigits) +
                  "-" + fixedText(n.high, rangeDigits) + unit;
      f.explainedBySpeed = (slow && below == fallsWithSpeed(n.measure)) ||
                           (fast && below != fallsWithSpeed(n.measure));
      flags.push_back(f);
    }
    return flags;
  }
  // Running: no double support, and flight.
  const double ds = s.stat(GaitMeasure::DoubleSupportPct).mean;
  const double allowance =
      runningDoubleSupportAllowancePct(s.stat(GaitMeasure::StrideTime).mean, s.frameTimeS);
  if (std::isfinite(ds) && ds > allowance + 1e-9) {
    GaitFlag f;
    f.measure = gaitMeasureInfo(GaitMeasure::DoubleSupportPct).key;
    f.value = ds;
    f.low = 0.0;
    f.high = allowance;
    f.message = "double support " + fixedText(ds, 1) + "% of the cycle in a run (none expected; " +
                fixedText(allowance, 1) + "% is one frame at each strike)";
    flags.push_back(f);
  }
  const double share = static_cast<double>(s.stepsWithFlight) / s.completeSteps;
  if (share < kRunningMinFlightStepShare) {
    GaitFlag f;
    f.measure = gaitMeasureInfo(GaitMeasure::Flight).key;
    f.value = share;
    f.low = kRunningMinFlightStepShare;
    f.high = 1.0;
    f.message = "flight phase in only " + std::to_string(s.stepsWithFlight) + " of " +
                std::to_string(s.completeSteps) + " steps of a run";
    flags.push_back(f);
  }
  return flags;
}

}  // namespace stepgraph
