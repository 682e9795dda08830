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
  std::vector<TakeSource> takes = table.provenance.takes;
  for (TakeSource& t : takes) t.path = resolveTakePath(tablePath, t).string();
  return addTakes(takes);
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
