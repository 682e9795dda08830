#include "stepgraph/analytics/IkFootLock.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

namespace {

// FK along the path from the root to the leg's ankle only: all the IK reads (the hip's parent,
// hip, knee, ankle). Fills those entries of `pose`, sized for the whole skeleton.
void legPose(const Motion& motion, int frame, const std::vector<int>& path, Pose& pose) {
  const size_t n = static_cast<size_t>(motion.jointCount());
  if (pose.positionsM.size() != n) {
    pose.positionsM.assign(n, Eigen::Vector3d::Zero());
    pose.orientations.assign(n, Eigen::Quaterniond::Identity());
  }
  for (size_t i = 0; i < path.size(); ++i) {
    const int j = path[i];
    const auto uj = static_cast<size_t>(j);
    if (i == 0) {
      pose.positionsM[uj] = motion.localTranslationM(frame, j);
      pose.orientations[uj] = motion.localRotation(frame, j);
    } else {
      const auto up = static_cast<size_t>(path[i - 1]);
      pose.positionsM[uj] =
          pose.positionsM[up] + pose.orientations[up] * motion.localTranslationM(frame, j);
      pose.orientations[uj] = pose.orientations[up] * motion.localRotation(frame, j);
    }
  }
}

std::vector<int> pathToRoot(const Skeleton& skeleton, int joint) {
  std::vector<int> path;
  for (int j = joint; j >= 0; j = skeleton.joint(j).parent) path.insert(path.begin(), j);
  return path;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// How far the pelvis must sink at a frame for a held ankle to be within the reach the knee's
// flexion allows there (its hip-to-ankle distance before the lock): the smallest d >= 0 with
// |target - (hip - d up)| = reach.
double neededDropM(const Eigen::Vector3d& hip, const Eigen::Vector3d& ankle,
                   const Eigen::Vector3d& target, int up) {
  const double reach = (ankle - hip).norm();
  const Eigen::Vector3d r = target - hip;
  const double excess = r.squaredNorm() - reach * reach;
  if (excess <= 0.0) return 0.0;
  const double above = -r[up];  // the hip's height over the target
  const double disc = above * above - excess;
  if (above <= 0.0 || disc < 0.0) return std::numeric_limits<double>::infinity();
  return above - std::sqrt(disc);
}

std::vector<double> pelvisDrop(const std::vector<Eigen::Vector3d>& positions, int joints,
                               const LegChains& legs,
                               const std::vector<Eigen::Vector3d> (&correction)[2],
                               const std::vector<unsigned char> (&active)[2],
                               const std::vector<unsigned char>& leftContact,
                               const std::vector<unsigned char>& rightContact, int up,
                               double frameTimeS, const FootLockOptions& options) {
  const int frames = static_cast<int>(active[0].size());
  std::vector<double> need(static_cast<size_t>(frames), 0.0);
  if (!(options.maxPelvisDropM > 0.0)) return need;
  auto at = [&](int f, int j) -> const Eigen::Vector3d& {
    return positions[static_cast<size_t>(f) * static_cast<size_t>(joints) + static_cast<size_t>(j)];
  };
  bool any = false;
  for (int f = 0; f < frames; ++f) {
    for (size_t side = 0; side < 2; ++side) {
      if (!active[side][static_cast<size_t>(f)]) continue;
      const LegChain& leg = side == 0 ? legs.left : legs.right;
      const Eigen::Vector3d target = at(f, leg.ankle) + correction[side][static_cast<size_t>(f)];
      const double d = std::min(options.maxPelvisDropM,
                                neededDropM(at(f, leg.hip), at(f, leg.ankle), target, up));
      need[static_cast<size_t>(f)] = std::max(need[static_cast<size_t>(f)], d);
      any = any || d > 0.0;
    }
  }
  if (!any) return need;
  // Smooth, and never below the need: the mean over +-h of the maximum over +-h.
  const int h =
      std::max(1, static_cast<int>(std::lround(0.5 * options.pelvisDropWindowS / frameTimeS)));
  std::vector<double> peak(need.size(), 0.0), drop(need.size(), 0.0);
  for (int f = 0; f < frames; ++f) {
    for (int g = std::max(0, f - h); g <= std::min(frames - 1, f + h); ++g)
      peak[static_cast<size_t>(f)] =
          std::max(peak[static_cast<size_t>(f)], need[static_cast<size_t>(g)]);
  }
  for (int f = 0; f < frames; ++f) {
    double sum = 0.0;
    for (int g = f - h; g <= f + h; ++g)
      sum += peak[static_cast<size_t>(std::clamp(g, 0, frames - 1))];
    drop[static_cast<size_t>(f)] = sum / (2 * h + 1);
  }
  // In a flight the body falls freely: the drop there is the straight line between its values at
  // take-off and landing, which adds no curvature to the fall.
  const auto grounded = [&](int f) {
    return (f < static_cast<int>(leftContact.size()) && leftContact[static_cast<size_t>(f)]) ||
           (f < static_cast<int>(rightContact.size()) && rightContact[static_cast<size_t>(f)]);
  };
  for (int f = 0; f < frames;) {
    if (grounded(f)) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < frames && !grounded(g + 1)) ++g;
    const int a = f - 1, b = g + 1;
    const double da =
        a >= 0 ? drop[static_cast<size_t>(a)] : (b < frames ? drop[static_cast<size_t>(b)] : 0.0);
    const double db = b < frames ? drop[static_cast<size_t>(b)] : da;
    for (int k = f; k <= g; ++k) {
      const double t = static_cast<double>(k - a) / (b - a);
      drop[static_cast<size_t>(k)] = da + t * (db - da);
    }
    f = g + 1;
  }
  // A swinging foot must not be lowered into the floor: where a foot swings, the drop stays
  // under its lowest point's clearance over where that foot stands when planted (smoothed from
  // below: the mean over +-h of the minimum over +-h).
  std::vector<double> allowed(need.size(), options.maxPelvisDropM);
  for (size_t side = 0; side < 2; ++side) {
    const LegChain& leg = side == 0 ? legs.left : legs.right;
    const auto& flags = side == 0 ? leftContact : rightContact;
    const auto lowest = [&](int f) {
      double lowM = at(f, leg.ankle)[up];
      for (int j : {leg.toe, leg.toeTip})
        if (j >= 0) lowM = std::min(lowM, at(f, j)[up]);
      return lowM;
    };
    std::vector<double> planted;
    for (int f = 0; f < frames; ++f)
      if (f < static_cast<int>(flags.size()) && flags[static_cast<size_t>(f)])
        planted.push_back(lowest(f));
    if (planted.empty()) continue;
    std::nth_element(planted.begin(),
                     planted.begin() + static_cast<std::ptrdiff_t>(planted.size() / 2),
                     planted.end());
    const double floorM = planted[planted.size() / 2];
    for (int f = 0; f < frames; ++f) {
      if (active[side][static_cast<size_t>(f)]) continue;
      allowed[static_cast<size_t>(f)] =
          std::min(allowed[static_cast<size_t>(f)], std::max(0.0, lowest(f) - floorM));
    }
  }
  std::vector<double> trough(need.size(), 0.0);
  for (int f = 0; f < frames; ++f) {
    trough[static_cast<size_t>(f)] = options.maxPelvisDropM;
    for (int g = std::max(0, f - h); g <= std::min(frames - 1, f + h); ++g)
      trough[static_cast<size_t>(f)] =
          std::min(trough[static_cast<size_t>(f)], allowed[static_cast<size_t>(g)]);
  }
  for (int f = 0; f < frames; ++f) {
    double sum = 0.0;
    for (int g = f - h; g <= f + h; ++g)
      sum += trough[static_cast<size_t>(std::clamp(g, 0, frames - 1))];
    drop[static_cast<size_t>(f)] = std::min(drop[static_cast<size_t>(f)], sum / (2 * h + 1));
  }
  return drop;
}

// Rolls a foot held at `pivotM` (its ball or toes) about the horizontal axis across it until the
// ankle (at pivotM + toAnkleM) is within `reachM` of the hip, by at most maxRollRad, raising the
// heel. Writes the rolled ankle and the roll; leaves them when the ankle is within reach.
void rollFoot(const Eigen::Vector3d& pivotM, const Eigen::Vector3d& toAnkleM,
              const Eigen::Vector3d& hipM, double reachM, int up, double maxRollRad,
              Eigen::Vector3d& ankleTargetM, Eigen::Quaterniond& turn) {
  if ((ankleTargetM - hipM).norm() <= reachM) return;
  Eigen::Vector3d back = toAnkleM;
  back[up] = 0.0;
  if (back.norm() < 1e-6) return;
  const Eigen::Vector3d axis = back.cross(Eigen::Vector3d::Unit(up)).normalized();
  // |pivot + R(theta) v - hip|^2 = |d|^2 + |v|^2 + 2 (C + A cos + B sin), d = pivot - hip.
  const Eigen::Vector3d d = pivotM - hipM;
  const Eigen::Vector3d along = toAnkleM.dot(axis) * axis;
  const Eigen::Vector3d across = toAnkleM - along;
  const double c = d.dot(along), a = d.dot(across), b = d.dot(axis.cross(across));
  const double want = 0.5 * (reachM * reachM - d.squaredNorm() - toAnkleM.squaredNorm()) - c;
  const double amplitude = std::hypot(a, b);
  double theta = maxRollRad;
  if (amplitude > 1e-12 && std::abs(want) <= amplitude) {
    // The smallest positive roll that reaches: theta = phi -/+ acos(want / amplitude).
    const double phi = std::atan2(b, a);
    const double spread = std::acos(std::clamp(want / amplitude, -1.0, 1.0));
    double best = maxRollRad;
    for (double t : {phi - spread, phi + spread}) {
      t = std::remainder(t, 2.0 * M_PI);
      if (t >= 0.0 && t < best) best = t;
    }
    theta = best;
  }
  turn = Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis));
  ankleTargetM = pivotM + turn * toAnkleM;
}

}  // namespace

std::vector<PlantSpan> plantSpans(const std::vector<unsigned char>& contact, Foot foot) {
  std::vector<PlantSpan> out;
  const int n = static_cast<int>(contact.size());
  for (int f = 0; f < n;) {
    if (!contact[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < n && contact[static_cast<size_t>(g + 1)]) ++g;
    out.push_back({foot, f, g});
    f = g + 1;
  }
  return out;
}

std::vector<int> contactPivots(const std::vector<Eigen::Vector3d>& positions, int jointCount,
                               const LegChain& leg, const PlantSpan& interval, int upAxis) {
  const int length = interval.lastFrame - interval.firstFrame + 1;
  std::vector<int> pivots(static_cast<size_t>(std::max(length, 0)), leg.ankle);
  if (leg.toe < 0 || length <= 0) return pivots;
  auto height = [&](int frame, int joint) {
    return positions[static_cast<size_t>(frame) * static_cast<size_t>(jointCount) +
                     static_cast<size_t>(joint)][upAxis];
  };
  // Each point's lift above its own lowest height in the contact (the points sit at different
  // heights above the sole).
  const int chain[3] = {leg.ankle, leg.toe, leg.toeTip};
  const int points = leg.toeTip >= 0 ? 3 : 2;
  double lowest[3];
  for (int i = 0; i < points; ++i) {
    lowest[i] = std::numeric_limits<double>::max();
    for (int f = interval.firstFrame; f <= interval.lastFrame; ++f)
      lowest[i] = std::min(lowest[i], height(f, chain[i]));
  }
  for (int f = interval.firstFrame; f <= interval.lastFrame; ++f) {
    // A 1 cm margin: a flat foot (all points near their lowest) keeps the ankle, so noise cannot
    // flip the pivot back and forth; a real heel-off lifts the heel by several cm.
    int pivot = 0;
    while (pivot + 1 < points && height(f, chain[pivot]) - lowest[pivot] >
                                     height(f, chain[pivot + 1]) - lowest[pivot + 1] + 0.01)
      ++pivot;
    pivots[static_cast<size_t>(f - interval.firstFrame)] = chain[pivot];
  }
  return pivots;
}

FootLockReport lockFeet(Motion& motion, const LegChains& legs,
                        const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options) {
  return lockFeet(motion, computeAllPositions(motion), legs, leftContact, rightContact, options);
}

FootLockReport lockFeet(Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                        const LegChains& legs, const std::vector<unsigned char>& leftContact,
                        const std::vector<unsigned char>& rightContact,
                        const FootLockOptions& options,
                        const std::vector<Eigen::Vector3d>* plantReference,
                        const std::vector<double>* groundLevelM) {
  FootLockReport report;
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  if (frames == 0) return report;
  const int up = static_cast<int>(motion.upAxis());
  const int releaseFrames =
      std::max(1, static_cast<int>(std::lround(options.releaseS / motion.frameTimeS())));
  const int landingFrames =
      std::max(1, static_cast<int>(std::lround(options.landingS / motion.frameTimeS())));
  // Positions before any change: the two legs are independent (IK touches hip, knee and ankle
  // of one leg), so one FK pass serves both.
  auto position = [&](int frame, int joint) -> const Eigen::Vector3d& {
    return positions[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
                     static_cast<size_t>(joint)];
  };
  // Where feet are planted: the reference motion's positions where given.
  const std::vector<Eigen::Vector3d>& plantPositions =
      plantReference && plantReference->size() == positions.size() ? *plantReference : positions;
  auto plant = [&](int frame, int joint) -> const Eigen::Vector3d& {
    return plantPositions[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
                          static_cast<size_t>(joint)];
  };
  auto horizontal = [up](Eigen::Vector3d v) {
    v[up] = 0.0;
    return v;
  };

  // Horizontal ankle correction per frame and foot: zero outside contacts, arrivals and releases.
  std::vector<Eigen::Vector3d> correction[2];
  std::vector<unsigned char> active[2];
  std::vector<int> heldPivot[2];  // per frame the pivot held (-1: none)
  std::vector<unsigned char>(&held)[2] = report.held;
  for (Foot foot : {Foot::Left, Foot::Right}) {
    const size_t side = foot == Foot::Left ? 0 : 1;
    const LegChain& leg = legs[foot];
    const auto& flags = foot == Foot::Left ? leftContact : rightContact;
    correction[side].assign(static_cast<size_t>(frames), Eigen::Vector3d::Zero());
    active[side].assign(static_cast<size_t>(frames), 0);
    heldPivot[side].assign(static_cast<size_t>(frames), -1);
    if (static_cast<int>(flags.size()) != frames) continue;
    held[side] = flags;
    // Two contacts of a foot with no time to swing between them are one: the foot never left
    // (two clips disagree at a seam about where it is), so it stays where it was planted.
    const int minSwingFrames =
        static_cast<int>(std::lround(options.minSwingS / motion.frameTimeS()));
    std::vector<PlantSpan> intervals;
    for (const PlantSpan& s : plantSpans(flags, foot)) {
      if (!intervals.empty() && s.firstFrame - intervals.back().lastFrame - 1 < minSwingFrames) {
        for (int f = intervals.back().lastFrame + 1; f < s.firstFrame; ++f)
          held[side][static_cast<size_t>(f)] = 1;
        intervals.back().lastFrame = s.lastFrame;
      } else {
        intervals.push_back(s);
      }
    }
    report.contacts += static_cast<int>(intervals.size());
    Eigen::Vector3d carried = Eigen::Vector3d::Zero();  // correction still fading from before
    int lastEnd = -1;
    for (const PlantSpan& interval : intervals) {
      // Whatever is still fading in carries into the new contact, keeping the foot continuous.
      if (lastEnd >= 0 && interval.firstFrame - lastEnd < releaseFrames) {
        carried = correction[side][static_cast<size_t>(std::max(lastEnd, interval.firstFrame - 1))];
      } else {
        carried.setZero();
      }
      // The pivots of the clip itself (its own heights, before any seam offset).
      const std::vector<int> pivots = contactPivots(plantPositions, joints, leg, interval, up);
      // The foot is planted where its first pivot comes to rest (its stillest frame), not where
      // the contact begins: a detected contact often starts while the heel still slides in
      // (4-5 cm in Bandai's walks), and holding the foot there left the leg short of it for the
      // whole stance.
      const int firstPivot = pivots.front();
      int settled = interval.firstFrame;
      double stillest = std::numeric_limits<double>::max();
      // Looked for in the contact's first settleS only: a heel slides in right after the strike,
      // and a foot that still sweeps along later is not settling but mis-flagged.
      const int settleEnd = interval.firstFrame +
                            static_cast<int>(std::lround(options.settleS / motion.frameTimeS()));
      for (int f = interval.firstFrame;
           f <= std::min(interval.lastFrame, settleEnd) &&
           pivots[static_cast<size_t>(f - interval.firstFrame)] == firstPivot;
           ++f) {
        const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
        const double speed =
            (horizontal(plant(b, firstPivot)) - horizontal(plant(a, firstPivot))).norm() /
            std::max(1, b - a);
        if (speed < stillest - 1e-12) {
          stillest = speed;
          settled = f;
        }
      }
      // Let go where the foot is already leaving: a detected contact may end a few frames after
      // the toe-off, and holding a foot that moves at a swing's speed asks the leg to reach
      // further than it can.
      int holdEnd = interval.lastFrame;
      const auto pivotSpeedMps = [&](int f) {
        const int j = pivots[static_cast<size_t>(f - interval.firstFrame)];
        const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
        return (horizontal(position(b, j)) - horizontal(position(a, j))).norm() /
               (std::max(1, b - a) * motion.frameTimeS());
      };
      while (holdEnd > settled && pivotSpeedMps(holdEnd) > options.leavingSpeedMps) --holdEnd;
      Eigen::Vector3d c = carried;
      int pivotJoint = -1;
      Eigen::Vector3d lockM = Eigen::Vector3d::Zero();
      // Held from where it settles; before, the foot arrives (blended in below).
      for (int f = settled; f <= holdEnd; ++f) {
        const int p = pivots[static_cast<size_t>(f - interval.firstFrame)];
        if (p != pivotJoint) {
          // A later pivot is held where it was on the previous, corrected frame (the foot is
          // rigid, so the handover from heel to ball does not move it).
          lockM =
              pivotJoint < 0 ? horizontal(plant(settled, p)) : horizontal(position(f - 1, p)) + c;
          pivotJoint = p;
        }
        c = lockM - horizontal(position(f, p));
        // Never lower than its own clip has it (a seam's offset may have sunk the leg).
        c[up] = std::max(0.0, plant(f, p)[up] - position(f, p)[up]);
        correction[side][static_cast<size_t>(f)] = c;
        active[side][static_cast<size_t>(f)] = 1;
        heldPivot[side][static_cast<size_t>(f)] = p;
      }
      // Arrival: over the landingS before the foot settles, its pivot moves from where it is
      // (with whatever still fades out from the last contact) to the plant with a smooth weight,
      // so it arrives there with no speed left instead of stopping dead in a frame.
      // The further the foot has to go, the longer it takes: a smoothstep over T moves it by
      // d with a peak acceleration of 6 d / T^2, kept under arrivalMaxAccelerationMps2.
      const Eigen::Vector3d plantM = horizontal(plant(settled, firstPivot));
      const double gapM = (plantM - horizontal(position(settled, firstPivot))).norm();
      const int arrivalFrames = std::max(
          landingFrames,
          static_cast<int>(
              std::ceil(std::sqrt(6.0 * gapM / std::max(options.arrivalMaxAccelerationMps2, 1e-6)) /
                        motion.frameTimeS())));
      for (int k = 1; k <= arrivalFrames && settled - k >= 0; ++k) {
        const int f = settled - k;
        if (f < interval.firstFrame && flags[static_cast<size_t>(f)]) break;
        const double w = smoothstep(1.0 - static_cast<double>(k) / arrivalFrames);
        const Eigen::Vector3d toPlant = plantM - horizontal(position(f, firstPivot));
        Eigen::Vector3d& cf = correction[side][static_cast<size_t>(f)];
        cf = (1.0 - w) * cf + w * toPlant;
        active[side][static_cast<size_t>(f)] = 1;
      }
      for (int f = interval.firstFrame; f < settled; ++f) held[side][static_cast<size_t>(f)] = 0;
      // Release: fade the last correction out after the hold.
      const int end = holdEnd;
      for (size_t f = static_cast<size_t>(holdEnd) + 1;
           f <= static_cast<size_t>(interval.lastFrame); ++f)
        held[side][f] = 0;
      for (int k = 1; k <= releaseFrames && end + k < frames; ++k) {
        const size_t f = static_cast<size_t>(end + k);
        if (end + k > interval.lastFrame && flags[f]) break;
        correction[side][f] = c * (1.0 - smoothstep(static_cast<double>(k) / releaseFrames));
        active[side][f] = 1;
      }
      lastEnd = interval.lastFrame;
    }
  }

  // The pelvis sinks where a held foot is further from the hip than the knee's own flexion
  // reaches (a longer stride is taken lower), so the knee does not have to straighten.
  const std::vector<double> drop =
      pelvisDrop(positions, joints, legs, correction, active, leftContact, rightContact, up,
                 motion.frameTimeS(), options);
  for (int f = 0; f < frames; ++f) {
    Eigen::Vector3d root = motion.localTranslationM(f, 0);
    root[up] -= drop[static_cast<size_t>(f)];
    motion.setLocalTranslationM(f, 0, root);
    report.maxPelvisDropCm = std::max(report.maxPelvisDropCm, 100.0 * drop[static_cast<size_t>(f)]);
  }

  // A foot that is not held must not pass through the floor (a seam's decaying offset can swing
  // a leg lower than either clip did): it is lifted by its depth below the ground, smoothed.
  std::vector<double> lift[2];
  for (size_t side = 0; side < 2; ++side) {
    lift[side].assign(static_cast<size_t>(frames), 0.0);
    if (!groundLevelM || static_cast<int>(groundLevelM->size()) != frames) continue;
    const LegChain& leg = side == 0 ? legs.left : legs.right;
    std::vector<double> depth(static_cast<size_t>(frames), 0.0);
    bool any = false;
    for (int f = 0; f < frames; ++f) {
      if (heldPivot[side][static_cast<size_t>(f)] >= 0) continue;
      double lowest = position(f, leg.ankle)[up];
      if (leg.toe >= 0) lowest = std::min(lowest, position(f, leg.toe)[up]);
      const double d =
          (*groundLevelM)[static_cast<size_t>(f)] - (lowest - drop[static_cast<size_t>(f)]);
      depth[static_cast<size_t>(f)] = std::max(0.0, d);
      any = any || d > 0.0;
    }
    if (!any) continue;
    const int h = std::max(1, releaseFrames / 2);
    std::vector<double> peak(depth.size(), 0.0);
    for (int f = 0; f < frames; ++f)
      for (int g = std::max(0, f - h); g <= std::min(frames - 1, f + h); ++g)
        peak[static_cast<size_t>(f)] =
            std::max(peak[static_cast<size_t>(f)], depth[static_cast<size_t>(g)]);
    for (int f = 0; f < frames; ++f) {
      double sum = 0.0;
      for (int g = f - h; g <= f + h; ++g)
        sum += peak[static_cast<size_t>(std::clamp(g, 0, frames - 1))];
      // Held frames keep their own height rule (never below their clip's).
      lift[side][static_cast<size_t>(f)] =
          heldPivot[side][static_cast<size_t>(f)] >= 0 ? 0.0 : sum / (2 * h + 1);
    }
  }

  for (Foot foot : {Foot::Left, Foot::Right}) {
    const size_t side = foot == Foot::Left ? 0 : 1;
    const LegChain& leg = legs[foot];
    Pose pose;
    Eigen::Vector3d bendAxis = Eigen::Vector3d::UnitX();
    const std::vector<int> path = pathToRoot(motion.skeleton(), leg.ankle);
    for (int f = 0; f < frames; ++f) {
      const double raise = lift[side][static_cast<size_t>(f)];
      if (!active[side][static_cast<size_t>(f)] && !(raise > 0.0)) continue;
      legPose(motion, f, path, pose);
      // The target is where the ankle was before the lock moved anything, corrected.
      Eigen::Vector3d target = position(f, leg.ankle) + correction[side][static_cast<size_t>(f)];
      target[up] += raise;
      Eigen::Quaterniond footTurn = Eigen::Quaterniond::Identity();
      const int pivot = heldPivot[side][static_cast<size_t>(f)];
      // Held and out of the knee's reach: the foot rolls (further) over its ball or toes, the
      // heel rising as at push-off, by up to maxRollDeg; a foot held on its heel lifts it.
      const int roll = pivot == leg.ankle ? leg.toe : pivot;
      if (pivot >= 0 && roll >= 0) {
        const Eigen::Vector3d rollAt =
            target - footTurn * (position(f, leg.ankle) - position(f, roll));
        Eigen::Quaterniond rollTurn = Eigen::Quaterniond::Identity();
        rollFoot(rollAt, target - rollAt, pose.positionsM[static_cast<size_t>(leg.hip)],
                 (pose.positionsM[static_cast<size_t>(leg.ankle)] -
                  pose.positionsM[static_cast<size_t>(leg.hip)])
                     .norm(),
                 up, options.maxRollDeg * kDegToRad, target, rollTurn);
        footTurn = rollTurn * footTurn;
      }
      const IkResult r = solveTwoBoneIk(motion, f, pose, leg, target, bendAxis, footTurn);
      // The lock's targets are the held frames' (arrivals and releases ease in and out of them;
      // a swinging foot that falls short of its eased target is not a foot off its plant).
      if (pivot < 0) continue;
      ++report.lockedFrames;
      // Within 2 mm is reached: marker noise is larger, and the written file rounds further.
      if (!r.reached && r.residualM > 0.002) {
        ++report.unreachedFrames;
        report.misses.push_back({foot, f, 100.0 * r.residualM, r.why});
      }
      report.maxResidualCm = std::max(report.maxResidualCm, 100.0 * r.residualM);
    }
  }
  // What is held is what stays put: at a contact's end the foot pitches over its toes, and where
  // a target was out of reach the foot slips; from where its pivot (as the skating measure finds
  // it on the locked motion) has left its plant by more than holdToleranceM the foot is not
  // reported as held (the misses say where and why).
  if (options.holdToleranceM > 0.0) {
    const std::vector<Eigen::Vector3d> locked = computeAllPositions(motion);
    auto lockedAt = [&](int frame, int joint) -> const Eigen::Vector3d& {
      return locked[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
                    static_cast<size_t>(joint)];
    };
    for (size_t side = 0; side < 2; ++side) {
      if (held[side].size() != static_cast<size_t>(frames)) continue;
      const LegChain& leg = side == 0 ? legs.left : legs.right;
      for (const PlantSpan& span : plantSpans(held[side], side == 0 ? Foot::Left : Foot::Right)) {
        const std::vector<int> pivots = contactPivots(locked, joints, leg, span, up);
        int pivot = -1, lastGood = span.lastFrame;
        Eigen::Vector3d plantM = Eigen::Vector3d::Zero();
        for (int f = span.firstFrame; f <= span.lastFrame; ++f) {
          const int j = pivots[static_cast<size_t>(f - span.firstFrame)];
          if (j != pivot) {
            plantM = horizontal(lockedAt(pivot < 0 ? f : f - 1, j));
            pivot = j;
          }
          if ((horizontal(lockedAt(f, j)) - plantM).norm() > options.holdToleranceM) {
            lastGood = f - 1;
            break;
          }
        }
        for (int f = lastGood + 1; f <= span.lastFrame; ++f) held[side][static_cast<size_t>(f)] = 0;
      }
    }
  }
  return report;
}

}  // namespace stepgraph
