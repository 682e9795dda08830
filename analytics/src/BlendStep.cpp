#include "stepgraph/analytics/BlendStep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stepgraph/analytics/Resample.h"

namespace stepgraph {

namespace {

// Per input: the transform into the step's ground frame, fixed at the clip's strike frame.
struct Normaliser {
  Eigen::Vector3d anchorM;   // pelvis at the strike, with the support level as its height
  Eigen::Quaterniond unyaw;  // removes the pelvis heading at the strike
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
  n.unyaw = yawRotation(-headingRad(q, axes), axes);
  n.riseM = source.supportAt(clip.endFrame) - source.supportAt(clip.startFrame);
  return n;
}

Eigen::Vector3d pelvisPosition(const Motion& motion, int frame, const std::vector<int>& pelvis) {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  chainPose(motion, frame, pelvis, p, q);
  return p;
}

}  // namespace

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
  double durationS = 0.0;
  for (const BlendInput& in : inputs) {
    durationS += in.weight / weightSum * (in.clip->endFrame - in.clip->startFrame) *
                 in.source->motion.frameTimeS();
  }
  durationS /= options.timeScale;

  StepSegment segment;
  segment.pre = std::max(0, options.pre);
  segment.post = std::max(0, options.post);
  segment.frames = std::max(2, static_cast<int>(std::lround(durationS / dt)));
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
    const double u = static_cast<double>(f - segment.pre) / segment.frames;
    double left = 0.0, right = 0.0, accumulated = 0.0;
    for (size_t c = 0; c < inputs.size(); ++c) {
      const BlendInput& in = inputs[c];
      const Motion& src = in.source->motion;
      const double srcDt = src.frameTimeS();
      const double srcFrame = in.clip->startFrame + u * (in.clip->endFrame - in.clip->startFrame);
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
        s.localTranslationM(0, 0) += q0 * (s.localTranslationM(0, p) - rest);
        s.localTranslationM(0, p) = rest;
      }
      // Into the step's ground frame, then retargeted (scaled about the anchor).
      const Normaliser& n = normalisers[c];
      s.localTranslationM(0, 0) = n.unyaw * (s.localTranslationM(0, 0) - n.anchorM);
      s.localRotation(0, 0) = n.unyaw * s.localRotation(0, 0);
      if (in.retargetScale != 1.0) {
        const Eigen::Vector3d p = pelvisPosition(s, 0, pelvis);
        s.localTranslationM(0, 0) += (in.retargetScale - 1.0) * p;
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
        Eigen::Quaterniond& q = segment.motion.localRotation(f, j);
        const Eigen::Quaterniond& qs = s.localRotation(0, j);
        q = c == 0 ? qs : interpolateRotation(q, qs, t);
        if (j == 0 || positional[static_cast<size_t>(j)]) {
          Eigen::Vector3d& p = segment.motion.localTranslationM(f, j);
          p = c == 0 ? s.localTranslationM(0, j)
                     : Eigen::Vector3d((1.0 - t) * p + t * s.localTranslationM(0, j));
        }
      }
    }
    segment.leftContact[static_cast<size_t>(f)] = left >= 0.5 ? 1 : 0;
    segment.rightContact[static_cast<size_t>(f)] = right >= 0.5 ? 1 : 0;
  }

  const int first = segment.pre, last = segment.pre + segment.frames;
  segment.sourceMps = horizontalSpeedMps(segment.motion, pelvis, first, last, axes);
  if (options.wantedMps >= 0.0 && segment.sourceMps > 1e-6) {
    segment.speedScale = options.wantedMps / segment.sourceMps;
    // Scaling every horizontal pelvis position about the strike position scales every
    // frame-to-frame displacement, hence the path length, by exactly speedScale.
    const Eigen::Vector3d origin = pelvisPosition(segment.motion, first, pelvis);
    for (int f = 0; f < total; ++f) {
      Eigen::Vector3d d = pelvisPosition(segment.motion, f, pelvis) - origin;
      d[axes.up] = 0.0;
      segment.motion.localTranslationM(f, 0) += (segment.speedScale - 1.0) * d;
    }
  }
  segment.achievedMps = horizontalSpeedMps(segment.motion, pelvis, first, last, axes);
  return segment;
}

}  // namespace stepgraph
