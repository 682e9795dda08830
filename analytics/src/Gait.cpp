// Gait parameters per step and stride (Gait.h; definitions and sources in docs/gait.md).
#include "stepgraph/analytics/Gait.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "StepSignals.h"

namespace stepgraph {

namespace {

Foot otherFoot(Foot foot) {
  return foot == Foot::Left ? Foot::Right : Foot::Left;
}

// The two axes other than up, as a vector with the up component zeroed.
Eigen::Vector3d horizontal(Eigen::Vector3d v, int up) {
  v[up] = 0.0;
  return v;
}

// Index of the contact of `contacts` holding `frame`, else of the first one starting in
// [frame, before); -1 when none.
int contactAt(const std::vector<ContactInterval>& contacts, int frame, int before) {
  for (size_t i = 0; i < contacts.size(); ++i) {
    const ContactInterval& c = contacts[i];
    if (c.first <= frame && frame <= c.last) return static_cast<int>(i);
    if (c.first > frame) return c.first < before ? static_cast<int>(i) : -1;
  }
  return -1;
}

// Per frame: 1 while the foot is in one of its contacts.
std::vector<unsigned char> flagsOf(const std::vector<ContactInterval>& contacts, int frames) {
  std::vector<unsigned char> flags(static_cast<size_t>(frames), 0);
  for (const ContactInterval& c : contacts) {
    for (int f = c.first; f <= c.last; ++f) flags[static_cast<size_t>(f)] = 1;
  }
  return flags;
}

// Per frame: 1 inside one of the ranges (clamped to the frames).
std::vector<unsigned char> rangeFlags(const std::vector<GaitFrameRange>& ranges, int frames) {
  std::vector<unsigned char> flags(static_cast<size_t>(frames), 0);
  for (const GaitFrameRange& r : ranges) {
    for (int f = std::max(0, r.first); f <= std::min(frames - 1, r.last); ++f) {
      flags[static_cast<size_t>(f)] = 1;
    }
  }
  return flags;
}

// The horizontal length of a track's path over frames [a, b].
double pathLengthM(const std::vector<Eigen::Vector3d>& track, int a, int b, int up) {
  double length = 0.0;
  for (int f = a; f < b; ++f) {
    length +=
        horizontal(track[static_cast<size_t>(f + 1)] - track[static_cast<size_t>(f)], up).norm();
  }
  return length;
}

class GaitMeasurer {
 public:
  explicit GaitMeasurer(const GaitInput& in)
      : in_(in),
        up_(static_cast<int>(in.upAxis)),
        upVector_(Eigen::Vector3d::Unit(up_)),
        left_(flagsOf(in.leftContacts, in.frameCount)),
        right_(flagsOf(in.rightContacts, in.frameCount)),
        brushed_(rangeFlags(in.brushes, in.frameCount)) {
    for (const Foot foot : {Foot::Left, Foot::Right}) {
      auto& positions = foot == Foot::Left ? leftPositions_ : rightPositions_;
      for (const ContactInterval& c : in.contacts(foot))
        positions.push_back(contactPosition(foot, c));
    }
  }

  GaitStep measure(const GaitStepSpan& span) const {
    const double dt = in_.frameTimeS;
    const int a = span.startFrame;
    const int b = span.endFrame;
    const Foot x = span.foot;
    const Foot y = span.endFoot;
    GaitStep s;
    s.index = span.index;
    s.startFrame = a;
    s.endFrame = b;
    s.startS = a * dt;
    s.endS = b * dt;
    s.foot = x;
    s.leadingFoot = y;
    if (span.fromRest || span.toRest) s.partial |= kGaitRest;
    if (x == y || span.bilateralStart || span.bilateralEnd) s.partial |= kGaitNotAlternating;

    s.stepTimeS = (b - a) * dt;
    s.cadenceStepsPerMin = 60.0 / s.stepTimeS;
    s.speedMps = pathLengthM(in_.rootM, a, b, up_) / s.stepTimeS;
    if (!in_.pelvisM.empty()) s.pelvisSpeedMps = pathLengthM(in_.pelvisM, a, b, up_) / s.stepTimeS;
    int flightFrames = 0;
    for (int f = a; f < b; ++f) {
      const auto k = static_cast<size_t>(f);
      flightFrames += !left_[k] && !right_[k] && !brushed_[k];
    }
    s.flightS = flightFrames * dt;

    const auto& xContacts = in_.contacts(x);
    const auto& yContacts = in_.contacts(y);
    // A: the stance foot's contact at the start; B: the leading foot's at the end (a strike
    // starts it; after a two-footed strike it may begin a few frames into the step).
    const int ia = contactAt(xContacts, a, b);
    const int ib = contactAt(yContacts, b, in_.frameCount);
    // C: the leading foot's contact before B (its stride's start); D: the stance foot's next.
    int ic = -1;
    if (ib >= 0) {
      ic = ib - 1;
    } else {
      for (size_t i = 0; i < yContacts.size() && yContacts[i].first < b; ++i)
        ic = static_cast<int>(i);
    }
    const int id = ia >= 0 && ia + 1 < static_cast<int>(xContacts.size()) ? ia + 1 : -1;

    if (ib < 0) {
      s.partial |= kGaitTakeEnd;
    } else {
      const ContactInterval& cb = yContacts[static_cast<size_t>(ib)];
      if (cb.last == in_.frameCount - 1 && (cb.last - cb.first + 1) * dt < kGaitSettleS - 1e-9)
        s.partial |= kGaitTakeEnd;
    }
    if (ic < 0 || yContacts[static_cast<size_t>(ic)].first == 0) s.partial |= kGaitTakeStart;
    if (ia < 0) s.partial |= kGaitNotAlternating;

    // The gait cycle of the leading foot: [c, b).
    if (ic >= 0) {
      const ContactInterval& cc = yContacts[static_cast<size_t>(ic)];
      const int c = cc.first;
      if (touchesGap(c, b)) s.partial |= kGaitGap;
      // Exactly one strike of the other foot inside the stride: the feet alternated.
      int strikes = 0;
      for (const ContactInterval& k : xContacts) strikes += k.first > c && k.first < b;
      if (x != y && strikes != 1) s.partial |= kGaitNotAlternating;
      if (cc.last < b) {
        s.strideTimeS = (b - c) * dt;
        s.stanceS = (cc.last + 1 - c) * dt;
        s.swingS = (b - cc.last - 1) * dt;
        int both = 0;
        for (int f = c; f < b; ++f)
          both += left_[static_cast<size_t>(f)] && right_[static_cast<size_t>(f)];
        s.doubleSupportS = both * dt;
        s.stancePct = 100.0 * s.stanceS / s.strideTimeS;
        s.swingPct = 100.0 * s.swingS / s.strideTimeS;
        s.doubleSupportPct = 100.0 * s.doubleSupportS / s.strideTimeS;
      } else {
        s.partial |= kGaitNotAlternating;  // the foot never lifted between its two contacts
      }
    } else if (touchesGap(a, b)) {
      s.partial |= kGaitGap;
    }

    if (ia >= 0 && ib >= 0) {
      const Eigen::Vector3d pa = position(x, ia);
      const Eigen::Vector3d pb = position(y, ib);
      if (ic >= 0) s.strideLengthM = (pb - position(y, ic)).norm();
      // The walking direction: the leading foot's stride, the stance foot's next stride, or
      // the root's displacement over the step, whichever is first long enough to point.
      Eigen::Vector3d direction = Eigen::Vector3d::Zero();
      if (ic >= 0) direction = pb - position(y, ic);
      if (direction.norm() < kGaitMinProgressionM && id >= 0) direction = position(x, id) - pa;
      if (direction.norm() < kGaitMinProgressionM) {
        direction =
            horizontal(in_.rootM[static_cast<size_t>(b)] - in_.rootM[static_cast<size_t>(a)], up_);
      }
      if (direction.norm() < kGaitMinProgressionM) {
        s.partial |= kGaitNoProgression;
      } else {
        direction.normalize();
        // Facing `direction` with `up` overhead, left is up x direction (right-handed axes).
        const Eigen::Vector3d leftward = upVector_.cross(direction);
        s.stepLengthM = (pb - pa).dot(direction);
        s.stepWidthM = (x == Foot::Left ? 1.0 : -1.0) * (pa - pb).dot(leftward);
      }
    } else {
      s.partial |= kGaitNoProgression;
    }
    return s;
  }

 private:
  // A contact's position: the per-axis median of the foot's contact point over the contact,
  // in the ground plane (the foot planted flat, whatever the strike's timing).
  Eigen::Vector3d contactPosition(Foot foot, const ContactInterval& c) const {
    const auto& track = in_.footM(foot);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      if (axis == up_) continue;
      std::vector<double> values;
      values.reserve(static_cast<size_t>(c.last - c.first + 1));
      for (int f = c.first; f <= c.last; ++f) values.push_back(track[static_cast<size_t>(f)][axis]);
      p[axis] = detail::median(std::move(values));
    }
    return p;
  }

  const Eigen::Vector3d& position(Foot foot, int contact) const {
    return (foot == Foot::Left ? leftPositions_ : rightPositions_)[static_cast<size_t>(contact)];
  }

  bool touchesGap(int first, int last) const {
    return std::any_of(in_.gaps.begin(), in_.gaps.end(),
                       [&](const GaitFrameRange& g) { return g.first <= last && g.last >= first; });
  }

  const GaitInput& in_;
  const int up_;
  const Eigen::Vector3d upVector_;
  const std::vector<unsigned char> left_, right_, brushed_;
  std::vector<Eigen::Vector3d> leftPositions_, rightPositions_;
};

void checkTrack(const std::vector<Eigen::Vector3d>& track, int frames, const char* name,
                bool optional) {
  if (optional && track.empty()) return;
  if (static_cast<int>(track.size()) != frames) {
    std::ostringstream msg;
    msg << "gait input: " << name << " has " << track.size()
        << " frames (expected frameCount = " << frames << ")";
    throw std::invalid_argument(msg.str());
  }
  for (size_t f = 0; f < track.size(); ++f) {
    if (!track[f].allFinite()) {
      std::ostringstream msg;
      msg << "gait input: " << name << " frame " << f << " is not finite (expected metres)";
      throw std::invalid_argument(msg.str());
    }
  }
}

void checkContacts(const std::vector<ContactInterval>& contacts, int frames, const char* name) {
  int previousLast = -1;
  for (size_t i = 0; i < contacts.size(); ++i) {
    const ContactInterval& c = contacts[i];
    if (c.first < 0 || c.last >= frames || c.first > c.last || c.first <= previousLast) {
      std::ostringstream msg;
      msg << "gait input: " << name << "[" << i << "] = frames " << c.first << "-" << c.last
          << " (expected first <= last within [0, " << frames << "), after the previous contact)";
      throw std::invalid_argument(msg.str());
    }
    previousLast = c.last;
  }
}

}  // namespace

std::string gaitPartialText(unsigned partial) {
  static const std::pair<unsigned, const char*> kNames[] = {
      {kGaitRest, "rest"},
      {kGaitTakeStart, "take_start"},
      {kGaitTakeEnd, "take_end"},
      {kGaitGap, "gap"},
      {kGaitNotAlternating, "not_alternating"},
      {kGaitNoProgression, "no_progression"}};
  std::string out;
  for (const auto& [bit, name] : kNames) {
    if (partial & bit) out += (out.empty() ? "" : "+") + std::string(name);
  }
  return out;
}

void validateGaitInput(const GaitInput& in) {
  if (!(in.frameTimeS > 0.0) || !std::isfinite(in.frameTimeS)) {
    throw std::invalid_argument("gait input: frame time must be > 0 s");
  }
  if (in.frameCount < 0) throw std::invalid_argument("gait input: negative frame count");
  if (!(in.legLengthM >= 0.0) || !std::isfinite(in.legLengthM)) {
    throw std::invalid_argument("gait input: leg length must be >= 0 m (0 = unknown)");
  }
  checkTrack(in.leftFootM, in.frameCount, "left foot track", false);
  checkTrack(in.rightFootM, in.frameCount, "right foot track", false);
  checkTrack(in.rootM, in.frameCount, "root track", false);
  checkTrack(in.pelvisM, in.frameCount, "pelvis track", true);
  checkContacts(in.leftContacts, in.frameCount, "left contacts");
  checkContacts(in.rightContacts, in.frameCount, "right contacts");
  for (const auto* ranges : {&in.gaps, &in.brushes}) {
    for (const GaitFrameRange& r : *ranges) {
      if (r.first > r.last) {
        std::ostringstream msg;
        msg << "gait input: " << (ranges == &in.gaps ? "gap" : "brush") << " frames " << r.first
            << "-" << r.last << " (expected first <= last)";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  for (size_t i = 0; i < in.steps.size(); ++i) {
    const GaitStepSpan& s = in.steps[i];
    if (s.startFrame < 0 || s.endFrame >= in.frameCount || s.startFrame >= s.endFrame) {
      std::ostringstream msg;
      msg << "gait input: step " << i << " spans frames " << s.startFrame << "-" << s.endFrame
          << " (expected start < end within [0, " << in.frameCount << "))";
      throw std::invalid_argument(msg.str());
    }
  }
}

TakeGait computeGait(const GaitInput& input) {
  validateGaitInput(input);
  TakeGait out;
  out.frameTimeS = input.frameTimeS;
  out.legLengthM = input.legLengthM;
  const GaitMeasurer measurer(input);
  for (const GaitStepSpan& span : input.steps) out.steps.push_back(measurer.measure(span));
  return out;
}

std::vector<GaitStepSpan> strikeToStrikeSteps(const GaitInput& in, double minSeparationS) {
  validateGaitInput(in);
  struct Strike {
    int frame;
    Foot foot;
    bool bilateral;
  };
  std::vector<Strike> strikes;
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    for (const ContactInterval& c : in.contacts(foot)) {
      if (c.first > 0) strikes.push_back({c.first, foot, false});
    }
  }
  std::sort(strikes.begin(), strikes.end(),
            [](const Strike& a, const Strike& b) { return a.frame < b.frame; });
  const int separation = static_cast<int>(std::lround(minSeparationS / in.frameTimeS));
  std::vector<Strike> merged;
  for (const Strike& s : strikes) {
    if (!merged.empty() && s.frame - merged.back().frame < separation) {
      // The other foot within the separation: one two-footed strike; the same foot: a flicker.
      if (s.foot != merged.back().foot) merged.back().bilateral = true;
      continue;
    }
    merged.push_back(s);
  }
  std::vector<GaitStepSpan> steps;
  for (size_t i = 0; i + 1 < merged.size(); ++i) {
    GaitStepSpan span;
    span.index = static_cast<int>(steps.size());
    span.startFrame = merged[i].frame;
    span.endFrame = merged[i + 1].frame;
    span.foot = merged[i].foot;
    span.endFoot = merged[i + 1].foot;
    span.bilateralStart = merged[i].bilateral;
    span.bilateralEnd = merged[i + 1].bilateral;
    if (span.bilateralEnd && span.endFoot == span.foot) span.endFoot = otherFoot(span.foot);
    steps.push_back(span);
  }
  return steps;
}

}  // namespace stepgraph
