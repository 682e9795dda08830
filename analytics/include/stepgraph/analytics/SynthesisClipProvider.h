#pragma once
// Where synthesis gets the motion behind a StepClip: the prepared (resampled, mirrored) take the
// clip's frame range indexes, with its foot contacts. The clip database serves it
// (ClipDatabase.h: from clips.bin or from takes in memory); tests hand in constructed takes
// (MemoryClipProvider).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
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
  /// preferredBlendClip(source(clip.take), clip) when the provider knows it without reading
  /// the take (a clip database stores it for every clip of its table); nullopt otherwise.
  virtual std::optional<bool> storedPreference(const StepClip& clip) const {
    (void)clip;
    return std::nullopt;
  }
  /// The skeleton of a take's copy (= source(take).motion.skeleton()); a clip database answers
  /// without decoding the take's frames. The reference stays valid for the provider's lifetime.
  virtual const Skeleton& skeleton(const TakeRef& take) { return source(take).motion.skeleton(); }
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
