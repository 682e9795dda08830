#pragma once
// Where synthesis gets the motion behind a StepClip: the prepared (resampled, mirrored) take the
// clip's frame range indexes, with its foot contacts. The clip database serves it
// (ClipDatabase.h: from clips.bin or from takes in memory); tests hand in constructed takes
// (MemoryClipProvider).

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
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

/// What synthesis asks of a candidate clip before it blends it, measured on the clip's prepared
/// take (measureClipTraits); a clip database stores it for every clip of its table, so that a
/// synthesis ranks candidates without decoding their takes.
struct ClipTraits {
  /// A gait step: the other foot strikes at the clip's end (within two frames), so the feet keep
  /// alternating across the seam. Hops and two-footed landings end on the same foot.
  bool gaitStep = true;
  /// Stairs: the support rises (stairs_up) or falls (stairs_down) by at least 8 cm from strike to
  /// strike. True for every other action.
  bool climbs = true;
  /// Where the pelvis travels over the step against where it faces on average (degrees, + to
  /// the left): about 0 for a forward step, 90 sideways, 180 backwards. 0 for a step that barely
  /// moves (under 5 cm).
  double travelVsFacingDeg = 0.0;
  /// How far the pelvis's mean facing turns from this step to the next one of the take (or from
  /// the previous one, at the take's end), degrees, + to the left.
  double turnDeg = 0.0;
  /// The contacts at the clip's ends: whether the other foot is still down when this one strikes
  /// (double support in a walk; a run lands from a flight), and whether this foot is still down
  /// when the other strikes at the end. Chaining a step that ends in flight with one that starts
  /// in double support asks a swinging foot to be planted at the seam.
  bool trailingDownAtStart = false;
  bool stanceDownAtEnd = false;
  /// Where the feet are at the clip's ends: per end (0 = the strike that starts it, 1 = the one
  /// that ends it) and foot (0 = left, 1 = right), the ankle's position on the ground relative
  /// to the pelvis, forward and to the left of the step's mean facing, over the leg's length.
  /// Two clips whose feet sit alike where they meet make a seam that needs no repair (the
  /// motion-graph criterion: Kovar, Gleicher and Pighin 2002).
  double feet[2][2][2] = {{{0.0, 0.0}, {0.0, 0.0}}, {{0.0, 0.0}, {0.0, 0.0}}};
  /// The longest stretch inside the step with neither foot in contact, frames.
  int flightFrames = 0;
  /// The gravity of a parabola through the root height over that flight (m/s^2); NaN without a
  /// flight long enough to fit (MotionQuality's minFlightFitS, 0.16 s).
  double flightGravityMps2 = std::numeric_limits<double>::quiet_NaN();
  /// What synthesis used to prefer (a gait step; on stairs, one that climbs).
  bool preferred() const { return gaitStep && climbs; }
};

/// The clip's traits on its prepared take. `source` must hold the clip's frames.
ClipTraits measureClipTraits(const ClipSource& source, const StepClip& clip);

/// A table that does not match its takes (edited, or hostile) must not index past them: throws
/// SynthesisError (ClipSource) unless the clip's frames lie inside its prepared take.
void checkClipWithinSource(const ClipSource& source, const StepClip& clip);

class ClipProvider {
 public:
  virtual ~ClipProvider() = default;
  /// The prepared take or mirrored copy. The reference stays valid for the provider's
  /// lifetime. Throws SynthesisError (Kind::ClipSource) with a clear message when the take
  /// cannot be found or loaded.
  virtual const ClipSource& source(const TakeRef& take) = 0;
  /// measureClipTraits(source(clip.take), clip) when the provider knows it without reading the
  /// take (a clip database stores it for every clip of its table); nullopt otherwise.
  virtual std::optional<ClipTraits> storedTraits(const StepClip& clip) const {
    (void)clip;
    return std::nullopt;
  }
  /// The skeleton of a take's copy (= source(take).motion.skeleton()); a clip database answers
  /// without decoding the take's frames. The reference stays valid for the provider's lifetime.
  virtual const Skeleton& skeleton(const TakeRef& take) { return source(take).motion.skeleton(); }
  /// The clip's traits: the stored ones, else measured on its take once and remembered. Throws
  /// SynthesisError (ClipSource) for a clip outside its take.
  const ClipTraits& traits(const StepClip& clip);
  /// A fingerprint of the take copy's skeleton (names, parents, offsets, end sites), remembered:
  /// takes of one subject share it, so skeletons are compared once per pair of fingerprints.
  std::uint64_t skeletonFingerprint(const TakeRef& take);

 private:
  std::map<TakeRef, std::uint64_t> fingerprints_;
  std::map<std::tuple<TakeRef, int, int, std::string>, ClipTraits> measured_;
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
