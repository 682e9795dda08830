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

/// Per frame of an interval, the joint the planted foot rolls over (its pivot): the ankle while
/// the heel is down, the toe joint (the ball) once the heel has lifted, the toe's tip once the
/// ball has lifted too (a point lifted by more than 1 cm above the next one's own lift hands
/// over). `positions` are frame-major FK positions (computeAllPositions).
std::vector<int> contactPivots(const std::vector<Eigen::Vector3d>& positions, int jointCount,
                               const LegChain& leg, const PlantSpan& interval, int upAxis);

struct FootLockOptions {
  /// Correction fade-out after a contact ends. 0.1 s (6 frames at 60 fps) is short next to a
  /// swing (0.3-0.4 s) yet long enough that the foot leaves the ground without a visible jump.
  double releaseS = 0.1;
  /// A foot is planted where its first pivot comes to rest within this long after the contact
  /// begins (the heel slides in after the strike).
  double settleS = 0.1;
  /// The swing's last landingS move the foot towards where it is planted (so it lands there
  /// rather than jumps there).
  double landingS = 0.15;
  /// ... and longer where the foot must move further (a seam's pose difference can move a
  /// landing foot by 30 cm): the arrival never accelerates the foot by more than this.
  double arrivalMaxAccelerationMps2 = 15.0;
  /// Two contacts of one foot closer than this are one (no swing is that short: a sprinter's
  /// lasts 0.25 s): the foot stays planted between them.
  double minSwingS = 0.05;
  /// A contact's last frames where the locked foot's pivot has left its plant by more than this
  /// (it pitches over its toes) are let go rather than reported as held (0: report them).
  double holdToleranceM = 0.01;
  /// A contact whose foot already moves this fast (its pivot, horizontally) at its end is let
  /// go there: the detector's contacts can end a few frames after the toe-off.
  double leavingSpeedMps = 0.6;
  /// A foot held on its ball or toes that the knee cannot reach rolls further over them (the heel
  /// rises, as at push-off), by at most this much.
  double maxRollDeg = 25.0;
  /// Where a held foot is further from the hip than the knee's own flexion reaches (a stride
  /// longer than its clip's, a seam's offset), the pelvis sinks, by at most this much: humans
  /// take a longer stride lower. Smoothed over pelvisDropWindowS, and in a flight a straight
  /// line between take-off and landing (the fall keeps its curvature).
  double maxPelvisDropM = 0.03;
  double pelvisDropWindowS = 0.15;
};

/// A frame where a locked foot's target was not reached, and why.
struct FootLockMiss {
  Foot foot = Foot::Left;
  int frame = 0;
  double residualCm = 0.0;
  IkMiss why = IkMiss::None;
};

struct FootLockReport {
  int contacts = 0;
  int lockedFrames = 0;        ///< frames where a foot was held (its contacts, as held)
  int unreachedFrames = 0;     ///< frames where the target was out of reach (misses.size())
  double maxResidualCm = 0.0;  ///< largest ankle-to-target miss after IK
  double maxPelvisDropCm = 0.0;
  std::vector<FootLockMiss> misses;
  /// Per foot (left, right) and frame: the contact frames the foot was held on (the contacts
  /// given, less the frames let go at their ends).
  std::vector<unsigned char> held[2];
};

/// Locks both feet in place over their contact intervals (per-frame flags, one per motion
/// frame). Modifies hip, knee and ankle rotations, and the root's height where the pelvis must
/// sink (FootLockOptions::maxPelvisDropM).
FootLockReport lockFeet(Motion& motion, const LegChains& legs,
                        const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options = {});
/// Same, with the motion's FK positions before locking already computed. `plantReference`
/// (optional, frame-major FK positions of a motion with the same frames): where each contact's
/// foot is planted is taken from it (synthesis passes its steps without the seams' offsets, so
/// a landing foot is planted where its own clip lands it, not where the previous clip's pose,
/// still decaying into the new one, puts it). `groundLevelM` (optional, per frame): a foot that
/// is not held and dips below it is lifted by the IK.
FootLockReport lockFeet(Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                        const LegChains& legs, const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options = {},
                        const std::vector<Eigen::Vector3d>* plantReference = nullptr,
                        const std::vector<double>* groundLevelM = nullptr);

}  // namespace stepgraph
