#include "stepgraph/views/FigureLook.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::views {

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

const char* legendPlacementName(LegendPlacement placement) {
  switch (placement) {
    case LegendPlacement::Auto:
      return "auto";
    case LegendPlacement::Above:
      return "above";
    case LegendPlacement::Below:
      return "below";
    case LegendPlacement::Right:
      return "right";
    case LegendPlacement::Inside:
      return "inside";
    case LegendPlacement::Off:
      return "off";
  }
  return "auto";
}

std::optional<LegendPlacement> legendPlacementFromName(std::string_view name) {
  for (LegendPlacement p :
       {LegendPlacement::Auto, LegendPlacement::Above, LegendPlacement::Below,
        LegendPlacement::Right, LegendPlacement::Inside, LegendPlacement::Off}) {
    if (name == legendPlacementName(p)) return p;
  }
  return std::nullopt;
}

const std::vector<FigureFont>& figureFonts() {
  // DejaVu Sans is the default; Liberation Sans and Serif have the metrics of Arial/Helvetica
  // and Times, which journals that ask for those fonts accept.
  static const std::vector<FigureFont> fonts = {
      {"dejavu-sans", "DejaVu Sans", "fonts-dejavu-core"},
      {"liberation-sans", "Liberation Sans", "fonts-liberation2"},
      {"liberation-serif", "Liberation Serif", "fonts-liberation2"},
  };
  return fonts;
}

std::optional<FigureFont> findFigureFont(std::string_view name) {
  const std::string wanted = lower(name);
  for (const FigureFont& f : figureFonts()) {
    if (wanted == f.name || wanted == lower(f.family)) return f;
  }
  return std::nullopt;
}

std::map<std::string, std::string> parseTakeLabels(std::string_view text,
                                                   const std::string& displayName) {
  std::map<std::string, std::string> labels;
  size_t start = 0;
  for (int line = 1; start <= text.size(); ++line) {
    const size_t end = std::min(text.find('\n', start), text.size());
    std::string_view row = text.substr(start, end - start);
    start = end + 1;
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    const std::string_view content = trim(row);
    if (content.empty() || content.front() == '#') {
      if (end == text.size()) break;
      continue;
    }
    const size_t tab = row.find('\t');
    const std::string_view key = tab == std::string_view::npos ? "" : trim(row.substr(0, tab));
    const std::string_view label = tab == std::string_view::npos ? "" : trim(row.substr(tab + 1));
    if (key.empty() || label.empty()) {
      throw std::runtime_error(displayName + ":" + std::to_string(line) +
                               ": expected \"take<TAB>label\" (a take's name, path, file name "
                               "or stem, a tab, and its label)");
    }
    if (!labels.emplace(std::string(key), std::string(label)).second) {
      throw std::runtime_error(displayName + ":" + std::to_string(line) + ": take '" +
                               std::string(key) + "' is labelled twice (expected one line each)");
    }
    if (end == text.size()) break;
  }
  return labels;
}

std::map<std::string, std::string> readTakeLabels(const std::string& path) {
  std::string text;
  try {
    text = io::readFileText(path);
  } catch (const io::ParseError& e) {
    throw std::runtime_error(e.what());
  }
  return parseTakeLabels(text, path);
}

}  // namespace stepgraph::views
