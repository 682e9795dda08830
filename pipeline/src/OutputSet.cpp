#include "stepgraph/pipeline/OutputSet.h"

#include <memory>
#include <stdexcept>

#include "stepgraph/analytics/GaitAnalysis.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/Session.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

ProtectedInputs& ProtectedInputs::file(const fs::path& path) {
  inputs_.addFile(path);
  return *this;
}

ProtectedInputs& ProtectedInputs::take(const TakeSource& source) {
  inputs_.addTakes({source});
  return *this;
}

ProtectedInputs& ProtectedInputs::dataset(const DatasetLoad& load,
                                          const std::vector<TakeSource>& takes) {
  inputs_.addFile(load.manifest).addTakes(takes).addFailures(load.failures);
  return *this;
}

ProtectedInputs& ProtectedInputs::table(const fs::path& tablePath, const LookupTable& table,
                                        const fs::path& setFolder) {
  inputs_.addTable(tablePath, table, setFolder);
  return *this;
}

ProtectedInputs& ProtectedInputs::session(const Session& session) {
  for (const fs::path& input : session.inputs) inputs_.addFile(input);
  for (const fs::path& manifest : session.manifests) inputs_.addFile(manifest);
  std::vector<TakeSource> takes;
  for (const TakeInput& t : session.takes) takes.push_back(t.source);
  inputs_.addTakes(takes).addFailures(session.failures);
  return *this;
}

void ProtectedInputs::refuse(const std::vector<io::NamedPath>& outputs) const {
  io::refuseOverwritingInputs(outputs, inputs_.list());
}

void writeAnalysisOutputs(const fs::path& dir, AnalysisResult& result, const BakedClips& clips,
                          const io::ReportContext& context, const io::InputList& inputs) {
  // A dataset analysis keeps its takes in its spool: written from here, its database would
  // hold no take.
  if (clips.takes.empty() && !clips.preferences.empty())
    throw std::logic_error(
        "writeAnalysisOutputs: clips without takes (an analyzeDataset result: pass the "
        "DatasetAnalysis, whose spool holds them)");
  // clips.bin is one file of the set: staged with the others, renamed with them, listed in
  // outputs.json, so a failure leaves the previous table and its database together.
  io::EncodedClipDatabase database =
      io::encodeClipDatabase(clips, clipTableDigest(result.table), io::kClipDatabaseFileName);
  result.table.clipDatabase = database.ref;
  // Formatted as written, beside the clip database (writeFileSet writes the files side by
  // side); the gait overview is measured once, for gait.csv and report.md's Gait section.
  std::vector<io::OutputFile> files = io::analysisOutputFilesFormattedAsWritten(
      dir, result, std::make_shared<const GaitOverview>(gaitOverview(result)), context);
  files.push_back(io::OutputFile::bytes(io::kClipDatabaseFileName, std::move(database.bytes)));
  io::writeFileSet(dir, files, inputs);
}

}  // namespace stepgraph::pipeline

namespace stepgraph::pipeline {

void writeAnalysisOutputs(const fs::path& dir, DatasetAnalysis& run,
                          const io::ReportContext& context, const io::InputList& inputs) {
  if (!run.clipSpool) {
    writeAnalysisOutputs(dir, run.result, run.clips, context, inputs);
    return;
  }
  AnalysisResult& result = run.result;
  // Laid out first (the table records the database's digest and size), copied from the spool
  // when the set is staged: no motion is held in memory for it.
  auto database = std::make_shared<io::ClipDatabaseSpool::Database>(
      run.clipSpool->database(clipTakeIds(result.table), run.clips.preferences,
                              clipTableDigest(result.table), io::kClipDatabaseFileName));
  result.table.clipDatabase = database->ref;
  // Formatted as written, beside the clip database (writeFileSet writes the files side by
  // side); the gait overview is measured once, for gait.csv and report.md's Gait section.
  std::vector<io::OutputFile> files = io::analysisOutputFilesFormattedAsWritten(
      dir, result, std::make_shared<const GaitOverview>(gaitOverview(result)), context);
  files.push_back(
      {io::kClipDatabaseFileName,
       [spool = run.clipSpool, database](io::AtomicFile& file) { spool->write(*database, file); }});
  io::writeFileSet(dir, files, inputs);
}

}  // namespace stepgraph::pipeline
