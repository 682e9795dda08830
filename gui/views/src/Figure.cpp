#include "stepgraph/views/Figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "GridFigure.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {

namespace fs = std::filesystem;

namespace {

constexpr double kMmPerIn = 25.4;
constexpr size_t kMaxGridPanels = 12;

double toInches(double value, LengthUnit unit) {
  return unit == LengthUnit::Millimetres ? value / kMmPerIn : value;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

bool isRaster(ExportFormat format) {
  return format == ExportFormat::Png || format == ExportFormat::Tiff;
}

/// "walk>run" or "walk:run" -> (walk, run); empty on anything else.
std::optional<std::pair<std::string, std::string>> splitTransition(const std::string& text) {
  const auto at = text.find_first_of(">:");
  if (at == std::string::npos || at == 0 || at + 1 >= text.size()) return std::nullopt;
  return std::make_pair(text.substr(0, at), text.substr(at + 1));
}

Theme figureTheme(const FigureOptions& options) {
  Theme theme = Theme::standard();
  theme.chartFont = findFigureFont(options.font)->family;
  return theme;
}

std::optional<SpeedRange> setRange(const FigureOptions& options) {
  if (options.range != RangeMode::Set) return std::nullopt;
  return SpeedRange{options.rangeMinMps, options.rangeMaxMps};
}

}  // namespace

const char* figureKindName(FigureKind kind) {
  switch (kind) {
    case FigureKind::Bars:
      return "bars";
    case FigureKind::Bands:
      return "bands";
    case FigureKind::Grid:
      return "grid";
  }
  return "bands";
}

const char* formatExtension(ExportFormat format) {
  switch (format) {
    case ExportFormat::Png:
      return ".png";
    case ExportFormat::Svg:
      return ".svg";
    case ExportFormat::Pdf:
      return ".pdf";
    case ExportFormat::Eps:
      return ".eps";
    case ExportFormat::Tiff:
      return ".tif";
  }
  return ".png";
}

fs::path fixFigureExtension(const fs::path& path, ExportFormat format) {
  try {
    if (exportFormatFor(path) == format) return path;
  } catch (const std::invalid_argument&) {
  }
  fs::path fixed = path;
  fixed.replace_extension(formatExtension(format));
  return fixed;
}

fs::path figureCsvPath(const fs::path& figure) {
  fs::path csv = figure;
  csv.replace_extension(".csv");
  return csv;
}

void validateFigureOptions(const FigureOptions& o) {
  const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
  if (o.kind == FigureKind::Grid) {
    if (o.transitions.empty() || o.transitions.size() > kMaxGridPanels) {
      fail("--transitions: expected 1 to " + std::to_string(kMaxGridPanels) +
           " transitions, e.g. walk>run,run>walk");
    }
    for (const std::string& t : o.transitions) {
      if (!splitTransition(t)) {
        fail("--transitions '" + t + "': expected ORIGIN>TARGET (or ORIGIN:TARGET), e.g. walk>run");
      }
    }
    if (o.gridOf == FigureKind::Grid) fail("a grid's panels are bars or bands");
  } else if (o.from.empty() || o.to.empty()) {
    fail("the figure needs a transition (--from and --to)");
  }
  if (o.preset == "custom") {
    if (!(o.width > 0.0)) fail("a custom size needs a width (--width-in or --width-mm)");
  } else if (!findFigurePreset(o.preset)) {
    fail("--figure '" + o.preset + "': expected one of column, page, slide (or a custom width)");
  }
  const double widthIn = toInches(o.width, o.unit), heightIn = toInches(o.height, o.unit);
  if (o.width < 0.0 || (o.width > 0.0 && (widthIn < 1.0 || widthIn > 40.0))) {
    fail("figure width " + number(o.width) + (o.unit == LengthUnit::Inches ? " in" : " mm") +
         ": expected 1 to 40 in (25.4 to 1016 mm)");
  }
  if (o.height < 0.0 || (o.height > 0.0 && (heightIn < 1.0 || heightIn > 40.0))) {
    fail("figure height " + number(o.height) + (o.unit == LengthUnit::Inches ? " in" : " mm") +
         ": expected 1 to 40 in (25.4 to 1016 mm)");
  }
  if (o.height > 0.0 && o.preset != "custom" && !(o.width > 0.0)) {
    // A preset's width with a height of one's own is fine: width stays the preset's.
  }
  if (o.dpi != 0.0 && (!(o.dpi >= 36.0) || o.dpi > 2400.0)) {
    fail("--dpi " + number(o.dpi) + ": expected 36 to 2400");
  }
  if (!findFigureFont(o.font)) {
    std::string names;
    for (const FigureFont& f : figureFonts()) names += (names.empty() ? "" : ", ") + f.name;
    fail("--font '" + o.font + "': expected one of " + names);
  }
  if (o.range == RangeMode::Set &&
      (!(o.rangeMaxMps > o.rangeMinMps) || o.rangeMinMps < 0.0 || !std::isfinite(o.rangeMaxMps))) {
    fail("velocity range " + number(o.rangeMinMps) + ":" + number(o.rangeMaxMps) +
         ": expected 0 <= LO < HI in m/s");
  }
}

ExportOptions figureExportOptions(const FigureOptions& o) {
  ExportOptions options;
  if (const auto preset = findFigurePreset(o.preset)) {
    options = presetOptions(*preset);
  } else {
    options.dpi = 300.0;
  }
  if (o.width > 0.0) options.widthIn = toInches(o.width, o.unit);
  if (o.height > 0.0) options.heightIn = toInches(o.height, o.unit);
  if (o.dpi > 0.0) options.dpi = o.dpi;
  return options;
}

void configureBars(StepBarsView& view, const FigureOptions& o) {
  StepBarsOptions options;
  options.mirrors = o.mirrors;
  options.panels = o.panels;
  options.speedRange = setRange(o);
  options.niceRange = o.range == RangeMode::Nice;
  view.setOptions(options);
  view.setLook(o.look);
}

void configureBands(VelocityBandView& view, const FigureOptions& o) {
  VelocityBandOptions options;
  options.mirrors = o.mirrors;
  options.showStd = o.showStd;
  options.showTakes = o.showTakes;
  options.showMinMax = o.showMinMax;
  options.speedRange = setRange(o);
  options.niceRange = o.range == RangeMode::Nice;
  view.setOptions(options);
  view.setLook(o.look);
}

namespace {

void highlight(TransitionChartView& view, const FigureOptions& o) {
  if (o.highlight.empty()) return;
  if (!view.setHighlightedTake(TakeRef::fromName(o.highlight))) {
    throw std::runtime_error("--highlight '" + o.highlight + "': no such take in " +
                             view.graph().origin + " > " + view.graph().target);
  }
}

}  // namespace

void renderFigure(const FigureOptions& o, const std::vector<TransitionGraph>& graphs,
                  const std::optional<SynthesisOverlay>& overlay, const fs::path& out,
                  const ExportOptions* sizeOverride) {
  validateFigureOptions(o);
  if (exportFormatFor(out) != o.format) {
    throw std::invalid_argument(out.string() + ": the file name's extension is not the figure's " +
                                "format (" + formatExtension(o.format) + ")");
  }
  const ExportOptions size = sizeOverride ? *sizeOverride : figureExportOptions(o);
  const Theme theme = figureTheme(o);
  std::string csv;
  if (o.kind == FigureKind::Grid) {
    if (graphs.size() != o.transitions.size()) {
      throw std::invalid_argument("a grid of " + std::to_string(o.transitions.size()) +
                                  " transitions was given " + std::to_string(graphs.size()) +
                                  " graphs");
    }
    GridFigure grid(o, graphs, overlay);
    grid.setTheme(theme);
    exportFigure(grid, out, size);
    csv = grid.plottedCsv();
  } else {
    if (graphs.size() != 1) throw std::invalid_argument("a chart figure draws one graph");
    if (o.kind == FigureKind::Bars) {
      StepBarsView view;
      view.setTheme(theme);
      view.setGraph(graphs.front());
      configureBars(view, o);
      highlight(view, o);
      exportFigure(view, out, size);
      csv = view.plottedCsv();
    } else {
      VelocityBandView view;
      view.setTheme(theme);
      view.setGraph(graphs.front());
      configureBands(view, o);
      if (overlay) view.setOverlay(*overlay);
      highlight(view, o);
      exportFigure(view, out, size);
      csv = view.plottedCsv();
    }
  }
  if (o.csv) io::writeFileAtomic(figureCsvPath(out), csv);
}

std::vector<std::string> figureCommandLine(const FigureOptions& o, const FigureSources& sources,
                                           const fs::path& out) {
  std::vector<std::string> args = {"stepgraph", "render", figureKindName(o.kind)};
  const auto add = [&args](std::initializer_list<std::string> more) {
    args.insert(args.end(), more.begin(), more.end());
  };
  add({"--table", sources.table.empty() ? std::string("lookup.json") : sources.table});
  const FigureKind drawn = o.kind == FigureKind::Grid ? o.gridOf : o.kind;
  if (o.kind == FigureKind::Grid) {
    std::string list;
    for (const std::string& t : o.transitions) list += (list.empty() ? "" : ",") + t;
    add({"--transitions", list});
    if (o.gridOf == FigureKind::Bars) add({"--of", "bars"});
  } else {
    add({"--from", o.from, "--to", o.to});
  }
  if (drawn == FigureKind::Bands && !sources.overlay.empty()) add({"--overlay", sources.overlay});
  add({"--out", fixFigureExtension(out, o.format).string()});
  if (o.preset != "custom" && o.preset != "page") add({"--figure", o.preset});
  const bool mm = o.unit == LengthUnit::Millimetres;
  if (o.width > 0.0) add({mm ? "--width-mm" : "--width-in", number(o.width)});
  if (o.height > 0.0) add({mm ? "--height-mm" : "--height-in", number(o.height)});
  const ExportOptions preset = figureExportOptions(FigureOptions{});
  if (o.dpi > 0.0 && isRaster(o.format) && o.dpi != preset.dpi) add({"--dpi", number(o.dpi)});
  if (!o.highlight.empty()) add({"--highlight", o.highlight});
  if (o.mirrors != MirrorMode::Merge) add({"--mirrors", mirrorModeName(o.mirrors)});
  if (drawn == FigureKind::Bars && o.panels != StepPanels::Both) {
    add({"--panels", o.panels == StepPanels::Before ? "before" : "after"});
  }
  if (drawn == FigureKind::Bands) {
    if (!o.showStd) add({"--no-std"});
    if (!o.showTakes) add({"--no-takes"});
    if (!o.showMinMax) add({"--no-minmax"});
  }
  if (!o.look.showTitle) {
    add({"--no-title"});
  } else if (!o.look.title.empty()) {
    add({"--title", o.look.title});
  }
  if (!o.look.showSubtitle) {
    add({"--no-subtitle"});
  } else if (!o.look.subtitle.empty()) {
    add({"--subtitle", o.look.subtitle});
  }
  if (!o.labelsFile.empty()) add({"--labels", o.labelsFile});
  if (o.look.legend != LegendPlacement::Auto) add({"--legend", legendPlacementName(o.look.legend)});
  if (const auto font = findFigureFont(o.font); font && font->name != "dejavu-sans") {
    add({"--font", font->name});
  }
  if (!o.look.panelLetter.empty()) add({"--panel-letter", o.look.panelLetter});
  const char* rangeFlag = drawn == FigureKind::Bars ? "--color-range" : "--y-range";
  if (o.range == RangeMode::Nice) add({rangeFlag, "auto"});
  if (o.range == RangeMode::Set) {
    add({rangeFlag, number(o.rangeMinMps) + ":" + number(o.rangeMaxMps)});
  }
  if (o.csv) add({"--csv"});
  return args;
}

std::string figureCommandText(const FigureOptions& options, const FigureSources& sources,
                              const fs::path& out) {
  std::string text;
  for (const std::string& arg : figureCommandLine(options, sources, out)) {
    const bool plain = !arg.empty() && std::all_of(arg.begin(), arg.end(), [](unsigned char c) {
      return std::isalnum(c) ||
             std::string_view("_./:=,+-@%").find(static_cast<char>(c)) != std::string_view::npos;
    });
    std::string quoted = arg;
    if (!plain) {
      quoted = "'";
      for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      quoted += "'";
    }
    text += (text.empty() ? "" : " ") + quoted;
  }
  return text;
}

}  // namespace stepgraph::views
