#include "stepgraph/analytics/SynthesisClipProvider.h"

#include "stepgraph/analytics/SynthesisRequest.h"

namespace stepgraph {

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
