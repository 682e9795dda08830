// Steps from contacts: strikes, per-step measures, classes and cadence (StepDetection.h).

#include "stepgraph/analytics/StepDetection.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "StepSignals.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

struct Strike {
  int frame = 0;
  Foot foot = Foot::Left;
  double levelM = 0.0;      ///< support level of the striking foot's contact
  double fromLevelM = 0.0;  ///< level the body steps from (see Step::supportRiseM)
  bool bilateral = false;
  int contactLast = 0;  ///< last frame of the striking foot's contact
  /// The foot that struck first: it ends the step before. `foot` carries the step after (in a
  /// two-footed strike, the foot that stays down longer).
  Foot arriving = Foot::Left;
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
      all.push_back({c.first, foot, c.levelM, from, false, c.last, foot});
    }
  }
  std::sort(all.begin(), all.end(), [](const Strike& a, const Strike& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.foot < b.foot;
  });
  std::vector<Strike> merged;
  for (const Strike& s : all) {
    if (!merged.empty() && s.frame - merged.back().frame < separationFrames) {
      Strike& m = merged.back();
      if (s.foot != m.foot) {
        m.bilateral = true;
        // A two-footed landing's next step belongs to the foot that stays down: the other lifts
        // first and makes the next strike, so the feet keep alternating. The step before ends
        // with the foot that landed first (m.arriving, kept).
        if (s.contactLast > m.contactLast) {
          m.foot = s.foot;
          m.levelM = s.levelM;
          m.contactLast = s.contactLast;
        }
      }
      continue;
    }
    merged.push_back(s);
  }
  return merged;
}

// Rest frames (RestConfig): both feet planted, both feet's stillest point slower than
// footSpeedMps, and the root's horizontal displacement across a centred window within
// maxTravelM; runs of at least minS.
std::vector<RestInterval> findRests(const FootContacts& contacts,
                                    const std::vector<Eigen::Vector3d>& positions, int jointCount,
                                    const std::vector<Eigen::Vector3d>& rootHorizontal,
                                    const RestConfig& config, int halfSpan, double dt) {
  const int frames = static_cast<int>(rootHorizontal.size());
  auto track = [&](int joint) {
    std::vector<Eigen::Vector3d> t(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
      t[static_cast<size_t>(f)] =
          positions[static_cast<size_t>(f) * static_cast<size_t>(jointCount) +
                    static_cast<size_t>(joint)];
    }
    return detail::velocitySeries(t, dt, halfSpan);
  };
  const auto la = track(contacts.leftAnkle), lt = track(contacts.leftToe);
  const auto ra = track(contacts.rightAnkle), rt = track(contacts.rightToe);
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * config.windowS / dt)));
  std::vector<unsigned char> rest(static_cast<size_t>(frames), 0);
  for (int f = 0; f < frames; ++f) {
    const auto uf = static_cast<size_t>(f);
    if (!contacts.left[uf] || !contacts.right[uf]) continue;
    if (detail::stillestPointSpeedMps(la[uf], lt[uf]) >= config.footSpeedMps ||
        detail::stillestPointSpeedMps(ra[uf], rt[uf]) >= config.footSpeedMps) {
      continue;
    }
    const int a = std::max(0, f - half);
    const int b = std::min(frames - 1, f + half);
    if ((rootHorizontal[static_cast<size_t>(b)] - rootHorizontal[static_cast<size_t>(a)]).norm() >
        config.maxTravelM) {
      continue;
    }
    rest[uf] = 1;
  }
  std::vector<RestInterval> out;
  const int minFrames = detail::framesFor(config.minS, dt);
  for (const detail::Run& r : detail::runsOf(rest)) {
    if (r.length() >= minFrames) out.push_back({r.first, r.last});
  }
  return out;
}

}  // namespace

void validateStepConfig(const StepConfig& config) {
  validateContactConfig(config.contact);
  validateClassificationConfig(config.classes);
  checkStepConfigRanges(config, "steps.");
  checkStepConfigRanges(config, "rest.");
}

TakeSteps detectSteps(const Motion& motion, const StepConfig& config) {
  if (!(motion.frameTimeS() > 0.0))
    throw std::invalid_argument("detectSteps: frame time must be > 0");
  return detectSteps(motion, computeAllPositions(motion), config);
}

TakeSteps detectSteps(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                      const StepConfig& config) {
  validateStepConfig(config);
  if (!(motion.frameTimeS() > 0.0))
    throw std::invalid_argument("detectSteps: frame time must be > 0");
  const FootJoints joints = findFootJoints(motion.skeleton(), config.feet);
  return stepsFromContacts(motion, positions,
                           detectContacts(motion, positions, joints, config.contact), config);
}

namespace {

/// One end of a step: a strike, or a rest boundary (the onset of motion, the arrival at rest).
struct Boundary {
  Strike strike;
  bool isStrike = true;  ///< false: a rest boundary
};
using StepSpan = std::pair<Boundary, Boundary>;

/// What the named steps of stepsFromContacts read: the take's root path and its feet.
struct TakeTrack {
  const std::vector<Eigen::Vector3d>& positions;
  int jointCount = 0;
  int up = 1;
  int leftAnkle = 0, leftToe = 0, rightAnkle = 0, rightToe = 0;
  std::vector<Eigen::Vector3d> root;  ///< the locomotion root, per frame

  /// The foot's ground point: the middle of ankle and toe, horizontal.
  Eigen::Vector3d footPoint(Foot foot, int frame) const {
    const int ankle = foot == Foot::Left ? leftAnkle : rightAnkle;
    const int toe = foot == Foot::Left ? leftToe : rightToe;
    const size_t base = static_cast<size_t>(frame) * static_cast<size_t>(jointCount);
    return horizontal(0.5 * (positions[base + static_cast<size_t>(ankle)] +
                             positions[base + static_cast<size_t>(toe)]),
                      up);
  }
};

Foot otherFoot(Foot f) {
  return f == Foot::Left ? Foot::Right : Foot::Left;
}

/// The step boundaries: strikes, plus the rest boundaries. A rest before the first strike gives
/// a step from rest (from its last frame), one after the last strike a step to rest (to its
/// first frame), and one between two strikes splits that step in two.
std::vector<StepSpan> stepSpans(const std::vector<Strike>& strikes,
                                const std::vector<RestInterval>& rests, int frames,
                                int minStepFrames, const TakeTrack& track) {
  std::vector<StepSpan> spans;
  auto restBetween = [&](int after, int before) -> const RestInterval* {
    for (const RestInterval& r : rests) {
      if (r.first > after && r.last < before) return &r;
    }
    return nullptr;
  };
  auto lastRestBetween = [&](int after, int before) -> const RestInterval* {
    const RestInterval* found = nullptr;
    for (const RestInterval& r : rests) {
      if (r.first > after && r.last < before) found = &r;
    }
    return found;
  };
  auto onsetBoundary = [&](const RestInterval& r, const Strike& next) {
    // The stance foot carries the step; the body leaves rest at the rest's last frame (kept at
    // least one shortest step before the strike).
    Strike s;
    s.frame = std::max(r.first, std::min(r.last, next.frame - minStepFrames));
    s.foot = otherFoot(next.arriving);
    s.arriving = s.foot;
    s.levelM = next.fromLevelM;
    s.fromLevelM = next.fromLevelM;
    return Boundary{s, false};
  };
  auto arrivalBoundary = [&](const RestInterval& r, const Strike& last) {
    Strike s;
    s.frame = std::min(r.last, std::max(r.first, last.frame + minStepFrames));
    s.foot = otherFoot(last.foot);
    s.arriving = s.foot;
    s.levelM = last.levelM;
    s.fromLevelM = last.levelM;
    return Boundary{s, false};
  };
  // A step from rest goes somewhere: a foot lifted and put down where it was (balancing,
  // shuffling) is not gait initiation. A two-footed landing ends a standing jump, which leaves
  // rest too (and is classified by its flight, not as standing).
  constexpr double kMinStepFromRestM = 0.15;
  auto startsFromRest = [&](const Boundary& onset, const Strike& next) {
    const Foot swing = next.arriving;
    return next.bilateral ||
           (track.footPoint(swing, next.frame) - track.footPoint(swing, onset.strike.frame))
                   .norm() >= kMinStepFromRestM;
  };
  // Whether the body was moving when the current strike happened (a step ended at it, or the
  // take started in motion): only then is the stretch after it a step *to* rest.
  bool moving = true;
  if (!strikes.empty()) {
    const Strike& first = strikes.front();
    if (const RestInterval* r = lastRestBetween(-1, first.frame)) {
      const Boundary onset = onsetBoundary(*r, first);
      moving = startsFromRest(onset, first);
      if (moving) spans.push_back({onset, Boundary{first, true}});
    }
  }
  for (size_t i = 0; i + 1 < strikes.size(); ++i) {
    const Strike& a = strikes[i];
    const Strike& b = strikes[i + 1];
    const RestInterval* arrival = restBetween(a.frame, b.frame);
    if (arrival && b.frame - a.frame >= 2 * minStepFrames) {
      const Boundary onset = onsetBoundary(*lastRestBetween(a.frame, b.frame), b);
      if (startsFromRest(onset, b)) {
        if (moving) spans.push_back({Boundary{a, true}, arrivalBoundary(*arrival, a)});
        spans.push_back({onset, Boundary{b, true}});
        moving = true;
        continue;
      }
    }
    spans.push_back({Boundary{a, true}, Boundary{b, true}});
    moving = true;
  }
  if (!strikes.empty() && moving) {
    const Strike& last = strikes.back();
    if (const RestInterval* r = restBetween(last.frame, frames)) {
      // Only after locomotion: a lone strike (a foot put down in place) is no step to rest.
      if (!spans.empty()) spans.push_back({Boundary{last, true}, arrivalBoundary(*r, last)});
    }
  }
  return spans;
}

/// The measures and class of the step `spans[i]` (its end after its start).
Step measureStep(const std::vector<StepSpan>& spans, size_t i, const TakeTrack& track,
                 const FootContacts& contacts, const std::vector<double>& rootSpeed, double dt,
                 int minFlightFrames, const ClassificationConfig& classes) {
  const std::vector<Eigen::Vector3d>& root = track.root;
  const int up = track.up;
  const Strike& a = spans[i].first.strike;
  const Strike& b = spans[i].second.strike;
  Step s;
  s.foot = a.foot;
  s.endFoot = spans[i].second.isStrike ? b.arriving : b.foot;
  s.bilateralStrike = a.bilateral && spans[i].first.isStrike;
  s.bilateralEnd = b.bilateral && spans[i].second.isStrike;
  s.fromRest = !spans[i].first.isStrike;
  s.toRest = !spans[i].second.isStrike;
  s.startFrame = a.frame;
  s.endFrame = b.frame;
  s.startS = a.frame * dt;
  s.endS = b.frame * dt;
  s.durationS = s.endS - s.startS;
  s.lengthM = (track.footPoint(s.endFoot, b.frame) - track.footPoint(a.foot, a.frame)).norm();

  double pathM = 0.0;
  int flightFrames = 0;
  int doubleFrames = 0;
  double apexM = root[static_cast<size_t>(a.frame)][up];
  for (int f = a.frame; f < b.frame; ++f) {
    const auto uf = static_cast<size_t>(f);
    pathM += horizontal(root[uf + 1] - root[uf], up).norm();
    if (!contacts.touching(f)) ++flightFrames;
    if (contacts.left[uf] && contacts.right[uf]) ++doubleFrames;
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
  const int windowStart =
      i > 0 ? spans[i - 1].first.strike.frame : std::max(0, a.frame - stepFrames);
  s.stairRootRiseM =
      root[static_cast<size_t>(b.frame)][up] - root[static_cast<size_t>(windowStart)][up];
  // A step out of rest or into it is part of standing still, whatever its speed (a run from
  // standing leaves rest at 1 m/s on average): phases and clips treat it as stand. A standing
  // jump or hop (its flight long or high enough for a jump) is a jump.
  s.actionClass = classifyStep(s, classes);
  if (s.toRest || (s.fromRest && s.actionClass != ActionClass::Jump)) {
    s.actionClass = ActionClass::Stand;
  }
  return s;
}

/// Flight phases over the whole take. Frames before the first and after the last contact do
/// not count: a flight cut by the take's ends has no measurable length.
std::vector<FlightPhase> findFlights(const FootContacts& c, int frames, int minFlightFrames,
                                     double dt) {
  std::vector<FlightPhase> flights;
  int firstContact = frames;
  int lastContact = -1;
  for (int f = 0; f < frames; ++f) {
    if (c.left[static_cast<size_t>(f)] || c.right[static_cast<size_t>(f)]) {
      firstContact = std::min(firstContact, f);
      lastContact = f;
    }
  }
  for (int f = firstContact; f <= lastContact;) {
    if (c.touching(f)) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 <= lastContact && !c.touching(g + 1)) ++g;
    if (g - f + 1 >= minFlightFrames) flights.push_back({f, g, (g - f + 1) * dt});
    f = g + 1;
  }
  return flights;
}

/// Locomotion steps per second of locomotion (standing steps count in neither).
double cadenceStepsPerS(const std::vector<Step>& steps) {
  double locomotionS = 0.0;
  int locomotionSteps = 0;
  for (const Step& s : steps) {
    if (s.actionClass == ActionClass::Stand) continue;
    locomotionS += s.durationS;
    ++locomotionSteps;
  }
  return locomotionS > 0.0 ? locomotionSteps / locomotionS : 0.0;
}

}  // namespace

TakeSteps stepsFromContacts(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                            FootContacts contacts, const StepConfig& config) {
  const double dt = motion.frameTimeS();
  if (!(dt > 0.0)) throw std::invalid_argument("detectSteps: frame time must be > 0");
  const int frames = motion.frameCount();
  const int jointCount = motion.jointCount();
  const int up = static_cast<int>(motion.upAxis());

  TakeSteps out;
  out.contacts = std::move(contacts);
  out.warnings = out.contacts.warnings;
  out.rootJoint = locomotionRootJoint(motion, positions);
  if (frames < 2) return out;
  TakeTrack track{positions,
                  jointCount,
                  up,
                  out.contacts.leftAnkle,
                  out.contacts.leftToe,
                  out.contacts.rightAnkle,
                  out.contacts.rightToe,
                  {}};
  track.root.resize(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    track.root[static_cast<size_t>(f)] =
        positions[static_cast<size_t>(f) * static_cast<size_t>(jointCount) +
                  static_cast<size_t>(out.rootJoint)];
  }
  const int halfSpan =
      std::max(1, static_cast<int>(std::lround(0.5 * config.contact.speedSpanS / dt)));
  const std::vector<double> rootSpeed = detail::speedSeries(
      track.root, dt, halfSpan, [up](const Eigen::Vector3d& d) { return horizontal(d, up); });

  const int separation = static_cast<int>(std::lround(config.minStrikeSeparationS / dt));
  const std::vector<Strike> strikes = findStrikes(out.contacts, separation);
  std::vector<Eigen::Vector3d> rootHorizontal(track.root.size());
  for (size_t f = 0; f < track.root.size(); ++f) rootHorizontal[f] = horizontal(track.root[f], up);
  out.rests =
      findRests(out.contacts, positions, jointCount, rootHorizontal, config.rest, halfSpan, dt);

  const std::vector<StepSpan> spans =
      stepSpans(strikes, out.rests, frames, std::max(1, separation), track);
  const int minFlightFrames =
      std::max(1, static_cast<int>(std::ceil(config.minFlightS / dt - 1e-9)));
  for (size_t i = 0; i < spans.size(); ++i) {
    if (spans[i].second.strike.frame <= spans[i].first.strike.frame) continue;
    Step s =
        measureStep(spans, i, track, out.contacts, rootSpeed, dt, minFlightFrames, config.classes);
    s.index = static_cast<int>(out.steps.size());
    out.steps.push_back(s);
  }
  out.flights = findFlights(out.contacts, frames, minFlightFrames, dt);
  out.cadenceStepsPerS = cadenceStepsPerS(out.steps);

  if (out.steps.empty()) {
    std::ostringstream msg;
    msg << "no steps: " << strikes.size() << " foot strike" << (strikes.size() == 1 ? "" : "s")
        << " in " << frames << " frames (a step needs two)";
    out.warnings.push_back(msg.str());
  }
  return out;
}

}  // namespace stepgraph
