#include "SynthFixtures.h"

#include <algorithm>
#include <cmath>

namespace stepgraph::test {

namespace {

const std::vector<Channel> kSix = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
const std::vector<Channel> kThree = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};

constexpr double kThighM = 0.45, kShankM = 0.45, kAnkleHeightM = 0.08;

int addJoint(Skeleton& s, const std::string& name, int parent, Eigen::Vector3d offset,
             bool endSite = false) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.restOffsetM = offset;
  j.isEndSite = endSite;
  if (!endSite) j.channels = parent < 0 ? kSix : kThree;
  return s.addJoint(j);
}

}  // namespace

GaitSpec walkSpec(double speedMps) {
  GaitSpec s;
  s.speedMps = speedMps;
  s.stepS = std::min(0.55, 0.66 / speedMps);
  s.dutyFactor = 0.6;
  return s;
}

GaitSpec runSpec(double speedMps) {
  GaitSpec s;
  s.speedMps = speedMps;
  s.stepS = 0.3;
  s.dutyFactor = std::min(0.45, 0.72 / (speedMps * 2.0 * s.stepS));
  s.pelvisHeightM = 0.85;
  return s;
}

Skeleton bipedSkeleton() {
  Skeleton s;
  const int hips = addJoint(s, "Hips", -1, {0, 0, 0});
  for (int side = 0; side < 2; ++side) {
    const std::string p = side == 0 ? "Left" : "Right";
    const double x = side == 0 ? 0.1 : -0.1;
    const int up = addJoint(s, p + "UpLeg", hips, {x, 0, 0});
    const int leg = addJoint(s, p + "Leg", up, {0, -kThighM, 0});
    const int foot = addJoint(s, p + "Foot", leg, {0, -kShankM, 0});
    const int toe = addJoint(s, p + "ToeBase", foot, {0, -kAnkleHeightM, 0.12});
    addJoint(s, p + "ToeBase_End", toe, {0, 0, 0.05}, true);
  }
  const int spine = addJoint(s, "Spine", hips, {0, 0.2, 0});
  const int head = addJoint(s, "Head", spine, {0, 0.4, 0});
  addJoint(s, "Head_End", head, {0, 0.2, 0}, true);
  return s;
}

ConstructedTake makeGait(const GaitSpec& spec) {
  ConstructedTake take;
  const Skeleton skeleton = bipedSkeleton();
  const double dt = spec.frameTimeS;
  const double cycleS = 2.0 * spec.stepS;
  const double stanceS = spec.dutyFactor * cycleS;
  const double durationS = (spec.steps + 1) * spec.stepS;
  const int frames = static_cast<int>(std::lround(durationS / dt)) + 1;
  Motion motion(skeleton, dt, frames);
  take.source.leftContact.assign(static_cast<size_t>(frames), 0);
  take.source.rightContact.assign(static_cast<size_t>(frames), 0);
  take.source.floorHeightM = 0.0;
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(spec.headingRad, Eigen::Vector3d::UnitY()));

  // Foot f strikes at t = (k + f * 0.5) * cycle (left first), lands at the position the pelvis
  // has at mid-stance, stays for stanceS, then swings to its next landing.
  auto ankleForward = [&](int foot, double t) -> std::pair<double, bool> {
    const double offset = foot * spec.stepS;
    const double local = t - offset;
    const double k = std::floor(local / cycleS);
    const double phase = local - k * cycleS;
    const auto landing = [&](double strikeS) { return spec.speedMps * (strikeS + 0.5 * stanceS); };
    const double strike = offset + k * cycleS;
    if (phase < stanceS) return {landing(strike), true};
    const double s = (phase - stanceS) / (cycleS - stanceS);  // swing progress
    const double eased = s * s * (3.0 - 2.0 * s);
    return {landing(strike) + eased * (landing(strike + cycleS) - landing(strike)), false};
  };
  auto swingHeight = [&](int foot, double t) {
    const double local = t - foot * spec.stepS;
    const double phase = local - std::floor(local / cycleS) * cycleS;
    if (phase < stanceS) return 0.0;
    const double s = (phase - stanceS) / (cycleS - stanceS);
    return 0.1 * std::sin(M_PI * s);
  };

  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    const double bob = 0.015 * std::cos(2.0 * M_PI * t / spec.stepS);
    const Eigen::Vector3d pelvis(0.0, spec.pelvisHeightM + bob, spec.speedMps * t);
    motion.setLocalTranslationM(f, 0, heading * pelvis);
    motion.setLocalRotation(f, 0, heading);
    for (int foot = 0; foot < 2; ++foot) {
      const auto [forward, planted] = ankleForward(foot, t);
      (foot == 0 ? take.source.leftContact : take.source.rightContact)[static_cast<size_t>(f)] =
          planted ? 1 : 0;
      const double x = foot == 0 ? 0.1 : -0.1;
      const Eigen::Vector3d hip(x, pelvis.y(), pelvis.z());
      const Eigen::Vector3d ankle(x, kAnkleHeightM + swingHeight(foot, t), forward);
      // Sagittal two-bone solve, knee ahead of the hip-ankle line.
      const Eigen::Vector3d d = ankle - hip;
      const double dist = std::min(d.norm(), (kThighM + kShankM) * 0.9999);
      const double alpha = std::acos(
          std::clamp((kThighM * kThighM + dist * dist - kShankM * kShankM) / (2.0 * kThighM * dist),
                     -1.0, 1.0));
      const double lineAngle = std::atan2(d.z(), -d.y());  // from straight down, towards +Z
      const double thighAngle = lineAngle + alpha;
      const Eigen::Vector3d knee =
          hip + kThighM * Eigen::Vector3d(0.0, -std::cos(thighAngle), std::sin(thighAngle));
      const Eigen::Vector3d down(0, -1, 0);
      const Eigen::Quaterniond hipWorld = Eigen::Quaterniond::FromTwoVectors(down, knee - hip);
      const Eigen::Quaterniond kneeWorld = Eigen::Quaterniond::FromTwoVectors(down, ankle - knee);
      const int upLeg = 1 + foot * 5;  // joint order of bipedSkeleton()
      motion.setLocalRotation(f, upLeg,
                              hipWorld);  // pelvis frame = heading; motion built unrotated
      motion.setLocalRotation(f, upLeg + 1, hipWorld.conjugate() * kneeWorld);
      motion.setLocalRotation(f, upLeg + 2, kneeWorld.conjugate());  // foot flat
    }
  }
  // The legs were solved in the walking frame; the heading only rotates the root, so the whole
  // body turns with it.
  take.source.motion = std::move(motion);
  take.source.motion.source().format = "synthetic";
  take.source.motion.source().path = "constructed";

  for (double t = 0.0; t < durationS + 1e-9; t += spec.stepS) {
    take.strikeFrames.push_back(static_cast<int>(std::lround(t / dt)));
  }
  return take;
}

std::vector<StepClip> gaitClips(const ConstructedTake& take, const std::string& takeId,
                                const std::string& action, const GaitSpec& spec) {
  std::vector<StepClip> clips;
  for (size_t s = 1; s + 2 < take.strikeFrames.size(); ++s) {
    StepClip clip;
    clip.take = {takeId};
    clip.action = action;
    clip.foot = s % 2 == 0 ? Foot::Left : Foot::Right;
    clip.startFrame = take.strikeFrames[s];
    clip.endFrame = take.strikeFrames[s + 1];
    clip.speedMps = spec.speedMps;
    clip.durationS = (clip.endFrame - clip.startFrame) * spec.frameTimeS;
    clips.push_back(clip);
  }
  return clips;
}

LookupTable constructedWalkRunTable(MemoryClipProvider& provider,
                                    const std::vector<double>& walkSpeeds,
                                    const std::vector<double>& runSpeeds) {
  LookupTable table;
  table.analysisFrameTimeS = 1.0 / 60.0;
  auto addTakes = [&](const std::vector<double>& speeds, const std::string& action, bool run) {
    for (double v : speeds) {
      const GaitSpec spec = run ? runSpec(v) : walkSpec(v);
      ConstructedTake take = makeGait(spec);
      char id[64];
      std::snprintf(id, sizeof id, "%s_%.2f", action.c_str(), v);
      for (StepClip& clip : gaitClips(take, id, action, spec)) table.clips.push_back(clip);
      provider.add({id}, std::move(take.source));
      TakeSource source;
      source.id = id;
      source.path = std::string(id) + ".bvh";
      source.actions = {action};
      table.provenance.takes.push_back(source);
    }
  };
  addTakes(walkSpeeds, "walk", false);
  addTakes(runSpeeds, "run", true);

  TransitionGraph graph;
  graph.origin = "walk";
  graph.target = "run";
  graph.extreme = KeyExtreme::Max;
  graph.stepsBefore = 2;
  graph.stepsAfter = 2;
  const double means[] = {1.3, 1.5, 2.6, 3.3, 3.5};
  for (int s = -2; s <= 2; ++s) {
    GraphPoint p;
    p.alignedStep = s;
    p.meanMps = means[s + 2];
    p.minMps = p.meanMps - 0.2;
    p.maxMps = p.meanMps + 0.2;
    p.count = 2;
    graph.points.push_back(p);
  }
  TakeAlignment a;  // five kept steps, ends at 3.6 m/s
  a.take = {"recorded_a"};
  for (int s = -2; s <= 2; ++s) a.steps.push_back({s + 2, s, true, means[s + 2] + 0.05, 0.4, 0.0});
  TakeAlignment b;  // four kept steps (-2..1), ends at 3.0 m/s
  b.take = {"recorded_b"};
  for (int s = -2; s <= 1; ++s) b.steps.push_back({s + 2, s, true, means[s + 2] - 0.3, 0.4, 0.0});
  b.steps.push_back({5, 2, false, 3.9, 0.3, 0.0});  // dropped: outside the window
  graph.takes = {a, b};
  table.graphs[{"walk", "run"}] = graph;
  table.bounds["walk"] = {0.8, 2.0, 40};
  table.bounds["run"] = {2.2, 4.5, 40};
  return table;
}

}  // namespace stepgraph::test
