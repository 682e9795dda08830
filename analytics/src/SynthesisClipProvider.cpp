#include "stepgraph/analytics/SynthesisClipProvider.h"

#include "stepgraph/analytics/SynthesisRequest.h"

namespace stepgraph {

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

std::uint64_t ClipProvider::skeletonFingerprint(const TakeRef& take) {
  if (const auto it = fingerprints_.find(take); it != fingerprints_.end()) return it->second;
  // FNV-1a over what skeletonsCompatible compares.
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto mix = [&h](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ull;
    }
  };
  for (const Joint& joint : skeleton(take).joints()) {
    mix(joint.name.data(), joint.name.size());
    mix(&joint.parent, sizeof joint.parent);
    mix(joint.restOffsetM.data(), 3 * sizeof(double));
    const unsigned char end = joint.isEndSite ? 1 : 0;
    mix(&end, 1);
  }
  return fingerprints_.emplace(take, h).first->second;
}

const ClipTraits& ClipProvider::traits(const StepClip& clip) {
  const auto key = std::make_tuple(clip.take, clip.startFrame, clip.endFrame, clip.action);
  if (const auto it = measured_.find(key); it != measured_.end()) return it->second;
  if (std::optional<ClipTraits> stored = storedTraits(clip))
    return measured_.emplace(key, *stored).first->second;
  const ClipSource& s = source(clip.take);
  checkClipWithinSource(s, clip);
  return measured_.emplace(key, measureClipTraits(s, clip)).first->second;
}

void MemoryClipProvider::add(const TakeRef& take, ClipSource source) {
  sources_[take] = std::move(source);
}

const ClipSource& MemoryClipProvider::source(const TakeRef& take) {
  const auto it = sources_.find(take);
  if (it == sources_.end()) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         "no motion for take '" + take.id + "'" +
                             (take.mirrored ? " (mirrored)" : "") + " in the clip provider");
  }
  return it->second;
}

}  // namespace stepgraph
