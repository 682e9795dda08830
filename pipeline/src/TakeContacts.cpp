#include "stepgraph/pipeline/TakeContacts.h"

#include "stepgraph/io/TakeLoad.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

namespace {

/// Whether `path` is the take `id`: equal, or ending with "/" + id.
bool pathNamesTake(const std::string& path, const std::string& id) {
  if (path == id) return true;
  return path.size() > id.size() && path.compare(path.size() - id.size(), id.size(), id) == 0 &&
         path[path.size() - id.size() - 1] == '/';
}

}  // namespace

TakeSource fileTakeSource(const fs::path& file, const AnalysisOptions& options) {
  TakeSource source;
  source.path = file.string();
  source.id = file.string();
  source.participant = file.parent_path().filename().string();
  const std::string path = file.lexically_normal().generic_string();
  for (const auto& take : options.takeOverrides) {
    if (pathNamesTake(path, take.first)) source.id = take.first;
  }
  return source;
}

TakeContacts takeContacts(const TakeSource& source, const AnalysisOptions& options) {
  TakeContacts out;
  out.input = io::loadTake(source, {}, options.steps.markers);
  AnalysisOptions single = options;
  single.mirror = false;
  std::vector<TakeAnalysis> copies = analyzeTakeCopies(out.input, 0, single, &out.prepared);
  out.analysis = std::move(copies.front());
  // The analysis failed before it had a prepared motion: preparing it again says why.
  if (out.prepared.frameCount() == 0) out.prepared = prepareMotion(out.input.motion, false, single);
  return out;
}

}  // namespace stepgraph::pipeline
