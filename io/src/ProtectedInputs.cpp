// The inputs no output may replace (ProtectedInputs.h).
#include "stepgraph/io/ProtectedInputs.h"

#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/TakeLoad.h"

namespace stepgraph::io {

namespace fs = std::filesystem;

ProtectedInputs& ProtectedInputs::addFile(const fs::path& file) {
  if (!file.empty()) list_.paths.push_back(file);
  return *this;
}

ProtectedInputs& ProtectedInputs::addMotion(const fs::path& file) {
  for (fs::path& f : motionFiles(file)) list_.paths.push_back(std::move(f));
  return *this;
}

ProtectedInputs& ProtectedInputs::addTakes(const std::vector<TakeSource>& takes,
                                           const fs::path& base) {
  for (const TakeSource& t : takes) {
    fs::path path = t.path;
    if (path.is_relative() && !base.empty()) path = (base / path).lexically_normal();
    addMotion(path);
    for (const std::string& text : t.fileIds) {
      if (const auto id = FileIdentity::parse(text)) list_.identities.push_back(*id);
    }
    // As the dataset names it: the take id is the manifest's file value (relative to the
    // dataset's folder), stable when the table and the data move.
    if (!t.id.empty()) {
      const std::string id = t.id.substr(0, t.id.find('@'));  // file@rep2: the file
      list_.motionPaths.push_back(id);
    }
  }
  return *this;
}

ProtectedInputs& ProtectedInputs::addTable(const fs::path& tablePath, const LookupTable& table,
                                           const fs::path& setFolder) {
  addFile(tablePath);
  if (table.clipDatabase) {
    addFile((setFolder.empty() ? tablePath.parent_path() : setFolder) / table.clipDatabase->file);
  }
  // Relative take paths resolve against the table's folder (resolveTakePath).
  // A take whose files' identities the table recorded is protected by them and by its path:
  // an AMC's ASF is not looked for again (that lists the take's folder; a table's reader such as
  // synth reads its set and nothing of the data). Older tables: found as the loader finds it.
  std::vector<TakeSource> unrecorded;
  for (const TakeSource& take : table.provenance.takes) {
    TakeSource t = take;
    t.path = resolveTakePath(tablePath, t).string();
    if (t.fileIds.empty()) {
      unrecorded.push_back(std::move(t));
      continue;
    }
    addFile(t.path);
    for (const std::string& text : t.fileIds) {
      if (const auto id = FileIdentity::parse(text)) list_.identities.push_back(*id);
    }
    if (!t.id.empty()) list_.motionPaths.push_back(t.id.substr(0, t.id.find('@')));
  }
  return addTakes(unrecorded);
}

ProtectedInputs& ProtectedInputs::addFailures(const std::vector<LoadFailure>& failures) {
  for (const LoadFailure& f : failures) addFile(f.file);
  return *this;
}

std::vector<std::string> takeFileIds(const fs::path& motion) {
  std::vector<std::string> ids;
  for (const fs::path& f : motionFiles(motion)) {
    if (const auto id = FileIdentity::of(f)) ids.push_back(id->text());
  }
  return ids;
}

}  // namespace stepgraph::io
