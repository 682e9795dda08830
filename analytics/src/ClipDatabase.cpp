#include "stepgraph/analytics/ClipDatabase.h"

#include <cstring>
#include <set>

#include "stepgraph/analytics/Mirror.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisRequest.h"

namespace stepgraph {

namespace {

ClipSource sourceWith(Motion motion, const CopyContacts& contacts) {
  ClipSource source;
  source.motion = std::move(motion);
  source.leftContact = contacts.left;
  source.rightContact = contacts.right;
  source.supportHeightM = contacts.supportHeightM;
  source.floorHeightM = contacts.floorHeightM;
  return source;
}

}  // namespace

ClipSource clipSourceOf(const BakedTake& take, bool mirrored, Axis lateralAxis) {
  if (!mirrored) return sourceWith(take.prepared, take.original);
  if (!take.mirrored) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         "take '" + take.id +
                             "' has no mirrored copy in the clip database (analysed without "
                             "mirroring?)");
  }
  return sourceWith(mirror(take.prepared, lateralAxis), *take.mirrored);
}

BakedClipProvider::BakedClipProvider(Axis lateralAxis, Fetch fetch,
                                     std::vector<ClipPreference> preferences,
                                     FetchSkeleton fetchSkeleton)
    : lateralAxis_(lateralAxis),
      fetch_(std::move(fetch)),
      fetchSkeleton_(std::move(fetchSkeleton)) {
  for (ClipPreference& p : preferences)
    traits_[{p.take, p.startFrame, p.endFrame, std::move(p.action)}] = p.traits;
}

const Skeleton& BakedClipProvider::skeleton(const TakeRef& take) {
  if (!fetchSkeleton_) return source(take).motion.skeleton();
  if (const auto it = skeletons_.find(take); it != skeletons_.end()) return it->second;
  Skeleton skeleton = fetchSkeleton_(take.id);
  if (take.mirrored) skeleton = mirroredSkeleton(skeleton);
  return skeletons_.emplace(take, std::move(skeleton)).first->second;
}

namespace {

bool sameSkeleton(const Skeleton& a, const Skeleton& b) {
  if (a.jointCount() != b.jointCount()) return false;
  for (int j = 0; j < a.jointCount(); ++j) {
    const Joint &x = a.joint(j), &y = b.joint(j);
    if (x.parent != y.parent || x.isEndSite != y.isEndSite || x.restOffsetM != y.restOffsetM ||
        x.channels != y.channels || x.name != y.name)
      return false;
  }
  return true;
}

}  // namespace

Skeleton BakedClipProvider::mirroredSkeleton(const Skeleton& original) {
  // The mirror's skeleton is a function of the original's alone, and the takes of one subject
  // share a skeleton exactly: mirrored once per distinct skeleton (mirroring every take's was
  // 6 % of a `synth`'s instructions). A motion without frames mirrors only its skeleton.
  for (const auto& [seen, mirrored] : mirroredSkeletons_)
    if (sameSkeleton(seen, original)) return mirrored;
  Skeleton mirrored = mirror(Motion(original, 1.0, 0), lateralAxis_).skeleton();
  mirroredSkeletons_.emplace_back(original, mirrored);
  return mirrored;
}

std::optional<ClipTraits> BakedClipProvider::storedTraits(const StepClip& clip) const {
  const auto it = traits_.find({clip.take, clip.startFrame, clip.endFrame, clip.action});
  if (it == traits_.end()) return std::nullopt;
  return it->second;
}

void bakePreferences(BakedClips& clips, const LookupTable& table) {
  std::map<std::string, const BakedTake*> byId;
  for (const BakedTake& t : clips.takes) byId[t.id] = &t;
  std::map<TakeRef, ClipSource> sources;  // each copy mirrored once
  clips.preferences.clear();
  for (const StepClip& clip : table.clips) {
    const auto take = byId.find(clip.take.id);
    if (take == byId.end()) continue;  // not baked: synthesis decides when it reads the take
    auto source = sources.find(clip.take);
    if (source == sources.end()) {
      source = sources
                   .emplace(clip.take,
                            clipSourceOf(*take->second, clip.take.mirrored, clips.lateralAxis))
                   .first;
    }
    // A clip the table places outside its take (edited, hostile) gets no traits: synthesis
    // refuses it with a clear error when it is asked for.
    if (clip.startFrame < 0 || clip.endFrame <= clip.startFrame ||
        clip.endFrame >= source->second.motion.frameCount())
      continue;
    clips.preferences.push_back({clip.take, clip.startFrame, clip.endFrame, clip.action,
                                 measureClipTraits(source->second, clip)});
  }
}

const ClipSource& BakedClipProvider::source(const TakeRef& take) {
  if (const auto it = sources_.find(take); it != sources_.end()) return *it->second;
  auto& baked = takes_[take.id];
  if (!baked) baked = std::make_unique<BakedTake>(fetch_(take.id));
  auto source = std::make_unique<ClipSource>(clipSourceOf(*baked, take.mirrored, lateralAxis_));
  return *sources_.emplace(take, std::move(source)).first->second;
}

std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = seed;
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

std::vector<std::string> clipTakeIds(const LookupTable& table) {
  std::set<std::string> ids;
  for (const StepClip& clip : table.clips) ids.insert(clip.take.id);
  return {ids.begin(), ids.end()};
}

std::uint64_t clipTableDigest(const LookupTable& table) {
  std::uint64_t h = fnv1a64(&table.analysisFrameTimeS, sizeof table.analysisFrameTimeS);
  for (const StepClip& clip : table.clips) {
    h = fnv1a64(clip.take.id.data(), clip.take.id.size(), h);
    const std::int32_t fields[] = {clip.take.mirrored ? 1 : 0, clip.startFrame, clip.endFrame};
    h = fnv1a64(fields, sizeof fields, h);
  }
  return h;
}

}  // namespace stepgraph
