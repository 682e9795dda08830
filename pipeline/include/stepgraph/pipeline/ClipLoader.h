#pragma once
// Clip sources for synthesis from files: the prepared motion of (take, mirrored) that a lookup
// table's step clips index, reproduced exactly as the analysis made it (io::loadTakeMotion with
// the take's load options, then prepareMotion with the table's analysis parameters), with foot
// contacts from the same step detector (and per-take overrides) that cut the clips.
// Takes are loaded once and cached; the mirrored copy is made from the cached load.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"

namespace stepgraph::pipeline {

/// The analysis options a table was made with, from its provenance parameters (mirroring axis,
/// resampling, frame time, step-detector values, per-take overrides). Parameters it does not
/// know are ignored; a malformed value throws std::invalid_argument naming the parameter.
AnalysisOptions analysisOptionsFromProvenance(const Provenance& provenance);

/// A prepared take with the detector's contacts (shared by the providers below), with the
/// take's contact edits applied as the analysis applied them (`loaded`: the motion as loaded,
/// whose frames the edits count), so that the clips' contacts are the ones that cut them.
ClipSource makeClipSource(const Motion& loaded, Motion prepared, const StepConfig& config,
                          const std::vector<ContactEdit>& edits, bool mirrored);

/// Loads clip sources for a table read from `tablePath`: TakeSource::path is relative to the
/// table's folder or absolute. A take whose file is gone gives SynthesisError(ClipSource) naming
/// the take, the path it looked for and the table, so the user knows which source moved.
class ClipLoader : public ClipProvider {
 public:
  ClipLoader(std::filesystem::path tablePath, const LookupTable& table);
  ClipLoader(std::filesystem::path tablePath, const LookupTable& table, AnalysisOptions options);

  const ClipSource& source(const TakeRef& take) override;
  /// Loads every take the table's clips use (e.g. before timing or a GUI session).
  void preloadAll();
  size_t cachedCount() const { return sources_.size(); }

 private:
  std::filesystem::path tablePath_;
  AnalysisOptions options_;
  std::map<std::string, TakeSource> takes_;
  std::vector<TakeRef> used_;
  std::map<std::string, std::unique_ptr<Motion>> loaded_;
  std::map<TakeRef, std::unique_ptr<ClipSource>> sources_;
};

/// Clip sources from takes already in memory (a loaded dataset), e.g. for the leave-one-out
/// evaluation where many tables share the same takes. `takes` must outlive the provider.
class DatasetClipProvider : public ClipProvider {
 public:
  DatasetClipProvider(const std::vector<TakeInput>& takes, AnalysisOptions options);
  const ClipSource& source(const TakeRef& take) override;

 private:
  std::map<std::string, const TakeInput*> takes_;
  AnalysisOptions options_;
  std::map<TakeRef, std::unique_ptr<ClipSource>> sources_;
};

}  // namespace stepgraph::pipeline
