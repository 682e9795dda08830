#pragma once
// Transition synthesis, the paper's Section IV: from a lookup table, an origin and a target
// action and their velocities, a new motion whose per-step root velocity follows the measured
// transition graph. Plan, with every step's clips ranked (SynthesisPlan.h,
// SynthesisClipRanking.h) -> per step a blend of real clips, flights aligned and kept, contact
// time and stride bounded (BlendStep.h) -> stitching with inertialized seams (StitchSteps.h) ->
// foot locking with a two-bone IK that keeps the knee's plane and flexion (IkFootLock.h) ->
// in-memory metrics (MetricsSynthesis.h). The quality users judge is measured on the motion as
// written (MotionQuality.h, pipeline/WrittenQuality.h).
//
// Skeletons: clips can only be blended with clips of the same joint layout. The output is on
// the "database skeleton" of the layout that carries most of the blend weight; clips of other
// layouts are not used (a warning says so) and the plan is redone without them. Clips of other
// takes of the same layout (other CMU subjects) are retargeted by scaling root motion with the
// leg-length ratio.

#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/IkFootLock.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/MetricsSynthesis.h"
#include "stepgraph/analytics/StitchSteps.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisPlan.h"

namespace stepgraph {

/// How a clip becomes the step that is asked for. One struct, one validation
/// (validateSynthesisOptions); `stepgraph synth` and the studio fill it.
struct SynthesisOptions {
  StitchOptions stitch;
  FootLockOptions footLock;
  bool lockFeet = true;
  /// Playback rate of the contact phases, bounded: a flight keeps its real duration (and so
  /// falls at the gravity it fell at), and the rest of a speed change comes from choosing and
  /// blending clips near the wanted speed and from stride length.
  double timeScaleMin = 0.9, timeScaleMax = 1.1;
  /// Stride length (the horizontal root travel of a step), bounded. What clips, time and stride
  /// cannot reach is reported, not stretched.
  double strideScaleMin = 0.85, strideScaleMax = 1.15;
  RankingOptions ranking;  ///< clip ranking (SynthesisClipRanking.h); its speed factors follow
                           ///< the two bounds above
  std::optional<Foot> firstFoot;
  ClipFilter accept;  ///< extra clip filter (e.g. leave-one-out); empty = all clips
  /// The take whose skeleton the output uses; absent = the take that the largest share of the
  /// planned blend weight is compatible with.
  std::optional<TakeRef> referenceTake;
  /// A synthesis whose first step leaves rest stands still this long before it, one whose last
  /// step reaches rest after it (the first or last pose held, both feet planted; the seam into
  /// and out of the hold is inertialized like any other, so the still pose is reached within
  /// the hold's first 0.1 s and the last 0.3 s stand still).
  double restHoldS = 0.4;
};

/// Throws std::invalid_argument naming the first option out of the range the option table gives
/// it (SynthesisOptionTable.h, resources/options/options.json: synthesis rows).
void validateSynthesisOptions(const SynthesisOptions& options);

struct SynthesizedClip {
  int clipIndex = -1;  ///< into LookupTable::clips
  TakeRef take;
  int startFrame = 0, endFrame = 0;  ///< prepared-take frames
  double speedMps = 0.0;
  double weight = 1.0;
};

struct SynthesizedStep {
  PlannedStep plan;
  std::vector<SynthesizedClip> clips;
  int startFrame = 0, endFrame = 0;  ///< output frames; endFrame = next step's start (a seam)
  double sourceMps = 0.0;            ///< blended clips' speed before stride scaling
  double speedScale = 1.0;           ///< stride scale applied towards the wanted velocity
  double timeScale = 1.0;            ///< playback rate of the contact phases
  double flightS = 0.0;              ///< the step's flight, as its clips flew it (0: none)
  double reachMps = 0.0;             ///< what blending and the bounded scales reach
  double achievedMps = 0.0;          ///< measured on the final motion (in memory)
  /// Why the wanted speed is not reached (no clip near enough); empty when it is.
  std::string note;
};

struct SynthesisResult {
  Motion motion;  ///< on the database skeleton (exportSkeleton channels), metres, +up as source
  SynthesisRequest requested;  ///< as asked
  SynthesisRequest request;    ///< as validated (velocities clamped under --clamp)
  std::string origin, target;
  StepWindow window;
  VelocityProfile profile;
  bool restAtStart = false, restAtEnd = false;  ///< the request starts (ends) at rest
  std::vector<SynthesizedStep> steps;
  std::vector<int> seamFrames;
  double seamHalflifeS = 0.0;  ///< the inertialization's half-life
  std::vector<unsigned char> leftContact, rightContact;
  std::vector<double> supportLevelM;
  QualityMetrics metrics;
  std::vector<ContactSlide> slidesBeforeIk;  ///< skating before foot locking, for comparison
  double meanSlideBeforeIkCm = 0.0, maxSlideBeforeIkCm = 0.0;
  bool footLocked = false;
  FootLockReport footLock;
  TakeRef referenceTake;   ///< the take whose skeleton the output uses
  int leadHoldFrames = 0;  ///< frames standing still before the first step (SynthesisOptions)
  int tailHoldFrames = 0;  ///< ... after the last step
  std::vector<std::string> excludedLayouts;  ///< takes skipped for an incompatible skeleton
  std::vector<std::string> warnings;
  double frameTimeS = 1.0 / 60.0;
};

/// Throws SynthesisError (validation, clips, sources), std::invalid_argument (options).
SynthesisResult synthesize(const LookupTable& table, const SynthesisRequest& request,
                           ClipProvider& clips, const SynthesisOptions& options = {});

/// The skeleton with every joint fully animatable, so a writer loses nothing: the root gets
/// three position channels, every joint (not end sites) three rotation channels; existing
/// channels keep their order, missing ones are appended.
Skeleton exportSkeleton(const Skeleton& skeleton);

}  // namespace stepgraph
