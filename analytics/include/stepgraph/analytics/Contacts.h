#pragma once
// Foot contacts: per foot and frame, is the foot planted? The first stage of the paper's step
// segmentation ("foot velocity and height").
//
// The rule, per foot (ankle and toe joints, found by name, and a heel point fixed in the foot
// between them, item 6):
//   1. A joint is *still* while its speed (m/s, 3D) is under onSpeedMps, and stays still until
//      it exceeds offSpeedMps (hysteresis); or while it is within slideHeightM of its planted
//      height on the floor, slower than slideSpeedMps and hardly moving vertically (rolling
//      over the heel, braking on a sliding foot). The foot is still when its joints are,
//      combined by ContactConfig::joints (default: ankle OR toe, because the heel is planted
//      from heel strike to heel-off and the ball of the foot from foot-flat to toe-off; neither
//      joint alone covers the whole stance).
//   2. Each joint's height is measured from its own planted height on the floor: a robust low
//      quantile of its heights over the take (floorQuantile). The floor is thus estimated per
//      take and per joint (ankle and toe sit at different heights above the sole).
//   3. A stretch of stillness is a candidate contact at a *level*: the median height of the
//      still joints over it. Its height above the *local support level* must be under
//      onHeightM (then, frame by frame, stay under offHeightM). The local support level is the
//      floor or a level already carrying a foot (stairs: contact height rises step by step).
//      A candidate at a new level (a stair, a box) becomes a support only with evidence that it
//      carries weight: it lasts newLevelMinContactS and the other foot swings for
//      weightTransferS meanwhile, or both feet are still at that level together, counting only
//      frames where the body is not in free fall (root vertical acceleration above -g/2). This
//      is what tells a foot planted on a stair from one held still in the air (balancing or
//      hopping on the other leg, the tucked feet at a jump's apex), which the speed test alone
//      cannot.
//   4. The per-frame flags then pass a median filter (medianWindowS), gaps shorter than
//      minGapS are closed and contacts shorter than minContactS are dropped.
//   5. Stillness: speed and height alone do not make a contact. The foot is rigid, so some point
//      of it (heel, ball or toes as it rolls) is nearly at rest while it is planted; a contact
//      whose stillest point on the ankle-toe line never drops below stillSpeedMps is a slide,
//      kept only when it lasts minSlideContactS (a foot braking under load), else dropped (a
//      swing foot brushing the floor).
//   6. Heel strike (ContactJoints::HeelAnkleOrToe, the default): each contact starts where the
//      heel landed. The ankle joint sits above the heel and keeps rolling forward over it at
//      0.6-0.8 m/s for 20-60 ms after the heel is down, so the contacts of items 1-5 start late;
//      a point fixed in the foot where the heel is (ContactConfig::heelBackFraction) moves each
//      start back over the frames where it was already planted. Nothing else moves: levels,
//      support, slides and contact ends are those of items 1-5.
// Positions are world, metres; the up axis is Motion::upAxis().

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

/// Joint names of the feet. Empty = find automatically (findFootJoints lists the names tried).
/// Filled from a mapping file by io; names must match the skeleton exactly.
struct FootJointNames {
  std::string leftAnkle, leftToe, rightAnkle, rightToe;
};

/// Thrown when the feet cannot be found; what() names the missing joint and what was tried.
class FootJointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The joints a detector uses, resolved in one skeleton. A toe may equal its ankle when the
/// skeleton has no toe (a warning says so).
struct FootJoints {
  int leftAnkle = -1, leftToe = -1, rightAnkle = -1, rightToe = -1;
  /// A joint that is the heel itself (a marker take's heel marker, MarkerMotion.h; a rig whose
  /// ankle joint is named a heel): item 6 follows it instead of a heel point derived behind the
  /// ankle. -1: derived.
  int leftHeel = -1, rightHeel = -1;
  std::vector<std::string> warnings;
};

/// Finds the foot joints: `names` where given (must exist), else by the usual names of CMU BVH
/// (LeftFoot/LeftToeBase), CMU ASF (lfoot/ltoes), Bandai Namco (Foot_L/Toes_L) and common
/// variants (LeftAnkle, l_ankle, Ankle_L, LeftToe, L_Toe, mixamorig:LeftFoot, Bip01 L Foot,
/// ...), compared case-insensitively without separators. A missing toe falls back to the
/// ankle's child, then to the ankle itself. Throws FootJointError when an ankle is missing.
FootJoints findFootJoints(const Skeleton& skeleton, const FootJointNames& names = {});

/// Which joints must be still (and low) for the foot to count as planted.
enum class ContactJoints : unsigned char {
  /// The ankle or the ball planted, each contact starting where the heel landed (default, item
  /// 6). The heel is a point of the rigid foot, behind and below the ankle
  /// (ContactConfig::heelBackFraction): skeletons have no heel joint, and the ankle still moves
  /// at 0.6-0.8 m/s for 20-60 ms after the heel has landed, rotating over it (the heel rocker).
  HeelAnkleOrToe,
  AnkleOrToe,   ///< the ankle or the ball planted (the detector before the heel point)
  AnkleAndToe,  ///< flat foot only: stricter, shorter contacts
  AnkleOnly,
  ToeOnly
};
const char* contactJointsName(ContactJoints joints);
/// Parses "heel_ankle_or_toe", "ankle_or_toe", "ankle_and_toe", "ankle", "toe"; throws
/// std::invalid_argument.
ContactJoints contactJointsFromName(const std::string& name);

/// Contact thresholds. Defaults were tuned on the real takes of ../shared/mocap (CMU at 120 Hz
/// and resampled to 60 fps, Bandai Namco at 30 fps; docs/step-detection.md says which takes);
/// the reasoning is given per field. A take can override any of them (the config file's
/// `takes` section, AnalysisOptions::takeOverrides).
struct ContactConfig {
  /// A planted joint moves only by marker noise and the roll of the foot (0.05-0.3 m/s in the
  /// CMU and Bandai takes), while a swinging foot moves at 2-5 m/s. Tuned on the corpus: at
  /// 0.45 m/s heel strikes of brisk walks (1.6-1.9 m/s) were found 3-5 frames (60 fps) late
  /// and their double support vanished; at 0.8 m/s the short flights of 30 fps jogs closed
  /// up. 0.6 m/s keeps 166 of 168 steady-walk steps walking and flight in 97 of 106 steady
  /// run/jog steps (StepConfig defaults, resampled to 60 fps).
  double onSpeedMps = 0.6;
  /// Leaving contact needs a clearly moving joint: heel-off and toe-off accelerate through
  /// 1 m/s within a frame or two, while 0.3-0.5 m/s of jitter and roll in mid-stance must not
  /// split the contact.
  double offSpeedMps = 0.9;
  /// A joint right at its planted height on the floor (within slideHeightM) counts as still
  /// up to slideSpeedMps: the ankle rolls over the heel at 0.5-0.8 m/s just after heel strike,
  /// and a braking foot slides (CMU 127_05's quick stop). Swing feet pass this low (the toe
  /// clears the floor by only 1-3 cm in mid-swing) but at 3-5 m/s.
  double slideSpeedMps = 1.2;
  double slideHeightM = 0.025;
  /// ... moving along the floor: a foot whose last centimetres of descent still run at
  /// 0.5-1 m/s has not landed yet (it would make strikes early by a frame or two).
  double slideMaxUpSpeedMps = 0.3;
  /// Height above the local support level (from each joint's own planted height). A planted
  /// joint stays within 1-3 cm of its planted height (marker noise, foot roll); a foot held
  /// up (balancing, hopping on the other leg) or tucked at a jump's apex is 10 cm or more
  /// above it. The swing is told apart by speed, not height.
  double onHeightM = 0.06;
  double offHeightM = 0.10;
  /// Span of the central difference used for speeds: 1/30 s smooths 120 Hz marker noise and
  /// is one frame either side at 30 and 60 fps.
  double speedSpanS = 1.0 / 30.0;
  /// Median filter over the contact flags (rounded to an odd frame count, at least 3 frames
  /// once it exceeds one frame): removes single-frame flickers at strike and toe-off.
  double medianWindowS = 0.05;
  /// Shortest contact kept. A sprint's stance is about 0.1 s; anything under 0.05 s is a
  /// foot brushing the ground in swing, or noise.
  double minContactS = 0.05;
  /// Contacts separated by less than this are one contact (a flicker inside a stance).
  double minGapS = 0.04;
  /// Quantile of a joint's heights taken as its planted height on the floor. Low enough to
  /// find the floor in takes that spend most of their time on stairs or in the air, high
  /// enough to ignore a few glitched frames.
  double floorQuantile = 0.05;
  /// A candidate contact at a new support level (stair, box) must last this long: a jump's
  /// apex holds the feet still for well under 0.1 s, a foot on a stair for 0.3 s or more.
  double newLevelMinContactS = 0.15;
  /// ... and the other foot must be moving (not still) this long meanwhile: weight transfer.
  double weightTransferS = 0.08;
  /// Stillness tolerance: the stillest point of a planted foot moves by marker noise and roll,
  /// 0.0-0.25 m/s in every stance of the corpus (0.35 m/s in the fastest CMU runs' 60 fps
  /// stances, whose contacts last 0.07 s). A slide that never gets below 0.3 m/s is not a
  /// planted foot.
  double stillSpeedMps = 0.3;
  /// A slide is a contact only when it lasts this long: a foot braking under load slides for
  /// 0.15-0.2 s (CMU 127_19's stop: 0.18 s at 0.5-1.2 m/s, the body decelerating by 1 m/s), a
  /// swing foot brushing the floor for a frame or three.
  double minSlideContactS = 0.1;
  /// Where the heel is (ContactJoints::HeelAnkleOrToe): a point fixed in the foot, at the
  /// level of the planted toe joint (the sole's height in stance) and behind the ankle by this
  /// fraction of the ankle-to-toe distance along the floor. The back of the heel lies about
  /// 40 % of the ankle-to-ball distance behind the ankle (the ankle sits about a quarter of
  /// the foot's length from the heel, the ball about three quarters). The heel is planted from
  /// when its speed along the floor drops under onSpeedMps until it exceeds offSpeedMps, while
  /// it stays within slideHeightM of the contact's level and does not move vertically faster
  /// than offSpeedMps: a landing heel still sinks at 0.3-0.6 m/s as the heel pad and the shoe
  /// compress, a foot dropping from a jump or lowered onto a stair moves faster. Checked on CMU
  /// 07_01 and 07_12 against their heel markers, where any value from 0 to 0.6 meets the same
  /// bounds (docs/step-detection.md).
  double heelBackFraction = 0.4;
  ContactJoints joints = ContactJoints::HeelAnkleOrToe;
};

/// A contact of one foot: frames [first, last] inclusive, planted at `levelM` above the floor.
struct ContactInterval {
  int first = 0;
  int last = 0;
  double levelM = 0.0;
};

struct FootContacts {
  std::vector<unsigned char> left, right;  ///< per frame: 1 = in contact
  double floorHeightM = 0.0;               ///< planted height of the lowest foot joint (world up)
  std::vector<double> supportHeightM;      ///< per frame local support level, world up (stairs)
  int leftAnkle = -1, leftToe = -1, rightAnkle = -1, rightToe = -1;  ///< joint indices used
  std::vector<ContactInterval> leftIntervals, rightIntervals;        ///< the contacts, in order
  /// Slides dropped by the stillness rule: the foot brushed the floor without planting. They
  /// make no strike, but the body was not in flight there either.
  std::vector<ContactInterval> brushes;
  /// Per frame, the height above its floor of the joint(s) that plant the foot (the signal
  /// contact levels are the median of): kept so that an edited contact gets its level the way
  /// a detected one does (ContactEdits.h).
  std::vector<double> leftHeightM, rightHeightM;
  std::vector<std::string> warnings;

  /// Whether either foot touched the floor at `frame` (a contact or a brush).
  bool touching(int frame) const;

  const std::vector<unsigned char>& flags(Foot foot) const {
    return foot == Foot::Left ? left : right;
  }
  const std::vector<ContactInterval>& intervals(Foot foot) const {
    return foot == Foot::Left ? leftIntervals : rightIntervals;
  }
  std::vector<ContactInterval>& intervals(Foot foot) {
    return foot == Foot::Left ? leftIntervals : rightIntervals;
  }
  const std::vector<double>& heightM(Foot foot) const {
    return foot == Foot::Left ? leftHeightM : rightHeightM;
  }
};

/// The level of a contact of `foot` over frames [first, last]: the median height of its
/// planted joint(s) above the floor, as detection measures it.
double contactLevelM(const FootContacts& contacts, Foot foot, int first, int last);
/// Recomputes supportHeightM from the intervals: per frame, the level of the most recent contact
/// to begin (before the first contact, the first contact's level), above floorHeightM.
void updateSupportHeights(FootContacts& contacts);

/// The joint that carries the body's trajectory: joint 0, or, when joint 0 never moves (a static
/// container such as Bandai's joint_Root), its most moving descendant along the first moving
/// chain (Bandai's Hips). Step velocities and the support checks follow it.
int locomotionRootJoint(const Motion& motion, const std::vector<Eigen::Vector3d>& positions);

/// Throws std::invalid_argument naming the first field outside its range (the option table's,
/// AnalysisOptionTable.h) or an off threshold below its on threshold.
void validateContactConfig(const ContactConfig& config);

/// Detects contacts on a motion in metres. `positions` are computeAllPositions(motion).
FootContacts detectContacts(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                            const FootJoints& joints, const ContactConfig& config = {});
/// Convenience: finds the feet and computes the positions itself.
FootContacts detectContacts(const Motion& motion, const ContactConfig& config = {},
                            const FootJointNames& names = {});

}  // namespace stepgraph
