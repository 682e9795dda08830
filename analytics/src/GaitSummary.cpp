// Gait statistics over takes (GaitSummary.h).
#include "stepgraph/analytics/GaitSummary.h"

#include <algorithm>
#include <cmath>

namespace stepgraph {

namespace {

constexpr std::array<GaitMeasureInfo, kGaitMeasureCount> kMeasures = {{
    {GaitMeasure::StepLength, "step_length_m", "step length", "m"},
    {GaitMeasure::StepWidth, "step_width_m", "step width", "m"},
    {GaitMeasure::StepTime, "step_time_s", "step time", "s"},
    {GaitMeasure::Cadence, "cadence_steps_per_min", "cadence", "steps/min"},
    {GaitMeasure::StrideLength, "stride_length_m", "stride length", "m"},
    {GaitMeasure::StrideTime, "stride_time_s", "stride time", "s"},
    {GaitMeasure::Stance, "stance_s", "stance", "s"},
    {GaitMeasure::Swing, "swing_s", "swing", "s"},
    {GaitMeasure::DoubleSupport, "double_support_s", "double support", "s"},
    {GaitMeasure::StancePct, "stance_pct", "stance", "% of the cycle"},
    {GaitMeasure::SwingPct, "swing_pct", "swing", "% of the cycle"},
    {GaitMeasure::DoubleSupportPct, "double_support_pct", "double support", "% of the cycle"},
    {GaitMeasure::Flight, "flight_s", "flight", "s"},
    {GaitMeasure::Speed, "speed_mps", "speed", "m/s"},
    {GaitMeasure::PelvisSpeed, "pelvis_speed_mps", "pelvis speed", "m/s"},
}};

}  // namespace

const std::array<GaitMeasureInfo, kGaitMeasureCount>& gaitMeasures() {
  return kMeasures;
}

const GaitMeasureInfo& gaitMeasureInfo(GaitMeasure measure) {
  return kMeasures[static_cast<size_t>(measure)];
}

double gaitValue(const GaitStep& s, GaitMeasure measure) {
  switch (measure) {
    case GaitMeasure::StepLength:
      return s.stepLengthM;
    case GaitMeasure::StepWidth:
      return s.stepWidthM;
    case GaitMeasure::StepTime:
      return s.stepTimeS;
    case GaitMeasure::Cadence:
      return s.cadenceStepsPerMin;
    case GaitMeasure::StrideLength:
      return s.strideLengthM;
    case GaitMeasure::StrideTime:
      return s.strideTimeS;
    case GaitMeasure::Stance:
      return s.stanceS;
    case GaitMeasure::Swing:
      return s.swingS;
    case GaitMeasure::DoubleSupport:
      return s.doubleSupportS;
    case GaitMeasure::StancePct:
      return s.stancePct;
    case GaitMeasure::SwingPct:
      return s.swingPct;
    case GaitMeasure::DoubleSupportPct:
      return s.doubleSupportPct;
    case GaitMeasure::Flight:
      return s.flightS;
    case GaitMeasure::Speed:
      return s.speedMps;
    case GaitMeasure::PelvisSpeed:
      return s.pelvisSpeedMps;
  }
  return kGaitNaN;
}

GaitStat gaitStat(const std::vector<double>& values) {
  GaitStat st;
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++st.count;
  }
  if (st.count == 0) return st;
  st.mean = sum / st.count;
  if (st.count < 2) return st;
  double squares = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) squares += (v - st.mean) * (v - st.mean);
  }
  st.sd = std::sqrt(squares / (st.count - 1));
  if (std::abs(st.mean) > 1e-12) st.cvPct = 100.0 * st.sd / std::abs(st.mean);
  return st;
}

GaitSymmetry gaitSymmetry(const std::vector<const GaitStep*>& steps, GaitMeasure measure) {
  std::vector<double> left, right;
  for (const GaitStep* s : steps) {
    (s->leadingFoot == Foot::Left ? left : right).push_back(gaitValue(*s, measure));
  }
  const GaitStat l = gaitStat(left);
  const GaitStat r = gaitStat(right);
  GaitSymmetry out;
  out.leftMean = l.mean;
  out.rightMean = r.mean;
  out.leftCount = l.count;
  out.rightCount = r.count;
  const double half = 0.5 * (r.mean + l.mean);
  if (l.count > 0 && r.count > 0 && std::abs(half) > 1e-12) {
    out.indexPct = 100.0 * (r.mean - l.mean) / half;
  }
  return out;
}

GaitSummary summarizeGait(const std::vector<const TakeGait*>& takes) {
  GaitSummary out;
  std::vector<const GaitStep*> complete;
  double legSum = 0.0;
  int legs = 0;
  for (const TakeGait* take : takes) {
    ++out.takes;
    out.frameTimeS = std::max(out.frameTimeS, take->frameTimeS);
    if (take->legLengthM > 0.0) {
      legSum += take->legLengthM;
      ++legs;
    }
    for (const GaitStep& s : take->steps) {
      ++out.steps;
      if (!s.complete()) continue;
      complete.push_back(&s);
      out.stepsWithFlight += s.flightS > 0.0;
    }
  }
  out.completeSteps = static_cast<int>(complete.size());
  for (const GaitMeasureInfo& m : gaitMeasures()) {
    std::vector<double> values;
    values.reserve(complete.size());
    for (const GaitStep* s : complete) values.push_back(gaitValue(*s, m.measure));
    out.stats[static_cast<size_t>(m.measure)] = gaitStat(values);
  }
  out.stepLength = gaitSymmetry(complete, GaitMeasure::StepLength);
  out.stepTime = gaitSymmetry(complete, GaitMeasure::StepTime);
  out.stance = gaitSymmetry(complete, GaitMeasure::Stance);
  if (legs > 0) {
    out.legLengthM = legSum / legs;
    const double v = out.stat(GaitMeasure::Speed).mean;
    const double gl = kStandardGravityMps2 * out.legLengthM;
    if (std::isfinite(v)) {
      out.froude = v * v / gl;
      out.dimensionlessSpeed = v / std::sqrt(gl);
    }
    const double step = out.stat(GaitMeasure::StepLength).mean;
    if (std::isfinite(step)) out.stepLengthPerLegLength = step / out.legLengthM;
  }
  return out;
}

GaitSummary summarizeGait(const TakeGait& take) {
  return summarizeGait(std::vector<const TakeGait*>{&take});
}

}  // namespace stepgraph
