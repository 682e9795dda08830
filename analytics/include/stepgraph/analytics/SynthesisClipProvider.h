#pragma once
// Where synthesis gets the motion behind a StepClip: the prepared (resampled, mirrored) take the
// clip's frame range indexes, with its foot contacts. io implements it on top of the motion
// readers (io/ClipLoader.h); tests hand in constructed takes (MemoryClipProvider).

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/TakeRef.h"

namespace stepgraph {

/// A prepared take as synthesis needs it. Contacts are per frame (1 = the foot is planted), from
/// the same detector that cut the table's clips, so clip boundaries fall on contact onsets.
struct ClipSource {
  Motion motion;  ///< analysis frames (LookupTable::analysisFrameTimeS), metres, mirrored if asked
  std::vector<unsigned char> leftContact, rightContact;
  /// Per-frame local support level (stairs); empty = floorHeightM everywhere.
  std::vector<double> supportHeightM;
  double floorHeightM = 0.0;

  double supportAt(int frame) const {
    if (supportHeightM.empty()) return floorHeightM;
    const int last = static_cast<int>(supportHeightM.size()) - 1;
    return supportHeightM[static_cast<size_t>(frame < 0 ? 0 : (frame > last ? last : frame))];
  }
};

class ClipProvider {
 public:
  virtual ~ClipProvider() = default;
  /// The prepared take or mirrored copy. The reference stays valid for the provider's
  /// lifetime. Throws SynthesisError (Kind::ClipSource) with a clear message when the take
  /// cannot be found or loaded.
  virtual const ClipSource& source(const TakeRef& take) = 0;
};

/// In-memory provider: constructed takes for tests and for callers that already hold motions.
class MemoryClipProvider : public ClipProvider {
 public:
  void add(const TakeRef& take, ClipSource source);
  const ClipSource& source(const TakeRef& take) override;
  size_t size() const { return sources_.size(); }

 private:
  std::map<TakeRef, ClipSource> sources_;
};

}  // namespace stepgraph
