#pragma once
// Procedural gaits with known foot strikes, for testing the contact and step detectors.
//
// A gait is a list of plants per foot (frame ranges where the foot is planted at a known
// position) and a root trajectory. Between plants a foot swings: its ankle moves on a smooth
// path to the next plant and lifts above the straight line. At the end of a plant the heel
// rises about the planted toe (heel-off) for heelOffS, so the toe alone carries the last part
// of the stance: the detector's ankle-OR-toe rule is exercised. Skeleton: Hips (root) with two
// feet (ankle + toe joint each) as its children; local translations carry the motion.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"

namespace stepgraph::test {

struct Plant {
  int first = 0;  ///< first planted frame (the strike); may be negative (before the take)
  int last = 0;   ///< last planted frame, inclusive; may lie beyond the take
  Eigen::Vector3d ankleM = Eigen::Vector3d::Zero();  ///< world ankle position while flat
};

struct GaitSpec {
  double frameTimeS = 1.0 / 60.0;
  int frames = 0;
  std::vector<Plant> left, right;  ///< in time order
  std::function<Eigen::Vector3d(double timeS)> rootM;
  double swingLiftM = 0.12;
  double heelOffS = 0.1;
  double heelOffRad = 0.6;
  Eigen::Vector3d toeOffsetM{0.0, -0.06, 0.14};  ///< toe from ankle, flat foot, facing +Z
  /// Joint names: root, left ankle, left toe, right ankle, right toe.
  std::array<std::string, 5> names = {"Hips", "LeftFoot", "LeftToeBase", "RightFoot",
                                      "RightToeBase"};
};

Motion buildGait(const GaitSpec& spec);

struct KnownStrike {
  int frame = 0;
  Foot foot = Foot::Left;
};

/// A gait and what a correct detector must find in it.
struct Gait {
  GaitSpec spec;
  Motion motion;
  std::vector<KnownStrike> strikes;  ///< strikes inside the take, in order (both feet merged)
};

/// Alternating gait (walk when stanceS > stepS, run with flight when stanceS < stepS) at a
/// constant root speed along +Z: `steps` complete steps, the first strike (left) at leadInS.
struct LocomotionParams {
  double fps = 60.0;
  double speedMps = 1.4;
  double stepS = 0.55;
  double stanceS = 0.68;
  int steps = 8;
  double leadInS = 0.3;
  double reachM = 0.3;      ///< how far ahead of the root the foot lands
  double halfWidthM = 0.1;  ///< lateral offset of each foot
  double bobM = 0.02;       ///< vertical root oscillation amplitude
  double swingLiftM = 0.12;
};
Gait makeLocomotion(const LocomotionParams& params);

/// Two-footed jumps in place (or forward by forwardM per jump), starting from standing.
struct JumpParams {
  double fps = 60.0;
  int jumps = 4;
  double groundS = 0.5;  ///< both feet planted between jumps
  double flightS = 0.45;
  double heightM = 0.3;  ///< root rise at the apex
  double forwardM = 0.0;
};
Gait makeJumps(const JumpParams& params);

/// Hops on the left foot; the right foot is held up (it moves with the body).
struct HopParams {
  double fps = 60.0;
  int hops = 5;
  double groundS = 0.25;
  double flightS = 0.3;
  double heightM = 0.12;
  double forwardM = 0.5;
};
Gait makeHops(const HopParams& params);

/// Step-over-step stair climbing: standS standing, `stairs` strikes on successive stairs
/// (first foot right), one joining strike on the top stair, standS standing. Descends when
/// `down` (starting on the top stair).
struct StairParams {
  double fps = 60.0;
  int stairs = 5;
  double riseM = 0.18;
  double treadM = 0.28;
  double stepS = 0.8;
  double stanceS = 1.0;
  double standS = 1.0;
  bool down = false;
};
Gait makeStairs(const StairParams& params);

}  // namespace stepgraph::test
