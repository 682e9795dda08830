#include "stepgraph/analytics/SynthesisClipProvider.h"

#include "stepgraph/analytics/SynthesisRequest.h"

namespace stepgraph {

void MemoryClipProvider::add(const std::string& take, bool mirrored, ClipSource source) {
  sources_[{take, mirrored}] = std::move(source);
}

const ClipSource& MemoryClipProvider::source(const std::string& take, bool mirrored) {
  const auto it = sources_.find({take, mirrored});
  if (it == sources_.end()) {
    throw SynthesisError(SynthesisError::Kind::ClipSource, "no motion for take '" + take + "'" +
                                                               (mirrored ? " (mirrored)" : "") +
                                                               " in the clip provider");
  }
  return it->second;
}

}  // namespace stepgraph
