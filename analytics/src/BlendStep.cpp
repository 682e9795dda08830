#include "stepgraph/analytics/BlendStep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stepgraph/analytics/Resample.h"

namespace stepgraph {

namespace {

// Per input: the transform into the step's ground frame: the pelvis at the strike is the
// origin, and the pelvis's mean facing over the step is forward. The mean, not the facing at
// the strike: the pelvis yaws to and fro by 5-10 degrees within every step, so placing steps by
// the facing at their strikes turned the path by the difference of two clips' swings at every
// seam (28 degrees over run>walk).
struct Normaliser {
  Eigen::Vector3d anchorM;   // pelvis at the strike, with the support level as its height
  Eigen::Quaterniond unyaw;  // removes the mean facing over the step
  double riseM = 0.0;
};

Normaliser makeNormaliser(const ClipSource& source, const StepClip& clip,
                          const std::vector<int>& pelvis, const GroundAxes& axes) {
  Normaliser n;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  chainPose(source.motion, clip.startFrame, pelvis, p, q);
  n.anchorM = p;
  n.anchorM[axes.up] = source.supportAt(clip.startFrame);
  const Facing facing(source.motion.skeleton());
  n.unyaw = yawRotation(-facing.meanOver(source.motion, clip.startFrame, clip.endFrame), axes);
  n.riseM = source.supportAt(clip.endFrame) - source.supportAt(clip.startFrame);
  return n;
}

bool noContact(const ClipSource& source, int f) {
  const auto at = [f](const std::vector<unsigned char>& v) {
    return f >= 0 && f < static_cast<int>(v.size()) && v[static_cast<size_t>(f)];
  };
  return !at(source.leftContact) && !at(source.rightContact);
}

// How an input's take frames follow the step's time: piecewise linear through the knots
// (output seconds -> take frames), extended past both ends with the outer pieces' rates.
struct TimeMap {
  std::vector<double> atS, frame;
  double operator()(double tS) const {
    // The piece holding tS; before the first and after the last, the outer non-empty pieces.
    int piece = -1;
    for (size_t i = 0; i + 1 < atS.size(); ++i) {
      if (atS[i + 1] - atS[i] < 1e-9) continue;
      piece = static_cast<int>(i);
      if (tS <= atS[i + 1]) break;
    }
    if (piece < 0) return frame.front();
    const size_t i = static_cast<size_t>(piece);
    return frame[i] + (tS - atS[i]) * (frame[i + 1] - frame[i]) / (atS[i + 1] - atS[i]);
  }
};

Eigen::Vector3d pelvisPosition(const Motion& motion, int frame, const std::vector<int>& pelvis) {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  chainPose(motion, frame, pelvis, p, q);
  return p;
}

}  // namespace

ClipPhases clipPhases(const ClipSource& source, const StepClip& clip) {
  ClipPhases p;
  p.start = clip.startFrame;
  p.end = clip.endFrame;
  p.flightStart = p.flightEnd = clip.endFrame;
  int bestFirst = -1, bestLength = 0;
  for (int f = clip.startFrame + 1; f < clip.endFrame;) {
    if (!noContact(source, f)) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < clip.endFrame && noContact(source, g + 1)) ++g;
    if (g - f + 1 > bestLength) {
      bestLength = g - f + 1;
      bestFirst = f;
    }
    f = g + 1;
  }
  // Two frames at least: a single frame without contact at a strike is the detector's slack.
  if (bestLength >= 2) {
    p.flightStart = bestFirst;
    p.flightEnd = bestFirst + bestLength;
  }
  return p;
}

namespace {

// Whether the step aligns its clips on their flights: the clips that fly carry at least half
// the weight. Then the flying clips decide the phases' durations and the others are warped
// evenly over the whole step.
bool alignsFlights(const std::vector<BlendInput>& inputs, const std::vector<ClipPhases>& phases,
                   double& flyingWeight) {
  double total = 0.0;
  flyingWeight = 0.0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    total += inputs[i].weight;
    if (phases[i].flies()) flyingWeight += inputs[i].weight;
  }
  return total > 0.0 && flyingWeight >= 0.5 * total;
}

struct Durations {
  double contact1S = 0.0, flightS = 0.0, contact2S = 0.0;
  double totalS() const { return contact1S + flightS + contact2S; }
};

Durations durationsOf(const std::vector<BlendInput>& inputs, const std::vector<ClipPhases>& phases,
                      double timeScale) {
  Durations d;
  double flyingWeight = 0.0;
  if (alignsFlights(inputs, phases, flyingWeight)) {
    for (size_t i = 0; i < inputs.size(); ++i) {
      if (!phases[i].flies()) continue;
      const double w = inputs[i].weight / flyingWeight;
      const double dt = inputs[i].source->motion.frameTimeS();
      d.contact1S += w * (phases[i].flightStart - phases[i].start) * dt / timeScale;
      d.flightS += w * (phases[i].flightEnd - phases[i].flightStart) * dt;
      d.contact2S += w * (phases[i].end - phases[i].flightEnd) * dt / timeScale;
    }
  } else {
    double total = 0.0;
    for (const BlendInput& in : inputs) total += in.weight;
    for (size_t i = 0; i < inputs.size(); ++i) {
      d.contact1S += inputs[i].weight / total * (phases[i].end - phases[i].start) *
                     inputs[i].source->motion.frameTimeS() / timeScale;
    }
  }
  return d;
}

std::vector<ClipPhases> phasesOf(const std::vector<BlendInput>& inputs) {
  std::vector<ClipPhases> out;
  for (const BlendInput& in : inputs) out.push_back(clipPhases(*in.source, *in.clip));
  return out;
}

}  // namespace

StepTiming stepTiming(const std::vector<BlendInput>& inputs, double timeScale) {
  const Durations d = durationsOf(inputs, phasesOf(inputs), timeScale);
  return {d.contact1S + d.contact2S, d.flightS};
}

double horizontalSpeedMps(const Motion& motion, const std::vector<int>& pelvis, int first, int last,
                          const GroundAxes& axes) {
  if (last <= first) return 0.0;
  double pathM = 0.0;
  Eigen::Vector3d previous = pelvisPosition(motion, first, pelvis);
  for (int f = first + 1; f <= last; ++f) {
    const Eigen::Vector3d p = pelvisPosition(motion, f, pelvis);
    pathM += std::hypot(p[axes.forward] - previous[axes.forward],
                        p[axes.lateral] - previous[axes.lateral]);
    previous = p;
  }
  return pathM / ((last - first) * motion.frameTimeS());
}

StepSegment blendStep(const std::vector<BlendInput>& inputs, const Skeleton& skeleton,
                      const std::vector<int>& pelvis, Axis upAxis, const BlendOptions& options) {
  if (inputs.empty()) throw std::invalid_argument("blendStep: no clips");
  if (!(options.frameTimeS > 0.0) || !(options.timeScale > 0.0)) {
    throw std::invalid_argument("blendStep: frame time and time scale must be > 0");
  }
  const int joints = skeleton.jointCount();
  double weightSum = 0.0;
  for (const BlendInput& in : inputs) {
    if (!in.source || !in.clip) throw std::invalid_argument("blendStep: missing clip or source");
    if (in.source->motion.jointCount() != joints) {
      throw std::invalid_argument("blendStep: clip '" + in.clip->take.id +
                                  "' has a different joint layout from the output skeleton");
    }
    const int last = in.source->motion.frameCount() - 1;
    if (in.clip->startFrame < 0 || in.clip->endFrame > last ||
        in.clip->endFrame <= in.clip->startFrame) {
      throw std::invalid_argument("blendStep: clip frames " + std::to_string(in.clip->startFrame) +
                                  ".." + std::to_string(in.clip->endFrame) + " of '" +
                                  in.clip->take.id + "' lie outside its " +
                                  std::to_string(last + 1) + "-frame prepared motion");
    }
    weightSum += in.weight;
  }
  if (!(weightSum > 0.0)) throw std::invalid_argument("blendStep: weights sum to zero");

  const GroundAxes axes(upAxis);
  const double dt = options.frameTimeS;
  const std::vector<ClipPhases> phases = phasesOf(inputs);
  double flyingWeight = 0.0;
  const bool aligned = alignsFlights(inputs, phases, flyingWeight);
  const Durations durations = durationsOf(inputs, phases, options.timeScale);

  StepSegment segment;
  segment.pre = std::max(0, options.pre);
  segment.post = std::max(0, options.post);
  segment.frames = std::max(2, static_cast<int>(std::lround(durations.totalS() / dt)));
  segment.flightS = durations.flightS;
  // Whole frames: the contact phases take up the rounding (under half a frame), so that a flight
  // keeps its duration exactly.
  const double contactS = durations.contact1S + durations.contact2S;
  const double stretch =
      contactS > 1e-9 ? std::max(0.0, segment.frames * dt - durations.flightS) / contactS : 1.0;
  std::vector<TimeMap> maps;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const ClipPhases& p = phases[i];
    TimeMap map;
    if (aligned && p.flies()) {
      const double t1 = durations.contact1S * stretch;
      const double t2 = t1 + durations.flightS;
      map.atS = {0.0, t1, t2, segment.frames * dt};
      map.frame = {p.start, p.flightStart, p.flightEnd, p.end};
    } else {
      map.atS = {0.0, segment.frames * dt};
      map.frame = {p.start, p.end};
    }
    maps.push_back(std::move(map));
  }
  const int total = segment.pre + segment.frames + segment.post + 1;
  segment.motion = Motion(skeleton, dt, total);
  segment.motion.setUpAxis(upAxis);
  segment.motion.source().format = "synthetic";
  segment.leftContact.assign(static_cast<size_t>(total), 0);
  segment.rightContact.assign(static_cast<size_t>(total), 0);

  std::vector<Normaliser> normalisers;
  std::vector<Motion> scratch;
  for (const BlendInput& in : inputs) {
    normalisers.push_back(makeNormaliser(*in.source, *in.clip, pelvis, axes));
    scratch.emplace_back(in.source->motion.skeleton(), in.source->motion.frameTimeS(), 1);
    segment.riseM += in.weight / weightSum * normalisers.back().riseM * in.retargetScale;
  }
  std::vector<bool> positional(static_cast<size_t>(joints), false);
  for (int j = 1; j < joints; ++j) {
    for (Channel c : skeleton.joint(j).channels) {
      if (!isRotation(c)) positional[static_cast<size_t>(j)] = true;
    }
  }

  for (int f = 0; f < total; ++f) {
    const double tS = (f - segment.pre) * dt;
    double left = 0.0, right = 0.0, accumulated = 0.0;
    for (size_t c = 0; c < inputs.size(); ++c) {
      const BlendInput& in = inputs[c];
      const Motion& src = in.source->motion;
      const double srcDt = src.frameTimeS();
      const double srcFrame = maps[c](tS);
      sampleFrame(src, srcFrame * srcDt, scratch[c], 0, RotationBlend::Fast);
      Motion& s = scratch[c];
      if (pelvis.size() > 1) {
        // The trajectory sits on a child of a static root (Bandai: joint_Root > Hips, both
        // with position channels, in the take's world coordinates). Fold it into joint 0 so
        // that normalising joint 0 normalises the whole body, and takes can be blended.
        const int p = pelvis.back();
        Eigen::Vector3d t0 = s.localTranslationM(0, 0);
        Eigen::Quaterniond q0 = s.localRotation(0, 0);
        for (size_t i = 1; i + 1 < pelvis.size(); ++i) {
          t0 += q0 * s.localTranslationM(0, pelvis[i]);
          q0 = q0 * s.localRotation(0, pelvis[i]);
        }
        const Eigen::Vector3d rest = src.skeleton().joint(p).restOffsetM;
        s.setLocalTranslationM(0, 0,
                               s.localTranslationM(0, 0) + q0 * (s.localTranslationM(0, p) - rest));
        s.setLocalTranslationM(0, p, rest);
      }
      // Into the step's ground frame, then retargeted (scaled about the anchor).
      const Normaliser& n = normalisers[c];
      s.setLocalTranslationM(0, 0, n.unyaw * (s.localTranslationM(0, 0) - n.anchorM));
      s.setLocalRotation(0, 0, n.unyaw * s.localRotation(0, 0));
      if (in.retargetScale != 1.0) {
        const Eigen::Vector3d p = pelvisPosition(s, 0, pelvis);
        s.setLocalTranslationM(0, 0, s.localTranslationM(0, 0) + (in.retargetScale - 1.0) * p);
      }
      const int contactFrame =
          std::clamp(static_cast<int>(std::lround(srcFrame)), 0, src.frameCount() - 1);
      const double w = in.weight / weightSum;
      const auto flag = [contactFrame](const std::vector<unsigned char>& v) {
        return contactFrame < static_cast<int>(v.size()) && v[static_cast<size_t>(contactFrame)];
      };
      left += w * flag(in.source->leftContact);
      right += w * flag(in.source->rightContact);

      // Incremental weighted slerp: after input c, the result is the weighted mean of 0..c.
      accumulated += w;
      const double t = accumulated > 0.0 ? w / accumulated : 1.0;
      for (int j = 0; j < joints; ++j) {
        const Eigen::Quaterniond q = segment.motion.localRotation(f, j);
        const Eigen::Quaterniond qs = s.localRotation(0, j);
        segment.motion.setLocalRotation(f, j, c == 0 ? qs : interpolateRotation(q, qs, t));
        if (j == 0 || positional[static_cast<size_t>(j)]) {
          const Eigen::Vector3d p = segment.motion.localTranslationM(f, j);
          segment.motion.setLocalTranslationM(
              f, j,
              c == 0 ? s.localTranslationM(0, j)
                     : Eigen::Vector3d((1.0 - t) * p + t * s.localTranslationM(0, j)));
        }
      }
    }
    segment.leftContact[static_cast<size_t>(f)] = left >= 0.5 ? 1 : 0;
    segment.rightContact[static_cast<size_t>(f)] = right >= 0.5 ? 1 : 0;
  }

  const int first = segment.pre, last = segment.pre + segment.frames;
  segment.sourceMps = horizontalSpeedMps(segment.motion, pelvis, first, last, axes);
  if (options.wantedMps >= 0.0 && segment.sourceMps > 1e-6) {
    // Stride length, within its bounds: what they cannot close is reported, not stretched.
    segment.speedScale = std::clamp(options.wantedMps / segment.sourceMps,
                                    std::min(options.strideScaleMin, options.strideScaleMax),
                                    std::max(options.strideScaleMin, options.strideScaleMax));
    // Scaling every horizontal pelvis position about the strike position scales every
    // frame-to-frame displacement, hence the path length, by exactly speedScale.
    const Eigen::Vector3d origin = pelvisPosition(segment.motion, first, pelvis);
    for (int f = 0; f < total; ++f) {
      Eigen::Vector3d d = pelvisPosition(segment.motion, f, pelvis) - origin;
      d[axes.up] = 0.0;
      segment.motion.setLocalTranslationM(
          f, 0, segment.motion.localTranslationM(f, 0) + (segment.speedScale - 1.0) * d);
    }
  }
  segment.achievedMps = horizontalSpeedMps(segment.motion, pelvis, first, last, axes);
  return segment;
}

}  // namespace stepgraph
