#pragma once
// Gait statistics over a take or a group of takes (a participant's takes of one action): per
// measure the mean, standard deviation, count and coefficient of variation over the complete
// steps, the left/right symmetry index of step length, step time and stance, and the speed
// normalised by leg length (docs/gait.md gives the formulas and their sources).

#include <array>
#include <string>
#include <vector>

#include "stepgraph/analytics/Gait.h"

namespace stepgraph {

/// The per-step measures, in the order gait.csv lists them.
enum class GaitMeasure : unsigned char {
  StepLength,
  StepWidth,
  StepTime,
  Cadence,
  StrideLength,
  StrideTime,
  Stance,
  Swing,
  DoubleSupport,
  StancePct,
  SwingPct,
  DoubleSupportPct,
  Flight,
  Speed,
  PelvisSpeed,
};
inline constexpr size_t kGaitMeasureCount = 15;

struct GaitMeasureInfo {
  GaitMeasure measure;
  const char* key;    ///< the column of gait.csv, unit included: "step_length_m"
  const char* label;  ///< for people: "step length"
  const char* unit;   ///< "m", "s", "steps/min", "%", "m/s"
};
/// Every measure, in enum order.
const std::array<GaitMeasureInfo, kGaitMeasureCount>& gaitMeasures();
const GaitMeasureInfo& gaitMeasureInfo(GaitMeasure measure);
/// One step's value of a measure (NaN when it was not computed).
double gaitValue(const GaitStep& step, GaitMeasure measure);

/// Statistics of the finite values of a measure. The standard deviation is the sample one
/// (n - 1); the coefficient of variation is 100 sd / |mean|. NaN where undefined (no values;
/// one value for sd and cv; a mean of 0 for cv).
struct GaitStat {
  int count = 0;
  double mean = kGaitNaN;
  double sd = kGaitNaN;
  double cvPct = kGaitNaN;
};
GaitStat gaitStat(const std::vector<double>& values);

/// The symmetry index of Herzog et al. (1989): SI = 100 (X_R - X_L) / (0.5 (X_R + X_L)), in %,
/// from the means over the complete steps whose leading foot is right (X_R) and left (X_L).
/// 0 is symmetric; positive means the right side's value is larger. NaN without a step of
/// each side.
struct GaitSymmetry {
  double leftMean = kGaitNaN;
  double rightMean = kGaitNaN;
  int leftCount = 0;
  int rightCount = 0;
  double indexPct = kGaitNaN;
};
GaitSymmetry gaitSymmetry(const std::vector<const GaitStep*>& steps, GaitMeasure measure);

/// Standard gravity, m/s^2, for the Froude number.
inline constexpr double kStandardGravityMps2 = 9.80665;

struct GaitSummary {
  int takes = 0;
  int steps = 0;            ///< every step of the takes
  int completeSteps = 0;    ///< the steps the statistics are over
  int stepsWithFlight = 0;  ///< complete steps with a flight phase (flightS > 0)
  std::array<GaitStat, kGaitMeasureCount> stats;
  GaitSymmetry stepLength, stepTime, stance;
  /// Mean leg length of the takes that know it, metres; 0 when none does.
  double legLengthM = 0.0;
  /// Froude number v^2 / (g L) and dimensionless speed v / sqrt(g L) (Alexander 1984; Hof
  /// 1996) from the mean step speed v and the leg length L; NaN without a leg length.
  double froude = kGaitNaN;
  double dimensionlessSpeed = kGaitNaN;
  /// Mean step length / leg length (Hof 1996); NaN without a leg length.
  double stepLengthPerLegLength = kGaitNaN;
  /// The coarsest frame time of the takes: times are quantised to it.
  double frameTimeS = 0.0;

  const GaitStat& stat(GaitMeasure measure) const { return stats[static_cast<size_t>(measure)]; }
};

/// Statistics over the complete steps of the takes (pooled: every step counts once, so a
/// participant's summary includes the variation between their takes).
GaitSummary summarizeGait(const std::vector<const TakeGait*>& takes);
GaitSummary summarizeGait(const TakeGait& take);

}  // namespace stepgraph
