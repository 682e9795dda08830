// stepgraph render: figures from the command line, through the same VTK views the studio uses.
// Built into stepgraph-render (see main.cpp), which `stepgraph render` runs.
//
//   stepgraph render bars --table DIR/lookup.json|DIR --from A --to B --out F.png|svg|pdf
//                         [SIZE] [--panels before|after|both] [--highlight T]
//                         [--mirrors show|hide|merge] [--color-range LO:HI]
//   stepgraph render bands --table ... --from A --to B [--overlay synth_report.json] --out F
//                         [SIZE] [--highlight T] [--no-std] [--no-takes] [--mirrors ...]
//   stepgraph render grid --table ... --transitions A>B,C>D,... [--of bands|bars] --out F
//                         [SIZE] [LOOK]   (panels a, b, c ... sharing their axes)
//   stepgraph render skeleton FILE... [--frame N | --frames A:B:STEP] --out F.png|DIR/
//                         [SIZE] [--no-contacts] [--no-trail] [--fixed-camera] [--config C]
// SIZE: --figure column|page|slide (charts default to page), --width-in W [--height-in H] or
//       --width-mm W [--height-mm H], --dpi D, --scale S (PNG density x S), or --size WxH
//       (pixels at 96 dpi). Charts write .png, .tif, .svg, .pdf or .eps.
// LOOK (charts, addFigureLook): --title T | --no-title, --subtitle T | --no-subtitle,
//       --labels FILE, --legend auto|above|below|right|inside|off, --font NAME,
//       --panel-letter L, --y-range fixed|auto|LO:HI (bands; bars: --color-range), --csv.
// The charts go through the figure model (stepgraph/views/Figure.h), as the studio's export.
//
// Exit codes: 0 written, 1 a data error (unreadable table, unknown transition, bad motion, an
// overlay of another transition, a derived graph's bars), 2 a usage error (an output format
// the form does not write, conflicting sizes) or no X display (the message suggests xvfb-run).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "RenderCommand.h"
#include "stepgraph/frontend/AnalysisFlags.h"
#include "stepgraph/frontend/FrontEnd.h"
#include "stepgraph/frontend/Progress.h"
#include "stepgraph/frontend/TableOptions.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SynthesisReportReader.h"
#include "stepgraph/pipeline/OutputSet.h"
#include "stepgraph/pipeline/TakeContacts.h"
#include "stepgraph/views/Display.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/Figure.h"
#include "stepgraph/views/SkeletonView.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/SynthesisOverlay.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::cli {

namespace {

namespace fs = std::filesystem;

/// Usage errors (exit 2) and data errors (exit 1) as exceptions, so each form reads straight.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CommonArgs {
  std::string out;
  std::string size;
  std::string figure;
  double scale = 1.0;
  double widthIn = 0.0, heightIn = 0.0, dpi = 0.0;
};

/// The journal options of every chart form (addFigureLook): one place, so the option table
/// that replaces these bindings finds them together.
struct LookArgs {
  std::string title, subtitle, labels, legend = "auto", font = "dejavu-sans", panelLetter;
  std::string yRange;
  bool noTitle = false, noSubtitle = false, csv = false;
  double widthMm = 0.0, heightMm = 0.0;
};

struct ChartArgs : CommonArgs {
  std::string table, from, to, highlight, overlay, panels = "both", mirrors = "merge";
  std::string colorRange;
  std::string transitions, of = "bands";  ///< grid
  bool noStd = false, noTakes = false, noMinMax = false;
  LookArgs look;
};

struct SkeletonArgs : CommonArgs {
  std::vector<std::string> files;
  int frame = 0;
  std::string frames;
  bool noContacts = false, noTrail = false, noGrid = false, fixedCamera = false, noAlign = false;
  AnalysisFlags flags;       ///< --config
  AnalysisOptions analysis;  ///< how the takes are prepared and their contacts found
  double azimuthDeg = 30.0;
  double laneM = 1.2;
};

void addCommon(CLI::App* cmd, CommonArgs& args, const char* outHelp,
               const std::string& defaultSize) {
  cmd->add_option("--out,-o", args.out, outHelp)->required();
  cmd->add_option("--figure", args.figure,
                  "Print preset: column (3.5 in, 300 dpi), page (7 in, 300 dpi) or slide "
                  "(13.33 in, 150 dpi, larger type); default " +
                      defaultSize);
  // The size flags are the option table's view rows (resources/options/options.json).
  addTableOption(cmd, "view.width_in", args.widthIn);
  addTableOption(cmd, "view.height_in", args.heightIn);
  addTableOption(cmd, "view.dpi", args.dpi);
  cmd->add_option("--size", args.size, "Size WxH in pixels at 96 dpi (instead of inches)");
  addTableOption(cmd, "view.scale", args.scale);
}

/// The export options the size flags ask for; `fallback` when none is given.
views::ExportOptions exportOptions(const CommonArgs& args, const views::ExportOptions& fallback,
                                   bool vectorOutput) {
  const bool inches = !args.figure.empty() || args.widthIn > 0.0 || args.heightIn > 0.0;
  if (!args.size.empty() && inches) {
    throw UsageError(
        "--size (pixels) and --figure/--width-in/--height-in (inches) both set "
        "the size: give one");
  }
  if (vectorOutput && args.scale != 1.0) {
    throw UsageError(
        "--scale sets the pixel density of a PNG; an SVG or PDF has none (it is "
        "drawn at the figure's size in inches: use --figure or --width-in)");
  }
  if (vectorOutput && args.dpi > 0.0) {
    throw UsageError("--dpi sets the pixel density of a PNG; an SVG or PDF has none");
  }
  views::ExportOptions options = fallback;
  if (!args.figure.empty()) {
    const auto preset = views::findFigurePreset(args.figure);
    if (!preset) {
      std::string names;
      for (const auto& p : views::figurePresets()) names += (names.empty() ? "" : ", ") + p.name;
      throw UsageError("--figure '" + args.figure + "': expected one of " + names);
    }
    options = views::presetOptions(*preset);
    // 3D views (a fallback with a height) take the preset's 16:9 height; charts fit theirs.
    if (fallback.heightIn > 0.0) options.heightIn = preset->heightIn;
  }
  if (!args.size.empty()) {
    const auto size = views::parseImageSize(args.size);
    if (!size) throw UsageError("--size '" + args.size + "': expected WxH, e.g. 1280x720");
    options = views::ExportOptions{};
    options.size = *size;
  }
  if (args.widthIn > 0.0) {
    if (options.widthIn <= 0.0) options.dpi = options.dpi > 0.0 ? options.dpi : 300.0;
    options.widthIn = args.widthIn;
    if (fallback.heightIn > 0.0 && args.heightIn <= 0.0) options.heightIn = args.widthIn * 9 / 16;
  }
  if (args.heightIn > 0.0) {
    if (options.widthIn <= 0.0) {
      throw UsageError("--height-in needs a width: --width-in or --figure");
    }
    options.heightIn = args.heightIn;
  }
  if (args.dpi > 0.0) options.dpi = args.dpi;
  options.scale = args.scale;
  return options;
}

/// Charts default to the page preset: 7 in wide, 300 dpi, type at print sizes.
views::ExportOptions chartDefault() {
  return views::presetOptions(*views::findFigurePreset("page"));
}

views::MirrorMode mirrorMode(const std::string& text) {
  if (const std::optional<views::MirrorMode> mode = views::mirrorModeFromName(text)) return *mode;
  throw UsageError("--mirrors '" + text + "': expected show, hide or merge");
}

std::optional<views::SpeedRange> speedRange(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const auto colon = text.find(':');
  views::SpeedRange range;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    size_t used = 0;
    range.minMps = std::stod(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("trailing");
    const std::string hi = text.substr(colon + 1);
    range.maxMps = std::stod(hi, &used);
    if (used != hi.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw UsageError("--color-range '" + text + "': expected LO:HI in m/s, e.g. 0:5");
  }
  if (!(range.maxMps > range.minMps) || range.minMps < 0.0) {
    throw UsageError("--color-range '" + text + "': expected 0 <= LO < HI");
  }
  return range;
}

bool isVector(const std::string& out) {
  const auto format = views::exportFormatFor(out);
  return format != views::ExportFormat::Png && format != views::ExportFormat::Tiff;
}

void checkDisplay() {
  std::string why;
  if (!views::displayAvailable(&why)) {
    throw views::DisplayUnavailableError("stepgraph render: cannot render: " + why);
  }
}

/// The table file: the argument itself, or DIR/lookup.json for an `analyze` output folder.
fs::path tablePath(const std::string& argument) {
  try {
    return io::lookupTableFile(argument);
  } catch (const std::runtime_error& e) {
    throw DataError(e.what());
  }
}

/// Refuses an --out that would replace one of the inputs.
void refuseInputs(const std::string& out, const pipeline::ProtectedInputs& inputs) {
  try {
    inputs.refuse({{"--out", out}});
  } catch (const io::OutputError& e) {
    throw DataError(e.what());
  }
}

TransitionGraph findGraph(const ChartArgs& args) {
  setCurrentFile(args.table);
  const fs::path path = tablePath(args.table);
  LookupTable table;
  fs::path setFolder;
  try {
    table = io::readLookupTable(path, &setFolder);
  } catch (const io::ParseError& e) {
    throw DataError(e.what());
  }
  refuseInputs(args.out,
               pipeline::ProtectedInputs().table(path, table, setFolder).file(args.overlay));
  const TransitionGraph* graph = table.findGraph(args.from, args.to);
  if (graph == nullptr) {
    std::string known;
    for (const auto& [key, g] : table.graphs) known += " " + key.first + ">" + key.second;
    throw DataError(path.string() + ": no transition " + args.from + " > " + args.to +
                    " (the table has:" + (known.empty() ? std::string(" none") : known) + ")");
  }
  return *graph;
}

void checkFormat(const std::string& out) {
  try {
    (void)views::exportFormatFor(out);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

/// "--highlight X: no such take", with the names that would do (the first dozen: a graph of
/// forty takes still fits a terminal).
std::string unknownTakeMessage(const ChartArgs& args, const TransitionGraph& graph) {
  std::string message = "--highlight '" + args.highlight + "': no such take in " + args.from +
                        " > " + args.to + "; its takes:";
  constexpr size_t kListed = 12;
  for (size_t i = 0; i < graph.takes.size() && i < kListed; ++i) {
    message += (i == 0 ? " " : ", ") + graph.takes[i].take.name();
  }
  if (graph.takes.size() > kListed) {
    message += " and " + std::to_string(graph.takes.size() - kListed) + " more";
  }
  return message;
}

/// A velocity range flag: fixed (the shared 0-5 m/s scale), auto (a nice range around the
/// graph's values) or LO:HI.
void readRange(const std::string& flag, const std::string& text, views::FigureOptions& o) {
  if (text.empty() || text == "fixed") {
    o.range = views::RangeMode::Fixed;
    return;
  }
  if (text == "auto") {
    o.range = views::RangeMode::Nice;
    return;
  }
  std::optional<views::SpeedRange> range;
  try {
    range = speedRange(text);
  } catch (const UsageError&) {
    throw UsageError(flag + " '" + text + "': expected fixed, auto or LO:HI in m/s, e.g. 0:5");
  }
  o.range = views::RangeMode::Set;
  o.rangeMinMps = range->minMps;
  o.rangeMaxMps = range->maxMps;
}

/// The figure model a chart form's flags describe (sizes through exportOptions, which also
/// checks them; `kind` bars, bands or grid).
views::FigureOptions figureOptions(const ChartArgs& args, views::FigureKind kind,
                                   views::FigureKind drawn) {
  views::FigureOptions o;
  o.kind = kind;
  o.gridOf = drawn;
  o.from = args.from;
  o.to = args.to;
  if (kind == views::FigureKind::Grid) {
    std::string item;
    for (size_t i = 0; i <= args.transitions.size(); ++i) {
      if (i == args.transitions.size() || args.transitions[i] == ',') {
        o.transitions.push_back(item);
        item.clear();
      } else {
        item += args.transitions[i];
      }
    }
  }
  o.highlight = args.highlight;
  o.mirrors = mirrorMode(args.mirrors);
  o.showStd = !args.noStd;
  o.showTakes = !args.noTakes;
  o.showMinMax = !args.noMinMax;
  if (args.panels == "before") {
    o.panels = views::StepPanels::Before;
  } else if (args.panels == "after") {
    o.panels = views::StepPanels::After;
  } else if (args.panels != "both") {
    throw UsageError("--panels '" + args.panels + "': expected before, after or both");
  }
  o.format = views::exportFormatFor(args.out);
  const LookArgs& l = args.look;
  if ((args.widthIn > 0.0 || args.heightIn > 0.0) && (l.widthMm > 0.0 || l.heightMm > 0.0)) {
    throw UsageError(
        "--width-in/--height-in and --width-mm/--height-mm: give the size in one unit");
  }
  o.preset = !args.figure.empty()                    ? args.figure
             : args.widthIn > 0.0 || l.widthMm > 0.0 ? "custom"
                                                     : "page";
  if (l.widthMm > 0.0 || l.heightMm > 0.0) {
    if (l.heightMm > 0.0 && l.widthMm <= 0.0 && args.figure.empty()) {
      throw UsageError("--height-mm needs a width: --width-mm or --figure");
    }
    o.unit = views::LengthUnit::Millimetres;
    o.width = l.widthMm;
    o.height = l.heightMm;
  } else {
    o.width = args.widthIn;
    o.height = args.heightIn;
  }
  o.dpi = args.dpi;
  if (!l.title.empty() && l.noTitle) throw UsageError("--title and --no-title: give one");
  if (!l.subtitle.empty() && l.noSubtitle) {
    throw UsageError("--subtitle and --no-subtitle: give one");
  }
  o.look.showTitle = !l.noTitle;
  o.look.title = l.title;
  o.look.showSubtitle = !l.noSubtitle;
  o.look.subtitle = l.subtitle;
  o.look.panelLetter = l.panelLetter;
  const auto legend = views::legendPlacementFromName(l.legend);
  if (!legend) {
    throw UsageError("--legend '" + l.legend +
                     "': expected auto, above, below, right, inside or off");
  }
  o.look.legend = *legend;
  o.font = l.font;
  if (drawn == views::FigureKind::Bars) {
    if (!l.yRange.empty()) {
      throw UsageError(
          "--y-range: the bars' rows are takes; their velocity scale is --color-range");
    }
    readRange("--color-range", args.colorRange, o);
  } else {
    if (!l.yRange.empty() && !args.colorRange.empty()) {
      throw UsageError("--y-range and --color-range both set the velocity axis: give one");
    }
    readRange(l.yRange.empty() ? "--color-range" : "--y-range",
              l.yRange.empty() ? args.colorRange : l.yRange, o);
  }
  o.csv = l.csv;
  if (!l.labels.empty()) {
    o.labelsFile = l.labels;
    setCurrentFile(l.labels);
    try {
      o.look.takeLabels = views::readTakeLabels(l.labels);
    } catch (const std::runtime_error& e) {
      throw DataError(e.what());
    }
  }
  try {
    views::validateFigureOptions(o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return o;
}

/// The size override for what the figure model does not spell (--size, --scale); empty when
/// the model's own size is the one asked for.
std::optional<views::ExportOptions> sizeOverride(const ChartArgs& args) {
  const views::ExportOptions checked = exportOptions(args, chartDefault(), isVector(args.out));
  if (args.size.empty() && args.scale == 1.0) return std::nullopt;
  return checked;
}

/// Refuses a derived graph (bars): it has no captured takes to draw.
void requireSteps(const TransitionGraph& graph) {
  if (!graph.derived && !graph.takes.empty()) return;
  // A derived graph is the inverse of a measured one: it has no steps of its own to draw,
  // and a figure of a note is not a figure.
  std::string source = graph.derivedFrom;
  const auto gt = source.find('>');
  const std::string hint = gt == std::string::npos
                               ? std::string()
                               : "; its source's steps: render bars --from " +
                                     source.substr(0, gt) + " --to " + source.substr(gt + 1);
  throw DataError(graph.origin + " > " + graph.target +
                  (graph.derived ? " is derived by inverting " + source +
                                       " (Table I): it has no captured takes to draw" + hint
                                 : " has no aligned takes to draw"));
}

std::optional<views::SynthesisOverlay> readOverlay(const ChartArgs& args) {
  if (args.overlay.empty()) return std::nullopt;
  setCurrentFile(args.overlay);
  try {
    return io::readSynthesisOverlay(args.overlay);
  } catch (const io::ParseError& e) {
    throw DataError(e.what());
  }
}

void writeFigure(const views::FigureOptions& o, const ChartArgs& args,
                 const std::vector<TransitionGraph>& graphs,
                 const std::optional<views::SynthesisOverlay>& overlay) {
  checkDisplay();
  const std::optional<views::ExportOptions> size = sizeOverride(args);
  try {
    views::renderFigure(o, graphs, overlay, args.out, size ? &*size : nullptr);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::cout << "wrote " << args.out << "\n";
  if (o.csv) std::cout << "wrote " << views::figureCsvPath(args.out).string() << "\n";
}

void runChart(const ChartArgs& args, views::FigureKind kind) {
  checkFormat(args.out);
  (void)exportOptions(args, chartDefault(), isVector(args.out));  // the size flags' checks
  const views::FigureOptions o = figureOptions(args, kind, kind);
  // The inputs first: a bad table or overlay is reported (naming it) even without a display.
  const TransitionGraph graph = findGraph(args);
  if (o.csv) refuseInputs(views::figureCsvPath(args.out).string(), {});
  if (kind == views::FigureKind::Bars) requireSteps(graph);
  std::optional<views::SynthesisOverlay> overlay;
  if (kind == views::FigureKind::Bands) {
    overlay = readOverlay(args);
    if (overlay && !views::overlayMatches(*overlay, graph.origin, graph.target)) {
      throw DataError("--overlay " + args.overlay + ": a " + overlay->origin + " > " +
                      overlay->target + " synthesis, but the chart is " + graph.origin + " > " +
                      graph.target + " (draw it with --from " + overlay->origin + " --to " +
                      overlay->target + ")");
    }
  }
  if (!args.highlight.empty() && findTake(graph, TakeRef::fromName(args.highlight)) < 0) {
    throw DataError(unknownTakeMessage(args, graph));
  }
  writeFigure(o, args, {graph}, overlay);
}

void runGrid(const ChartArgs& args) {
  checkFormat(args.out);
  (void)exportOptions(args, chartDefault(), isVector(args.out));
  if (args.of != "bands" && args.of != "bars") {
    throw UsageError("--of '" + args.of + "': expected bands or bars");
  }
  const views::FigureKind drawn =
      args.of == "bars" ? views::FigureKind::Bars : views::FigureKind::Bands;
  const views::FigureOptions o = figureOptions(args, views::FigureKind::Grid, drawn);
  std::vector<TransitionGraph> graphs;
  for (const std::string& t : o.transitions) {
    const auto at = t.find_first_of(">:");
    ChartArgs one = args;
    one.from = t.substr(0, at);
    one.to = t.substr(at + 1);
    graphs.push_back(findGraph(one));
    if (drawn == views::FigureKind::Bars) requireSteps(graphs.back());
  }
  if (o.csv) refuseInputs(views::figureCsvPath(args.out).string(), {});
  const std::optional<views::SynthesisOverlay> overlay =
      drawn == views::FigureKind::Bands ? readOverlay(args) : std::nullopt;
  if (!args.highlight.empty()) {
    bool found = false;
    for (const TransitionGraph& g : graphs)
      found |= findTake(g, TakeRef::fromName(args.highlight)) >= 0;
    if (!found)
      throw DataError("--highlight '" + args.highlight + "': no such take in these transitions");
  }
  writeFigure(o, args, graphs, overlay);
}

void runSkeleton(const SkeletonArgs& args, CLI::App* cmd) {
  const bool sequence = !args.frames.empty();
  const bool folderOut =
      !args.out.empty() && (args.out.back() == '/' || fs::is_directory(args.out));
  if (sequence && !folderOut) {
    throw UsageError("--frames writes a PNG sequence: --out must be a folder (end it with '/')");
  }
  if (!sequence && folderOut) {
    throw UsageError("--out is a folder: give --frames A:B:STEP, or a .png file for --frame");
  }
  if (!sequence) {
    bool png = false;
    try {
      png = views::exportFormatFor(args.out) == views::ExportFormat::Png;
    } catch (const std::invalid_argument&) {
    }
    if (!png) {
      throw UsageError(args.out + ": skeleton frames are written as PNG only (supported: .png)");
    }
  }
  views::ExportOptions skeletonDefault;
  skeletonDefault.size = {1280, 720};
  skeletonDefault.heightIn = 1.0;  // marks "3D: presets give a 16:9 height"
  views::ExportOptions exportOpts = exportOptions(args, skeletonDefault, false);
  if (exportOpts.widthIn <= 0.0) exportOpts.heightIn = 0.0;
  std::optional<views::FrameRange> range;
  if (sequence) {
    range = views::parseFrameRange(args.frames);
    if (!range) throw UsageError("--frames '" + args.frames + "': expected A:B:STEP, A:B or A");
  }
  // The inputs first: a bad motion is reported (naming it) even where there is no display.
  // Each take as the studio plays it (pipeline/TakeContacts.h): loaded, prepared at the
  // analysis frame rate, its contacts found as the analysis finds them.
  std::vector<pipeline::TakeContacts> takes;
  pipeline::ProtectedInputs inputs;
  inputs.file(args.flags.config);
  for (const std::string& file : args.files) {
    setCurrentFile(file);
    const TakeSource source = pipeline::fileTakeSource(file, args.analysis);
    try {
      takes.push_back(pipeline::takeContacts(source, args.analysis));
    } catch (const io::ParseError& e) {
      throw DataError(e.what());
    } catch (const std::exception& e) {
      throw DataError(file + ": " + e.what());
    }
    inputs.take(source);
  }
  if (!sequence) refuseInputs(args.out, inputs);
  checkDisplay();
  views::SkeletonView view;
  views::SkeletonViewOptions options;
  options.showContacts = !args.noContacts;
  options.showTrail = !args.noTrail;
  options.showGrid = !args.noGrid;
  options.followRoot = !args.fixedCamera;
  options.azimuthDeg = args.azimuthDeg;
  options.laneSpacingM = args.laneM;
  options.alignStarts = !args.noAlign;
  view.setOptions(options);
  for (size_t i = 0; i < args.files.size(); ++i) {
    const std::string& file = args.files[i];
    const pipeline::TakeContacts& take = takes[i];
    views::CharacterStyle style;
    style.label = fs::path(file).filename().string();
    const int c = view.addCharacter(take.prepared, style);
    if (options.showContacts) {
      if (take.analysis.failed) {
        // Contacts are an overlay: a skeleton without recognisable feet still plays.
        std::cerr << "stepgraph render: " << file << ": no contacts shown (" << take.analysis.error
                  << ")\n";
      } else {
        view.setContacts(c, take.analysis.steps.contacts);
      }
    }
  }
  if (!sequence) {
    if (cmd->count("--frame") && (args.frame < 0 || args.frame >= view.frameCount())) {
      throw DataError("--frame " + std::to_string(args.frame) + ": the timeline has frames 0.." +
                      std::to_string(view.frameCount() - 1));
    }
    view.setFrame(args.frame);
    views::exportPng(view, args.out, exportOpts);
    std::cout << "wrote " << args.out << "\n";
    return;
  }
  if (range->first >= view.frameCount()) {
    throw DataError("--frames starts at " + std::to_string(range->first) +
                    " but the timeline has frames 0.." + std::to_string(view.frameCount() - 1));
  }
  TerminalProgress progress("rendering frames");
  const auto files =
      views::exportFrameSequence(view, args.out, *range, exportOpts, [&](int done, int total) {
        progress.update(done, total);
        return true;
      });
  progress.finish();
  std::cout << "wrote " << files.size() << " frames to " << args.out << "\n";
}

template <typename Fn>
int guarded(const char* form, Fn&& fn) {
  try {
    fn();
    return 0;
  } catch (const views::DisplayUnavailableError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "stepgraph render " << form << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "stepgraph render " << form << ": " << e.what() << "\n";
    return 1;
  }
}

void addChartOptions(CLI::App* cmd, ChartArgs& args) {
  cmd->add_option("--table,-t", args.table,
                  "lookup.json, or the output folder of `stepgraph analyze`")
      ->required();
  cmd->add_option("--from", args.from, "Origin action (e.g. walk)")->required();
  cmd->add_option("--to", args.to, "Target action (e.g. run)")->required();
  cmd->add_option("--highlight", args.highlight, "Take to highlight (TakeAlignment name)");
}

constexpr const char* kChartOut = "Output .png, .tif, .svg, .pdf or .eps";

void addBandOptions(CLI::App* cmd, ChartArgs& args) {
  if (cmd->get_name() == "bands") {
    cmd->add_option("--overlay", args.overlay, "Synthesis report JSON to draw over the graph");
    cmd->add_option("--color-range", args.colorRange,
                    "Velocity axis LO:HI in m/s (the older spelling of --y-range)");
  } else {
    cmd->add_option("--overlay", args.overlay,
                    "Synthesis report JSON, drawn on the panel of its transition");
  }
  cmd->add_flag("--no-std", args.noStd, "Hide the +-1 std band");
  cmd->add_flag("--no-takes", args.noTakes, "Hide the per-take lines");
  cmd->add_flag("--no-minmax", args.noMinMax, "Hide the min/max band");
  addTableOption(cmd, "view.mirrors", args.mirrors,
                 "Mirrored copies: merge (one line per capture), show or hide");
}

/// The journal options of every chart form, in one place.
void addFigureLook(CLI::App* cmd, ChartArgs& args) {
  LookArgs& l = args.look;
  const std::string group = "Figure (journal)";
  const auto in = [&](CLI::Option* o) { o->group(group); };
  in(cmd->add_option("--title", l.title, "Title text instead of the automatic one"));
  in(cmd->add_flag("--no-title", l.noTitle, "No title (a caption says what the figure shows)"));
  in(cmd->add_option("--subtitle", l.subtitle, "Subtitle text instead of the automatic one"));
  in(cmd->add_flag("--no-subtitle", l.noSubtitle, "No subtitle"));
  in(cmd->add_option("--labels", l.labels,
                     "Take labels: a file of take<TAB>label lines (take: its name, path, file "
                     "name or stem; a mirror without a line of its own gets \"(mirror)\")"));
  in(cmd->add_option("--legend", l.legend,
                     "Legend placement: auto (right from 5 in wide, else below), above, below, "
                     "right, inside or off"));
  std::string fonts;
  for (const views::FigureFont& f : views::figureFonts()) {
    fonts += (fonts.empty() ? "" : ", ") + f.name + " (" + f.package + ")";
  }
  in(cmd->add_option("--font", l.font, "Font: " + fonts + "; default dejavu-sans"));
  in(cmd->add_option("--panel-letter", l.panelLetter, "Panel letter drawn bold at the top left"));
  if (cmd->get_name() != "bars") {
    in(cmd->add_option("--y-range", l.yRange,
                       "Velocity axis: fixed (the shared 0:5 m/s, default), auto (a nice range "
                       "around this graph) or LO:HI in m/s"));
  }
  in(cmd->add_option("--width-mm", l.widthMm, "Figure width in millimetres")
         ->check(finiteNumber(25.4, 1016.0)));
  in(cmd->add_option("--height-mm", l.heightMm, "Figure height in millimetres")
         ->check(finiteNumber(25.4, 1016.0)));
  in(cmd->add_flag("--csv", l.csv, "Also write the plotted values as F.csv beside the figure"));
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto* render = app.add_subcommand("render", kRenderDescription);
  render->require_subcommand(1);
  addRenderForms(*render, exitCode);
}

void addRenderForms(CLI::App& render, int& exitCode) {
  auto bars = std::make_shared<ChartArgs>();
  auto* barsCmd = render.add_subcommand("bars", "Steps per take before/after alignment (Fig. 2)");
  addChartOptions(barsCmd, *bars);
  addTableOption(barsCmd, "view.panels", bars->panels);
  addTableOption(barsCmd, "view.mirrors", bars->mirrors,
                 "Mirrored copies: merge (one row per capture), show or hide");
  barsCmd->add_option("--color-range", bars->colorRange,
                      "Velocity colour scale: fixed (the shared 0:5, default), auto (a nice "
                      "range around this graph's steps) or LO:HI in m/s");
  addCommon(barsCmd, *bars, kChartOut, "page; height from the rows");
  addFigureLook(barsCmd, *bars);
  barsCmd->callback([bars, &exitCode] {
    exitCode = guarded("bars", [&] { runChart(*bars, views::FigureKind::Bars); });
  });

  auto bands = std::make_shared<ChartArgs>();
  auto* bandsCmd = render.add_subcommand("bands", "Velocity graph with min/max band (Fig. 3)");
  addChartOptions(bandsCmd, *bands);
  addBandOptions(bandsCmd, *bands);
  addCommon(bandsCmd, *bands, kChartOut, "page");
  addFigureLook(bandsCmd, *bands);
  bandsCmd->callback([bands, &exitCode] {
    exitCode = guarded("bands", [&] { runChart(*bands, views::FigureKind::Bands); });
  });

  auto grid = std::make_shared<ChartArgs>();
  auto* gridCmd = render.add_subcommand(
      "grid", "Several transitions in one figure, panels a, b, c ... sharing their axes");
  gridCmd
      ->add_option("--table,-t", grid->table,
                   "lookup.json, or the output folder of `stepgraph analyze`")
      ->required();
  gridCmd
      ->add_option("--transitions", grid->transitions,
                   "ORIGIN>TARGET,... (or ORIGIN:TARGET), one panel each, up to 12")
      ->required();
  gridCmd->add_option("--of", grid->of, "What each panel draws: bands (default) or bars");
  gridCmd->add_option("--highlight", grid->highlight, "Take to highlight where it appears");
  addTableOption(gridCmd, "view.panels", grid->panels, "bars: before, after or both");
  gridCmd->add_option("--color-range", grid->colorRange,
                      "bars: the shared colour scale, fixed, auto or LO:HI");
  addBandOptions(gridCmd, *grid);
  addCommon(gridCmd, *grid, kChartOut, "page");
  addFigureLook(gridCmd, *grid);
  gridCmd->callback([grid, &exitCode] { exitCode = guarded("grid", [&] { runGrid(*grid); }); });

  auto skel = std::make_shared<SkeletonArgs>();
  auto* skelCmd = render.add_subcommand("skeleton", "3D skeleton frames with contacts");
  skelCmd->add_option("files", skel->files, "Motion files (BVH, AMC); several play side by side")
      ->required()
      ->check(CLI::ExistingFile);
  addTableOption(skelCmd, "view.frame", skel->frame,
                 "Timeline frame to render, counted as the studio's --frame and timeline count: "
                 "analysis frames, 60 per second, the leading T-pose frames skipped");
  skelCmd->add_option("--frames", skel->frames,
                      "A:B:STEP, a PNG sequence into the --out folder (frames as for --frame)");
  skelCmd->add_flag("--no-contacts", skel->noContacts, "Do not detect and show foot contacts");
  skelCmd->add_flag("--no-trail", skel->noTrail, "Hide the root trail");
  skelCmd->add_flag("--no-grid", skel->noGrid, "Hide the ground grid");
  skelCmd->add_flag("--fixed-camera", skel->fixedCamera, "Frame the whole path, do not follow");
  addTableOption(skelCmd, "view.azimuth_deg", skel->azimuthDeg);
  addTableOption(skelCmd, "view.lane_m", skel->laneM);
  skelCmd->add_flag("--no-align", skel->noAlign,
                    "Keep each motion where it was captured (default: start them together)");
  addCommon(skelCmd, *skel, "Output .png (with --frame) or folder/ (with --frames)",
            "1280x720 px; presets are 16:9");
  addAnalysisFlags(skelCmd, skel->flags, kConfigFlag,
                   "; how the takes are prepared and their contacts found");
  skelCmd->callback([skel, skelCmd, &exitCode] {
    if (!readAnalysisFlags("render skeleton", skel->flags, skel->analysis)) {
      exitCode = 2;
      return;
    }
    exitCode = guarded("skeleton", [&] { runSkeleton(*skel, skelCmd); });
  });
}

}  // namespace stepgraph::cli
