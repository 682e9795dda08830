#pragma once
// What a synthesised transition must do to be accepted, in one place: the thresholds of issue 18
// ("flights that fall at gravity, stops that stop, straight paths, seams you cannot see, knees
// that bend"), checked against the quality measured on the motion as written (MotionQuality.h).
// The report, the studio and the real-data tests read these, so a threshold changes here only.
//
//   flights     every fitted flight falls at 7.5-12.5 m/s^2 (real CMU runs: 8.3-11.3 by the
//               same fit of the root height);
//   heading     the smoothed pelvis heading drifts under 20 degrees over the motion, and the
//               pelvis faces within 30 degrees of where it travels;
//   seams       no seam rougher than 1.3 x the interior's 99th percentile of joint acceleration
//               relative to the root;
//   ends        a moving end's step within 0.1 m/s of the request; a rest end still (the root
//               under 0.1 m/s over the last or first 0.3 s, both feet down);
//   foot lock   at most 2 % of the planted frames missed.

#include <string>
#include <vector>

#include "stepgraph/analytics/MotionQuality.h"

namespace stepgraph {

struct AcceptanceThresholds {
  double flightGravityMinMps2 = 7.5;
  double flightGravityMaxMps2 = 12.5;
  double maxHeadingDriftDeg = 20.0;
  double maxFacingVsTravelDeg = 30.0;
  double maxSeamAccelerationRatio = 1.3;
  double movingEndToleranceMps = 0.1;
  double restEndMaxSpeedMps = 0.1;  ///< over QualityOptions::endWindowS (0.3 s)
  double maxLockMissShare = 0.02;
};

struct AcceptanceCheck {
  std::string key;  ///< "flights", "heading_drift", "facing_vs_travel", "seams", "start", "end",
                    ///< "foot_lock"
  bool met = false;
  std::string measured;  ///< what the motion does, in words and numbers
  std::string limit;     ///< what it must do
};

/// One check per criterion (ends only where the expectations name a velocity). A criterion with
/// nothing to judge (no flight, no seam) is met and says so.
std::vector<AcceptanceCheck> checkAcceptance(const MotionQuality& quality,
                                             const QualityExpectations& expectations,
                                             const AcceptanceThresholds& thresholds = {});

/// Whether every check is met.
bool accepted(const std::vector<AcceptanceCheck>& checks);

}  // namespace stepgraph
