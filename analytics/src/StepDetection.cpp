// Steps from contacts: strikes, per-step measures, classes and cadence (StepDetection.h).

#include "stepgraph/analytics/StepDetection.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "StepSignals.h"
#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

struct Strike {
  int frame = 0;
  Foot foot = Foot::Left;
  double levelM = 0.0;
  bool bilateral = false;
};

// Horizontal components (the two axes other than up) as a vector with the up part zeroed.
Eigen::Vector3d horizontal(const Eigen::Vector3d& v, int up) {
  Eigen::Vector3d h = v;
  h[up] = 0.0;
  return h;
}

std::vector<Strike> findStrikes(const FootContacts& contacts, int separationFrames) {
  std::vector<Strike> all;
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    for (const ContactInterval& c : contacts.intervals(foot)) {
      if (c.first == 0) continue;  // already in contact when the take starts
      all.push_back({c.first, foot, c.levelM, false});
    }
  }
  std::sort(all.begin(), all.end(), [](const Strike& a, const Strike& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.foot < b.foot;
  });
  std::vector<Strike> merged;
  for (const Strike& s : all) {
    if (!merged.empty() && s.frame - merged.back().frame < separationFrames) {
      if (s.foot != merged.back().foot) merged.back().bilateral = true;
      continue;
    }
    merged.push_back(s);
  }
  return merged;
}

}  // namespace

void validateStepConfig(const StepConfig& config) {
  validateContactConfig(config.contact);
  validateClassificationConfig(config.classes);
  if (!(config.minStrikeSeparationS >= 0.0)) {
    throw std::invalid_argument("step config: min_strike_separation_s must be >= 0");
  }
  if (!(config.minFlightS > 0.0))
    throw std::invalid_argument("step config: min_flight_s must be > 0");
}

int locomotionRootJoint(const Motion& motion, const std::vector<Eigen::Vector3d>& positions) {
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  if (frames == 0 || joints == 0) return 0;
  auto range = [&](int joint) {
    Eigen::Vector3d lo = positions[static_cast<size_t>(joint)];
    Eigen::Vector3d hi = lo;
    for (int f = 1; f < frames; ++f) {
      const Eigen::Vector3d& p = positions[static_cast<size_t>(f) * static_cast<size_t>(joints) +
                                           static_cast<size_t>(joint)];
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return (hi - lo).maxCoeff();
  };
  // A root that never moves (Bandai's joint_Root at the origin) is a container: follow the
  // child that moves most until a joint moves by more than a millimetre.
  constexpr double kStaticM = 1e-3;
  int joint = 0;
  while (frames > 1 && range(joint) < kStaticM) {
    const std::vector<int> children = motion.skeleton().children(joint);
    if (children.empty()) break;
    int best = children.front();
    double bestRange = range(best);
    for (const int c : children) {
      const double r = range(c);
      if (r > bestRange) {
        best = c;
        bestRange = r;
      }
    }
    joint = best;
  }
  return joint;
}

TakeSteps detectSteps(const Motion& motion, const StepConfig& config) {
  if (!(motion.frameTimeS() > 0.0))
    throw std::invalid_argument("detectSteps: frame time must be > 0");
  return detectSteps(motion, computeAllPositions(motion), config);
}

TakeSteps detectSteps(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                      const StepConfig& config) {
  validateStepConfig(config);
  const double dt = motion.frameTimeS();
  if (!(dt > 0.0)) throw std::invalid_argument("detectSteps: frame time must be > 0");
  const int frames = motion.frameCount();
  const int jointCount = motion.jointCount();
  const int up = static_cast<int>(motion.upAxis());

  TakeSteps out;
  const FootJoints joints = findFootJoints(motion.skeleton(), config.feet);
  out.contacts = detectContacts(motion, positions, joints, config.contact);
  out.warnings = out.contacts.warnings;
  out.rootJoint = locomotionRootJoint(motion, positions);
  if (frames < 2) return out;

  std::vector<Eigen::Vector3d> root(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    root[static_cast<size_t>(f)] =
        positions[static_cast<size_t>(f) * static_cast<size_t>(jointCount) +
                  static_cast<size_t>(out.rootJoint)];
  }
  const int halfSpan =
      std::max(1, static_cast<int>(std::lround(0.5 * config.contact.speedSpanS / dt)));
  const std::vector<double> rootSpeed = detail::speedSeries(
      root, dt, halfSpan, [up](const Eigen::Vector3d& d) { return horizontal(d, up); });

  auto footPoint = [&](Foot foot, int frame) {
    const int ankle = foot == Foot::Left ? joints.leftAnkle : joints.rightAnkle;
    const int toe = foot == Foot::Left ? joints.leftToe : joints.rightToe;
    const size_t base = static_cast<size_t>(frame) * static_cast<size_t>(jointCount);
    return horizontal(0.5 * (positions[base + static_cast<size_t>(ankle)] +
                             positions[base + static_cast<size_t>(toe)]),
                      up);
  };

  const int separation = static_cast<int>(std::lround(config.minStrikeSeparationS / dt));
  const std::vector<Strike> strikes = findStrikes(out.contacts, separation);
  const int minFlightFrames =
      std::max(1, static_cast<int>(std::ceil(config.minFlightS / dt - 1e-9)));
  const auto& left = out.contacts.left;
  const auto& right = out.contacts.right;

  for (size_t i = 0; i + 1 < strikes.size(); ++i) {
    const Strike& a = strikes[i];
    const Strike& b = strikes[i + 1];
    Step s;
    s.index = static_cast<int>(out.steps.size());
    s.foot = a.foot;
    s.endFoot = b.foot;
    s.bilateralStrike = a.bilateral;
    s.startFrame = a.frame;
    s.endFrame = b.frame;
    s.startS = a.frame * dt;
    s.endS = b.frame * dt;
    s.durationS = s.endS - s.startS;
    s.lengthM = (footPoint(b.foot, b.frame) - footPoint(a.foot, a.frame)).norm();

    double pathM = 0.0;
    int flightFrames = 0;
    int doubleFrames = 0;
    double apexM = root[static_cast<size_t>(a.frame)][up];
    for (int f = a.frame; f < b.frame; ++f) {
      const auto uf = static_cast<size_t>(f);
      pathM += horizontal(root[uf + 1] - root[uf], up).norm();
      if (!left[uf] && !right[uf]) ++flightFrames;
      if (left[uf] && right[uf]) ++doubleFrames;
      apexM = std::max(apexM, root[uf + 1][up]);
    }
    const int stepFrames = b.frame - a.frame;
    s.speedMps = pathM / s.durationS;
    s.strikeSpeedMps = rootSpeed[static_cast<size_t>(a.frame)];
    s.rootRiseM = root[static_cast<size_t>(b.frame)][up] - root[static_cast<size_t>(a.frame)][up];
    s.rootApexRiseM = apexM - root[static_cast<size_t>(a.frame)][up];
    s.flightS = flightFrames * dt;
    s.flight = flightFrames >= minFlightFrames;
    s.doubleSupportRatio = static_cast<double>(doubleFrames) / stepFrames;
    s.strikeLevelM = a.levelM;
    s.supportRiseM = b.levelM - a.levelM;
    s.actionClass = classifyStep(s, config.classes);
    out.steps.push_back(s);
  }

  double locomotionS = 0.0;
  int locomotionSteps = 0;
  for (const Step& s : out.steps) {
    if (s.actionClass == ActionClass::Stand) continue;
    locomotionS += s.durationS;
    ++locomotionSteps;
  }
  out.cadenceStepsPerS = locomotionS > 0.0 ? locomotionSteps / locomotionS : 0.0;

  if (out.steps.empty()) {
    std::ostringstream msg;
    msg << "no steps: " << strikes.size() << " foot strike" << (strikes.size() == 1 ? "" : "s")
        << " in " << frames << " frames (a step needs two)";
    out.warnings.push_back(msg.str());
  }
  return out;
}

}  // namespace stepgraph
