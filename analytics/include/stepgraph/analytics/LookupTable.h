#pragma once
// The lookup table: everything the synthesis needs, produced by the analysis. Serialised as
// JSON by io (LookupTableJson); this header knows no file format.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/RestEquivalence.h"
#include "stepgraph/analytics/Steps.h"
#include "stepgraph/analytics/TakeRef.h"
#include "stepgraph/analytics/TransitionGraph.h"

namespace stepgraph {

struct VelocityBounds {
  double minMps = 0.0;
  double maxMps = 0.0;
  int stepCount = 0;  ///< how many classified steps support the bounds
};

/// Where a take's motion lives and how it is loaded (io::loadTake): a manifest row's load
/// options, and after loading what loading decided (the skipped frames).
struct TakeSource {
  std::string id;    ///< TakeRef::id: manifest file value (or file@rep... for a repeat)
  std::string path;  ///< relative to the table's folder, or absolute
  std::string participant;
  std::vector<std::string> actions;  ///< phases from the manifest, in order
  std::optional<double> frameTimeS;  ///< overrides the file's frame time
  /// Leading file frames dropped. Absent before loading: loading then skips leading anomaly
  /// frames (synthetic T-pose, root teleports) and records how many here.
  std::optional<int> skipFrames;
  std::optional<double> unitScaleM;  ///< metres per file unit; absent = detected
  std::optional<int> firstFrame;     ///< file frame range kept (inclusive); absent = the ends
  std::optional<int> lastFrame;
  std::string repetition;  ///< manifest repetition column (free text), may be empty
  /// The file's up axis (absent before loading: detected from the data; loading records the
  /// one it used).
  std::optional<UpDirection> up;
  /// Device and inode ("2049:131075") of the files the take was read from (its motion, an
  /// AMC's ASF), recorded when it was loaded: a table moved away from its data still knows
  /// them, so no output may replace them (io::ProtectedInputs).
  std::vector<std::string> fileIds;
};

/// One real step clip that synthesis may blend.
struct StepClip {
  TakeRef take;
  /// The action the clip stands for: its phase label when the step is of that action
  /// (labelMember), else the step's own class.
  std::string action;
  std::string origin, target;  ///< transition it belongs to (empty outside any)
  int alignedStep = 0;         ///< valid when origin/target are set
  Foot foot = Foot::Left;
  int startFrame = 0;  ///< analysis frames (at LookupTable::analysisFrameTimeS)
  int endFrame = 0;
  double speedMps = 0.0;
  double durationS = 0.0;
  std::string stepClass;    ///< the step's own classification (actionClassName)
  double frameTimeS = 0.0;  ///< frame time of startFrame/endFrame (the prepared motion's)
  bool fromRest = false;    ///< starts standing still (Step::fromRest)
  bool toRest = false;      ///< ends standing still (Step::toRest)
};

struct Provenance {
  std::string softwareVersion;
  std::string createdUtc;
  std::map<std::string, std::string> parameters;  ///< analysis parameters, as text
  std::vector<TakeSource> takes;
};

/// The clip database baked beside the table (ClipDatabase.h): its file name, relative to the
/// table's folder, and what identifies its contents.
struct ClipDatabaseRef {
  std::string file;         ///< "clips.bin"
  std::uint64_t bytes = 0;  ///< the file's size
  std::string digest;       ///< the database's own digest, 16 hex digits
};

struct LookupTable {
  static constexpr int kSchemaVersion = 2;
  double analysisFrameTimeS = 1.0 / 60.0;
  std::map<std::pair<std::string, std::string>, TransitionGraph> graphs;  ///< (origin, target)
  std::map<std::string, VelocityBounds> bounds;                           ///< per action
  std::vector<StepClip> clips;
  Provenance provenance;
  /// Absent in a table written without its clips (older versions, in-memory analyses).
  std::optional<ClipDatabaseRef> clipDatabase;

  /// Pairs served by the measured graph of the same meaning (RestEquivalence.h): run>stand by
  /// run>stop when only run>stop was captured. Never a key of `graphs`.
  RestAliases restAliases;

  /// The graph of (origin, target): its own, or the measured graph of the same meaning that
  /// serves it (restAliases; that graph's origin and target are the measured labels, which the
  /// clips of the synthesis are keyed on).
  const TransitionGraph* findGraph(const std::string& origin, const std::string& target) const {
    auto it = graphs.find({origin, target});
    if (it == graphs.end()) {
      const auto alias = restAliases.find({origin, target});
      if (alias != restAliases.end()) it = graphs.find(alias->second);
    }
    return it == graphs.end() ? nullptr : &it->second;
  }
};

}  // namespace stepgraph
