#include "stepgraph/analytics/MotionQuality.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

namespace {

// Frame-major world positions with the accessors every measure needs.
struct Positions {
  const std::vector<Eigen::Vector3d>& all;
  int joints;
  const Eigen::Vector3d& at(int frame, int joint) const {
    return all[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
               static_cast<size_t>(joint)];
  }
};

double wrapRad(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

// Unwraps in place so that consecutive values never differ by more than pi.
void unwrap(std::vector<double>& angles) {
  for (size_t i = 1; i < angles.size(); ++i)
    angles[i] = angles[i - 1] + wrapRad(angles[i] - angles[i - 1]);
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const size_t at = std::min(values.size() - 1, static_cast<size_t>(p * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at), values.end());
  return values[at];
}

double horizontalDistance(Eigen::Vector3d a, Eigen::Vector3d b, int up) {
  a[up] = 0.0;
  b[up] = 0.0;
  return (a - b).norm();
}

// Mean horizontal root speed over frames [first, last] (path length / time).
double rootSpeedMps(const Positions& p, int root, int first, int last, int up, double dt) {
  if (last <= first) return 0.0;
  double pathM = 0.0;
  for (int f = first + 1; f <= last; ++f)
    pathM += horizontalDistance(p.at(f, root), p.at(f - 1, root), up);
  return pathM / ((last - first) * dt);
}

void measureFlights(const TakeSteps& steps, const Positions& p, int root, int up, double dt,
                    const QualityOptions& options, MotionQuality& q) {
  for (const FlightPhase& flight : steps.flights) {
    FlightQuality f;
    f.firstFrame = flight.first;
    f.lastFrame = flight.last;
    f.durationS = (flight.last - flight.first + 1) * dt;
    if (f.durationS >= options.minFlightFitS - 1e-9) {
      // The frames at either end may still be the push-off's or already the landing's (the
      // detector's slack): the parabola is fitted to the flight inside them.
      const int trim = std::max(0, static_cast<int>(std::lround(options.flightTrimS / dt)));
      std::vector<double> heights;
      for (int g = flight.first + trim; g <= flight.last - trim; ++g)
        heights.push_back(p.at(g, root)[up]);
      f.gravityMps2 = fitFlightGravityMps2(heights, dt, &f.fitRmsM);
    }
    q.flights.push_back(f);
  }
}

// Heading drift, path turn and facing against travel, from the hip line and the root path, both
// smoothed over options.headingWindowS (shrinking at the ends of the motion).
void measureHeading(const Motion& motion, const Positions& p, const LegChains* legs, int root,
                    const QualityOptions& options, MotionQuality& q) {
  const int frames = motion.frameCount();
  const GroundAxes axes(motion.upAxis());
  const double dt = motion.frameTimeS();
  std::vector<double> heading(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    if (legs) {
      heading[static_cast<size_t>(f)] =
          hipLineHeadingRad(p.at(f, legs->left.hip), p.at(f, legs->right.hip), motion.upAxis());
    } else {
      Eigen::Vector3d position;
      Eigen::Quaterniond orientation;
      chainPose(motion, f, {0}, position, orientation);
      heading[static_cast<size_t>(f)] = headingRad(orientation, axes);
    }
  }
  unwrap(heading);
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * options.headingWindowS / dt)));
  std::vector<double> prefix(static_cast<size_t>(frames) + 1, 0.0);
  for (int f = 0; f < frames; ++f)
    prefix[static_cast<size_t>(f) + 1] =
        prefix[static_cast<size_t>(f)] + heading[static_cast<size_t>(f)];
  std::vector<double> smooth(static_cast<size_t>(frames));
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (int f = 0; f < frames; ++f) {
    const int a = std::max(0, f - half), b = std::min(frames - 1, f + half);
    smooth[static_cast<size_t>(f)] =
        (prefix[static_cast<size_t>(b) + 1] - prefix[static_cast<size_t>(a)]) / (b - a + 1);
    lo = std::min(lo, smooth[static_cast<size_t>(f)]);
    hi = std::max(hi, smooth[static_cast<size_t>(f)]);
  }
  q.headingDriftDeg = frames > 0 ? (hi - lo) * kRadToDeg : 0.0;

  std::vector<double> travel;
  double worst = 0.0;
  for (int f = 0; f < frames; ++f) {
    const int a = std::max(0, f - half), b = std::min(frames - 1, f + half);
    if (b - a < half) continue;  // less than half a window: the direction is not a stride's
    Eigen::Vector3d d = p.at(b, root) - p.at(a, root);
    d[axes.up] = 0.0;
    if (d.norm() / ((b - a) * dt) < options.travelMinMps) continue;
    const double angle = std::atan2(d[axes.lateral], d[axes.forward]);
    travel.push_back(travel.empty() ? angle : travel.back() + wrapRad(angle - travel.back()));
    worst = std::max(worst, std::abs(wrapRad(smooth[static_cast<size_t>(f)] - angle)));
  }
  if (!travel.empty()) {
    const auto [mn, mx] = std::minmax_element(travel.begin(), travel.end());
    q.pathTurnDeg = (*mx - *mn) * kRadToDeg;
  }
  q.maxFacingVsTravelDeg = worst * kRadToDeg;
}

// Hands, fingers and toes: their captured rotations are noisy and flick (CMU 104_56's toes reach
// 800 m/s^2 at the 99th percentile against 240 at the ankle), so they would decide both the seams
// and the interior. The wrist's and the ankle's parents carry the limbs' own motion.
bool isNoisyExtremity(const Joint& joint) {
  std::string n = joint.name;
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* part : {"thumb", "finger", "index", "hand", "toe"}) {
    if (n.find(part) != std::string::npos) return true;
  }
  return false;
}

// Seam roughness: per frame the largest acceleration (and jerk) of a body joint relative to the
// root; at each seam the largest within options.seamFrames of it, against the interior's 99th
// percentile.
void measureSeams(const Motion& motion, const Positions& p, int root,
                  const QualityExpectations& expect, const QualityOptions& options,
                  MotionQuality& q) {
  const int frames = motion.frameCount();
  const double dt = motion.frameTimeS();
  std::vector<int> body;
  for (int j = 0; j < motion.jointCount(); ++j) {
    const Joint& joint = motion.skeleton().joint(j);
    if (j != root && !joint.isEndSite && !isNoisyExtremity(joint)) body.push_back(j);
  }
  if (body.empty() || frames < 5) return;
  auto rel = [&](int f, int j) -> Eigen::Vector3d { return p.at(f, j) - p.at(f, root); };
  std::vector<double> accel(static_cast<size_t>(frames), 0.0),
      jerk(static_cast<size_t>(frames), 0.0);
  std::vector<int> accelJoint(static_cast<size_t>(frames), -1);
  for (int f = 1; f + 1 < frames; ++f) {
    for (int j : body) {
      const double a = (rel(f + 1, j) - 2.0 * rel(f, j) + rel(f - 1, j)).norm() / (dt * dt);
      if (a > accel[static_cast<size_t>(f)]) {
        accel[static_cast<size_t>(f)] = a;
        accelJoint[static_cast<size_t>(f)] = j;
      }
      if (f + 2 < frames) {
        const double k =
            (rel(f + 2, j) - 3.0 * rel(f + 1, j) + 3.0 * rel(f, j) - rel(f - 1, j)).norm() /
            (dt * dt * dt);
        jerk[static_cast<size_t>(f)] = std::max(jerk[static_cast<size_t>(f)], k);
      }
    }
  }
  const int near = std::max(0, options.seamFrames);
  std::vector<unsigned char> seamy(static_cast<size_t>(frames), 0);
  for (int s : expect.seamFrames) {
    for (int f = s - near - 1; f <= s + near + 1; ++f)
      if (f >= 0 && f < frames) seamy[static_cast<size_t>(f)] = 1;
  }
  std::vector<double> interiorA, interiorJ;
  for (int f = 1; f + 2 < frames; ++f) {
    if (seamy[static_cast<size_t>(f)]) continue;
    interiorA.push_back(accel[static_cast<size_t>(f)]);
    interiorJ.push_back(jerk[static_cast<size_t>(f)]);
  }
  q.interiorAccelerationP99Mps2 = percentile(interiorA, 0.99);
  q.interiorJerkP99Mps3 = percentile(interiorJ, 0.99);
  for (int s : expect.seamFrames) {
    if (s < 0 || s >= frames) continue;
    SeamQuality seam;
    seam.frame = s;
    int worstJoint = -1;
    for (int f = std::max(1, s - near); f <= std::min(frames - 2, s + near); ++f) {
      if (accel[static_cast<size_t>(f)] > seam.accelerationMps2) {
        seam.accelerationMps2 = accel[static_cast<size_t>(f)];
        worstJoint = accelJoint[static_cast<size_t>(f)];
      }
      seam.jerkMps3 = std::max(seam.jerkMps3, jerk[static_cast<size_t>(f)]);
    }
    if (worstJoint >= 0) seam.joint = motion.skeleton().joint(worstJoint).name;
    seam.accelerationRatio = q.interiorAccelerationP99Mps2 > 0.0
                                 ? seam.accelerationMps2 / q.interiorAccelerationP99Mps2
                                 : 0.0;
    seam.jerkRatio = q.interiorJerkP99Mps3 > 0.0 ? seam.jerkMps3 / q.interiorJerkP99Mps3 : 0.0;
    q.maxSeamAccelerationRatio = std::max(q.maxSeamAccelerationRatio, seam.accelerationRatio);
    q.maxSeamJerkRatio = std::max(q.maxSeamJerkRatio, seam.jerkRatio);
    q.seams.push_back(seam);
  }
}

std::vector<unsigned char> spanFlags(const std::vector<PlantSpan>& spans, Foot foot, int frames) {
  std::vector<unsigned char> flags(static_cast<size_t>(frames), 0);
  for (const PlantSpan& s : spans) {
    if (s.foot != foot) continue;
    for (int f = std::max(0, s.firstFrame); f <= std::min(frames - 1, s.lastFrame); ++f)
      flags[static_cast<size_t>(f)] = 1;
  }
  return flags;
}

void measureKnees(const Positions& p, const LegChains& legs, int frames,
                  const std::vector<PlantSpan>& planted, MotionQuality& q) {
  for (Foot foot : {Foot::Left, Foot::Right}) {
    const LegChain& leg = legs[foot];
    KneeQuality& k = foot == Foot::Left ? q.leftKnee : q.rightKnee;
    k.minFlexionDeg = k.minPlantedFlexionDeg = 180.0;
    k.maxFlexionDeg = 0.0;
    const std::vector<unsigned char> flags = spanFlags(planted, foot, frames);
    for (int f = 0; f < frames; ++f) {
      const double flex = kneeFlexionDeg(p.at(f, leg.hip), p.at(f, leg.knee), p.at(f, leg.ankle));
      k.minFlexionDeg = std::min(k.minFlexionDeg, flex);
      k.maxFlexionDeg = std::max(k.maxFlexionDeg, flex);
      if (flags[static_cast<size_t>(f)])
        k.minPlantedFlexionDeg = std::min(k.minPlantedFlexionDeg, flex);
    }
  }
}

// Per planted frame, how far the foot's pivot is from where it was planted: the pivot as the
// skating measure defines it (contactPivots: ankle while the heel is down, ball after heel-off,
// toes last), found on this motion's own heights; a new pivot's plant is where it was the frame
// before it took over.
void measureLock(const std::vector<Eigen::Vector3d>& all, const Positions& p, const LegChains& legs,
                 int joints, int up, const std::vector<PlantSpan>& spans,
                 const QualityOptions& options, MotionQuality& q) {
  for (const PlantSpan& span : spans) {
    const LegChain& leg = legs[span.foot];
    const std::vector<int> pivots = contactPivots(all, joints, leg, span, up);
    int pivot = -1;
    Eigen::Vector3d plant = Eigen::Vector3d::Zero();
    for (int f = span.firstFrame; f <= span.lastFrame; ++f) {
      const int j = pivots[static_cast<size_t>(f - span.firstFrame)];
      if (j != pivot) {
        plant = p.at(pivot < 0 ? f : f - 1, j);
        pivot = j;
      }
      const double deviationM = horizontalDistance(p.at(f, j), plant, up);
      ++q.lock.plantedFrames;
      q.lock.maxDeviationCm = std::max(q.lock.maxDeviationCm, 100.0 * deviationM);
      if (deviationM > options.lockToleranceM) {
        ++q.lock.missedFrames;
        q.lock.misses.push_back({span.foot, f, 100.0 * deviationM});
      }
    }
  }
}

void measureSteps(const TakeSteps& detected, const Positions& p, int root, int up, double dt,
                  const QualityExpectations& expect, MotionQuality& q) {
  for (size_t i = 0; i < expect.steps.size(); ++i) {
    const auto& want = expect.steps[i];
    StepSpeedQuality s;
    s.index = static_cast<int>(i);
    s.startFrame = want.startFrame;
    s.endFrame = want.endFrame;
    s.wantedMps = want.wantedMps;
    const int length = want.endFrame - want.startFrame;
    int bestOverlap = 0;
    const Step* best = nullptr;
    for (const Step& d : detected.steps) {
      const int overlap =
          std::min(d.endFrame, want.endFrame) - std::max(d.startFrame, want.startFrame);
      if (overlap > bestOverlap) {
        bestOverlap = overlap;
        best = &d;
      }
    }
    if (best && length > 0 && 2 * bestOverlap >= length &&
        2 * bestOverlap >= best->endFrame - best->startFrame) {
      s.redetected = true;
      s.achievedMps = best->speedMps;
      s.redetectedStart = best->startFrame;
      s.redetectedEnd = best->endFrame;
    } else {
      const int last = std::min(want.endFrame, q.frames - 1);
      s.achievedMps = rootSpeedMps(p, root, std::max(0, want.startFrame), last, up, dt);
    }
    q.steps.push_back(s);
  }
}

EndQuality measureEnd(const Positions& p, const FootContacts& contacts, int root, int up, double dt,
                      int frames, double windowS, bool atStart) {
  EndQuality e;
  const int n = std::min(frames - 1, std::max(1, static_cast<int>(std::lround(windowS / dt))));
  e.windowS = n * dt;
  const int first = atStart ? 0 : frames - 1 - n;
  const int last = first + n;
  e.meanSpeedMps = rootSpeedMps(p, root, first, last, up, dt);
  for (int f = first + 1; f <= last; ++f)
    e.maxSpeedMps =
        std::max(e.maxSpeedMps, horizontalDistance(p.at(f, root), p.at(f - 1, root), up) / dt);
  e.bothFeetDown = true;
  for (int f = first; f <= last; ++f) {
    const size_t i = static_cast<size_t>(f);
    if (i >= contacts.left.size() || i >= contacts.right.size() || !contacts.left[i] ||
        !contacts.right[i])
      e.bothFeetDown = false;
  }
  return e;
}

}  // namespace

double MotionQuality::minKneeFlexionDeg() const {
  return std::min(leftKnee.minFlexionDeg, rightKnee.minFlexionDeg);
}

double MotionQuality::minPlantedKneeFlexionDeg() const {
  return std::min(leftKnee.minPlantedFlexionDeg, rightKnee.minPlantedFlexionDeg);
}

std::optional<double> MotionQuality::minFlightGravityMps2() const {
  std::optional<double> out;
  for (const FlightQuality& f : flights)
    if (f.gravityMps2) out = out ? std::min(*out, *f.gravityMps2) : *f.gravityMps2;
  return out;
}

std::optional<double> MotionQuality::maxFlightGravityMps2() const {
  std::optional<double> out;
  for (const FlightQuality& f : flights)
    if (f.gravityMps2) out = out ? std::max(*out, *f.gravityMps2) : *f.gravityMps2;
  return out;
}

MotionQuality measureMotionQuality(const Motion& motion, const QualityExpectations& expect,
                                   const QualityOptions& options) {
  if (motion.frameCount() < 3 || !(motion.frameTimeS() > 0.0)) {
    throw std::invalid_argument("the motion has fewer than 3 frames: nothing to measure");
  }
  MotionQuality q;
  q.frames = motion.frameCount();
  q.frameTimeS = motion.frameTimeS();
  const double dt = motion.frameTimeS();
  const int up = static_cast<int>(motion.upAxis());
  const int joints = motion.jointCount();
  const std::vector<Eigen::Vector3d> all = computeAllPositions(motion);
  const Positions p{all, joints};
  // Contacts, steps and flights by the project's detector, on this motion alone.
  const TakeSteps detected = detectSteps(motion, all, options.steps);
  for (const std::string& w : detected.warnings) q.warnings.push_back("step detection: " + w);
  const int root = detected.rootJoint;
  q.rootJoint = root;
  q.redetectedSteps = static_cast<int>(detected.steps.size());
  const std::optional<LegChains> legs = findLegChains(motion.skeleton());

  measureFlights(detected, p, root, up, dt, options, q);
  measureHeading(motion, p, legs ? &*legs : nullptr, root, options, q);
  measureSeams(motion, p, root, expect, options, q);
  if (legs) {
    std::vector<PlantSpan> planted = expect.plantedSpans;
    if (planted.empty()) {
      q.lock.fromRedetectedContacts = true;
      for (Foot foot : {Foot::Left, Foot::Right}) {
        for (const PlantSpan& s : plantSpans(detected.contacts.flags(foot), foot))
          planted.push_back(s);
      }
    }
    measureKnees(p, *legs, q.frames, planted, q);
    measureLock(all, p, *legs, joints, up, planted, options, q);
    q.skating =
        measureContactSlides(motion, all, *legs, detected.contacts.left, detected.contacts.right);
    for (const ContactSlide& c : q.skating) {
      q.meanSkatingCm += c.slideCm;
      q.maxSkatingCm = std::max(q.maxSkatingCm, c.slideCm);
    }
    if (!q.skating.empty()) q.meanSkatingCm /= static_cast<double>(q.skating.size());
  } else {
    q.warnings.push_back(
        "no hip-knee-ankle chains found by name: knees, foot lock and skating "
        "are not measured");
  }
  measureSteps(detected, p, root, up, dt, expect, q);
  q.start = measureEnd(p, detected.contacts, root, up, dt, q.frames, options.endWindowS, true);
  q.end = measureEnd(p, detected.contacts, root, up, dt, q.frames, options.endWindowS, false);
  return q;
}

}  // namespace stepgraph
