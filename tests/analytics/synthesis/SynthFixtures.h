#pragma once
// Constructed gaits for the synthesis tests: a small biped (CMU-BVH joint names) walking or
// running in a straight line at a known speed, with feet that are exactly planted during stance
// (the legs are solved analytically from the foot and hip positions), known contact frames and
// known step clips.

#include <string>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisRequest.h"

namespace stepgraph::test {

struct GaitSpec {
  double speedMps = 1.3;
  double stepS = 0.5;       ///< strike to strike
  double dutyFactor = 0.6;  ///< stance fraction of a gait cycle (walk > 0.5, run < 0.5)
  double pelvisHeightM = 0.86;
  int steps = 8;
  double frameTimeS = 1.0 / 60.0;
  double headingRad = 0.0;  ///< walking direction (0 = +Z)
};

GaitSpec walkSpec(double speedMps);
GaitSpec runSpec(double speedMps);

/// The biped's skeleton: Hips (6 channels) > LeftUpLeg > LeftLeg > LeftFoot > LeftToeBase >
/// end site, the right twin, and Spine > Head.
Skeleton bipedSkeleton();

struct ConstructedTake {
  ClipSource source;
  std::vector<int> strikeFrames;  ///< frame of each strike; left strikes first
};

ConstructedTake makeGait(const GaitSpec& spec);

/// Step clips of a constructed take: steps 1 .. steps-2 (so every clip has frames on both
/// sides), with the take's speed.
std::vector<StepClip> gaitClips(const ConstructedTake& take, const std::string& takeId,
                                const std::string& action, const GaitSpec& spec);

/// A walk>run table over constructed takes: walks at `walkSpeeds`, runs at `runSpeeds`, a graph
/// with means {1.3, 1.5, 2.6, 3.3, 3.5} on aligned steps -2..2, bounds walk [0.8, 2.0] and run
/// [2.2, 4.5], and two recorded takes in the graph (5 and 4 kept steps). The provider receives
/// the takes.
LookupTable constructedWalkRunTable(MemoryClipProvider& provider,
                                    const std::vector<double>& walkSpeeds = {1.0, 1.3, 1.6, 1.9},
                                    const std::vector<double>& runSpeeds = {2.4, 3.0, 3.6, 4.2});

/// A walk > run request from `fromMps` to `toMps` (the other fields at their defaults).
inline SynthesisRequest walkToRunRequest(double fromMps, double toMps) {
  SynthesisRequest r;
  r.origin = "walk";
  r.target = "run";
  r.vFromMps = fromMps;
  r.vToMps = toMps;
  return r;
}

}  // namespace stepgraph::test
