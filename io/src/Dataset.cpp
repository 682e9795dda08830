#include "stepgraph/io/Dataset.h"
#include "stepgraph/analytics/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>

#include "LoadCommon.h"
#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {

namespace fs = std::filesystem;

std::string LoadFailure::text() const {
  return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string> splitTabs(std::string_view line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t tab = line.find('\t', start);
    cells.emplace_back(trim(line.substr(start, tab == std::string_view::npos ? tab : tab - start)));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return cells;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Strict numeric cells: the whole cell must be the number.
double parseDoubleCell(const std::string& cell, const std::string& column) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw std::invalid_argument("column " + column + ": '" + cell + "' is not a number");
  }
  return v;
}

int parseIntCell(const std::string& cell, const std::string& column) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(cell.c_str(), &end, 10);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || v < 0 || v > 100000000) {
    throw std::invalid_argument("column " + column + ": '" + cell + "' is not a whole number >= 0");
  }
  return static_cast<int>(v);
}

bool isMotionFile(const fs::path& p) {
  const std::string ext = lower(p.extension().string());
  return ext == ".bvh" || ext == ".amc";
}

// Loads one take: overrides, automatic skip of leading anomaly frames, frame range.
TakeInput loadOne(TakeSource source, const fs::path& absolutePath, bool autoSkip) {
  TakeInput in;
  LoadOptions opts;
  opts.frameTimeS = source.frameTimeS;
  opts.unitScaleM = source.unitScaleM;
  opts.skipFrames = autoSkip ? 0 : source.skipFrames;
  Motion motion = loadMotion(absolutePath, opts);
  const std::string name = absolutePath.string();
  if (autoSkip) {
    const int skip = suggestedSkipFrames(motion.source().anomalies);
    if (skip > 0) {
      if (skip >= motion.frameCount()) {
        throw ParseError(name, 0,
                         "every frame is an anomaly (suggested skip " + std::to_string(skip) +
                             " of " + std::to_string(motion.frameCount()) + " frames)");
      }
      skipLeadingFrames(motion, skip, "automatically (no skip_frames given)");
    }
    source.skipFrames = skip;
  }
  if (source.firstFrame >= 0 || source.lastFrame >= 0) {
    const int offset = motion.source().fileFrameOffset;
    const int lastFile = offset + motion.frameCount() - 1;
    const int first = std::max(source.firstFrame >= 0 ? source.firstFrame : offset, offset);
    const int last = std::min(source.lastFrame >= 0 ? source.lastFrame : lastFile, lastFile);
    if (first > last) {
      throw ParseError(name, 0,
                       "frame range " + std::to_string(source.firstFrame) + ".." +
                           std::to_string(source.lastFrame) + " keeps no frame (file frames " +
                           std::to_string(offset) + ".." + std::to_string(lastFile) +
                           " after skipping)");
    }
    if (source.firstFrame >= 0 && source.firstFrame < offset) {
      in.notes.push_back("first_frame " + std::to_string(source.firstFrame) +
                         " lies in the skipped frames: starting at file frame " +
                         std::to_string(offset));
    }
    motion.cropFrames(first - offset, last - offset);
    motion.source().fileFrameOffset = first;
    detail::noteDroppedFrames(motion.source(), offset,
                              "by first_frame " + std::to_string(source.firstFrame));
  }
  // What loading did to the file (skipped frames, and why) comes before what the manifest
  // row's range did.
  in.notes.insert(in.notes.begin(), motion.source().notes.begin(), motion.source().notes.end());
  in.source = std::move(source);
  in.motion = std::move(motion);
  return in;
}

}  // namespace

std::vector<std::string> parseActions(std::string_view cell) {
  const std::string_view text = trim(cell);
  if (text.empty()) {
    throw std::invalid_argument("empty actions (expected phases joined by '>', e.g. walk>run)");
  }
  std::vector<std::string> phases;
  size_t start = 0;
  while (true) {
    const size_t gt = text.find('>', start);
    const std::string phase =
        lower(trim(text.substr(start, gt == std::string_view::npos ? gt : gt - start)));
    if (phase.empty()) {
      throw std::invalid_argument("actions '" + std::string(text) +
                                  "' has an empty phase (expected phases joined by '>')");
    }
    for (char c : phase) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
        throw std::invalid_argument("actions '" + std::string(text) + "': phase '" + phase +
                                    "' may hold only letters, digits, '_' and '-'");
      }
    }
    if (!phases.empty() && phases.back() == phase) {
      throw std::invalid_argument("actions '" + std::string(text) + "' repeats phase '" + phase +
                                  "' (a transition needs two different actions)");
    }
    phases.push_back(phase);
    if (gt == std::string_view::npos) break;
    start = gt + 1;
  }
  return phases;
}

Manifest parseManifest(std::string_view text, const std::string& displayName) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  Manifest m;
  std::map<std::string, int> columns;
  int lineNo = 0;
  bool haveHeader = false;
  int headerCount = 0;
  std::map<std::string, int> seenIds;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty() || trim(line).front() == '#') {
      if (nl == text.size()) break;
      continue;
    }
    const std::vector<std::string> cells = splitTabs(line);
    if (!haveHeader) {
      haveHeader = true;
      headerCount = static_cast<int>(cells.size());
      for (int i = 0; i < headerCount; ++i) {
        const std::string name = lower(cells[static_cast<size_t>(i)]);
        if (name.empty()) continue;
        if (!columns.emplace(name, i).second) {
          throw ParseError(displayName, lineNo,
                           "column '" + name + "' appears twice in the header");
        }
      }
      for (const char* required : {"file", "actions"}) {
        if (!columns.count(required)) {
          throw ParseError(displayName, lineNo,
                           std::string("header has no '") + required +
                               "' column (expected a tab-separated header with at least "
                               "file and actions)");
        }
      }
      if (nl == text.size()) break;
      continue;
    }
    auto cell = [&](const char* name) -> std::string {
      const auto it = columns.find(name);
      if (it == columns.end() || it->second >= static_cast<int>(cells.size())) return {};
      return cells[static_cast<size_t>(it->second)];
    };
    try {
      if (static_cast<int>(cells.size()) > headerCount) {
        throw std::invalid_argument("row has " + std::to_string(cells.size()) +
                                    " tab-separated cells, the header has " +
                                    std::to_string(headerCount));
      }
      ManifestRow row;
      row.line = lineNo;
      row.file = cell("file");
      const std::string actions = lower(cell("actions"));
      if (actions == "skeleton" || actions == "doc") {
        ++m.ignoredRows;
        if (nl == text.size()) break;
        continue;
      }
      if (row.file.empty()) throw std::invalid_argument("empty file cell (expected a path)");
      row.actions = parseActions(actions);
      row.participant = cell("participant");
      if (row.participant.empty()) row.participant = cell("subject");
      if (const std::string v = cell("frame_time_s"); !v.empty()) {
        const double ft = parseDoubleCell(v, "frame_time_s");
        if (!(ft > 0.0 && ft < 10.0)) {
          throw std::invalid_argument("column frame_time_s: " + v +
                                      " is not a frame time (expected seconds > 0, e.g. "
                                      "0.0083333 for 120 fps)");
        }
        row.frameTimeS = ft;
      }
      if (const std::string v = cell("skip_frames"); !v.empty())
        row.skipFrames = parseIntCell(v, "skip_frames");
      if (const std::string v = cell("unit_scale_m"); !v.empty()) {
        const double s = parseDoubleCell(v, "unit_scale_m");
        if (!(s > 0.0)) {
          throw std::invalid_argument("column unit_scale_m: " + v +
                                      " (expected metres per file unit > 0, e.g. 0.01 for cm)");
        }
        row.unitScaleM = s;
      }
      if (const std::string v = cell("first_frame"); !v.empty())
        row.firstFrame = parseIntCell(v, "first_frame");
      if (const std::string v = cell("last_frame"); !v.empty())
        row.lastFrame = parseIntCell(v, "last_frame");
      if (row.firstFrame && row.lastFrame && *row.firstFrame > *row.lastFrame) {
        throw std::invalid_argument("first_frame " + std::to_string(*row.firstFrame) +
                                    " is after last_frame " + std::to_string(*row.lastFrame));
      }
      row.repetition = cell("repetition");
      row.id = row.file;
      if (const auto it = seenIds.find(row.id); it != seenIds.end()) {
        // The same file again: fine for another repetition or another frame range, which
        // then name the take; an identical row is a mistake.
        if (!row.repetition.empty()) {
          row.id += "@rep" + row.repetition;
        } else if (row.firstFrame || row.lastFrame) {
          row.id += "@" + (row.firstFrame ? std::to_string(*row.firstFrame) : std::string()) + "-" +
                    (row.lastFrame ? std::to_string(*row.lastFrame) : std::string());
        }
        if (seenIds.count(row.id)) {
          throw std::invalid_argument("duplicate take " + row.file + " (first listed on line " +
                                      std::to_string(it->second) +
                                      "; give a repetition or a different frame range)");
        }
      }
      seenIds.emplace(row.id, lineNo);
      m.rows.push_back(std::move(row));
    } catch (const std::invalid_argument& e) {
      m.errors.push_back({displayName, e.what(), lineNo});
    }
    if (nl == text.size()) break;
  }
  if (!haveHeader) {
    throw ParseError(displayName, 0,
                     "empty manifest (expected a tab-separated header with "
                     "file and actions, then one row per take)");
  }
  return m;
}

namespace {

struct Job {
  TakeSource source;
  fs::path path;
  bool autoSkip = true;
  int line = 0;
};

// Reads the manifest (or lists the folder): the takes to load, plus the row errors in `out`.
std::vector<Job> planDataset(const fs::path& manifestOrFolder, DatasetLoad& out) {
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
    const Manifest m = parseManifest(readFileText(manifestPath), display);
    out.failures = m.errors;
    out.ignoredRows = m.ignoredRows;
    for (const ManifestRow& row : m.rows) {
      Job j;
      j.path = (out.root / row.file).lexically_normal();
      j.source.id = row.id;
      j.source.path = j.path.string();
      j.source.participant = row.participant;
      j.source.actions = row.actions;
      j.source.frameTimeS = row.frameTimeS.value_or(0.0);
      j.source.unitScaleM = row.unitScaleM.value_or(0.0);
      j.source.skipFrames = row.skipFrames.value_or(0);
      j.source.firstFrame = row.firstFrame.value_or(-1);
      j.source.lastFrame = row.lastFrame.value_or(-1);
      j.source.repetition = row.repetition;
      j.autoSkip = !row.skipFrames.has_value();
      j.line = row.line;
      jobs.push_back(std::move(j));
    }
  } else {
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(
             out.root, fs::directory_options::follow_directory_symlink, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_regular_file(ec) && isMotionFile(it->path())) files.push_back(it->path());
    }
    if (ec) throw ParseError(out.root.string(), 0, "cannot list folder: " + ec.message());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      Job j;
      j.path = f.lexically_normal();
      const fs::path rel = j.path.lexically_relative(out.root);
      j.source.id = rel.generic_string();
      j.source.path = j.path.string();
      // The folder a file sits in usually names the participant (cmu_asfamc/16/16_01.amc).
      j.source.participant = j.path.parent_path().filename().string();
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
    const std::uintmax_t size = fs::file_size(jobs[i].path, ec);
    sized.emplace_back(ec ? 0 : size, static_cast<int>(i));
  }
  std::stable_sort(sized.begin(), sized.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<int> order;
  for (const auto& s : sized) order.push_back(s.second);
  return order;
}

LoadFailure failureOf(const Job& j, const std::exception& e, const fs::path& manifest) {
  LoadFailure f;
  if (const auto* pe = dynamic_cast<const ParseError*>(&e)) {
    f = LoadFailure{pe->file(), pe->message(), pe->line()};
  } else {
    f = LoadFailure{j.path.string(), e.what(), 0};
  }
  if (j.line > 0 && !manifest.empty()) {
    f.message += " (manifest " + manifest.string() + " line " + std::to_string(j.line) + ")";
  }
  return f;
}

}  // namespace

DatasetLoad loadDataset(const fs::path& manifestOrFolder, const DatasetOptions& options) {
  DatasetLoad out;
  const std::vector<Job> jobs = planDataset(manifestOrFolder, out);
  const std::vector<int> order = largestFirst(jobs);
  std::vector<std::optional<TakeInput>> loaded(jobs.size());
  std::vector<std::optional<LoadFailure>> failed(jobs.size());
  std::mutex progressMutex;
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  parallelFor(total, options.threads, [&](int k) {
    const size_t i = static_cast<size_t>(order[static_cast<size_t>(k)]);
    const Job& j = jobs[i];
    try {
      TakeInput in = loadOne(j.source, j.path, j.autoSkip);
      in.manifestLine = j.line;
      loaded[i] = std::move(in);
    } catch (const std::exception& e) {
      failed[i] = failureOf(j, e, out.manifest);
    }
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(++done, total);
    }
  });
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (loaded[i]) out.takes.push_back(std::move(*loaded[i]));
    if (failed[i]) out.failures.push_back(std::move(*failed[i]));
  }
  return out;
}

DatasetAnalysis analyzeDataset(const fs::path& manifestOrFolder, const AnalysisOptions& analysis,
                               const DatasetOptions& options) {
  validateAnalysisOptions(analysis);
  DatasetAnalysis out;
  const std::vector<Job> jobs = planDataset(manifestOrFolder, out.load);
  const std::vector<int> order = largestFirst(jobs);
  std::vector<std::vector<TakeAnalysis>> analysed(jobs.size());
  std::vector<std::optional<TakeSource>> sources(jobs.size());
  std::vector<std::optional<LoadFailure>> failed(jobs.size());
  std::mutex progressMutex;
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  // One task per take: load it, analyse it and its mirrored copy, and drop the motion (memory
  // stays flat however many takes there are; loading and detection share the cores).
  parallelFor(total, options.threads > 0 ? options.threads : analysis.threads, [&](int k) {
    const size_t i = static_cast<size_t>(order[static_cast<size_t>(k)]);
    const Job& j = jobs[i];
    try {
      TakeInput in = loadOne(j.source, j.path, j.autoSkip);
      in.manifestLine = j.line;
      analysed[i] = analyzeTakeCopies(in, 0, analysis);
      sources[i] = std::move(in.source);
    } catch (const std::exception& e) {
      failed[i] = failureOf(j, e, out.load.manifest);
    }
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(++done, total);
    }
  });
  std::vector<TakeAnalysis> takes;
  std::vector<TakeSource> loaded;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (failed[i]) out.load.failures.push_back(std::move(*failed[i]));
    if (!sources[i]) continue;
    for (TakeAnalysis& t : analysed[i]) {
      t.sourceIndex = static_cast<int>(loaded.size());
      takes.push_back(std::move(t));
    }
    loaded.push_back(std::move(*sources[i]));
  }
  out.loadedTakes = static_cast<int>(loaded.size());
  out.result = assembleAnalysis(std::move(takes), loaded, analysis);
  return out;
}

Motion loadTakeMotion(const TakeSource& source, const fs::path& baseDir) {
  fs::path p = source.path;
  if (p.is_relative() && !baseDir.empty()) p = baseDir / p;
  return loadOne(source, p.lexically_normal(), false).motion;
}

fs::path resolveTakePath(const fs::path& tablePath, const TakeSource& source) {
  const fs::path p = source.path;
  if (p.is_absolute()) return p;
  return (tablePath.parent_path() / p).lexically_normal();
}

}  // namespace stepgraph::io
