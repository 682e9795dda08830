#include "ProceduralGait.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stepgraph::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAnkleHeightM = 0.08;

struct FootPose {
  Eigen::Vector3d ankle;
  Eigen::Vector3d toe;
};

int frameAt(double timeS, double frameTimeS) {
  return static_cast<int>(std::lround(timeS / frameTimeS));
}

FootPose plantedPose(const GaitSpec& spec, const Plant& plant, int frame, bool hasNext) {
  const Eigen::Vector3d toe = plant.ankleM + spec.toeOffsetM;
  Eigen::Vector3d ankle = plant.ankleM;
  const int heelOff = frameAt(spec.heelOffS, spec.frameTimeS);
  if (hasNext && heelOff > 0 && frame > plant.last - heelOff) {
    // Heel-off: the foot rotates about the planted toe, the heel (ankle) rising.
    const double theta =
        spec.heelOffRad * static_cast<double>(frame - (plant.last - heelOff)) / heelOff;
    ankle = toe + Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()) * (plant.ankleM - toe);
  }
  return {ankle, toe};
}

FootPose footPose(const GaitSpec& spec, const std::vector<Plant>& plants, int frame) {
  if (plants.empty()) throw std::invalid_argument("buildGait: a foot has no plants");
  for (size_t i = 0; i < plants.size(); ++i) {
    const Plant& p = plants[i];
    const bool hasNext = i + 1 < plants.size();
    if (frame > p.last) continue;
    if (frame >= p.first || i == 0) return plantedPose(spec, p, frame, hasNext);
    // Swing from the previous plant (as it left it, heel up) to this one.
    const Plant& a = plants[i - 1];
    const FootPose start = plantedPose(spec, a, a.last, true);
    const double tau = static_cast<double>(frame - a.last) / static_cast<double>(p.first - a.last);
    // Leaves at speed (toe-off is quick) and lands softly: a cubic with s'(0) = 1/2, s'(1) = 0.
    const double s = 0.5 * tau + 2.0 * tau * tau - 1.5 * tau * tau * tau;
    Eigen::Vector3d ankle = start.ankle + (p.ankleM - start.ankle) * s;
    ankle.y() += spec.swingLiftM * std::sin(kPi * tau);
    const Eigen::Vector3d offStart = start.toe - start.ankle;
    const Eigen::Vector3d toe = ankle + offStart + (spec.toeOffsetM - offStart) * s;
    return {ankle, toe};
  }
  return plantedPose(spec, plants.back(), plants.back().last, false);
}

Joint makeJoint(const std::string& name, int parent, const Eigen::Vector3d& offset) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.restOffsetM = offset;
  j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  return j;
}

}  // namespace

Motion buildGait(const GaitSpec& spec) {
  Skeleton skeleton;
  skeleton.addJoint(makeJoint(spec.names[0], -1, Eigen::Vector3d::Zero()));
  skeleton.addJoint(makeJoint(spec.names[1], 0, {0.1, -0.87, 0.0}));
  skeleton.addJoint(makeJoint(spec.names[2], 1, spec.toeOffsetM));
  skeleton.addJoint(makeJoint(spec.names[3], 0, {-0.1, -0.87, 0.0}));
  skeleton.addJoint(makeJoint(spec.names[4], 3, spec.toeOffsetM));
  Motion motion(skeleton, spec.frameTimeS, spec.frames);
  motion.source().format = "synthetic";
  motion.source().path = "procedural gait";
  for (int f = 0; f < spec.frames; ++f) {
    const Eigen::Vector3d root = spec.rootM(f * spec.frameTimeS);
    const FootPose left = footPose(spec, spec.left, f);
    const FootPose right = footPose(spec, spec.right, f);
    motion.setLocalTranslationM(f, 0, root);
    motion.setLocalTranslationM(f, 1, left.ankle - root);
    motion.setLocalTranslationM(f, 2, left.toe - left.ankle);
    motion.setLocalTranslationM(f, 3, right.ankle - root);
    motion.setLocalTranslationM(f, 4, right.toe - right.ankle);
  }
  return motion;
}

Gait makeLocomotion(const LocomotionParams& p) {
  Gait gait;
  GaitSpec& spec = gait.spec;
  const double dt = 1.0 / p.fps;
  spec.frameTimeS = dt;
  spec.swingLiftM = p.swingLiftM;
  auto strikeTime = [&](int i) { return p.leadInS + i * p.stepS; };
  for (int i = -2; i <= p.steps + 1; ++i) {
    const Foot foot = (i % 2 == 0) ? Foot::Left : Foot::Right;
    const double t = strikeTime(i);
    Plant plant;
    plant.first = frameAt(t, dt);
    plant.last = frameAt(t + p.stanceS, dt) - 1;
    plant.ankleM = {foot == Foot::Left ? p.halfWidthM : -p.halfWidthM, kAnkleHeightM,
                    p.speedMps * t + p.reachM};
    (foot == Foot::Left ? spec.left : spec.right).push_back(plant);
    if (i >= 0 && i <= p.steps) gait.strikes.push_back({plant.first, foot});
  }
  spec.frames = frameAt(strikeTime(p.steps) + 0.5 * std::min(p.stanceS, p.stepS), dt) + 1;
  spec.rootM = [p](double t) {
    return Eigen::Vector3d(0.0, 0.95 + p.bobM * std::cos(2.0 * kPi * (t - p.leadInS) / p.stepS),
                           p.speedMps * t);
  };
  gait.motion = buildGait(spec);
  return gait;
}

Gait makeJumps(const JumpParams& p) {
  Gait gait;
  GaitSpec& spec = gait.spec;
  const double dt = 1.0 / p.fps;
  spec.frameTimeS = dt;
  spec.swingLiftM = p.heightM;
  const double cycle = p.groundS + p.flightS;
  // Ground phase k spans [k * cycle, k * cycle + groundS); the last one lasts to the end.
  for (int k = 0; k <= p.jumps; ++k) {
    const double start = k * cycle;
    const double end = k == p.jumps ? start + 2.0 * p.groundS : start + p.groundS;
    for (const Foot foot : {Foot::Left, Foot::Right}) {
      Plant plant;
      plant.first = k == 0 ? -10 : frameAt(start, dt);
      plant.last = frameAt(end, dt) - 1;
      plant.ankleM = {foot == Foot::Left ? 0.1 : -0.1, kAnkleHeightM, k * p.forwardM};
      (foot == Foot::Left ? spec.left : spec.right).push_back(plant);
    }
    if (k > 0) gait.strikes.push_back({frameAt(start, dt), Foot::Left});
  }
  spec.frames = frameAt(p.jumps * cycle + 2.0 * p.groundS, dt);
  spec.rootM = [p, cycle](double t) {
    const int k = std::min(static_cast<int>(std::floor(t / cycle)), p.jumps);
    const double inCycle = t - k * cycle;
    double up = 0.0;
    double forward = k * p.forwardM;
    if (k < p.jumps && inCycle >= p.groundS) {
      const double tau = (inCycle - p.groundS) / p.flightS;
      up = 4.0 * p.heightM * tau * (1.0 - tau);
      forward += p.forwardM * (0.5 - 0.5 * std::cos(kPi * tau));
    }
    return Eigen::Vector3d(0.0, 0.95 + up, forward - 0.05);
  };
  gait.motion = buildGait(spec);
  return gait;
}

Gait makeHops(const HopParams& p) {
  Gait gait;
  GaitSpec& spec = gait.spec;
  const double dt = 1.0 / p.fps;
  spec.frameTimeS = dt;
  spec.swingLiftM = p.heightM;
  const double standS = 0.6;
  const double cycle = p.groundS + p.flightS;
  auto groundStart = [&](int k) { return k == 0 ? 0.0 : standS + (k - 1) * cycle + p.flightS; };
  // Left ground phases: standing, then one after each hop.
  for (int k = 0; k <= p.hops; ++k) {
    const double start = groundStart(k);
    const double end = k == 0 ? standS : k == p.hops ? start + 1.0 : start + p.groundS;
    Plant plant;
    plant.first = k == 0 ? -10 : frameAt(start, dt);
    plant.last = frameAt(end, dt) - 1;
    plant.ankleM = {0.1, kAnkleHeightM, k * p.forwardM};
    spec.left.push_back(plant);
    if (k > 0) gait.strikes.push_back({plant.first, Foot::Left});
  }
  spec.frames = frameAt(groundStart(p.hops) + 1.0, dt);
  spec.rootM = [=](double t) {
    double up = 0.0;
    double forward = 0.0;
    for (int k = 1; k <= p.hops; ++k) {
      const double takeoff = groundStart(k) - p.flightS;
      if (t >= groundStart(k)) {
        forward = k * p.forwardM;
      } else if (t >= takeoff) {
        const double tau = (t - takeoff) / p.flightS;
        up = 4.0 * p.heightM * tau * (1.0 - tau);
        forward = (k - 1 + 0.5 - 0.5 * std::cos(kPi * tau)) * p.forwardM;
        break;
      } else {
        break;
      }
    }
    return Eigen::Vector3d(0.0, 0.95 + up, forward - 0.05);
  };
  // The right foot is planted while standing, then held up behind the body: one plant at the
  // start and the rest is a "plant" that follows the root (rebuilt per frame below).
  spec.right.push_back({-10, frameAt(0.3, dt), {-0.1, kAnkleHeightM, 0.0}});
  spec.right.push_back({frameAt(0.5, dt), spec.frames + 10, {-0.1, 0.4, -0.2}});
  gait.motion = buildGait(spec);
  // Held up: from 0.5 s the right foot moves rigidly with the root.
  const int held = frameAt(0.5, dt);
  for (int f = held; f < spec.frames; ++f) {
    const Eigen::Vector3d root = spec.rootM(f * dt);
    const Eigen::Vector3d ankle = root + Eigen::Vector3d(-0.1, -0.55, -0.25);
    gait.motion.setLocalTranslationM(f, 3, ankle - root);
    gait.motion.setLocalTranslationM(f, 4, spec.toeOffsetM);
  }
  return gait;
}

Gait makeStairs(const StairParams& p) {
  Gait gait;
  GaitSpec& spec = gait.spec;
  const double dt = 1.0 / p.fps;
  spec.frameTimeS = dt;
  // A high lift brings the foot down onto the stair steeply, as real feet are placed: a flat
  // approach would hover just above the tread.
  spec.swingLiftM = 0.25;
  const int n = p.stairs;
  const double swingS = 2.0 * p.stepS - p.stanceS;
  auto level = [&](int stair) { return p.down ? n - stair : stair; };  // stair index from the start
  auto strikeTime = [&](int i) { return p.standS + i * p.stepS; };
  auto position = [&](Foot foot, int stair) {
    return Eigen::Vector3d(foot == Foot::Left ? 0.1 : -0.1, kAnkleHeightM + p.riseM * level(stair),
                           p.treadM * stair);
  };
  // Standing plants on the starting level (stair 0).
  spec.right.push_back({-10, frameAt(strikeTime(0) - swingS, dt) - 1, position(Foot::Right, 0)});
  spec.left.push_back({-10, frameAt(strikeTime(1) - swingS, dt) - 1, position(Foot::Left, 0)});
  const int endFrame = frameAt(strikeTime(n) + p.standS, dt) + 1;
  for (int i = 0; i <= n; ++i) {
    const Foot foot = (i % 2 == 0) ? Foot::Right : Foot::Left;
    const int stair = i < n ? i + 1 : n;
    Plant plant;
    plant.first = frameAt(strikeTime(i), dt);
    plant.last = i >= n - 1 ? endFrame + 10 : frameAt(strikeTime(i) + p.stanceS, dt) - 1;
    plant.ankleM = position(foot, stair);
    (foot == Foot::Left ? spec.left : spec.right).push_back(plant);
    gait.strikes.push_back({plant.first, foot});
  }
  spec.frames = endFrame;
  spec.rootM = [=](double t) {
    const double s = std::clamp((t - strikeTime(0)) / p.stepS, 0.0, static_cast<double>(n));
    const double height = p.down ? n - s : s;
    return Eigen::Vector3d(0.0, 0.95 + p.riseM * height, p.treadM * s - 0.1);
  };
  gait.motion = buildGait(spec);
  return gait;
}

}  // namespace stepgraph::test
