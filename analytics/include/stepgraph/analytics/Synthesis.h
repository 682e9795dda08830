#pragma once
// Transition synthesis, the paper's Section IV: from a lookup table, an origin and a target
// action and their velocities, a new motion whose per-step root velocity follows the measured
// transition graph. Plan (SynthesisPlan.h) -> per step blend of real clips (BlendStep.h) ->
// motion-graph stitching (StitchSteps.h) -> foot locking with two-bone IK (IkFootLock.h) ->
// quality metrics (MetricsSynthesis.h).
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

struct SynthesisOptions {
  StitchOptions stitch;
  FootLockOptions footLock;
  bool lockFeet = true;
  double maxTimeScale = 1.5;  ///< see ClipSelectionOptions
  std::optional<Foot> firstFoot;
  ClipFilter accept;  ///< extra clip filter (e.g. leave-one-out); empty = all clips
  /// The take whose skeleton the output uses; absent = the take that the largest share of the
  /// planned blend weight is compatible with.
  std::optional<TakeRef> referenceTake;
  /// A synthesis whose first step leaves rest stands still this long before it, one whose last
  /// step reaches rest after it (the first or last pose held, both feet planted).
  double restHoldS = 0.3;
};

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
  double sourceMps = 0.0;            ///< blended clips' speed before root speed scaling
  double speedScale = 1.0;           ///< root speed factor applied to hit the wanted velocity
  double timeScale = 1.0;            ///< playback rate of a single clip
  double achievedMps = 0.0;          ///< measured on the final motion
};

struct SynthesisResult {
  Motion motion;  ///< on the database skeleton (exportSkeleton channels), metres, +up as source
  SynthesisRequest requested;  ///< as asked
  SynthesisRequest request;    ///< as validated (velocities clamped under --clamp)
  std::string origin, target;
  StepWindow window;
  VelocityProfile profile;
  std::vector<SynthesizedStep> steps;
  std::vector<int> seamFrames, seamHalfWindows;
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

/// Throws SynthesisError (validation, clips, sources).
/// Whether synthesis prefers a clip for blending: a gait step (the other foot strikes at its
/// end, so the feet keep alternating across the seam), travelling forward (within 35 degrees of
/// where the pelvis faces) and, for a stair action, climbing (descending) a stair.
bool preferredBlendClip(const ClipSource& source, const StepClip& clip);

SynthesisResult synthesize(const LookupTable& table, const SynthesisRequest& request,
                           ClipProvider& clips, const SynthesisOptions& options = {});

/// The skeleton with every joint fully animatable, so a writer loses nothing: the root gets
/// three position channels, every joint (not end sites) three rotation channels; existing
/// channels keep their order, missing ones are appended.
Skeleton exportSkeleton(const Skeleton& skeleton);

}  // namespace stepgraph
