#pragma once
// A session: what an interactive front end opens (manifests, folders, single motion files),
// loaded and analysed once and kept in memory, so that a take can be shown, edited and
// re-analysed alone and a synthesis reads clips baked from the takes it holds. The studio runs
// these functions on a worker thread (gui/studio/SessionJob); nothing here knows Qt.
//
// A session holds skeleton takes (TakeInput: a Motion and where it came from). Marker takes
// (C3D) are to join as a second kind of input opened by the same openSession; the analysis of
// the skeleton takes is what `stepgraph analyze` runs on a dataset.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisInput.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/io/Manifest.h"

namespace stepgraph::pipeline {

/// An immutable session once built; front ends share it through shared_ptr<const Session>.
class Session {
 public:
  std::vector<std::filesystem::path> inputs;     ///< what was opened, in order
  std::vector<TakeInput> takes;                  ///< as loaded
  std::vector<io::LoadFailure> failures;         ///< inputs, rows and takes that did not load
  int ignoredRows = 0;                           ///< manifest skeleton and doc rows
  std::vector<std::filesystem::path> roots;      ///< dataset folders, in input order
  std::vector<std::filesystem::path> manifests;  ///< the manifests read (datasets that had one)
  AnalysisOptions options;
  AnalysisResult result;
  std::string analysisError;  ///< set when the analysis threw (no usable take, ...)

  Session() = default;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const LookupTable& table() const { return result.table; }
  /// The loaded take by TakeSource::id, or nullptr.
  const TakeInput* input(const std::string& id) const;
  /// The analysis of a take or its mirrored copy, or nullptr.
  const TakeAnalysis* analysis(const TakeRef& take) const;
  /// The prepared (resampled, mirrored) motion the take's step frames index. Thread-safe and
  /// cached; nullptr for an unknown take.
  std::shared_ptr<const Motion> prepared(const TakeRef& take) const;
  /// Graphs in which a take appears, in table order.
  std::vector<std::pair<std::string, std::string>> transitionsOf(const TakeRef& take) const;
  /// The clips a synthesis reads: baked from the takes in memory on first use (no reloading,
  /// no re-analysis), byte for byte what `stepgraph analyze` writes to clips.bin. Not
  /// thread-safe: one synthesis at a time.
  ClipProvider& clipProvider() const;

 private:
  mutable std::mutex cacheMutex_;
  mutable std::map<TakeRef, std::shared_ptr<const Motion>> prepared_;
  mutable std::unique_ptr<ClipProvider> clips_;
};

/// The stages a session's work reports, so that a front end words them itself.
enum class SessionStage {
  Loading,          ///< `count` inputs
  Analysing,        ///< `count` takes (the total counts a take and its copy apart)
  ReanalysingTakes  ///< `count` edited takes
};

/// How the work reports progress and learns that it is no longer wanted. Every member may be
/// empty. Called from the thread that runs the work.
struct SessionProgress {
  std::function<void(SessionStage stage, int count, int total)> stage;
  std::function<void()> advance;
  /// Checked between inputs and stages: when it returns true the work throws SessionCancelled.
  std::function<bool()> cancelled;
};

/// Thrown by the session functions at a checkpoint after `cancelled` said so.
struct SessionCancelled {};

/// Loads every input (a manifest, a folder, or a motion file opened on its own: no labels,
/// the participant its folder, leading anomaly frames skipped as for a manifest row without
/// skip_frames), then analyses the takes. An input that cannot be read is a failure of the
/// session, never an exception; an analysis that throws leaves analysisError set.
std::shared_ptr<Session> openSession(const std::vector<std::filesystem::path>& inputs,
                                     const AnalysisOptions& options,
                                     const SessionProgress& progress = {});
/// The loaded takes of `loaded` analysed again with other options.
std::shared_ptr<Session> reanalyseSession(const Session& loaded, const AnalysisOptions& options,
                                          const SessionProgress& progress = {});
/// Only the takes `takeIds` analysed again (their annotations changed; `options` differs from
/// the session's in its annotations alone), the graphs assembled anew: the same result as
/// reanalyseSession in a fraction of the time. Without a usable analysis to start from, the
/// whole analysis.
std::shared_ptr<Session> reanalyseSessionTakes(const Session& loaded,
                                               const AnalysisOptions& options,
                                               const std::vector<std::string>& takeIds,
                                               const SessionProgress& progress = {});

}  // namespace stepgraph::pipeline
