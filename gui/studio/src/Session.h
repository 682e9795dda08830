#pragma once
// One loaded and analysed session: the takes as loaded, the files that failed, the analysis
// (the same analyze() `stepgraph analyze` runs) and what the studio derives from it on demand.
// Immutable once built; the window and the workers share it through shared_ptr<const Session>.

#include <QString>
#include <QStringList>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "SessionTree.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::studio {

class Session {
 public:
  QStringList inputs;            ///< what was opened
  std::vector<TakeInput> takes;  ///< as loaded
  std::vector<io::LoadFailure> failures;
  int ignoredRows = 0;  ///< manifest skeleton and doc rows (report.md counts them)
  std::vector<std::filesystem::path> roots;  ///< dataset folders, in input order
  AnalysisOptions options;
  AnalysisResult result;
  QString analysisError;  ///< set when analyze() threw (no usable take, ...)

  /// "MANIFEST.tsv (16 takes)", for titles.
  QString title() const;
  const LookupTable& table() const { return result.table; }

  /// The loaded take by TakeSource::id.
  const TakeInput* input(const std::string& id) const;
  /// The analysis of a take or mirrored copy.
  const TakeAnalysis* analysis(const TakeRef& take) const;
  /// The prepared (resampled, mirrored) motion the take's step frames index. Thread-safe and
  /// cached; nullptr for an unknown take.
  std::shared_ptr<const Motion> prepared(const TakeRef& take) const;

  /// Graphs in which a take appears, in table order.
  std::vector<std::pair<std::string, std::string>> transitionsOf(const TakeRef& take) const;

  /// The browser's tree (participants, transitions, takes with status, failures).
  SessionTree tree() const;

  /// Synthesis reads step clips baked from this session's loaded takes (no reloading from
  /// disk, no re-analysis).
  /// Not thread-safe: one synthesis at a time (SynthesisRunner guarantees it).
  ClipProvider& clipProvider() const;

 private:
  mutable std::mutex cacheMutex_;
  mutable std::map<TakeRef, std::shared_ptr<const Motion>> prepared_;
  mutable std::unique_ptr<ClipProvider> clips_;
};

}  // namespace stepgraph::studio
