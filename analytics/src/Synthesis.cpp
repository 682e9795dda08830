#include "stepgraph/analytics/Synthesis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "stepgraph/analytics/BlendStep.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/SynthesisFrames.h"
#include "stepgraph/analytics/SynthesisOptionTable.h"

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
// Takes of one subject share a skeleton exactly, so compatibility is decided once per pair of
// distinct skeletons (the provider's fingerprints), not per pair of takes.
class Compatibility {
 public:
  explicit Compatibility(ClipProvider& provider) : provider_(provider) {}
  bool operator()(const TakeKey& reference, const TakeKey& other) {
    if (reference == other) return true;
    const std::uint64_t a = provider_.skeletonFingerprint(reference);
    const std::uint64_t b = provider_.skeletonFingerprint(other);
    if (a == b) return true;
    const auto key = std::make_pair(a, b);
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      it = cache_
               .emplace(key, skeletonsCompatible(provider_.skeleton(reference),
                                                 provider_.skeleton(other)))
               .first;
    }
    return it->second;
  }

 private:
  ClipProvider& provider_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, bool> cache_;
};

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

void validateSynthesisOptions(const SynthesisOptions& o) {
  // The ranges are the option table's (synthesis rows): the scales' lower bounds in (0, 1], their
  // upper in [1, 4] (1 = unchanged), the hold in [0, 10] s, the seam half-life in [0.001, 1] s,
  // the ranking's angles in [0, 180] degrees.
  checkSynthesisOptionRanges(o);
}

namespace {

// The output's skeleton and what every step is placed with.
struct OutputFrame {
  TakeRef reference;
  Skeleton skeleton;
  std::vector<int> pelvis;
  Axis up = Axis::Y;
  double legM = 1.0;
  double frameTimeS = 1.0 / 60.0;
};

// Step 1: the plan. Clips are only blended with clips of a compatible skeleton, so the corpus
// falls into skeleton families (CMU ASF, CMU BVH, Bandai, ...): every family that can serve the
// request is planned, every step's clips ranked within it, and the plan whose steps rank best
// in all is kept (before, the family of the largest blend weight of an unconstrained plan
// decided, however poorly its clips then fitted). Its output skeleton is that of the take
// carrying most of the blend weight. planOnOneSkeleton runs the named steps below in order.
double planCostMps(const SynthesisPlan& plan) {
  double cost = 0.0;
  for (const PlannedStep& step : plan.steps) cost += step.ranking.choiceCostMps;
  return cost;
}

// The takes of the table's usable clips, numbered, and each clip's take number (-1: none), so
// that a family's filter is a lookup, not a comparison of take names.
struct ClipTakes {
  std::vector<TakeKey> takes;  ///< sorted, distinct
  std::vector<int> ofClip;     ///< per clip of the table
};

ClipTakes clipTakes(const LookupTable& table) {
  std::set<TakeKey> distinct;
  for (const StepClip& clip : table.clips)
    if (usableClip(clip)) distinct.insert(clip.take);
  ClipTakes out;
  out.takes.assign(distinct.begin(), distinct.end());
  out.ofClip.assign(table.clips.size(), -1);
  for (size_t c = 0; c < table.clips.size(); ++c) {
    const auto it = std::lower_bound(out.takes.begin(), out.takes.end(), table.clips[c].take);
    if (it != out.takes.end() && *it == table.clips[c].take)
      out.ofClip[c] = static_cast<int>(it - out.takes.begin());
  }
  return out;
}

// A clip of `family`: accepted by the caller's filter (options.accept) and of a take whose
// skeleton is compatible with the family's representative. Compatibility is decided once per
// take here, not per clip in the ranking's loops.
ClipFilter familyFilter(const LookupTable& table, const ClipTakes& takes, const TakeKey& family,
                        Compatibility& compatible, const SynthesisOptions& options) {
  auto fits = std::make_shared<std::vector<unsigned char>>(takes.takes.size(), 0);
  for (size_t t = 0; t < takes.takes.size(); ++t)
    (*fits)[t] = compatible(family, takes.takes[t]) ? 1 : 0;
  const StepClip* first = table.clips.data();
  const ClipFilter* accept = &options.accept;
  const std::vector<int>* ofClip = &takes.ofClip;
  return ClipFilter([first, accept, ofClip, fits](const StepClip& clip) {
    if (*accept && !(*accept)(clip)) return false;
    const int t = (*ofClip)[static_cast<size_t>(&clip - first)];
    return t >= 0 && (*fits)[static_cast<size_t>(t)] == 1;
  });
}

// One representative take per family: the asked reference take's (--skeleton) alone, or one
// take per distinct skeleton, then one per family of compatible skeletons.
std::vector<TakeKey> skeletonFamilies(const ClipTakes& takes, ClipProvider& clips,
                                      const SynthesisOptions& options, Compatibility& compatible) {
  std::vector<TakeKey> families;
  if (options.referenceTake) {
    clips.source(*options.referenceTake);  // fails clearly if absent
    families.push_back(*options.referenceTake);
    return families;
  }
  std::map<std::uint64_t, TakeKey> distinct;
  for (const TakeKey& take : takes.takes) distinct.emplace(clips.skeletonFingerprint(take), take);
  for (const auto& entry : distinct) {
    if (std::none_of(families.begin(), families.end(),
                     [&](const TakeKey& r) { return compatible(r, entry.second); }))
      families.push_back(entry.second);
  }
  return families;
}

// The plan options every family shares: the ranking and its scale bounds, the clips' traits
// (looked up once per clip for all the plans: the provider keys them by take and frames), the
// first foot and the table's index. `traitsCache` (one slot per clip) and `index` must outlive
// the options.
PlanOptions sharedPlanOptions(const LookupTable& table, ClipProvider& clips,
                              const SynthesisOptions& options, const PlanIndex& index,
                              std::vector<const ClipTraits*>& traitsCache) {
  PlanOptions planOptions;
  planOptions.ranking = options.ranking;
  planOptions.ranking.timeScaleMin = options.timeScaleMin;
  planOptions.ranking.timeScaleMax = options.timeScaleMax;
  planOptions.ranking.strideScaleMin = options.strideScaleMin;
  planOptions.ranking.strideScaleMax = options.strideScaleMax;
  traitsCache.assign(table.clips.size(), nullptr);
  const StepClip* first = table.clips.data();
  planOptions.traits = [&clips, &traitsCache, first](const StepClip& clip) -> const ClipTraits& {
    const ClipTraits*& cached = traitsCache[static_cast<size_t>(&clip - first)];
    if (!cached) cached = &clips.traits(clip);
    return *cached;
  };
  planOptions.firstFoot = options.firstFoot;
  planOptions.index = &index;
  return planOptions;
}

// The best family's plan: every family planned, the lowest summed ranking cost kept (ties to
// the first). A request the table cannot serve in any family throws the last family's reason.
struct FamilyPlan {
  SynthesisPlan plan;
  TakeKey family;
};

FamilyPlan bestFamilyPlan(const LookupTable& table, const SynthesisRequest& request,
                          const std::vector<TakeKey>& families, PlanOptions& planOptions,
                          const std::function<ClipFilter(const TakeKey&)>& filterOf) {
  std::optional<SynthesisPlan> best;
  TakeKey bestFamily;
  double bestCost = std::numeric_limits<double>::infinity();
  std::optional<SynthesisError> lastError;
  for (const TakeKey& family : families) {
    planOptions.accept = filterOf(family);
    try {
      SynthesisPlan plan = planSynthesis(table, request, planOptions);
      const double cost = planCostMps(plan);
      if (cost < bestCost - 1e-9) {
        bestCost = cost;
        best = std::move(plan);
        bestFamily = family;
      }
    } catch (const SynthesisError& e) {
      // Validation errors are the request's, whatever the family: report them at once.
      if (e.kind() != SynthesisError::Kind::NoClips) throw;
      lastError = e;
    }
  }
  if (!best) {
    if (lastError) throw *lastError;
    throw SynthesisError(SynthesisError::Kind::NoClips, "the table has no usable step clips");
  }
  return {std::move(*best), bestFamily};
}

// The output skeleton's take: the asked one (--skeleton), else the family's take carrying most
// of the plan's blend weight (ties to the first in take order).
TakeKey outputReferenceTake(const LookupTable& table, const FamilyPlan& chosen,
                            const SynthesisOptions& options) {
  if (options.referenceTake) return *options.referenceTake;
  std::map<TakeKey, double> byTake;
  for (const PlannedStep& step : chosen.plan.steps) {
    for (const auto& [clip, w] : weightedClips(step))
      byTake[table.clips[static_cast<size_t>(clip)].take] += w;
  }
  TakeKey reference = chosen.family;
  double most = -1.0;
  for (const auto& [take, w] : byTake) {
    if (w > most + 1e-12) {
      most = w;
      reference = take;
    }
  }
  return reference;
}

// What a clip's speed becomes on the reference take's skeleton: retargeting scales a stride by
// the leg-length ratio (a clip of a shorter subject runs slower on a taller one). Memoised per
// take.
std::function<double(const StepClip&)> retargetSpeedFactor(ClipProvider& clips,
                                                           const TakeKey& reference) {
  const double referenceLegM = legLengthM(clips.source(reference).motion);
  auto factors = std::make_shared<std::map<TakeKey, double>>();
  return [&clips, referenceLegM, factors](const StepClip& clip) {
    auto it = factors->find(clip.take);
    if (it == factors->end()) {
      const std::optional<LegChains> legs = findLegChains(clips.skeleton(clip.take));
      const double leg = legs ? 0.5 * (legs->left.lengthM + legs->right.lengthM) : 0.0;
      it = factors->emplace(clip.take, leg > 1e-6 ? referenceLegM / leg : 1.0).first;
    }
    return it->second;
  };
}

// The takes left out because their skeleton is not of the chosen family: listed in the result
// and, the first three named, in a warning (a user who expected them blended learns why not).
void noteExcludedTakes(const ClipTakes& takes, const TakeKey& family, const TakeKey& reference,
                       Compatibility& compatible, SynthesisPlan& plan, SynthesisResult& result) {
  std::set<std::string> excluded;
  for (const TakeKey& take : takes.takes)
    if (!compatible(family, take)) excluded.insert(takeLabel(take));
  if (excluded.empty()) return;
  result.excludedLayouts.assign(excluded.begin(), excluded.end());
  std::string list;
  for (auto it = excluded.begin(); it != excluded.end() && std::distance(excluded.begin(), it) < 3;
       ++it) {
    list += (list.empty() ? "" : ", ") + *it;
  }
  if (excluded.size() > 3) list += ", ...";
  plan.warnings.push_back(std::to_string(excluded.size()) +
                          " take(s) whose skeleton does not match " + takeLabel(reference) +
                          " were not blended (" + list + ")");
}

SynthesisPlan planOnOneSkeleton(const LookupTable& table, const SynthesisRequest& request,
                                ClipProvider& clips, const SynthesisOptions& options,
                                Compatibility& compatible, SynthesisResult& result) {
  const PlanIndex index = planIndex(table);
  std::vector<const ClipTraits*> traitsCache;
  PlanOptions planOptions = sharedPlanOptions(table, clips, options, index, traitsCache);
  const ClipTakes takes = clipTakes(table);
  const auto filterOf = [&](const TakeKey& family) {
    return familyFilter(table, takes, family, compatible, options);
  };
  const std::vector<TakeKey> families = skeletonFamilies(takes, clips, options, compatible);
  const FamilyPlan chosen = bestFamilyPlan(table, request, families, planOptions, filterOf);
  const TakeKey reference = outputReferenceTake(table, chosen, options);
  // Planned again with every clip's speed as it will be on that skeleton.
  planOptions.speedFactor = retargetSpeedFactor(clips, reference);
  planOptions.accept = filterOf(chosen.family);
  SynthesisPlan plan = planSynthesis(table, request, planOptions);
  result.referenceTake = reference;
  noteExcludedTakes(takes, chosen.family, reference, compatible, plan, result);
  return plan;
}

OutputFrame outputFrameOf(const LookupTable& table, ClipProvider& clips, const TakeRef& reference) {
  OutputFrame out;
  out.reference = reference;
  const Motion& motion = clips.source(reference).motion;
  out.skeleton = exportSkeleton(motion.skeleton());
  out.pelvis = pelvisChain(motion);
  out.up = motion.upAxis();
  out.legM = legLengthM(motion);
  out.frameTimeS = table.analysisFrameTimeS > 0.0 ? table.analysisFrameTimeS : motion.frameTimeS();
  return out;
}

// The playback rate of a step's contact phases: half of the speed change the blend still needs
// (its clips' speeds blended, against the wanted one) comes from cadence, half from stride; where
// the stride would leave its bounds, cadence takes the rest, itself within its bounds, and on
// contact only (a flight keeps its duration).
double contactTimeScale(const std::vector<BlendInput>& inputs, double wantedMps,
                        const SynthesisOptions& options) {
  const StepTiming natural = stepTiming(inputs, 1.0);
  const double durationS = natural.contactS + natural.flightS;
  if (!(durationS > 0.0) || !(wantedMps > 0.0) || natural.contactS < 0.05 * durationS) return 1.0;
  double pathM = 0.0, weights = 0.0;
  for (const BlendInput& in : inputs) {
    pathM += in.weight * in.clip->speedMps * (in.clip->endFrame - in.clip->startFrame) *
             in.source->motion.frameTimeS() * in.retargetScale;
    weights += in.weight;
  }
  if (!(pathM > 0.0) || !(weights > 0.0)) return 1.0;
  const double needed = wantedMps / (pathM / weights / durationS);
  const double stride =
      std::clamp(std::sqrt(needed), options.strideScaleMin, options.strideScaleMax);
  const double cadence = needed / stride;
  // Duration factor f/ts + (1 - f) = 1 / cadence, f the contact share of the step.
  const double f = natural.contactS / durationS;
  const double denominator = 1.0 / cadence - 1.0 + f;
  const double scale = denominator > 1e-6 ? f / denominator : options.timeScaleMax;
  return std::clamp(scale, options.timeScaleMin, options.timeScaleMax);
}

// Step 2: every planned step blended from its clips into its own ground frame.
std::vector<StepSegment> blendPlannedSteps(const LookupTable& table, const SynthesisPlan& plan,
                                           ClipProvider& clips, const OutputFrame& out,
                                           const SynthesisOptions& options,
                                           SynthesisResult& result) {
  std::map<TakeKey, double> retarget;
  std::vector<StepSegment> segments;
  segments.reserve(plan.steps.size());
  for (const PlannedStep& step : plan.steps) {
    SynthesizedStep done;
    done.plan = step;
    std::vector<BlendInput> inputs;
    for (const auto& [clip, w] : weightedClips(step)) {
      const StepClip& c = table.clips[static_cast<size_t>(clip)];
      const ClipSource& source = clips.source(c.take);
      checkClipWithinSource(source, c);
      if (std::abs(source.motion.frameTimeS() - out.frameTimeS) > 1e-6) {
        throw SynthesisError(SynthesisError::Kind::ClipSource,
                             "take '" + takeLabel(c.take) + "' is prepared at " +
                                 std::to_string(source.motion.frameTimeS()) +
                                 " s per frame but the table's clips are at " +
                                 std::to_string(out.frameTimeS) + " s");
      }
      auto it = retarget.find(c.take);
      if (it == retarget.end()) {
        const double leg = legLengthM(source.motion);
        it = retarget.emplace(c.take, leg > 1e-6 ? out.legM / leg : 1.0).first;
      }
      inputs.push_back({&source, &c, w, it->second});
      done.clips.push_back({clip, c.take, c.startFrame, c.endFrame, c.speedMps, w});
    }
    BlendOptions blend;
    blend.frameTimeS = out.frameTimeS;
    blend.timeScale = contactTimeScale(inputs, step.wantedMps, options);
    blend.wantedMps = step.wantedMps;
    blend.strideScaleMin = options.strideScaleMin;
    blend.strideScaleMax = options.strideScaleMax;
    blend.pre = kSeamExtensionFrames;
    blend.post = kSeamExtensionFrames;
    segments.push_back(blendStep(inputs, out.skeleton, out.pelvis, out.up, blend));
    // A straight request continues straight; only where no straight clip was found (the
    // transition itself turns, as a turn on a stair landing does) the clip's own turn is kept.
    if (step.ranking.rulesRelaxed && step.clips.primary >= 0)
      segments.back().turnRad =
          clips.traits(table.clips[static_cast<size_t>(step.clips.primary)]).turnDeg * kDegToRad;
    const StepSegment& seg = segments.back();
    done.sourceMps = seg.sourceMps;
    done.speedScale = seg.speedScale;
    done.timeScale = blend.timeScale;
    done.flightS = seg.flightS;
    done.reachMps = seg.achievedMps;
    if (seg.sourceMps < 1e-6 && step.wantedMps > 1e-3) {
      done.note = "its clips do not move, so no stride reaches the wanted speed";
    } else if (std::abs(seg.achievedMps - step.wantedMps) > 0.02 + 0.03 * step.wantedMps) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "reaches %.2f of the wanted %.2f m/s: its clips move at %.2f m/s, and contact "
                    "time (x%.2f-%.2f) and stride (x%.2f-%.2f) are bounded; the table has no "
                    "clip nearer",
                    seg.achievedMps, step.wantedMps, seg.sourceMps, options.timeScaleMin,
                    options.timeScaleMax, options.strideScaleMin, options.strideScaleMax);
      done.note = buf;
    }
    if (!done.note.empty())
      result.warnings.push_back("step " + std::to_string(step.step) + ": " + done.note);
    result.steps.push_back(std::move(done));
  }
  return segments;
}

// Step 4: the planted feet held where they landed, with the IK that keeps the knees' plane and
// flexion; skating before the lock is kept for comparison.
void lockPlantedFeet(SynthesisResult& result, const Motion& plain,
                     const std::vector<double>& groundLevelM, const Skeleton& skeleton,
                     const SynthesisOptions& options) {
  const std::optional<LegChains> legs = findLegChains(skeleton);
  if (!legs) {
    result.warnings.push_back(
        "no leg chains found by name: feet are not locked and skating is not measured");
    return;
  }
  // One FK pass serves the before-lock skating and the lock itself.
  const std::vector<Eigen::Vector3d> positions = computeAllPositions(result.motion);
  result.slidesBeforeIk = measureContactSlides(result.motion, positions, *legs, result.leftContact,
                                               result.rightContact);
  for (const ContactSlide& c : result.slidesBeforeIk) {
    result.meanSlideBeforeIkCm += c.slideCm;
    result.maxSlideBeforeIkCm = std::max(result.maxSlideBeforeIkCm, c.slideCm);
  }
  if (!result.slidesBeforeIk.empty())
    result.meanSlideBeforeIkCm /= static_cast<double>(result.slidesBeforeIk.size());
  if (!options.lockFeet) return;
  const std::vector<Eigen::Vector3d> plainPositions = computeAllPositions(plain);
  result.footLock = lockFeet(result.motion, positions, *legs, result.leftContact,
                             result.rightContact, options.footLock, &plainPositions, &groundLevelM);
  result.footLocked = true;
  // The contacts are the frames the feet are held on: where the lock let a leaving foot go,
  // the foot is not planted, and nothing downstream (report, studio, measures) should say so.
  if (result.footLock.held[0].size() == result.leftContact.size())
    result.leftContact = result.footLock.held[0];
  if (result.footLock.held[1].size() == result.rightContact.size())
    result.rightContact = result.footLock.held[1];
  if (result.footLock.unreachedFrames > 0) {
    std::map<IkMiss, int> byReason;
    for (const FootLockMiss& m : result.footLock.misses) ++byReason[m.why];
    std::string why;
    for (const auto& [reason, count] : byReason)
      why += (why.empty() ? "" : "; ") + std::to_string(count) + ": " + ikMissName(reason);
    result.warnings.push_back(std::to_string(result.footLock.unreachedFrames) + " of " +
                              std::to_string(result.footLock.lockedFrames) +
                              " locked frame(s) where a planted foot was out of reach (" + why +
                              ")");
  }
}

}  // namespace

SynthesisResult synthesize(const LookupTable& table, const SynthesisRequest& request,
                           ClipProvider& clips, const SynthesisOptions& options) {
  validateSynthesisOptions(options);
  Compatibility compatible(clips);
  SynthesisResult result;
  const SynthesisPlan plan = planOnOneSkeleton(table, request, clips, options, compatible, result);
  const OutputFrame out = outputFrameOf(table, clips, result.referenceTake);
  result.requested = request;
  result.request = plan.request;
  result.origin = plan.graph->origin;
  result.target = plan.graph->target;
  result.window = plan.window;
  result.profile = plan.profile;
  result.restAtStart = plan.anchors.restBefore;
  result.restAtEnd = plan.anchors.restAfter;
  result.warnings = plan.warnings;
  result.frameTimeS = out.frameTimeS;
  result.seamHalflifeS = options.stitch.halflifeS;

  const std::vector<StepSegment> segments =
      blendPlannedSteps(table, plan, clips, out, options, result);

  // Step 3: the steps joined, seams inertialized; from rest or to rest, standing still before
  // the first step or after the last.
  const int holdFrames = static_cast<int>(std::lround(options.restHoldS / out.frameTimeS));
  result.leadHoldFrames = plan.steps.front().rest == RestKind::From ? holdFrames : 0;
  result.tailHoldFrames = plan.steps.back().rest == RestKind::To ? holdFrames : 0;
  StitchedMotion stitched = stitchSteps(segments, out.pelvis, options.stitch, result.leadHoldFrames,
                                        result.tailHoldFrames);
  result.motion = std::move(stitched.motion);
  const Motion& referenceMotion = clips.source(out.reference).motion;
  result.motion.source().path.clear();
  result.motion.source().unitScaleM = referenceMotion.source().unitScaleM;
  result.motion.source().unitsGuess = referenceMotion.source().unitsGuess;
  result.motion.source().fileFrameCount = result.motion.frameCount();
  result.seamFrames = stitched.seamFrames;
  result.leftContact = std::move(stitched.leftContact);
  result.rightContact = std::move(stitched.rightContact);
  result.supportLevelM = std::move(stitched.supportLevelM);
  for (size_t s = 0; s < result.steps.size(); ++s) {
    result.steps[s].startFrame = stitched.stepStartFrames[s];
    result.steps[s].endFrame = stitched.stepStartFrames[s + 1];
  }

  lockPlantedFeet(result, stitched.plain, stitched.groundLevelM, out.skeleton, options);

  // Step 5: in-memory metrics (the quality users judge is measured on the file as written).
  MetricsInput metrics;
  metrics.motion = &result.motion;
  metrics.pelvis = out.pelvis;
  metrics.legs = findLegChains(out.skeleton);
  metrics.leftContact = result.leftContact;
  metrics.rightContact = result.rightContact;
  metrics.stepStartFrames = stitched.stepStartFrames;
  for (const auto& step : result.steps) metrics.wantedMps.push_back(step.plan.wantedMps);
  metrics.seamFrames = result.seamFrames;
  metrics.seamHalfWindows.assign(result.seamFrames.size(), kSeamExtensionFrames);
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
