// Steps from contacts: strikes, per-step measures, classes and cadence (StepDetection.h).

#include "stepgraph/analytics/StepDetection.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "StepSignals.h"
#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

struct Strike {
  int frame = 0;
  Foot foot = Foot::Left;
  double levelM = 0.0;      ///< support level of the striking foot's contact
  double fromLevelM = 0.0;  ///< level the body steps from (see Step::supportRiseM)
  bool bilateral = false;
};

// The level of `foot`'s most recent contact that began before `frame`; false when none.
bool levelBefore(const FootContacts& contacts, Foot foot, int frame, double& levelM) {
  bool found = false;
  for (const ContactInterval& c : contacts.intervals(foot)) {
    if (c.first >= frame) break;
    levelM = c.levelM;
    found = true;
  }
  return found;
}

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
      // Stepping from the other foot's support (in gait); in a hop, from the same foot's.
      const Foot other = foot == Foot::Left ? Foot::Right : Foot::Left;
      double from = c.levelM;
      if (!levelBefore(contacts, other, c.first, from)) levelBefore(contacts, foot, c.first, from);
      all.push_back({c.first, foot, c.levelM, from, false});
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

// The start of a step from rest before the first strike (StepConfig::minStandBeforeFirstStepS):
// the frame the striking foot lifted off, with the other foot as the stance foot, when both had
// been planted and the root nearly still (on average) for long enough before it. Nothing for a take
// that starts in motion or with a jump (the stance foot must carry most of the step).
std::optional<Strike> restStart(const FootContacts& contacts, const Strike& first,
                                const std::vector<double>& rootSpeedMps, double minStandS,
                                double dt) {
  if (!(minStandS > 0.0) || first.bilateral) return std::nullopt;
  const Foot swing = first.foot;
  const Foot stance = swing == Foot::Left ? Foot::Right : Foot::Left;
  const ContactInterval* lifted = nullptr;
  for (const ContactInterval& c : contacts.intervals(swing)) {
    if (c.last < first.frame) lifted = &c;
  }
  if (lifted == nullptr) return std::nullopt;
  const int liftOff = lifted->last + 1;
  const int standFrames = static_cast<int>(std::lround(minStandS / dt));
  const int standStart = liftOff - standFrames;
  if (standStart < 0 || lifted->first > standStart) return std::nullopt;
  const ContactInterval* support = nullptr;
  for (const ContactInterval& c : contacts.intervals(stance)) {
    if (c.first <= standStart && c.last >= liftOff) support = &c;
  }
  if (support == nullptr) return std::nullopt;
  const auto& stanceFlags = stance == Foot::Left ? contacts.left : contacts.right;
  int planted = 0;
  for (int f = liftOff; f < first.frame; ++f) planted += stanceFlags[static_cast<size_t>(f)] != 0;
  if (planted < 0.8 * (first.frame - liftOff)) return std::nullopt;
  // Nearly still on average: the weight shift onto the stance foot just before the lift-off
  // already moves the root (up to about 0.3 m/s in the CMU stand > walk takes).
  constexpr double kStillMeanMps = 0.25;
  double sum = 0.0;
  for (int f = standStart; f < liftOff; ++f) sum += rootSpeedMps[static_cast<size_t>(f)];
  if (sum / standFrames > kStillMeanMps) return std::nullopt;
  return Strike{liftOff, stance, support->levelM, support->levelM, false};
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
  if (!(config.minStandBeforeFirstStepS >= 0.0)) {
    throw std::invalid_argument("step config: min_stand_before_first_step_s must be >= 0");
  }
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
  std::vector<Strike> strikes = findStrikes(out.contacts, separation);
  bool startsFromRest = false;
  if (!strikes.empty()) {
    const Strike& first = strikes.front();
    const auto rest =
        restStart(out.contacts, first, rootSpeed, config.minStandBeforeFirstStepS, dt);
    // A step goes somewhere: a foot lifted and put down where it was (balancing, shuffling)
    // is not a step from rest.
    constexpr double kMinStepFromRestM = 0.15;
    if (rest &&
        (footPoint(first.foot, first.frame) - footPoint(first.foot, rest->frame - 1)).norm() >=
            kMinStepFromRestM) {
      strikes.insert(strikes.begin(), *rest);
      startsFromRest = true;
    }
  }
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
    s.fromRest = startsFromRest && i == 0;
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
    s.supportRiseM = a.levelM - a.fromLevelM;
    const int windowStart = i > 0 ? strikes[i - 1].frame : std::max(0, a.frame - stepFrames);
    s.stairRootRiseM =
        root[static_cast<size_t>(b.frame)][up] - root[static_cast<size_t>(windowStart)][up];
    s.actionClass = classifyStep(s, config.classes);
    out.steps.push_back(s);
  }

  // Flight phases over the whole take. Frames before the first and after the last contact
  // do not count: a flight cut by the take's ends has no measurable length.
  {
    int firstContact = frames;
    int lastContact = -1;
    for (int f = 0; f < frames; ++f) {
      if (left[static_cast<size_t>(f)] || right[static_cast<size_t>(f)]) {
        firstContact = std::min(firstContact, f);
        lastContact = f;
      }
    }
    for (int f = firstContact; f <= lastContact;) {
      if (left[static_cast<size_t>(f)] || right[static_cast<size_t>(f)]) {
        ++f;
        continue;
      }
      int g = f;
      while (g + 1 <= lastContact && !left[static_cast<size_t>(g + 1)] &&
             !right[static_cast<size_t>(g + 1)]) {
        ++g;
      }
      if (g - f + 1 >= minFlightFrames) out.flights.push_back({f, g, (g - f + 1) * dt});
      f = g + 1;
    }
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
