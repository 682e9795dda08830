#include "stepgraph/pipeline/OutputSet.h"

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
  // clips.bin is one file of the set: staged with the others, renamed with them, listed in
  // outputs.json, so a failure leaves the previous table and its database together.
  io::EncodedClipDatabase database =
      io::encodeClipDatabase(clips, clipTableDigest(result.table), io::kClipDatabaseFileName);
  result.table.clipDatabase = database.ref;
  // The gait overview is measured once, for gait.csv and report.md's Gait section.
  std::vector<io::OutputFile> files =
      io::analysisOutputFiles(dir, result, gaitOverview(result), context);
  files.push_back(io::OutputFile::bytes(io::kClipDatabaseFileName, std::move(database.bytes)));
  io::writeFileSet(dir, files, inputs);
}

}  // namespace stepgraph::pipeline
