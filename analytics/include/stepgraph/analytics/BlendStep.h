#pragma once
// One synthesised step from one or two real step clips. Both clips are time-warped to a common
// duration contact to contact (normalised time u in [0, 1] from one strike to the next), each is
// moved into the step's own ground frame (pelvis at the horizontal origin, heading 0, heights
// over the support under the striking foot), joint rotations are slerped with the weights, and
// finally the horizontal root motion is scaled so the step's mean horizontal root speed is
// exactly the wanted velocity. Frames before u = 0 and after u = 1 come from the clips' own
// takes, so stitching can blend across a seam with real motion on both sides (Kovar 2002).

#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

struct BlendInput {
  const ClipSource* source = nullptr;
  const StepClip* clip = nullptr;
  double weight = 1.0;  ///< weights of all inputs sum to 1
  /// Retargeting to the output skeleton: root displacement and height are multiplied by this
  /// (output leg length / source leg length). 1 for the output skeleton's own takes.
  double retargetScale = 1.0;
};

struct StepSegment {
  Motion motion;   ///< frames [0, pre + frames + post]: local ground frame of the step
  int pre = 0;     ///< frames before the strike (u < 0)
  int frames = 0;  ///< strike to next strike: segment frames pre .. pre + frames
  int post = 0;    ///< frames after the next strike (u > 1)
  std::vector<unsigned char> leftContact, rightContact;  ///< per segment frame
  double riseM = 0.0;        ///< support level change over the step (stairs)
  double sourceMps = 0.0;    ///< horizontal root speed after blending, before speed scaling
  double speedScale = 1.0;   ///< factor applied to the horizontal root motion
  double achievedMps = 0.0;  ///< after scaling (== wanted up to rounding)
  int frame(int local) const { return pre + local; }
};

struct BlendOptions {
  double frameTimeS = 1.0 / 60.0;  ///< output frame time
  double timeScale = 1.0;          ///< playback rate (> 1: shorter step)
  double wantedMps = 0.0;          ///< < 0: no speed scaling
  int pre = 0, post = 0;           ///< extension frames for seam blending
};

/// `skeleton`: the output skeleton; every input motion must have the same joint layout
/// (skeletonSignature). `pelvis`: the chain to the trajectory joint (pelvisChain).
/// Throws std::invalid_argument on inconsistent input (no inputs, joint-count mismatch).
StepSegment blendStep(const std::vector<BlendInput>& inputs, const Skeleton& skeleton,
                      const std::vector<int>& pelvis, Axis upAxis, const BlendOptions& options);

/// Mean horizontal speed of the pelvis over segment frames [first, last] (path length / time).
double horizontalSpeedMps(const Motion& motion, const std::vector<int>& pelvis, int first, int last,
                          const GroundAxes& axes);

}  // namespace stepgraph
