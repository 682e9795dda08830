#pragma once
// Plausibility of a take's gait against published norms (docs/gait.md lists every range with
// its source). A take outside them is not wrong by itself (a slow walk has a low cadence by
// design): the flag says which measure is out, by how much, and at what speed, so that an
// analyst validating captures knows where to look first.
//
// Walking (adults at self-selected speed): cadence, step length, stance and double support as a
// share of the gait cycle. Running: no double support (within the frame quantisation) and a
// flight phase in most steps.

#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/GaitSummary.h"

namespace stepgraph {

enum class GaitRegime : unsigned char { Walk, Run };
/// walk -> Walk; run, jog -> Run; anything else (stairs, jump, transitions) has no norms.
std::optional<GaitRegime> gaitRegimeOf(const std::string& action);
const char* gaitRegimeName(GaitRegime regime);

/// A normal range of one measure's take mean.
struct GaitNorm {
  GaitMeasure measure;
  double low = 0.0;
  double high = 0.0;
  const char* source;  ///< short citation, docs/gait.md has the full reference
};
/// Adult walking at self-selected speed.
const std::vector<GaitNorm>& walkingNorms();

/// Self-selected ("comfortable") walking speeds of healthy adults, m/s: the speeds the walking
/// norms hold at (Bohannon 1997: group means 1.27-1.46 m/s; Murray et al. 1964, 1970: 1.54 m/s
/// men, 1.31 m/s women).
inline constexpr double kSelfSelectedWalkMinMps = 1.2;
inline constexpr double kSelfSelectedWalkMaxMps = 1.5;
/// Adults change from walking to running at about 2 m/s (Froude about 0.5, Alexander 1989):
/// beyond it a "walk" is no walk, and no flag of it is explained by its speed.
inline constexpr double kWalkRunTransitionMps = 2.0;

/// Running: the most double support (% of the cycle) counted as none, for a stride of
/// `strideTimeS` sampled every `frameTimeS`: one frame at each of the cycle's two strikes,
/// where the frames of two contacts can touch without any true overlap.
double runningDoubleSupportAllowancePct(double strideTimeS, double frameTimeS);
/// Running: the share of the complete steps that must hold a flight phase.
inline constexpr double kRunningMinFlightStepShare = 0.5;

/// One measure out of its range.
struct GaitFlag {
  std::string measure;  ///< the gait.csv column ("cadence_steps_per_min"), or "complete_steps"
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
  /// What is out, by how much, against which norm: "cadence 81.2 steps/min, 18.8 below the
  /// 100-130 steps/min of adult walking at self-selected speed".
  std::string message;
  /// A walk slower than self-selected walking with a lower cadence or step length, or a
  /// higher stance or double support share (faster, up to the walk-run transition and with
  /// some double support left: the other way round): what its speed predicts, so the take is
  /// plausible as a slow (brisk) walk rather than one to check.
  bool explainedBySpeed = false;
};

/// The flag as a report shows it: its message, and "(as expected at this speed)" when its
/// speed explains it.
std::string gaitFlagText(const GaitFlag& flag);

/// The speed a summary's flags are read at: "mean speed 0.95 m/s, Froude 0.11, 6 complete
/// steps", and for a walk outside self-selected speeds "slower than self-selected walking".
std::string gaitContextText(const GaitSummary& summary, GaitRegime regime);

/// The flags of a take (or group) summary under the norms of `regime`. A summary without a
/// complete step gets one flag saying so.
std::vector<GaitFlag> checkGaitNorms(const GaitSummary& summary, GaitRegime regime);

}  // namespace stepgraph
