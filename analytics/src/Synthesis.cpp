#include "stepgraph/analytics/Synthesis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "stepgraph/analytics/BlendStep.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

namespace {

using TakeKey = TakeRef;

std::string takeLabel(const TakeKey& key) {
  return key.name();
}

double legLengthM(const Motion& motion) {
  if (const auto legs = findLegChains(motion.skeleton())) {
    return 0.5 * (legs->left.lengthM + legs->right.lengthM);
  }
  return restHeightM(motion);  // no legs found: the body height ratio is the next best scale
}

// Memoises which takes can be blended with a reference take (skeletonsCompatible).
class Compatibility {
 public:
  explicit Compatibility(ClipProvider& provider) : provider_(provider) {}
  bool operator()(const TakeKey& reference, const TakeKey& other) {
    if (reference == other) return true;
    const auto key = std::make_pair(reference, other);
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      const Skeleton& a = provider_.skeleton(reference);
      const Skeleton& b = provider_.skeleton(other);
      it = cache_.emplace(key, skeletonsCompatible(a, b)).first;
    }
    return it->second;
  }

 private:
  ClipProvider& provider_;
  std::map<std::pair<TakeKey, TakeKey>, bool> cache_;
};

// A gait step: the other foot strikes at the clip's end (within two frames), so the feet keep
// alternating across the seam. Hops and two-footed landings end on the same foot.
bool endsWithOtherFootStrike(const ClipSource& source, const StepClip& clip) {
  const auto& other = clip.foot == Foot::Left ? source.rightContact : source.leftContact;
  const int n = static_cast<int>(other.size());
  if (n == 0) return true;  // no contacts to check against
  // 64-bit: a table's end_frame may be as large as an int holds (endFrame + 2 overflowed).
  const long long last = std::min<long long>(n - 1, static_cast<long long>(clip.endFrame) + 2);
  for (long long f = std::max(1LL, static_cast<long long>(clip.endFrame) - 2); f <= last; ++f) {
    if (other[static_cast<size_t>(f)] && !other[static_cast<size_t>(f - 1)]) return true;
  }
  return false;
}

// A forward step: the pelvis travels within 35 degrees of where it faces at the strike. Blending
// a forward step with a sideways or backward one (cmu_bvh/09/09_12 walks every way) would cancel
// part of the displacement, and a turning step bends the path. All our skeletons face their
// root's local forward axis (travel angles of straight walks and runs lie within +-15 degrees).
// Steps that barely move (standing) pass.
bool travelsForward(const ClipSource& source, const StepClip& clip) {
  const GroundAxes axes(source.motion.upAxis());
  const std::vector<int> pelvis = pelvisChain(source.motion);
  Eigen::Vector3d p0, p1;
  Eigen::Quaterniond q0, q1;
  chainPose(source.motion, clip.startFrame, pelvis, p0, q0);
  chainPose(source.motion, clip.endFrame, pelvis, p1, q1);
  const Eigen::Vector3d d = yawRotation(-headingRad(q0, axes), axes) * (p1 - p0);
  if (std::hypot(d[axes.forward], d[axes.lateral]) < 0.05) return true;
  return std::abs(std::atan2(d[axes.lateral], d[axes.forward])) <= 35.0 * M_PI / 180.0;
}

// A stair step that climbs (or descends) a stair: its support rises (falls) by at least 8 cm
// from its strike to the next. The last step onto a landing also belongs to stairs_up, but its
// next strike lands on the same level while the pelvis still rises onto it: chaining it with
// another step leaves the pelvis 0.2 m too high or drops it at the seam (the body and the
// support no longer agree), so synthesis prefers real flight steps on stairs. Other actions
// pass.
bool climbsWithItsAction(const ClipSource& source, const StepClip& clip) {
  constexpr double kMinRiseM = 0.08;
  const double riseM = source.supportAt(clip.endFrame) - source.supportAt(clip.startFrame);
  if (clip.action == "stairs_up") return riseM >= kMinRiseM;
  if (clip.action == "stairs_down") return riseM <= -kMinRiseM;
  return true;
}

}  // namespace

bool preferredBlendClip(const ClipSource& source, const StepClip& clip) {
  return endsWithOtherFootStrike(source, clip) && travelsForward(source, clip) &&
         climbsWithItsAction(source, clip);
}

namespace {

// A table that does not match its takes (edited, or hostile) must not index past them: every
// clip is checked against its prepared take before its frames are read.
void checkClipWithinSource(const ClipSource& source, const StepClip& clip) {
  if (clip.startFrame < 0 || clip.endFrame <= clip.startFrame ||
      clip.endFrame >= source.motion.frameCount()) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         "clip of take '" + clip.take.name() + "' spans frames " +
                             std::to_string(clip.startFrame) + ".." +
                             std::to_string(clip.endFrame) + ", outside its " +
                             std::to_string(source.motion.frameCount()) +
                             "-frame prepared motion: the table does not match its takes "
                             "(re-run stepgraph analyze)");
  }
}

std::vector<std::pair<int, double>> weightedClips(const PlannedStep& step) {
  std::vector<std::pair<int, double>> out;
  if (step.clips.primary >= 0) out.emplace_back(step.clips.primary, step.clips.weight);
  if (step.clips.secondary >= 0) out.emplace_back(step.clips.secondary, 1.0 - step.clips.weight);
  return out;
}

}  // namespace

Skeleton exportSkeleton(const Skeleton& skeleton) {
  Skeleton out = skeleton;
  for (int j = 0; j < out.jointCount(); ++j) {
    Joint& joint = out.joint(j);
    if (joint.isEndSite) continue;
    std::vector<Channel> channels = joint.channels;
    auto has = [&channels](Channel c) {
      return std::find(channels.begin(), channels.end(), c) != channels.end();
    };
    if (j == 0) {
      std::vector<Channel> positions;
      for (Channel c : {Channel::Xposition, Channel::Yposition, Channel::Zposition}) {
        if (!has(c)) positions.push_back(c);
      }
      channels.insert(channels.begin(), positions.begin(), positions.end());
    }
    for (Channel c : {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}) {
      if (!has(c)) channels.push_back(c);
    }
    joint.channels = channels;
  }
  return out;
}

SynthesisResult synthesize(const LookupTable& table, const SynthesisRequest& request,
                           ClipProvider& clips, const SynthesisOptions& options) {
  Compatibility compatible(clips);
  PlanOptions planOptions;
  planOptions.clipSelection.maxTimeScale = options.maxTimeScale;
  planOptions.clipSelection.accept = options.accept;
  // Per-clip caches (by index into table.clips; the planner hands out references into it), so
  // repeated planning does not re-derive what it already knows.
  auto clipIndex = [&table](const StepClip& clip) {
    return static_cast<size_t>(&clip - table.clips.data());
  };
  std::vector<signed char> preferred(table.clips.size(), -1);
  planOptions.clipSelection.prefer = [&](const StepClip& clip) {
    signed char& cached = preferred[clipIndex(clip)];
    if (cached < 0) {
      // A clip database knows every clip's answer without decoding its take.
      const std::optional<bool> stored = clips.storedPreference(clip);
      if (stored) {
        cached = *stored ? 1 : 0;
      } else {
        const ClipSource& source = clips.source(clip.take);
        checkClipWithinSource(source, clip);
        cached = preferredBlendClip(source, clip) ? 1 : 0;
      }
    }
    return cached == 1;
  };
  planOptions.firstFoot = options.firstFoot;
  SynthesisPlan plan = planSynthesis(table, request, planOptions);

  // The database skeleton: the take whose skeleton the largest share of the blend weight can
  // be applied to. Clips that cannot be (another layout or convention) are planned out.
  auto keyOf = [&table](int clip) {
    const StepClip& c = table.clips[static_cast<size_t>(clip)];
    return c.take;
  };
  std::vector<std::pair<TakeKey, double>> used;  // planned clips' takes with their weights
  {
    std::map<TakeKey, double> byTake;
    for (const PlannedStep& step : plan.steps) {
      for (const auto& [clip, w] : weightedClips(step)) byTake[keyOf(clip)] += w;
    }
    used.assign(byTake.begin(), byTake.end());
  }
  TakeKey reference = used.front().first;
  double best = -1.0;
  bool allCompatible = true;
  std::vector<TakeKey> candidates;
  if (options.referenceTake) {
    candidates.push_back(*options.referenceTake);
    clips.source(candidates.back());  // fails clearly if absent
  } else {
    for (const auto& u : used) candidates.push_back(u.first);
  }
  for (const TakeKey& candidate : candidates) {
    double weight = 0.0;
    bool all = true;
    for (const auto& [other, w] : used) {
      if (compatible(candidate, other)) {
        weight += w;
      } else {
        all = false;
      }
    }
    if (weight > best + 1e-12 || candidates.size() == 1) {
      best = weight;
      reference = candidate;
      allCompatible = all;
    }
  }
  SynthesisResult result;
  if (!allCompatible) {
    std::set<std::string> excluded;
    const ClipFilter userAccept = options.accept;
    std::vector<signed char> fits(table.clips.size(), -1);
    planOptions.clipSelection.accept = [&, userAccept](const StepClip& clip) {
      if (userAccept && !userAccept(clip)) return false;
      signed char& cached = fits[clipIndex(clip)];
      if (cached < 0) cached = compatible(reference, clip.take) ? 1 : 0;
      if (cached == 0) excluded.insert(takeLabel(clip.take));
      return cached == 1;
    };
    plan = planSynthesis(table, request, planOptions);
    result.excludedLayouts.assign(excluded.begin(), excluded.end());
    std::string list;
    for (auto it = excluded.begin();
         it != excluded.end() && std::distance(excluded.begin(), it) < 3; ++it) {
      list += (list.empty() ? "" : ", ") + *it;
    }
    if (excluded.size() > 3) list += ", ...";
    plan.warnings.push_back(std::to_string(excluded.size()) +
                            " take(s) whose skeleton does not match " + takeLabel(reference) +
                            " were not blended (" + list + ")");
  }

  const ClipSource& referenceSource = clips.source(reference);
  const Motion& referenceMotion = referenceSource.motion;
  const Skeleton skeleton = exportSkeleton(referenceMotion.skeleton());
  const std::vector<int> pelvis = pelvisChain(referenceMotion);
  const Axis up = referenceMotion.upAxis();
  const double referenceLegM = legLengthM(referenceMotion);
  const double dt =
      table.analysisFrameTimeS > 0.0 ? table.analysisFrameTimeS : referenceMotion.frameTimeS();
  const int halfWindow = seamHalfWindowFrames(options.stitch.blendWindowS, dt);

  result.requested = request;
  result.request = plan.request;
  result.origin = plan.graph->origin;
  result.target = plan.graph->target;
  result.window = plan.window;
  result.profile = plan.profile;
  result.warnings = plan.warnings;
  result.referenceTake = reference;
  result.frameTimeS = dt;

  std::map<TakeKey, double> retarget;
  std::vector<StepSegment> segments;
  segments.reserve(plan.steps.size());
  for (const PlannedStep& step : plan.steps) {
    SynthesizedStep out;
    out.plan = step;
    std::vector<BlendInput> inputs;
    for (const auto& [clip, w] : weightedClips(step)) {
      const StepClip& c = table.clips[static_cast<size_t>(clip)];
      const TakeKey& key = c.take;
      const ClipSource& source = clips.source(c.take);
      checkClipWithinSource(source, c);
      if (std::abs(source.motion.frameTimeS() - dt) > 1e-6) {
        throw SynthesisError(SynthesisError::Kind::ClipSource,
                             "take '" + takeLabel(key) + "' is prepared at " +
                                 std::to_string(source.motion.frameTimeS()) +
                                 " s per frame but the table's clips are at " + std::to_string(dt) +
                                 " s");
      }
      auto it = retarget.find(key);
      if (it == retarget.end()) {
        const double leg = legLengthM(source.motion);
        it = retarget.emplace(key, leg > 1e-6 ? referenceLegM / leg : 1.0).first;
      }
      inputs.push_back({&source, &c, w, it->second});
      out.clips.push_back({clip, c.take, c.startFrame, c.endFrame, c.speedMps, w});
    }
    BlendOptions blend;
    blend.frameTimeS = dt;
    blend.timeScale = step.clips.timeScale;
    blend.wantedMps = step.wantedMps;
    blend.pre = halfWindow;
    blend.post = halfWindow;
    segments.push_back(blendStep(inputs, skeleton, pelvis, up, blend));
    out.sourceMps = segments.back().sourceMps;
    out.speedScale = segments.back().speedScale;
    out.timeScale = step.clips.timeScale;
    if (segments.back().sourceMps < 1e-6 && step.wantedMps > 1e-3) {
      result.warnings.push_back("step " + std::to_string(step.step) +
                                ": the clips do not move, so the root speed cannot be scaled");
    }
    if (out.speedScale > 1.3 || out.speedScale < 0.77) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "step %d: the root speed is scaled by %.2f to reach %.2f m/s (no clips close "
                    "to it); expect longer strides than the clips'",
                    step.step, out.speedScale, step.wantedMps);
      result.warnings.push_back(buf);
    }
    result.steps.push_back(std::move(out));
  }

  StitchedMotion stitched = stitchSteps(segments, pelvis, options.stitch);
  // From rest or to rest: stand still before the first step or after the last.
  const int holdFrames = static_cast<int>(std::lround(options.restHoldS / dt));
  result.leadHoldFrames =
      !plan.steps.empty() && plan.steps.front().rest == RestKind::From ? holdFrames : 0;
  result.tailHoldFrames =
      !plan.steps.empty() && plan.steps.back().rest == RestKind::To ? holdFrames : 0;
  holdAtEnds(stitched, result.leadHoldFrames, result.tailHoldFrames);
  result.motion = std::move(stitched.motion);
  result.motion.source().path.clear();
  result.motion.source().unitScaleM = referenceMotion.source().unitScaleM;
  result.motion.source().unitsGuess = referenceMotion.source().unitsGuess;
  result.motion.source().fileFrameCount = result.motion.frameCount();
  result.seamFrames = stitched.seamFrames;
  result.seamHalfWindows = stitched.seamHalfWindows;
  result.leftContact = std::move(stitched.leftContact);
  result.rightContact = std::move(stitched.rightContact);
  result.supportLevelM = std::move(stitched.supportLevelM);
  for (size_t s = 0; s < result.steps.size(); ++s) {
    result.steps[s].startFrame = stitched.stepStartFrames[s];
    result.steps[s].endFrame = stitched.stepStartFrames[s + 1];
  }

  const std::optional<LegChains> legs = findLegChains(skeleton);
  if (legs) {
    // One FK pass serves the before-lock skating and the lock itself.
    const std::vector<Eigen::Vector3d> positions = computeAllPositions(result.motion);
    result.slidesBeforeIk = measureContactSlides(result.motion, positions, *legs,
                                                 result.leftContact, result.rightContact);
    for (const ContactSlide& c : result.slidesBeforeIk) {
      result.meanSlideBeforeIkCm += c.slideCm;
      result.maxSlideBeforeIkCm = std::max(result.maxSlideBeforeIkCm, c.slideCm);
    }
    if (!result.slidesBeforeIk.empty()) {
      result.meanSlideBeforeIkCm /= static_cast<double>(result.slidesBeforeIk.size());
    }
    if (options.lockFeet) {
      result.footLock = lockFeet(result.motion, positions, *legs, result.leftContact,
                                 result.rightContact, options.footLock);
      result.footLocked = true;
      if (result.footLock.unreachedFrames > 0) {
        result.warnings.push_back(std::to_string(result.footLock.unreachedFrames) +
                                  " frame(s) where a locked foot was out of the leg's reach");
      }
    }
  } else {
    result.warnings.push_back(
        "no leg chains found by name: feet are not locked and skating is "
        "not measured");
  }

  MetricsInput metrics;
  metrics.motion = &result.motion;
  metrics.pelvis = pelvis;
  metrics.legs = legs;
  metrics.leftContact = result.leftContact;
  metrics.rightContact = result.rightContact;
  metrics.stepStartFrames = stitched.stepStartFrames;
  for (const auto& step : result.steps) metrics.wantedMps.push_back(step.plan.wantedMps);
  metrics.seamFrames = result.seamFrames;
  metrics.seamHalfWindows = result.seamHalfWindows;
  metrics.supportLevelM = stitched.groundLevelM;
  result.metrics = computeQualityMetrics(metrics);
  for (size_t s = 0; s < result.steps.size() && s < result.metrics.stepAchievedMps.size(); ++s) {
    result.steps[s].achievedMps = result.metrics.stepAchievedMps[s];
  }
  if (!result.metrics.finite) {
    throw SynthesisError(SynthesisError::Kind::InvalidInput,
                         "the synthesised motion contains NaN or Inf (a clip source is corrupt)");
  }
  return result;
}

}  // namespace stepgraph
