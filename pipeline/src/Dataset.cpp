// Dataset loading and analysis: the manifest (or folder) planned into takes, loaded and
// analysed on all cores, largest takes first.
#include "stepgraph/pipeline/Dataset.h"

#include <sys/stat.h>

#include <climits>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <mutex>
#include <new>
#include <optional>
#include <set>
#include <stdexcept>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/ParallelFor.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/Memory.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SafeText.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/ClipDatabase.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;
using io::LoadFailure;
using io::Manifest;
using io::ManifestRow;
using io::ParseError;

namespace {

// Every .bvh, .amc and .c3d below `root`, each file once, in a fixed order: folders are walked in
// sorted order, a folder reached again through a symbolic link (a cycle such as a/up -> ..,
// or a second link to the same folder) is not entered again, and a file reached under two
// names is listed under the first. Names that are not UTF-8 go to `failures`: lookup.json
// (JSON) could not name them.
std::vector<fs::path> listMotionFiles(const fs::path& root, std::vector<LoadFailure>& failures) {
  using Identity = std::pair<std::uint64_t, std::uint64_t>;  // (device, inode), links followed
  auto identity = [](const fs::path& p) -> std::optional<Identity> {
    struct stat info {};
    if (::stat(p.c_str(), &info) != 0) return std::nullopt;
    return Identity{static_cast<std::uint64_t>(info.st_dev),
                    static_cast<std::uint64_t>(info.st_ino)};
  };
  // Marks p seen; false when it was already (or cannot be examined: a dangling link).
  auto firstVisit = [&](std::set<Identity>& seen, const fs::path& p) {
    const std::optional<Identity> id = identity(p);
    return id && seen.insert(*id).second;
  };
  std::set<Identity> seenFolders, seenFiles;
  std::vector<fs::path> files;
  std::vector<fs::path> pending{root};
  std::error_code ec;
  if (!firstVisit(seenFolders, root)) {
    throw ParseError(root.string(), 0, std::string("cannot list folder: ") + std::strerror(errno));
  }
  while (!pending.empty()) {
    const fs::path folder = pending.back();
    pending.pop_back();
    std::vector<fs::path> entries;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      entries.push_back(it->path());
    }
    if (ec) {
      // The dataset's own folder must be listed; a folder inside it that cannot be is one
      // failure, not a lost dataset.
      if (folder == root)
        throw ParseError(folder.string(), 0, "cannot list folder: " + ec.message());
      failures.push_back({folder.string(), "cannot list folder: " + ec.message(), 0});
      ec.clear();
      continue;
    }
    std::sort(entries.begin(), entries.end());
    std::vector<fs::path> subfolders;
    for (const fs::path& entry : entries) {
      std::error_code entryError;
      const fs::file_status st = fs::status(entry, entryError);  // follows links
      if (entryError) {
        // What cannot be examined is listed as a failure when it may hold takes: a motion file
        // (a dangling link, a path longer than PATH_MAX) or anything whose path is too long (a
        // folder there could hold takes). Once, such a file was skipped without a word.
        const bool tooLong = entryError == std::errc::filename_too_long;
        if (tooLong || io::isTakeFile(entry)) {
          failures.push_back(
              {entry.string(),
               tooLong
                   ? "path of " + std::to_string(entry.native().size()) +
                         " bytes, longer than the system's PATH_MAX (" + std::to_string(PATH_MAX) +
                         "): it cannot be opened by its path (shorten the folder names, or "
                         "move it up)"
                   : "cannot examine it: " + entryError.message() +
                         (fs::is_symlink(entry, ec)
                              ? " (a link to " + fs::read_symlink(entry, ec).string() + ")"
                              : std::string()),
               0});
        }
        continue;
      }
      if (fs::is_directory(st)) {
        if (firstVisit(seenFolders, entry)) subfolders.push_back(entry);
      } else if (fs::is_regular_file(st) && io::isTakeFile(entry)) {
        if (!firstVisit(seenFiles, entry)) continue;
        const std::string relative = entry.lexically_relative(root).generic_string();
        if (!io::isValidUtf8(relative)) {
          failures.push_back({entry.string(),
                              "file name is not valid UTF-8: lookup.json (JSON) cannot name it; "
                              "rename the file (e.g. convmv -f latin1 -t utf8)",
                              0});
          continue;
        }
        files.push_back(entry);
      }
    }
    // Depth first in sorted order: the first name of a file reached twice is the smaller one.
    for (auto it = subfolders.rbegin(); it != subfolders.rend(); ++it) pending.push_back(*it);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// One take to load: its source (path absolute) and its manifest line (0 in folder mode).
struct Job {
  TakeSource source;
  int line = 0;
};

// Reads the manifest (or lists the folder): the takes to load, plus the row errors in `out`.
std::vector<Job> planJobs(const fs::path& manifestOrFolder, DatasetLoad& out) {
  std::error_code ec;
  if (!fs::exists(manifestOrFolder, ec)) {
    throw ParseError(manifestOrFolder.string(), 0, "no such file or folder");
  }
  fs::path manifestPath;
  if (fs::is_directory(manifestOrFolder, ec)) {
    out.root = manifestOrFolder;
    if (fs::exists(manifestOrFolder / "MANIFEST.tsv"))
      manifestPath = manifestOrFolder / "MANIFEST.tsv";
  } else {
    manifestPath = manifestOrFolder;
    out.root = manifestOrFolder.parent_path();
  }
  if (out.root.empty()) out.root = ".";
  out.root = fs::absolute(out.root).lexically_normal();

  std::vector<Job> jobs;
  if (!manifestPath.empty()) {
    out.manifest = manifestPath;
    const std::string display = manifestPath.string();
    const Manifest m = io::parseManifest(io::readFileText(manifestPath), display);
    out.failures = m.errors;
    out.ignoredRows = m.ignoredRows;
    for (const ManifestRow& row : m.rows) jobs.push_back({row.takeSource(out.root), row.line});
  } else {
    for (const fs::path& f : listMotionFiles(out.root, out.failures)) {
      const fs::path path = f.lexically_normal();
      Job j;
      j.source.id = path.lexically_relative(out.root).generic_string();
      j.source.path = path.string();
      // The folder a file sits in usually names the participant (cmu_asfamc/16/16_01.amc).
      j.source.participant = path.parent_path().filename().string();
      jobs.push_back(std::move(j));
    }
  }
  return jobs;
}

// Large files first, so the last task to finish is a short one (longest-processing-time
// scheduling: two cores stay busy to the end).
std::vector<int> largestFirst(const std::vector<Job>& jobs) {
  std::vector<std::pair<std::uintmax_t, int>> sized;
  for (size_t i = 0; i < jobs.size(); ++i) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(jobs[i].source.path, ec);
    sized.emplace_back(ec ? 0 : size, static_cast<int>(i));
  }
  std::stable_sort(sized.begin(), sized.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<int> order;
  for (const auto& s : sized) order.push_back(s.second);
  return order;
}

// The run stops at the first take that finds the memory bound passed (memory_bytes): every later
// one would too, and the results so far would pass for the dataset's.
class MemoryStop {
 public:
  struct Skipped {};  ///< thrown for a take not started once the run stops
  bool stopped() const { return stopped_.load(); }
  void record(const LimitError& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = e;
    stopped_ = true;
  }
  void rethrow() const {
    if (error_) throw *error_;
  }

 private:
  std::atomic<bool> stopped_{false};
  std::mutex mutex_;
  std::optional<LimitError> error_;
};

// What analysing a loaded take adds, about: the prepared motion and its world positions, for
// the take and its mirrored copy (the loaded motion is already counted).
std::uint64_t analysisBytes(const Motion& loaded, const AnalysisOptions& options) {
  double frames = loaded.frameCount();
  if (options.resample && options.targetFrameTimeS > 0.0)
    frames = loaded.durationS() / options.targetFrameTimeS + 1.0;
  constexpr double kPerJointFrame = 2.0 * (kMotionBytesPerJointFrame + sizeof(Eigen::Vector3d));
  return static_cast<std::uint64_t>(frames * loaded.jointCount() * kPerJointFrame);
}

// A take's source with what the options give for all takes (its own row wins).
TakeSource withDefaults(TakeSource source, const DatasetOptions& options) {
  if (!source.up) source.up = options.up;
  return source;
}

LoadFailure failureOf(const Job& j, const std::exception& e, const fs::path& manifest) {
  LoadFailure f;
  if (const auto* pe = dynamic_cast<const ParseError*>(&e)) {
    f = LoadFailure{pe->file(), pe->message(), pe->line()};
  } else if (dynamic_cast<const std::bad_alloc*>(&e)) {
    f = LoadFailure{j.source.path,
                    "out of memory while loading or analysing it (the run stops sooner, with a "
                    "message, under a lower --limit memory_bytes=N)",
                    0};
  } else {
    f = LoadFailure{j.source.path, io::printable(e.what()), 0};
  }
  if (j.line > 0 && !manifest.empty()) {
    f.message += " (manifest " + manifest.string() + " line " + std::to_string(j.line) + ")";
  }
  return f;
}

}  // namespace

DatasetPlan planDataset(const fs::path& manifestOrFolder) {
  DatasetPlan plan;
  for (Job& j : planJobs(manifestOrFolder, plan.load)) {
    plan.takes.push_back(std::move(j.source));
    plan.lines.push_back(j.line);
  }
  return plan;
}

std::optional<TakeSource> findDatasetTake(const fs::path& manifestOrFolder, const fs::path& file) {
  DatasetPlan plan = planDataset(manifestOrFolder);
  std::error_code ec;
  const fs::path wanted = fs::weakly_canonical(fs::absolute(file), ec);
  for (TakeSource& take : plan.takes) {
    if (fs::weakly_canonical(take.path, ec) == wanted) return std::move(take);
  }
  return std::nullopt;
}

DatasetLoad loadDataset(const fs::path& manifestOrFolder, const DatasetOptions& options) {
  DatasetLoad out;
  const std::vector<Job> jobs = planJobs(manifestOrFolder, out);
  const std::vector<int> order = largestFirst(jobs);
  std::vector<std::optional<TakeInput>> loaded(jobs.size());
  std::vector<std::optional<LoadFailure>> failed(jobs.size());
  std::mutex progressMutex;
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  MemoryStop memory;
  parallelFor(total, options.threads, [&](int k) {
    const size_t i = static_cast<size_t>(order[static_cast<size_t>(k)]);
    const Job& j = jobs[i];
    try {
      if (!memory.stopped()) {
        // The takes stay in memory: each must find room.
        io::checkMemory(0, "loading take " + shortened(j.source.id) + " (" + std::to_string(k) +
                               " of " + std::to_string(total) + " loaded)");
        TakeInput in = io::loadTake(withDefaults(j.source, options), {}, options.markers);
        in.manifestLine = j.line;
        loaded[i] = std::move(in);
      }
    } catch (const LimitError& e) {
      if (e.key() != "memory_bytes") throw;
      memory.record(e);
    } catch (const std::exception& e) {
      failed[i] = failureOf(j, e, out.manifest);
    }
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(++done, total);
    }
  });
  memory.rethrow();
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (loaded[i]) out.takes.push_back(std::move(*loaded[i]));
    if (failed[i]) out.failures.push_back(std::move(*failed[i]));
  }
  return out;
}

void protectDataset(io::ProtectedInputs& inputs, const DatasetLoad& dataset,
                    const fs::path& manifestOrFolder) {
  inputs.addFile(manifestOrFolder).addFile(dataset.manifest).addFailures(dataset.failures);
  std::vector<TakeSource> takes;
  for (const TakeInput& t : dataset.takes) takes.push_back(t.source);
  inputs.addTakes(takes);
}

DatasetTakes analyzeDatasetTakes(const fs::path& manifestOrFolder, const AnalysisOptions& analysis,
                                 const DatasetOptions& options,
                                 const std::function<bool(int job)>& select) {
  validateAnalysisOptions(analysis);
  DatasetTakes out;
  const std::vector<Job> plan = planJobs(manifestOrFolder, out.load);
  for (const Job& j : plan) out.ids.push_back(j.source.id);
  // A per-take override for a take the dataset does not have is a typo (docs/config.md): it
  // would silently leave the detector's defaults on the take that was meant.
  for (const auto& take : analysis.takeOverrides) {
    const bool known = std::any_of(plan.begin(), plan.end(),
                                   [&](const Job& j) { return j.source.id == take.first; });
    if (!known) {
      std::string ids;
      for (size_t i = 0; i < plan.size() && i < 3; ++i) ids += (i ? ", " : "") + plan[i].source.id;
      throw std::invalid_argument("takes." + shortened(take.first) + ": no take with this id in " +
                                  manifestOrFolder.string() +
                                  " (expected an id as the manifest's file column gives it, e.g. " +
                                  (ids.empty() ? std::string("none: the dataset is empty") : ids) +
                                  ")");
    }
  }
  // The takes this run analyses (a shard's share, or all), in plan order.
  std::vector<int> planIndex;
  std::vector<Job> jobs;
  for (size_t i = 0; i < plan.size(); ++i) {
    if (select && !select(static_cast<int>(i))) continue;
    planIndex.push_back(static_cast<int>(i));
    jobs.push_back(plan[i]);
  }
  const std::vector<int> order = largestFirst(jobs);
  std::vector<io::TakeRecord> records(jobs.size());
  // The clip database grows as the takes are analysed: each task encodes its take into the
  // spool and keeps only the traits of its steps, so no motion outlives its task.
  if (options.bakeClips)
    out.clipSpool = std::make_shared<io::ClipDatabaseSpool>(analysis.mirrorLateralAxis);
  std::mutex progressMutex;
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  // One task per take: load it, analyse it and its mirrored copy, bake it into the clip
  // database's spool with the copies' contacts, and drop every motion (loading, detection and
  // baking share the cores). What stays is per step: the records the graphs need and the
  // traits of the step clips.
  MemoryStop memory;
  // The spool cannot be written (a full disk, a file-size limit): the run's output fails, not a
  // take; the run stops and the error goes to the caller, nothing written.
  std::mutex spoolMutex;
  std::optional<io::OutputError> spoolError;
  std::atomic<bool> spoolFailed{false};
  parallelFor(total, options.threads > 0 ? options.threads : analysis.threads, [&](int k) {
    const size_t i = static_cast<size_t>(order[static_cast<size_t>(k)]);
    const Job& j = jobs[i];
    io::TakeRecord& record = records[i];
    record.job = planIndex[i];
    record.id = j.source.id;
    try {
      if (memory.stopped() || spoolFailed) throw MemoryStop::Skipped{};
      const std::string id = shortened(j.source.id);
      io::checkMemory(0, "loading take " + id + " (" + std::to_string(k) + " of " +
                             std::to_string(total) + " analysed)");
      TakeInput in = io::loadTake(withDefaults(j.source, options), {}, analysis.steps.markers);
      in.manifestLine = j.line;
      io::checkMemory(analysisBytes(in.motion, analysis), "analysing take " + id);
      Motion prepared;
      std::vector<TakeAnalysis> analysed =
          analyzeTakeCopies(in, 0, analysis, options.bakeClips ? &prepared : nullptr);
      if (options.bakeClips) {
        std::vector<const TakeAnalysis*> copies;
        for (const TakeAnalysis& t : analysed) {
          // A marker take has no skeleton to blend: it gives the graphs no synthesis clip.
          if (!t.failed && !t.markerTake) copies.push_back(&t);
        }
        if (!copies.empty()) {
          const BakedTake take = bakeTake(std::move(prepared), copies);
          record.candidates = stepPreferences(take, copies, analysis.mirrorLateralAxis);
          try {
            out.clipSpool->add(take);
          } catch (const io::OutputError& e) {
            std::lock_guard<std::mutex> lock(spoolMutex);
            if (!spoolError) spoolError = e;
            spoolFailed = true;
          }
        }
      }
      // Of a copy's contacts the outputs read the flags and the intervals; the per-frame height
      // signals (three doubles a frame) served detection and went into the clip database with
      // the take. Kept for 10,000 takes they would be most of what the run holds.
      for (TakeAnalysis& t : analysed) {
        FootContacts& c = t.steps.contacts;
        std::vector<double>().swap(c.leftHeightM);
        std::vector<double>().swap(c.rightHeightM);
        std::vector<double>().swap(c.supportHeightM);
      }
      record.copies = std::move(analysed);
      record.source = std::move(in.source);
    } catch (const LimitError& e) {
      if (e.key() != "memory_bytes") {
        record.failure = failureOf(j, e, out.load.manifest);
      } else {
        memory.record(e);
      }
    } catch (const MemoryStop::Skipped&) {
      // Not loaded: the run stops.
    } catch (const std::exception& e) {
      record.failure = failureOf(j, e, out.load.manifest);
    }
    if (record.failure) {
      record.copies.clear();
      record.candidates.clear();
      record.source.reset();
    }
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(++done, total);
    }
  });
  memory.rethrow();
  if (spoolError) throw *spoolError;
  for (io::TakeRecord& r : records) {
    if (r.source || r.failure) out.records.push_back(std::move(r));
  }
  return out;
}

DatasetAnalysis assembleDataset(DatasetTakes takes, const AnalysisOptions& analysis) {
  DatasetAnalysis out;
  out.load = std::move(takes.load);
  out.clipSpool = std::move(takes.clipSpool);
  std::sort(takes.records.begin(), takes.records.end(),
            [](const io::TakeRecord& a, const io::TakeRecord& b) { return a.job < b.job; });
  std::vector<TakeAnalysis> analysed;
  std::vector<TakeSource> loaded;
  std::vector<ClipPreference> candidates;
  for (io::TakeRecord& r : takes.records) {
    if (r.failure) out.load.failures.push_back(std::move(*r.failure));
    if (!r.source) continue;
    for (TakeAnalysis& t : r.copies) {
      t.sourceIndex = static_cast<int>(loaded.size());
      analysed.push_back(std::move(t));
    }
    loaded.push_back(std::move(*r.source));
    candidates.insert(candidates.end(), std::make_move_iterator(r.candidates.begin()),
                      std::make_move_iterator(r.candidates.end()));
    std::vector<ClipPreference>().swap(r.candidates);
  }
  out.loadedTakes = static_cast<int>(loaded.size());
  out.result = assembleAnalysis(std::move(analysed), loaded, analysis);
  // The database holds the takes the clips index, nothing more (writeAnalysisOutputs copies
  // them from the spool), and one preference per clip of the table.
  out.clips.lateralAxis = analysis.mirrorLateralAxis;
  if (out.clipSpool)
    out.clips.preferences = clipPreferencesFor(out.result.table, std::move(candidates));
  if (analysis.annotations.active()) {
    // Against every take of the dataset, loaded or not: a take that failed to load is
    // reported as such, not as unknown.
    const fs::path dataset = out.load.manifest.empty() ? out.load.root : out.load.manifest;
    std::vector<AnnotationError> errors =
        unknownAnnotatedTakes(analysis.annotations, takes.ids, dataset.string());
    errors.insert(errors.end(), out.result.annotationErrors.begin(),
                  out.result.annotationErrors.end());
    out.result.annotationErrors = std::move(errors);
  }
  return out;
}

DatasetAnalysis analyzeDataset(const fs::path& manifestOrFolder, const AnalysisOptions& analysis,
                               const DatasetOptions& options) {
  return assembleDataset(analyzeDatasetTakes(manifestOrFolder, analysis, options), analysis);
}

}  // namespace stepgraph::pipeline
