// The manifest reader: a TSV of takes with a header (columns in Manifest.h).
#include "stepgraph/io/Manifest.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "LoadCommon.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::io {

namespace fs = std::filesystem;

std::string LoadFailure::text() const {
  // The file as a message names it: a manifest cell of megabytes cut at 200 bytes, invalid
  // UTF-8 and control bytes visible.
  const std::string name = printable(file);
  return line > 0 ? name + ":" + std::to_string(line) + ": " + message : name + ": " + message;
}

namespace {

std::vector<std::string> splitTabs(std::string_view line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t tab = line.find('\t', start);
    cells.emplace_back(
        trimmed(line.substr(start, tab == std::string_view::npos ? tab : tab - start)));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return cells;
}

// Strict numeric cells: the whole cell must be the number.
double parseDoubleCell(const std::string& cell, const std::string& column) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw std::invalid_argument("column " + column + ": " + quoteToken(cell) + " is not a number");
  }
  return v;
}

int parseIntCell(const std::string& cell, const std::string& column) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(cell.c_str(), &end, 10);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || v < 0 || v > 100000000) {
    throw std::invalid_argument("column " + column + ": " + quoteToken(cell) +
                                " is not a whole number >= 0");
  }
  return static_cast<int>(v);
}

}  // namespace

std::vector<std::string> parseActions(std::string_view cell) {
  const std::string_view text = trimmed(cell);
  if (text.empty()) {
    throw std::invalid_argument("empty actions (expected phases joined by '>', e.g. walk>run)");
  }
  std::vector<std::string> phases;
  size_t start = 0;
  while (true) {
    const size_t gt = text.find('>', start);
    const std::string phase =
        toLower(trimmed(text.substr(start, gt == std::string_view::npos ? gt : gt - start)));
    if (phase.empty()) {
      throw std::invalid_argument("actions '" + shortened(text) +
                                  "' has an empty phase (expected phases joined by '>')");
    }
    for (char c : phase) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
        throw std::invalid_argument("actions '" + shortened(text) + "': phase '" +
                                    shortened(phase) +
                                    "' may hold only letters, digits, '_' and '-'");
      }
    }
    if (!phases.empty() && phases.back() == phase) {
      throw std::invalid_argument("actions '" + shortened(text) + "' repeats phase '" +
                                  shortened(phase) +
                                  "' (a transition needs two different actions)");
    }
    phases.push_back(phase);
    if (gt == std::string_view::npos) break;
    start = gt + 1;
  }
  return phases;
}

Manifest parseManifest(std::string_view text, const std::string& displayName) {
  detail::checkLineLengths(text, displayName);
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
    if (trimmed(line).empty() || trimmed(line).front() == '#') {
      if (nl == text.size()) break;
      continue;
    }
    const std::vector<std::string> cells = splitTabs(line);
    if (!haveHeader) {
      haveHeader = true;
      headerCount = static_cast<int>(cells.size());
      for (int i = 0; i < headerCount; ++i) {
        const std::string name = toLower(cells[static_cast<size_t>(i)]);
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
      // Text cells end up in lookup.json (JSON holds UTF-8 only) and name files the table must
      // find again, so they are taken as written or not at all.
      for (const char* column : {"file", "participant", "subject", "repetition"}) {
        if (!isValidUtf8(cell(column))) {
          throw std::invalid_argument("column " + std::string(column) + ": " +
                                      quoteToken(cell(column)) +
                                      " is not valid UTF-8 (expected UTF-8 text; re-save the "
                                      "manifest as UTF-8, or rename the file)");
        }
      }
      ManifestRow row;
      row.line = lineNo;
      row.file = cell("file");
      const std::string actions = toLower(cell("actions"));
      if (actions == "skeleton" || actions == "doc") {
        ++m.ignoredRows;
        if (nl == text.size()) break;
        continue;
      }
      if (row.file.empty()) throw std::invalid_argument("empty file cell (expected a path)");
      // A manifest names files below its own folder: "../x.bvh" or an absolute path could read
      // any file (another user's, /proc's) into the outputs.
      if (!filePolicy().readOutsideManifestFolder) {
        const fs::path named = fs::path(row.file).lexically_normal();
        if (named.is_absolute() || (!named.empty() && *named.begin() == "..")) {
          throw std::invalid_argument(
              "column file: " + quoteToken(row.file, 200) +
              " is outside the manifest's folder (expected a path below it; "
              "--allow-outside-manifest reads it anyway)");
        }
      }
      row.actions = parseActions(actions);
      row.participant = cell("participant");
      if (row.participant.empty()) row.participant = cell("subject");
      if (const std::string v = cell("frame_time_s"); !v.empty()) {
        const double ft = parseDoubleCell(v, "frame_time_s");
        if (!(ft >= limits().minFrameTimeS && ft <= limits().maxFrameTimeS)) {
          throw std::invalid_argument(
              "column frame_time_s: " + v +
              " is not a frame time (expected seconds, e.g. 0.0083333 "
              "for 120 fps) " +
              limitHint(ft > 0.0 ? "max_frame_time_s" : "min_frame_time_s"));
        }
        row.frameTimeS = ft;
      }
      if (const std::string v = cell("skip_frames"); !v.empty())
        row.skipFrames = parseIntCell(v, "skip_frames");
      if (const std::string v = cell("unit_scale_m"); !v.empty()) {
        const double s = parseDoubleCell(v, "unit_scale_m");
        if (!(s > 0.0 && s <= kMaxUnitScaleM)) {
          throw std::invalid_argument("column unit_scale_m: " + quoteToken(v) +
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
      if (const std::string v = cell("up"); !v.empty() && toLower(v) != "auto") {
        row.up = parseUpDirection(v);
        if (!row.up) {
          throw std::invalid_argument("column up: " + quoteToken(v) +
                                      " is not an axis (expected x, y, z, -x, -y, -z, or auto)");
        }
      }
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
          throw std::invalid_argument("duplicate take " + shortened(row.file) +
                                      " (first listed on line " + std::to_string(it->second) +
                                      "; give a repetition or a different frame range)");
        }
      }
      seenIds.emplace(row.id, lineNo);
      m.rows.push_back(std::move(row));
    } catch (const std::invalid_argument& e) {
      m.errors.push_back({displayName, printable(e.what()), lineNo});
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

TakeSource ManifestRow::takeSource(const fs::path& root) const {
  TakeSource source;
  source.id = id;
  source.path = (root / file).lexically_normal().string();
  source.participant = participant;
  source.actions = actions;
  source.frameTimeS = frameTimeS;
  source.skipFrames = skipFrames;
  source.unitScaleM = unitScaleM;
  source.firstFrame = firstFrame;
  source.lastFrame = lastFrame;
  source.repetition = repetition;
  source.up = up;
  return source;
}

}  // namespace stepgraph::io
