#pragma once
// The outputs of `stepgraph analyze`: steps.csv, graphs.csv, gait.csv (GaitCsv.h), report.md
// (and lookup.json, see LookupTableJson.h). Column sets are fixed (docs/method.md, "Outputs"):
//   steps.csv   take,participant,origin,target,step,aligned_step,kept,foot,start_frame,
//               end_frame,start_s,end_s,speed_mps,class,capture,mirrored,rest,edited
//   graphs.csv  origin,target,aligned_step,mean_mps,min_mps,max_mps,std_mps,count,derived
// The files are written as one set (writeFileSet in AtomicFile.h).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/GaitAnalysis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/Manifest.h"

namespace stepgraph::io {

inline constexpr const char* kStepsCsvHeader =
    "take,participant,origin,target,step,aligned_step,kept,foot,start_frame,end_frame,start_s,"
    "end_s,speed_mps,class,capture,mirrored,rest,edited";
/// count = captures (a take and its mirrored copy are one), takes = clips, mirrors included.
inline constexpr const char* kGraphsCsvHeader =
    "origin,target,aligned_step,mean_mps,min_mps,max_mps,std_mps,count,derived,takes";

/// One row per step of every analysed take (mirrored copies included, "#mirror" appended to
/// the take). A step inside a transition's window gets that transition's origin, target and
/// aligned index, and kept = 1 inside the trimmed window, 0 when dropped; a step shared by two
/// transitions (the middle step of a middle phase) has one row per transition. Steps outside
/// any transition have empty origin/target/aligned_step and kept = 1 when they are in the
/// step-clip index (single-action takes), 0 otherwise. `capture` is the manifest file value
/// (shared by a take and its mirrored copy), `mirrored` 0 or 1, `rest` "from" (a step out of
/// rest), "to" (into rest) or empty, `edited` 1 when an annotation's contact edit changed the
/// step's boundaries (Step::edited), else 0. Takes excluded by the annotations have no rows.
std::string stepsCsv(const AnalysisResult& result);
/// One row per point of every graph (measured and derived).
std::string graphsCsv(const LookupTable& table);

/// Context for the report that the analysis does not know.
struct ReportContext {
  std::string input;                  ///< manifest or folder as given
  std::vector<LoadFailure> failures;  ///< malformed rows and takes that failed to load
  int ignoredRows = 0;
  double loadSeconds = 0.0;      ///< 0: not measured separately
  double analysisSeconds = 0.0;  ///< load included when loadSeconds is 0
  std::string configPath;        ///< empty: built-in defaults
};

/// The analyst's report (Markdown): summary, load failures, Table I as used, the gait
/// parameters per participant and the takes outside the gait norms, per take the contacts,
/// steps, classification, cadence, warnings, anomalies and label/classification
/// disagreements, and per transition its graph in a small table.
/// `gait` is the analysis' gait overview (gaitOverview(result), measured once by the pipeline:
/// pipeline/OutputSet.h).
std::string reportMarkdown(const AnalysisResult& result, const GaitOverview& gait,
                           const ReportContext& context);

/// The output set of `stepgraph analyze` for folder `dir`: lookup.json (take paths relative
/// to `dir`), steps.csv, graphs.csv, gait.csv and report.md, in that order. The set is written
/// with its clip database by pipeline::writeAnalysisOutputs (pipeline/OutputSet.h).
std::vector<OutputFile> analysisOutputFiles(const std::filesystem::path& dir,
                                            const AnalysisResult& result, const GaitOverview& gait,
                                            const ReportContext& context);
/// The same files, each formatted by its write function when writeFileSet writes it (the files
/// side by side, each on a thread of its own): the same bytes, without building them all
/// first. `result` and `context` are referred to, not copied: they must outlive the
/// writeFileSet call; the files share the gait overview.
std::vector<OutputFile> analysisOutputFilesFormattedAsWritten(
    const std::filesystem::path& dir, const AnalysisResult& result,
    std::shared_ptr<const GaitOverview> gait, const ReportContext& context);

}  // namespace stepgraph::io
