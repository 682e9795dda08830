#include "stepgraph/pipeline/ClipDatabase.h"

#include <map>
#include <set>
#include <tuple>

#include "stepgraph/analytics/SynthesisClipProvider.h"
#include "stepgraph/analytics/SynthesisRequest.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

namespace {

CopyContacts contactsOf(const TakeAnalysis& copy) {
  const FootContacts& c = copy.steps.contacts;
  return {c.left, c.right, c.supportHeightM, c.floorHeightM};
}

SynthesisError clipError(const std::string& message) {
  return SynthesisError(SynthesisError::Kind::ClipSource, message);
}

const char* kRebuild = "re-run `stepgraph analyze` on the table's manifest to rebuild it";

}  // namespace

BakedTake bakeTake(Motion prepared, const std::vector<const TakeAnalysis*>& copies) {
  BakedTake take;
  take.prepared = std::move(prepared);
  for (const TakeAnalysis* copy : copies) {
    take.id = copy->take.id;
    if (copy->take.mirrored) {
      take.mirrored = contactsOf(*copy);
    } else {
      take.original = contactsOf(*copy);
    }
  }
  return take;
}

std::vector<ClipPreference> stepPreferences(const BakedTake& take,
                                            const std::vector<const TakeAnalysis*>& copies,
                                            Axis lateralAxis) {
  std::vector<ClipPreference> out;
  for (const TakeAnalysis* copy : copies) {
    if (copy->excluded) continue;  // no clip of it is indexed
    const ClipSource source = clipSourceOf(take, copy->take.mirrored, lateralAxis);
    for (const Step& s : copy->steps.steps) {
      const StepClip clip = stepClipOf(*copy, s);
      if (clip.startFrame < 0 || clip.endFrame <= clip.startFrame ||
          clip.endFrame >= source.motion.frameCount())
        continue;
      out.push_back({clip.take, clip.startFrame, clip.endFrame, clip.action,
                     measureClipTraits(source, clip)});
    }
  }
  return out;
}

std::vector<ClipPreference> clipPreferencesFor(const LookupTable& table,
                                               std::vector<ClipPreference> candidates) {
  // Traits depend on the take's copy, the frames, the action and the foot (SynthesisClipTraits):
  // a step's candidate is its clip's preference, whichever transition indexes it.
  using Key = std::tuple<TakeRef, int, int, std::string>;
  std::map<Key, ClipPreference> byKey;
  for (ClipPreference& c : candidates) {
    Key key{c.take, c.startFrame, c.endFrame, c.action};
    byKey.emplace(std::move(key), std::move(c));
  }
  std::vector<ClipPreference> out;
  out.reserve(table.clips.size());
  for (const StepClip& clip : table.clips) {
    const auto it = byKey.find({clip.take, clip.startFrame, clip.endFrame, clip.action});
    if (it != byKey.end()) out.push_back(it->second);
  }
  return out;
}

namespace {

// The analysed copies of each take, by id.
std::map<std::string, std::vector<const TakeAnalysis*>> copiesById(const AnalysisResult& result) {
  std::map<std::string, std::vector<const TakeAnalysis*>> out;
  for (const TakeAnalysis& t : result.takes) {
    if (!t.failed) out[t.take.id].push_back(&t);
  }
  return out;
}

BakedTake bakeFromMemory(const std::string& id, const std::vector<TakeInput>& takes,
                         const std::map<std::string, std::vector<const TakeAnalysis*>>& copies,
                         const AnalysisOptions& options) {
  const TakeInput* input = nullptr;
  for (const TakeInput& t : takes) {
    if (t.source.id == id) input = &t;
  }
  const auto analysed = copies.find(id);
  if (!input || analysed == copies.end())
    throw clipError("take '" + id + "' is not among the analysed takes in memory");
  return bakeTake(prepareMotion(input->motion, false, options), analysed->second);
}

}  // namespace

BakedClips bakeClips(const std::vector<TakeInput>& takes, const AnalysisResult& result,
                     const AnalysisOptions& options) {
  const auto copies = copiesById(result);
  BakedClips out;
  out.lateralAxis = options.mirrorLateralAxis;
  for (const std::string& id : clipTakeIds(result.table))
    out.takes.push_back(bakeFromMemory(id, takes, copies, options));
  bakePreferences(out, result.table);
  return out;
}

std::unique_ptr<ClipProvider> memoryClipProvider(const std::vector<TakeInput>& takes,
                                                 const AnalysisResult& result,
                                                 const AnalysisOptions& options) {
  return std::make_unique<BakedClipProvider>(
      options.mirrorLateralAxis,
      [&takes, copies = copiesById(result), options](const std::string& id) {
        return bakeFromMemory(id, takes, copies, options);
      });
}

std::unique_ptr<ClipProvider> openClipDatabase(const fs::path& tablePath, const LookupTable& table,
                                               const fs::path& setFolder) {
  const std::string where = " (table " + tablePath.string() + ")";
  if (!table.clipDatabase) {
    throw clipError(
        "the table names no clip database: it was written without its clips (by an "
        "older stepgraph, or by hand)" +
        where + "; " + kRebuild);
  }
  // The clips.bin of the table's own set (in an analyze folder the names are links through the
  // current set, which may have been switched since the table was read).
  const fs::path folder = setFolder.empty() ? io::outputSetFolderOf(tablePath) : setFolder;
  const fs::path path = folder / table.clipDatabase->file;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw clipError("the clip database " + path.string() + " is missing" + where +
                    ": a table is read with the clips.bin written beside it; copy both, or " +
                    kRebuild);
  }
  auto file = std::make_shared<io::ClipDatabaseFile>([&] {
    try {
      return io::ClipDatabaseFile::open(path);
    } catch (const io::ParseError& e) {
      throw clipError(e.what());
    }
  }());
  if (file->digest() != table.clipDatabase->digest ||
      file->fileBytes() != table.clipDatabase->bytes)
    throw clipError("the clip database " + path.string() +
                    " is not the one this table was "
                    "written with (digest " +
                    file->digest() + ", the table records " + table.clipDatabase->digest + ")" +
                    where + ": it is stale; " + kRebuild);
  if (file->tableDigest() != clipTableDigest(table))
    throw clipError("the clip database " + path.string() +
                    " holds other clips than this "
                    "table indexes" +
                    where + ": it is stale; " + kRebuild);
  for (const std::string& id : clipTakeIds(table)) {
    if (!file->contains(id))
      throw clipError("the clip database " + path.string() + " holds no take '" + id + "'" + where +
                      "; " + kRebuild);
  }
  return std::make_unique<BakedClipProvider>(
      file->lateralAxis(),
      [file](const std::string& id) {
        try {
          return file->read(id);
        } catch (const io::ParseError& e) {
          throw clipError(e.what());
        }
      },
      file->preferences(),
      [file](const std::string& id) {
        try {
          return file->skeleton(id);
        } catch (const io::ParseError& e) {
          throw clipError(e.what());
        }
      });
}

}  // namespace stepgraph::pipeline
