#pragma once
// The clip database: what synthesis reads instead of the raw captures. Baked once by the
// analysis (Daniel Holden's motion matching bakes its database the same way), it holds, for
// every take a table's step clips index, the prepared motion the clips' frames count in
// (resampled, not mirrored) and the step detector's contacts for the take and its mirrored
// copy. A mirrored copy's motion is mirrored when it is first read: mirror() of the prepared
// motion is exactly what the analysis measured, at half the storage.
//
// io writes and maps the file (io/ClipDatabaseFile.h, clips.bin beside lookup.json); pipeline
// bakes it from an analysis and opens it for a table (pipeline/ClipDatabase.h).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/TakeRef.h"

namespace stepgraph {

/// The foot contacts of one copy of a take, as the step detector found them.
struct CopyContacts {
  std::vector<unsigned char> left, right;  ///< per frame, 1 = planted
  std::vector<double> supportHeightM;      ///< per frame local support level; empty = floor
  double floorHeightM = 0.0;
};

/// One take as synthesis reads it.
struct BakedTake {
  std::string id;                        ///< TakeRef::id
  Motion prepared;                       ///< analysis frames, metres, not mirrored
  CopyContacts original;                 ///< of the take
  std::optional<CopyContacts> mirrored;  ///< of its mirrored copy (absent without mirroring)
};

/// What synthesis asks of every candidate clip (its ClipTraits), answered at bake time so that
/// a synthesis decodes only the takes it blends, not every take it considers.
struct ClipPreference {
  TakeRef take;
  int startFrame = 0, endFrame = 0;
  std::string action;
  ClipTraits traits;
};

/// A database's contents: its takes, sorted by id, the axis their mirrored copies mirror
/// across (the analysis' analysis.mirror_lateral_axis) and the table's clip preferences.
struct BakedClips {
  Axis lateralAxis = Axis::X;
  std::vector<BakedTake> takes;
  std::vector<ClipPreference> preferences;  ///< one per clip of the table, in table order
};

/// Fills clips.preferences (every clip's traits) for `table`'s clips from the baked takes.
void bakePreferences(BakedClips& clips, const LookupTable& table);

/// The ClipSource of a copy of a baked take: the mirrored copy mirrors the prepared motion
/// across `lateralAxis` (the analysis' mirror). Throws SynthesisError (ClipSource) for a
/// mirrored copy the take has no contacts for.
ClipSource clipSourceOf(const BakedTake& take, bool mirrored, Axis lateralAxis);

/// A ClipProvider over baked takes, fetched on first use (from the database file, or from memory)
/// and kept. `fetch` throws for an unknown id or a damaged take.
class BakedClipProvider : public ClipProvider {
 public:
  using Fetch = std::function<BakedTake(const std::string& id)>;
  /// A take's skeleton without its frames (absent: the skeleton of the fetched take).
  using FetchSkeleton = std::function<Skeleton(const std::string& id)>;
  BakedClipProvider(Axis lateralAxis, Fetch fetch, std::vector<ClipPreference> preferences = {},
                    FetchSkeleton fetchSkeleton = {});
  const ClipSource& source(const TakeRef& take) override;
  std::optional<ClipTraits> storedTraits(const StepClip& clip) const override;
  const Skeleton& skeleton(const TakeRef& take) override;
  /// Copies read so far (the original and the mirrored copy count apart).
  size_t loadedCount() const { return sources_.size(); }

 private:
  Axis lateralAxis_;
  /// The mirrored copy's skeleton: the mirror of `original` (one per distinct skeleton).
  Skeleton mirroredSkeleton(const Skeleton& original);

  Fetch fetch_;
  FetchSkeleton fetchSkeleton_;
  std::map<TakeRef, Skeleton> skeletons_;
  std::vector<std::pair<Skeleton, Skeleton>> mirroredSkeletons_;  ///< original, its mirror
  std::map<std::string, std::unique_ptr<BakedTake>> takes_;
  std::map<TakeRef, std::unique_ptr<ClipSource>> sources_;
  using ClipKey = std::tuple<TakeRef, int, int, std::string>;
  std::map<ClipKey, ClipTraits> traits_;
};

/// FNV-1a, 64 bits: a fast checksum for the database's blocks (not a cryptographic hash).
std::uint64_t fnv1a64(const void* data, std::size_t bytes,
                      std::uint64_t seed = 0xcbf29ce484222325ull);
/// The ids of the takes the table's clips index, sorted (what a database for it must hold).
std::vector<std::string> clipTakeIds(const LookupTable& table);
/// What ties a database to its table: the analysis frame time and every clip's take, copy and
/// frames. A table whose clips changed (re-analysed with other options) gets another digest,
/// so a database left over from before is recognised as stale.
std::uint64_t clipTableDigest(const LookupTable& table);

}  // namespace stepgraph
