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
