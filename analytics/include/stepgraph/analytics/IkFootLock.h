#pragma once
// Foot locking: during each contact the planted foot stays where it landed, so it does not
// slide across a seam or under a scaled root. Heel-to-toe roll is kept: the "pivot" of a
// planted foot is the ankle while the heel is down and the toe once the heel has lifted (the
// joint nearer its own lowest height in the contact), and the pivot's ground position is held.
// The ankle is moved with the two-bone IK (IkLeg.h); after a contact the correction fades out
// over a short release window so the swing starts without a pop.

#include <vector>

#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

struct PlantSpan {
  Foot foot = Foot::Left;
  int firstFrame = 0, lastFrame = 0;  ///< inclusive
};

/// Maximal runs of 1 in `contact`.
std::vector<PlantSpan> plantSpans(const std::vector<unsigned char>& contact, Foot foot);

/// Per frame of an interval: 0 = the ankle is the pivot, 1 = the toe (legs without a toe: 0).
/// `positions` are frame-major FK positions (computeAllPositions).
std::vector<int> contactPivots(const std::vector<Eigen::Vector3d>& positions, int jointCount,
                               const LegChain& leg, const PlantSpan& interval, int upAxis);

struct FootLockOptions {
  /// Correction fade-out after a contact ends. 0.1 s (6 frames at 60 fps) is short next to a
  /// swing (0.3-0.4 s) yet long enough that the foot leaves the ground without a visible jump.
  double releaseS = 0.1;
};

struct FootLockReport {
  int contacts = 0;
  int unreachedFrames = 0;     ///< frames where the target was beyond the leg's reach
  double maxResidualCm = 0.0;  ///< largest ankle-to-target miss after IK
};

/// Locks both feet in place over their contact intervals (per-frame flags, one per motion
/// frame). Modifies hip, knee and ankle rotations only; the pelvis is untouched.
FootLockReport lockFeet(Motion& motion, const LegChains& legs,
                        const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options = {});
/// Same, with the motion's FK positions before locking already computed.
FootLockReport lockFeet(Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                        const LegChains& legs, const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options = {});

}  // namespace stepgraph
