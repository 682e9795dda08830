#pragma once
// Per-step action classes (stand, walk, jog, run, jump, stairs_up, stairs_down) from the
// step's contact pattern (flight, double support, hops, two-footed landings), its speed and
// its vertical motion. The rules, first match wins:
//   1. stairs_up / stairs_down: the strike put the foot at least stairMinRiseM above (below)
//      the support the body stepped from (Step::supportRiseM), and the root moved at least
//      stairMinRootRiseM the same way between the previous strike and the step's end
//      (Step::stairRootRiseM). Stepping onto a stair is the only thing that raises the level
//      carrying a foot.
//   2. jump: a flight phase that is too long for running (flightS >= jumpMinFlightS), or one
//      that lifts the root well above its height at the strike (rootApexRiseM >=
//      jumpMinApexRiseM), or a flight ended by a hop (the same foot strikes again), or one
//      between two two-footed landings (bunny hops).
//   3. stand: no flight and a mean root speed under standMaxSpeedMps (weight shifts, the last
//      shuffles of a stop).
//   4. jog / run: a flight phase, or no double support at a speed of at least
//      jogMinSpeedMps, or any speed of at least walkMaxSpeedMps; run from runMinSpeedMps on.
//   5. walk otherwise.

#include <vector>

#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

struct ClassificationConfig {
  /// Standing weight shifts move the pelvis a few cm/s to 0.2 m/s; the slowest walks in the
  /// corpus (CMU "slow walk") stay above 0.5 m/s.
  double standMaxSpeedMps = 0.4;
  /// Walking faster than about 2.5 m/s is rare outside race walking: the walk-to-run
  /// transition speed of adults is near 2.0-2.2 m/s. A step this fast without detected flight
  /// is a run whose flight was too short for the frame rate.
  double walkMaxSpeedMps = 2.5;
  /// A step with no double support is a run or jog only when it is not slow: very slow,
  /// shuffling steps can miss double support by a frame.
  double jogMinSpeedMps = 1.6;
  /// Jog/run boundary. Jogging is usually quoted at 2-3 m/s; CMU's "run/jog" takes (subject
  /// 16) move at 2.3-3 m/s while the "run" takes of subjects 09 and 127 exceed 3.3 m/s.
  double runMinSpeedMps = 3.0;
  /// A running step's flight lasts 0.05-0.15 s (up to 0.2 s in a sprint); the longest in the
  /// corpus are 0.20-0.25 s (CMU 09 runs, a Bandai run at 30 fps), while jumps and leaps fly
  /// for 0.43-0.62 s.
  double jumpMinFlightS = 0.3;
  /// In running the root bobs 5-10 cm; a jump lifts it by 15 cm or more.
  double jumpMinApexRiseM = 0.15;
  /// Stair risers are 15-20 cm (building codes cap them near 0.18-0.2 m); half a riser keeps
  /// floor noise and kerbs of a few cm out.
  double stairMinRiseM = 0.08;
  /// The body follows the foot onto the stair (by a riser over the two steps around the
  /// strike); a couple of centimetres the right way rule out a foot set on a box alone.
  double stairMinRootRiseM = 0.02;
};

/// Throws std::invalid_argument: a field outside its range or out of order (stand, jog, walk).
void validateClassificationConfig(const ClassificationConfig& config);

/// The class of one step (rules above). The step's measures must be filled in.
ActionClass classifyStep(const Step& step, const ClassificationConfig& config = {});

/// Sets actionClass on every step.
void classifySteps(std::vector<Step>& steps, const ClassificationConfig& config = {});

}  // namespace stepgraph
