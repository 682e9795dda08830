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
  if (!path.empty()) paths_.push_back(path);
  return *this;
}

ProtectedInputs& ProtectedInputs::take(const TakeSource& source) {
  for (fs::path& f : io::motionFiles(source.path)) paths_.push_back(std::move(f));
  return *this;
}

ProtectedInputs& ProtectedInputs::dataset(const DatasetLoad& load,
                                          const std::vector<TakeSource>& takes) {
  file(load.manifest);
  for (const TakeSource& t : takes) take(t);
  for (const io::LoadFailure& f : load.failures) file(f.file);
  return *this;
}

ProtectedInputs& ProtectedInputs::table(const fs::path& tablePath, const LookupTable& table) {
  file(tablePath);
  if (table.clipDatabase) file(tablePath.parent_path() / table.clipDatabase->file);
  for (const TakeSource& t : table.provenance.takes) {
    TakeSource resolved = t;
    resolved.path = io::resolveTakePath(tablePath, t).string();
    take(resolved);
  }
  return *this;
}

ProtectedInputs& ProtectedInputs::session(const Session& session) {
  for (const fs::path& input : session.inputs) file(input);
  for (const fs::path& manifest : session.manifests) file(manifest);
  for (const TakeInput& t : session.takes) take(t.source);
  for (const io::LoadFailure& f : session.failures) file(f.file);
  return *this;
}

void ProtectedInputs::refuse(const std::vector<io::NamedPath>& outputs) const {
  io::refuseOverwritingInputs(outputs, paths_);
}

void writeAnalysisOutputs(const fs::path& dir, AnalysisResult& result, const BakedClips& clips,
                          const io::ReportContext& context, const ProtectedInputs& inputs) {
  // clips.bin is one file of the set: staged with the others, renamed with them, listed in
  // outputs.json, so a failure leaves the previous table and its database together.
  io::EncodedClipDatabase database =
      io::encodeClipDatabase(clips, clipTableDigest(result.table), io::kClipDatabaseFileName);
  result.table.clipDatabase = database.ref;
  // The gait overview is measured once, for gait.csv and report.md's Gait section.
  std::vector<io::OutputFile> files =
      io::analysisOutputFiles(dir, result, gaitOverview(result), context);
  files.push_back(io::OutputFile::bytes(io::kClipDatabaseFileName, std::move(database.bytes)));
  io::writeFileSet(dir, files, inputs.paths());
}

}  // namespace stepgraph::pipeline
