#pragma once
// Joining synthesised steps into one motion, motion-graph style (Kovar, Gleicher and Pighin
// 2002): every seam falls on a foot-contact frame (the strike that ends one step and starts the
// next); at each seam the next step's root position and heading on the ground plane are aligned
// with the end of the previous step (and its height with the support level reached, for
// stairs); over a short window centred on the seam both steps are played and blended with
// Kovar's smooth weight (positions linearly, rotations by slerp).

#include <vector>

#include "stepgraph/analytics/BlendStep.h"

namespace stepgraph {

struct StitchOptions {
  /// Seam blend window, seconds, centred on the contact frame. 0.1 s = 6 frames at 60 fps:
  /// long enough to hide the pose difference between two clips at a strike, short enough to
  /// stay inside the double support of a walk and well inside a 0.25-0.35 s running step.
  /// Clamped per seam to a third of the shorter neighbouring step.
  double blendWindowS = 0.1;
};

/// Half-window in frames for a given window length and frame time (the extension each segment
/// needs: BlendOptions::pre / post).
int seamHalfWindowFrames(double blendWindowS, double frameTimeS);

struct StitchedMotion {
  Motion motion;
  std::vector<int> stepStartFrames;  ///< per step, plus the final frame (size steps + 1)
  std::vector<int> seamFrames;       ///< contact frames where steps meet (size steps - 1)
  std::vector<unsigned char> leftContact, rightContact;
  std::vector<double> supportLevelM;  ///< per frame: the support level of the step's strike
  /// Per frame: the lowest ground a foot may stand on, the minimum of the support levels of the
  /// previous, this and the next step (on stairs the trailing foot is still on the tread
  /// below, and descending the swing foot reaches down to the next one).
  std::vector<double> groundLevelM;
  std::vector<int> seamHalfWindows;  ///< per seam, the half window actually used (frames)
};

/// `segments` must share the skeleton; each needs pre/post >= the half window (the window
/// shrinks to what they have). `pelvis`: pelvisChain of the output skeleton.
StitchedMotion stitchSteps(const std::vector<StepSegment>& segments, const std::vector<int>& pelvis,
                           const StitchOptions& options = {});

/// Standing still before the first frame and after the last: the first (last) pose held for
/// `leadFrames` (`tailFrames`) frames with both feet planted; every per-frame track and frame
/// index follows. A synthesis from or to rest starts or ends this way, because its first clip
/// leaves rest at its first frame and its last one reaches rest at its last.
void holdAtEnds(StitchedMotion& stitched, int leadFrames, int tailFrames);

}  // namespace stepgraph
