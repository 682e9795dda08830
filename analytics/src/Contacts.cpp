// Foot-contact detection: stillness, per-joint floor, stair-aware support levels, filtering.
// The rules are documented in Contacts.h.

#include "stepgraph/analytics/Contacts.h"

#include "stepgraph/analytics/AnalysisOptionTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "StepSignals.h"
#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

using detail::Run;

// Per-frame signals of one joint.
struct JointSignal {
  std::vector<double> heightM;       ///< above the joint's own planted height on the floor
  std::vector<unsigned char> still;  ///< speed hysteresis
};

// Per-frame signals of one foot.
struct FootSignal {
  std::vector<unsigned char> still;  ///< combined per ContactJoints
  std::vector<double> heightM;       ///< height of the still joint(s) above the floor
};

// A stretch of stillness at one level: a candidate contact.
struct Candidate {
  int foot = 0;  ///< 0 left, 1 right
  Run run;
  double levelM = 0.0;
  bool accepted = false;
};

FootSignal combine(const JointSignal& ankle, const JointSignal& toe, ContactJoints mode) {
  const size_t n = ankle.still.size();
  FootSignal foot;
  foot.still.assign(n, 0);
  foot.heightM.assign(n, 0.0);
  for (size_t f = 0; f < n; ++f) {
    const bool a = ankle.still[f] != 0;
    const bool t = toe.still[f] != 0;
    const double ha = ankle.heightM[f];
    const double ht = toe.heightM[f];
    switch (mode) {
      case ContactJoints::HeelAnkleOrToe:  // the heel moves strikes earlier afterwards
      case ContactJoints::AnkleOrToe:
        foot.still[f] = (a || t) ? 1 : 0;
        // The planted joint is the still one; when both are (foot flat), the lower one.
        foot.heightM[f] = (a && !t) ? ha : (t && !a) ? ht : std::min(ha, ht);
        break;
      case ContactJoints::AnkleAndToe:
        foot.still[f] = (a && t) ? 1 : 0;
        foot.heightM[f] = std::max(ha, ht);
        break;
      case ContactJoints::AnkleOnly:
        foot.still[f] = a ? 1 : 0;
        foot.heightM[f] = ha;
        break;
      case ContactJoints::ToeOnly:
        foot.still[f] = t ? 1 : 0;
        foot.heightM[f] = ht;
        break;
    }
  }
  return foot;
}

// A joint's track and what detection reads from it.
struct JointData {
  std::vector<Eigen::Vector3d> track;
  std::vector<Eigen::Vector3d> velocity;
  double plantedM = 0.0;  ///< its height on the floor
  JointSignal signal;
};

// Still and height signals of one joint (Contacts.h, item 1). `slides`: whether the joint may
// count as still while it moves along the floor (item 1's slide clause). Not for a heel joint
// (FootJoints::leftHeel): the clause is for a joint that rolls over the planted heel (the ankle
// at 0.5-0.8 m/s after heel strike), and the heel itself does not roll; it skims the floor at
// 1-2 m/s in the last frames of the swing, within a centimetre of its planted height (Plug-in
// Gait heel markers, ../shared/c3d/omcs), which the clause would take for a planted foot.
// A braking slide still counts through the foot's other joint.
JointData jointData(std::vector<Eigen::Vector3d> track, double dt, int halfSpan, int up,
                    const ContactConfig& config, bool slides = true) {
  JointData j;
  j.track = std::move(track);
  const int frames = static_cast<int>(j.track.size());
  std::vector<double> height(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f)
    height[static_cast<size_t>(f)] = j.track[static_cast<size_t>(f)][up];
  j.velocity = detail::velocitySeries(j.track, dt, halfSpan);
  std::vector<double> speed(static_cast<size_t>(frames)), upSpeed(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    speed[static_cast<size_t>(f)] = j.velocity[static_cast<size_t>(f)].norm();
    upSpeed[static_cast<size_t>(f)] = std::abs(j.velocity[static_cast<size_t>(f)][up]);
  }
  const std::vector<unsigned char> slow = detail::hysteresis(
      frames, [&](int f) { return speed[static_cast<size_t>(f)] < config.onSpeedMps; },
      [&](int f) { return speed[static_cast<size_t>(f)] <= config.offSpeedMps; });
  // The joint's planted height: a low quantile of its heights while slow. Swing frames would
  // only dilute the floor's share (a stair take visits the floor briefly).
  std::vector<double> slowHeights;
  for (int f = 0; f < frames; ++f) {
    if (slow[static_cast<size_t>(f)]) slowHeights.push_back(height[static_cast<size_t>(f)]);
  }
  constexpr size_t kMinSlowFrames = 10;
  j.plantedM = detail::quantile(slowHeights.size() >= kMinSlowFrames ? slowHeights : height,
                                config.floorQuantile);
  // Still = slow, or right at the floor and moving along it: rolling or sliding (heel
  // rocker, braking). A foot still coming down is not on the floor yet.
  j.signal.still = slow;
  for (int f = 0; f < frames; ++f) {
    const auto uf = static_cast<size_t>(f);
    if (slides && speed[uf] < config.slideSpeedMps && upSpeed[uf] < config.slideMaxUpSpeedMps &&
        height[uf] - j.plantedM < config.slideHeightM) {
      j.signal.still[uf] = 1;
    }
  }
  j.signal.heightM.resize(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f)
    j.signal.heightM[static_cast<size_t>(f)] = height[static_cast<size_t>(f)] - j.plantedM;
  return j;
}

// The heel point of one foot (ContactConfig::heelBackFraction): fixed in the foot, whose
// orientation the ankle-to-toe line and the up axis give (the foot's own up is perpendicular
// to that line in the plane it spans with the up axis). Its place in the foot is measured where
// the foot stands flat (ankle and toe both slower than stillSpeedMps): at the planted toe's
// level, `heelBackFraction` of the ankle-to-toe distance behind the ankle along the floor.
// Empty when the foot gives no such place (no toe joint, or never standing flat).
std::vector<Eigen::Vector3d> heelTrack(const JointData& ankle, const JointData& toe, int up,
                                       const ContactConfig& config) {
  const size_t frames = ankle.track.size();
  const Eigen::Vector3d upAxis = Eigen::Vector3d::Unit(up);
  struct Frame {
    Eigen::Vector3d along, foot;  ///< unit ankle -> toe, and the foot's up
    bool ok = false;
  };
  std::vector<Frame> axes(frames);
  for (size_t f = 0; f < frames; ++f) {
    const Eigen::Vector3d d = toe.track[f] - ankle.track[f];
    if (d.norm() < 1e-3) continue;  // no toe joint: the toe is the ankle
    const Eigen::Vector3d along = d.normalized();
    const Eigen::Vector3d lateral = along.cross(upAxis);
    if (lateral.norm() < 1e-6) continue;  // the foot points straight up or down
    axes[f] = {along, lateral.normalized().cross(along), true};
  }
  const double dropM = std::max(0.0, ankle.plantedM - toe.plantedM);
  std::vector<double> alongM, footM;
  for (size_t f = 0; f < frames; ++f) {
    if (!axes[f].ok || ankle.velocity[f].norm() >= config.stillSpeedMps ||
        toe.velocity[f].norm() >= config.stillSpeedMps)
      continue;
    const Eigen::Vector3d d = toe.track[f] - ankle.track[f];
    const Eigen::Vector3d floorward = d - d.dot(upAxis) * upAxis;
    const Eigen::Vector3d offset = -dropM * upAxis - config.heelBackFraction * floorward;
    alongM.push_back(offset.dot(axes[f].along));
    footM.push_back(offset.dot(axes[f].foot));
  }
  constexpr size_t kMinFlatFrames = 3;
  if (alongM.size() < kMinFlatFrames) return {};
  const double a = detail::median(alongM);
  const double b = detail::median(footM);
  std::vector<Eigen::Vector3d> heel(frames);
  for (size_t f = 0; f < frames; ++f) {
    heel[f] = axes[f].ok ? Eigen::Vector3d(ankle.track[f] + a * axes[f].along + b * axes[f].foot)
                         : Eigen::Vector3d(ankle.track[f] - dropM * upAxis);
  }
  return heel;
}

// Splits a run of stillness where the foot's height drifts by more than `bandM` (a foot
// lowered or lifted slowly, still by the speed test): each part gets its own level.
std::vector<Run> splitByLevel(const Run& run, const std::vector<double>& heightM, double bandM) {
  std::vector<Run> parts;
  int start = run.first;
  double lo = heightM[static_cast<size_t>(start)];
  double hi = lo;
  for (int f = run.first + 1; f <= run.last; ++f) {
    const double h = heightM[static_cast<size_t>(f)];
    lo = std::min(lo, h);
    hi = std::max(hi, h);
    if (hi - lo > bandM) {
      parts.push_back({start, f - 1});
      start = f;
      lo = hi = h;
    }
  }
  parts.push_back({start, run.last});
  return parts;
}

double levelOf(const Run& run, const std::vector<double>& heightM) {
  std::vector<double> values(heightM.begin() + run.first, heightM.begin() + run.last + 1);
  return detail::median(std::move(values));
}

// A contact starts when the heel lands, before the ankle and the toe are still: while the foot
// rotates over the heel (the heel rocker) the ankle joint above it moves at 0.6-0.8 m/s for
// 20-60 ms. Each contact's first frame moves back over the frames just before it where the heel
// point was planted: slower along the floor than onSpeedMps, not moving vertically faster than
// offSpeedMps (a landing heel still sinks at 0.3-0.6 m/s as the heel pad and the shoe compress;
// a foot dropping from a jump or lowered onto a stair moves faster), and within slideHeightM of
// the contact's level, until it moves faster than offSpeedMps. At most kMaxHeelLeadS, and never
// closer than `minGapFrames` to the foot's previous contact. Levels, support and slides were
// decided without the heel, so a stair or a jump's landing keeps its contacts; only the strikes
// move.
void extendToHeelStrike(std::vector<unsigned char>& flags, const JointData& heel,
                        const std::vector<double>& footHeightM, int up, double dt, int minGapFrames,
                        const ContactConfig& config) {
  constexpr double kMaxHeelLeadS = 0.15;  // heel strike to foot-flat takes about 0.1 s
  const int maxLead = detail::framesFor(kMaxHeelLeadS, dt);
  int previousLast = -1 - minGapFrames;
  for (const Run& r : detail::runsOf(flags)) {
    if (r.first > 0) {
      const double level = levelOf(r, footHeightM);
      const int limit = std::max({0, previousLast + 1 + minGapFrames, r.first - maxLead});
      // The heel is planted from the frame it gets slower than onSpeedMps until it exceeds
      // offSpeedMps (the same hysteresis as the joints: its bounce at impact, up to 0.7 m/s for
      // a frame, does not lift it); the contact starts where the heel's planted stretch that
      // reaches it begins.
      int first = r.first;
      bool planted = false;
      for (int g = limit; g < r.first; ++g) {
        const Eigen::Vector3d& v = heel.velocity[static_cast<size_t>(g)];
        const double vertical = std::abs(v[up]);
        const double along = std::sqrt(std::max(0.0, v.squaredNorm() - vertical * vertical));
        const bool low = heel.signal.heightM[static_cast<size_t>(g)] - level < config.slideHeightM;
        planted = planted ? (along <= config.offSpeedMps && vertical <= config.offSpeedMps && low)
                          : (along < config.onSpeedMps && vertical < config.offSpeedMps && low);
        if (!planted) {
          first = r.first;
        } else if (first == r.first) {
          first = g;
        }
      }
      std::fill(flags.begin() + first, flags.begin() + r.first, 1);
    }
    previousLast = r.last;
  }
}

}  // namespace

double contactLevelM(const FootContacts& contacts, Foot foot, int first, int last) {
  const std::vector<double>& height = contacts.heightM(foot);
  first = std::max(first, 0);
  last = std::min(last, static_cast<int>(height.size()) - 1);
  if (first > last) return 0.0;
  return levelOf({first, last}, height);
}

void updateSupportHeights(FootContacts& contacts) {
  struct Start {
    int frame;
    double levelM;
  };
  std::vector<Start> starts;
  for (const Foot f : {Foot::Left, Foot::Right}) {
    for (const ContactInterval& c : contacts.intervals(f)) starts.push_back({c.first, c.levelM});
  }
  // std::sort as detection always did: ties (both feet striking on one frame) keep the order
  // they have always had, so outputs do not move.
  std::sort(starts.begin(), starts.end(),
            [](const Start& a, const Start& b) { return a.frame < b.frame; });
  double level = starts.empty() ? 0.0 : starts.front().levelM;
  size_t next = 0;
  for (size_t f = 0; f < contacts.supportHeightM.size(); ++f) {
    while (next < starts.size() && starts[next].frame <= static_cast<int>(f))
      level = starts[next++].levelM;
    contacts.supportHeightM[f] = contacts.floorHeightM + level;
  }
}

bool FootContacts::touching(int frame) const {
  const auto f = static_cast<size_t>(frame);
  if ((f < left.size() && left[f]) || (f < right.size() && right[f])) return true;
  for (const ContactInterval& b : brushes) {
    if (frame >= b.first && frame <= b.last) return true;
  }
  return false;
}

const char* contactJointsName(ContactJoints joints) {
  switch (joints) {
    case ContactJoints::HeelAnkleOrToe:
      return "heel_ankle_or_toe";
    case ContactJoints::AnkleOrToe:
      return "ankle_or_toe";
    case ContactJoints::AnkleAndToe:
      return "ankle_and_toe";
    case ContactJoints::AnkleOnly:
      return "ankle";
    case ContactJoints::ToeOnly:
      return "toe";
  }
  return "heel_ankle_or_toe";
}

ContactJoints contactJointsFromName(const std::string& name) {
  for (const ContactJoints j :
       {ContactJoints::HeelAnkleOrToe, ContactJoints::AnkleOrToe, ContactJoints::AnkleAndToe,
        ContactJoints::AnkleOnly, ContactJoints::ToeOnly}) {
    if (name == contactJointsName(j)) return j;
  }
  throw std::invalid_argument(
      "unknown contact joints '" + name +
      "' (expected heel_ankle_or_toe, ankle_or_toe, ankle_and_toe, ankle or toe)");
}

void validateContactConfig(const ContactConfig& c) {
  // The ranges are the option table's; what relates two options is checked here.
  StepConfig probe;
  probe.contact = c;
  checkStepConfigRanges(probe, "contact.");
  if (!(c.offSpeedMps >= c.onSpeedMps))
    throw std::invalid_argument("contact.off_speed_mps must be >= contact.on_speed_mps");
  if (!(c.offHeightM >= c.onHeightM))
    throw std::invalid_argument("contact.off_height_m must be >= contact.on_height_m");
}

namespace {

// The named steps of detectContacts, in the order it runs them.

/// Candidate contacts: stretches of stillness, split where the level drifts, in time order.
std::vector<Candidate> candidateContacts(const std::array<FootSignal, 2>& foot,
                                         const ContactConfig& config) {
  std::vector<Candidate> candidates;
  for (int side = 0; side < 2; ++side) {
    for (const Run& run : detail::runsOf(foot[static_cast<size_t>(side)].still)) {
      for (const Run& part :
           splitByLevel(run, foot[static_cast<size_t>(side)].heightM, config.onHeightM)) {
        candidates.push_back(
            {side, part, levelOf(part, foot[static_cast<size_t>(side)].heightM), false});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.run.first != b.run.first ? a.run.first < b.run.first : a.foot < b.foot;
  });
  return candidates;
}

/// Free fall, per frame: the root's vertical acceleration near -g. Second differences over
/// +-0.05 s keep marker noise (about 1 mm) to a few tenths of a m/s^2.
std::vector<unsigned char> freeFallFrames(const Motion& motion,
                                          const std::vector<Eigen::Vector3d>& positions) {
  const int frames = motion.frameCount();
  const int jointCount = motion.jointCount();
  const double dt = motion.frameTimeS();
  const int up = static_cast<int>(motion.upAxis());
  const int root = locomotionRootJoint(motion, positions);
  const int accSpan = detail::framesFor(0.05, dt);
  constexpr double kGravityMps2 = 9.81;
  std::vector<unsigned char> freeFall(static_cast<size_t>(frames), 0);
  for (int f = accSpan; f + accSpan < frames; ++f) {
    auto rootUp = [&](int g) {
      return positions[static_cast<size_t>(g) * static_cast<size_t>(jointCount) +
                       static_cast<size_t>(root)][up];
    };
    const double spanS = accSpan * dt;
    const double accMps2 =
        (rootUp(f + accSpan) - 2.0 * rootUp(f) + rootUp(f - accSpan)) / (spanS * spanS);
    freeFall[static_cast<size_t>(f)] = accMps2 < -0.5 * kGravityMps2 ? 1 : 0;
  }
  return freeFall;
}

/// Support levels, in time order: a candidate at the floor, or at a level one of the feet
/// already stands on, is supported; a new level needs evidence of weight (Contacts.h).
void acceptSupported(std::vector<Candidate>& candidates, const std::array<FootSignal, 2>& foot,
                     const std::vector<unsigned char>& freeFall, const ContactConfig& config,
                     double dt) {
  const int newLevelFrames = detail::framesFor(config.newLevelMinContactS, dt);
  const int transferFrames = detail::framesFor(config.weightTransferS, dt);
  std::array<double, 2> footLevel = {0.0, 0.0};
  std::array<bool, 2> footHasLevel = {false, false};
  for (Candidate& c : candidates) {
    const size_t self = static_cast<size_t>(c.foot);
    const size_t other = 1 - self;
    const auto near = [&](double level) { return std::abs(c.levelM - level) <= config.onHeightM; };
    bool supported = near(0.0) || (footHasLevel[self] && near(footLevel[self])) ||
                     (footHasLevel[other] && near(footLevel[other]));
    if (!supported && c.run.length() >= newLevelFrames) {
      // Weight on the candidate: the other foot swings, or stands at the same level, while
      // the body is not in free fall (a hop's take-off or a jump's apex is no support).
      int otherMoving = 0;
      int otherTogether = 0;
      for (int f = c.run.first; f <= c.run.last; ++f) {
        const auto uf = static_cast<size_t>(f);
        if (freeFall[uf]) continue;
        if (!foot[other].still[uf]) {
          ++otherMoving;
        } else if (std::abs(foot[other].heightM[uf] - c.levelM) <= config.onHeightM) {
          ++otherTogether;
        }
      }
      supported = otherMoving >= transferFrames || otherTogether >= newLevelFrames;
    }
    if (!supported) continue;
    c.accepted = true;
    footLevel[self] = c.levelM;
    footHasLevel[self] = true;
  }
}

/// Per frame: still, and low above the candidate's (accepted) support level.
void markContactFrames(const std::vector<Candidate>& candidates,
                       const std::array<FootSignal, 2>& foot, const ContactConfig& config,
                       const std::array<std::vector<unsigned char>*, 2>& flags) {
  for (const Candidate& c : candidates) {
    if (!c.accepted) continue;
    const FootSignal& fs = foot[static_cast<size_t>(c.foot)];
    std::vector<unsigned char>& target = *flags[static_cast<size_t>(c.foot)];
    bool on = false;
    for (int f = c.run.first; f <= c.run.last; ++f) {
      const double above = fs.heightM[static_cast<size_t>(f)] - c.levelM;
      on = on ? above <= config.offHeightM : above < config.onHeightM;
      if (on) target[static_cast<size_t>(f)] = 1;
    }
  }
}

}  // namespace

FootContacts detectContacts(const Motion& motion, const ContactConfig& config,
                            const FootJointNames& names) {
  const FootJoints joints = findFootJoints(motion.skeleton(), names);
  return detectContacts(motion, computeAllPositions(motion), joints, config);
}

namespace {

// The track of one joint, frame by frame, out of the motion's positions (frame-major).
std::vector<Eigen::Vector3d> jointTrack(const std::vector<Eigen::Vector3d>& positions, int frames,
                                        int jointCount, int joint) {
  std::vector<Eigen::Vector3d> track(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    track[static_cast<size_t>(f)] =
        positions[static_cast<size_t>(f) * static_cast<size_t>(jointCount) +
                  static_cast<size_t>(joint)];
  }
  return track;
}

// What detection reads of the feet's joints: ankle and toe of each foot (left ankle, left toe,
// right ankle, right toe) and, for HeelAnkleOrToe, each foot's heel.
struct FootJointSignals {
  std::array<JointData, 4> joints;
  std::array<std::optional<JointData>, 2> heel;
};

// Step 1: every foot joint's track, velocity, planted height and still/height signals.
FootJointSignals footJointSignals(const Motion& motion,
                                  const std::vector<Eigen::Vector3d>& positions,
                                  const FootJoints& joints, const ContactConfig& config) {
  const int frames = motion.frameCount();
  const int jointCount = motion.jointCount();
  const double dt = motion.frameTimeS();
  const int up = static_cast<int>(motion.upAxis());
  const std::array<int, 4> slots = {joints.leftAnkle, joints.leftToe, joints.rightAnkle,
                                    joints.rightToe};
  const int halfSpan = std::max(1, static_cast<int>(std::lround(0.5 * config.speedSpanS / dt)));
  FootJointSignals out;
  for (size_t s = 0; s < slots.size(); ++s) {
    // A heel joint standing in for the ankle does not roll over itself: no slide clause.
    const bool heelJoint = (s == 0 && joints.leftHeel >= 0 && joints.leftHeel == slots[s]) ||
                           (s == 2 && joints.rightHeel >= 0 && joints.rightHeel == slots[s]);
    out.joints[s] = jointData(jointTrack(positions, frames, jointCount, slots[s]), dt, halfSpan, up,
                              config, !heelJoint);
  }
  if (config.joints != ContactJoints::HeelAnkleOrToe) return out;
  const std::array<int, 2> heelJoints = {joints.leftHeel, joints.rightHeel};
  for (size_t side = 0; side < 2; ++side) {
    // A heel joint (a marker take's heel marker) is the heel itself; else a point derived
    // behind the ankle.
    std::vector<Eigen::Vector3d> track =
        heelJoints[side] >= 0 && heelJoints[side] < jointCount
            ? jointTrack(positions, frames, jointCount, heelJoints[side])
            : heelTrack(out.joints[2 * side], out.joints[2 * side + 1], up, config);
    if (!track.empty()) out.heel[side] = jointData(std::move(track), dt, halfSpan, up, config);
  }
  return out;
}

// Step 3: the accepted frames of each foot filtered: median, gap closing and minimum contact
// time, then contacts that never hold the foot still dropped as brushes, then each contact
// started at its heel strike.
void filterContactFrames(const Motion& motion, const FootJointSignals& signals,
                         const std::array<FootSignal, 2>& foot, const ContactConfig& config,
                         const std::array<std::vector<unsigned char>*, 2>& flags,
                         FootContacts& out) {
  const int frames = motion.frameCount();
  const double dt = motion.frameTimeS();
  const int up = static_cast<int>(motion.upAxis());
  int window = detail::framesFor(config.medianWindowS, dt);
  if (window > 1 && window % 2 == 0) ++window;
  const int minGap = static_cast<int>(std::lround(config.minGapS / dt));
  const int minContact = static_cast<int>(std::lround(config.minContactS / dt));
  const int minSlideFrames = detail::framesFor(config.minSlideContactS, dt, 0);
  for (int side = 0; side < 2; ++side) {
    std::vector<unsigned char>& target = *flags[static_cast<size_t>(side)];
    target = detail::medianFilter(target, window);
    detail::cleanRuns(target, minGap, minContact);
    // Stillness: a contact must hold the foot still somewhere (its stillest point slower than
    // stillSpeedMps on some frame). A foot that only slides counts when it slides long enough
    // to be braking under load (minSlideContactS); a brief slide is a brush of the swing foot,
    // not a footfall (CMU 127_05's quick stop: 0.05 s slides at 0.6-1 m/s).
    const auto& ankleV = signals.joints[static_cast<size_t>(2 * side)].velocity;
    const auto& toeV = signals.joints[static_cast<size_t>(2 * side + 1)].velocity;
    for (const Run& r : detail::runsOf(target)) {
      // A contact cut by the take's end had no time to come to rest: it keeps its strike.
      if (r.last == frames - 1) continue;
      double stillest = std::numeric_limits<double>::infinity();
      for (int f = r.first; f <= r.last; ++f) {
        const auto uf = static_cast<size_t>(f);
        stillest = std::min(stillest, detail::stillestPointSpeedMps(ankleV[uf], toeV[uf]));
      }
      if (stillest > config.stillSpeedMps && r.length() < minSlideFrames) {
        std::fill(target.begin() + r.first, target.begin() + r.last + 1, 0);
        out.brushes.push_back({r.first, r.last, 0.0});
      }
    }
    if (signals.heel[static_cast<size_t>(side)]) {
      extendToHeelStrike(target, *signals.heel[static_cast<size_t>(side)],
                         foot[static_cast<size_t>(side)].heightM, up, dt, std::max(1, minGap),
                         config);
    }
  }
}

// Step 4: each foot's contacts as intervals at their levels, and the per-frame local support
// level they give.
void contactIntervals(const std::array<FootSignal, 2>& foot, FootContacts& out) {
  const std::array<const std::vector<unsigned char>*, 2> flags = {&out.left, &out.right};
  std::array<std::vector<ContactInterval>*, 2> intervals = {&out.leftIntervals,
                                                            &out.rightIntervals};
  for (int side = 0; side < 2; ++side) {
    const FootSignal& fs = foot[static_cast<size_t>(side)];
    for (const Run& r : detail::runsOf(*flags[static_cast<size_t>(side)])) {
      intervals[static_cast<size_t>(side)]->push_back({r.first, r.last, levelOf(r, fs.heightM)});
    }
  }
  out.leftHeightM = foot[0].heightM;
  out.rightHeightM = foot[1].heightM;
  updateSupportHeights(out);
}

// A foot without a single contact is worth a warning that names the joints read: most often
// the foot joints were guessed wrong (FootJointNames), not that the foot never lands.
void warnOfContactlessFeet(const Motion& motion, const FootJoints& joints, FootContacts& out) {
  if (!out.leftIntervals.empty() && !out.rightIntervals.empty()) return;
  std::ostringstream msg;
  msg << "no contacts found for the "
      << (out.leftIntervals.empty() && out.rightIntervals.empty() ? "left and right feet"
          : out.leftIntervals.empty()                             ? "left foot"
                                                                  : "right foot")
      << " (foot joints '" << motion.skeleton().joint(joints.leftAnkle).name << "', '"
      << motion.skeleton().joint(joints.rightAnkle).name << "')";
  out.warnings.push_back(msg.str());
}

}  // namespace

FootContacts detectContacts(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                            const FootJoints& joints, const ContactConfig& config) {
  validateContactConfig(config);
  const int frames = motion.frameCount();
  const int jointCount = motion.jointCount();
  const double dt = motion.frameTimeS();
  if (!(dt > 0.0)) throw std::invalid_argument("detectContacts: frame time must be > 0");
  if (positions.size() != static_cast<size_t>(frames) * static_cast<size_t>(jointCount)) {
    throw std::invalid_argument("detectContacts: positions do not match the motion");
  }

  FootContacts out;
  out.leftAnkle = joints.leftAnkle;
  out.leftToe = joints.leftToe;
  out.rightAnkle = joints.rightAnkle;
  out.rightToe = joints.rightToe;
  out.warnings = joints.warnings;
  out.left.assign(static_cast<size_t>(frames), 0);
  out.right.assign(static_cast<size_t>(frames), 0);
  out.supportHeightM.assign(static_cast<size_t>(frames), 0.0);
  if (frames < 2) {
    out.warnings.push_back("fewer than 2 frames: no contacts can be measured");
    return out;
  }

  // Step 1: the joints' signals; the floor is the lowest planted joint, and each foot's signal
  // combines its ankle and toe as config.joints says.
  const FootJointSignals signals = footJointSignals(motion, positions, joints, config);
  std::array<double, 4> plantedM{};
  for (size_t s = 0; s < plantedM.size(); ++s) plantedM[s] = signals.joints[s].plantedM;
  out.floorHeightM = *std::min_element(plantedM.begin(), plantedM.end());
  const std::array<FootSignal, 2> foot = {
      combine(signals.joints[0].signal, signals.joints[1].signal, config.joints),
      combine(signals.joints[2].signal, signals.joints[3].signal, config.joints)};

  // Step 2: candidates, the support they stand on, and the frames each accepted one holds.
  std::vector<Candidate> candidates = candidateContacts(foot, config);
  acceptSupported(candidates, foot, freeFallFrames(motion, positions), config, dt);
  const std::array<std::vector<unsigned char>*, 2> flags = {&out.left, &out.right};
  markContactFrames(candidates, foot, config, flags);

  filterContactFrames(motion, signals, foot, config, flags, out);
  contactIntervals(foot, out);
  warnOfContactlessFeet(motion, joints, out);
  return out;
}

}  // namespace stepgraph
