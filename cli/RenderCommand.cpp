// stepgraph render: figures from the command line, through the same VTK views the studio uses.
//
//   stepgraph render bars --table DIR/lookup.json|DIR --from A --to B --out F.png|svg|pdf
//                         [--size WxH] [--scale S] [--panels before|after|both] [--highlight T]
//   stepgraph render bands --table ... --from A --to B [--overlay synth_report.json] --out F
//                         [--size WxH] [--scale S] [--highlight T] [--no-std] [--no-takes]
//   stepgraph render skeleton FILE... [--frame N | --frames A:B:STEP] --out F.png|DIR/
//                         [--size WxH] [--scale S] [--no-contacts] [--no-trail] [--fixed-camera]
//
// Exit codes: 0 written, 1 a data error (unreadable table, unknown transition, bad motion),
// 2 a usage error or no X display (the message suggests xvfb-run).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Commands.h"

#ifdef STEPGRAPH_HAVE_VIEWS
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/views/Display.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SkeletonView.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/SynthesisOverlay.h"
#include "stepgraph/views/VelocityBandView.h"
#endif

namespace stepgraph::cli {

#ifdef STEPGRAPH_HAVE_VIEWS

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
  double scale = 1.0;
};

struct ChartArgs : CommonArgs {
  std::string table, from, to, highlight, overlay, panels = "both";
  bool noStd = false, noTakes = false, noMinMax = false;
};

struct SkeletonArgs : CommonArgs {
  std::vector<std::string> files;
  int frame = 0;
  std::string frames;
  bool noContacts = false, noTrail = false, noGrid = false, fixedCamera = false, noAlign = false;
  double azimuthDeg = 30.0;
  double laneM = 1.2;
};

void addCommon(CLI::App* cmd, CommonArgs& args, const char* outHelp,
               const std::string& defaultSize) {
  cmd->add_option("--out,-o", args.out, outHelp)->required();
  cmd->add_option("--size", args.size,
                  "Figure size WxH in pixels at scale 1 (default " + defaultSize + ")");
  cmd->add_option("--scale", args.scale,
                  "Multiplies pixels, fonts and lines (print resolution), PNG only")
      ->check(CLI::Range(0.1, 16.0));
}

views::ExportOptions exportOptions(const CommonArgs& args, views::ImageSize fallback) {
  views::ExportOptions options;
  options.size = fallback;
  if (!args.size.empty()) {
    const auto size = views::parseImageSize(args.size);
    if (!size) throw UsageError("--size '" + args.size + "': expected WxH, e.g. 1280x720");
    options.size = *size;
  }
  options.scale = args.scale;
  return options;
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
void refuseInputs(const std::string& out, const std::vector<fs::path>& inputs) {
  try {
    io::refuseOverwritingInputs({{"--out", out}}, inputs);
  } catch (const io::OutputError& e) {
    throw DataError(e.what());
  }
}

TransitionGraph findGraph(const ChartArgs& args) {
  setCurrentFile(args.table);
  const fs::path path = tablePath(args.table);
  LookupTable table;
  try {
    table = io::readLookupTable(path);
  } catch (const io::ParseError& e) {
    throw DataError(e.what());
  }
  refuseInputs(args.out, {path, args.overlay});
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

void runBars(const ChartArgs& args) {
  checkFormat(args.out);
  views::StepBarsOptions options;
  if (args.panels == "before") {
    options.panels = views::StepPanels::Before;
  } else if (args.panels == "after") {
    options.panels = views::StepPanels::After;
  } else if (args.panels != "both") {
    throw UsageError("--panels '" + args.panels + "': expected before, after or both");
  }
  // The inputs first: a bad table is reported (naming it) even where there is no display.
  const TransitionGraph graph = findGraph(args);
  checkDisplay();
  views::StepBarsView view;
  view.setGraph(graph);
  view.setOptions(options);
  if (!args.highlight.empty() && !view.setHighlightedTake(args.highlight)) {
    throw DataError("--highlight '" + args.highlight + "': no such take in " + args.from + " > " +
                    args.to);
  }
  const auto preferred =
      views::StepBarsView::preferredSize(static_cast<int>(graph.takes.size()), options.panels);
  views::exportFigure(view, args.out, exportOptions(args, {preferred.first, preferred.second}));
  std::cout << "wrote " << args.out << "\n";
}

void runBands(const ChartArgs& args) {
  checkFormat(args.out);
  // The inputs first: a bad table or overlay is reported (naming it) even without a display.
  const TransitionGraph graph = findGraph(args);
  std::optional<views::SynthesisOverlay> overlay;
  if (!args.overlay.empty()) {
    setCurrentFile(args.overlay);
    try {
      overlay = views::readSynthesisOverlay(args.overlay);
    } catch (const views::OverlayError& e) {
      throw DataError(e.what());
    } catch (const std::exception& e) {
      // nlohmann's type and range errors (a number where a string belongs, 1e400).
      throw DataError(args.overlay + ": not a synthesis report (" + e.what() + ")");
    }
  }
  checkDisplay();
  views::VelocityBandView view;
  view.setGraph(graph);
  views::VelocityBandOptions options;
  options.showStd = !args.noStd;
  options.showTakes = !args.noTakes;
  options.showMinMax = !args.noMinMax;
  view.setOptions(options);
  if (overlay) view.setOverlay(*overlay);
  if (!args.highlight.empty() && !view.setHighlightedTake(args.highlight)) {
    throw DataError("--highlight '" + args.highlight + "': no such take in " + args.from + " > " +
                    args.to);
  }
  const auto preferred = views::VelocityBandView::preferredSize();
  views::exportFigure(view, args.out, exportOptions(args, {preferred.first, preferred.second}));
  std::cout << "wrote " << args.out << "\n";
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
    if (views::exportFormatFor(args.out) != views::ExportFormat::Png) {
      throw UsageError(args.out + ": skeleton frames are written as PNG");
    }
  }
  std::optional<views::FrameRange> range;
  if (sequence) {
    range = views::parseFrameRange(args.frames);
    if (!range) throw UsageError("--frames '" + args.frames + "': expected A:B:STEP, A:B or A");
  }
  // The inputs first: a bad motion is reported (naming it) even where there is no display.
  std::vector<Motion> motions;
  std::vector<fs::path> inputs;
  for (const std::string& file : args.files) {
    setCurrentFile(file);
    try {
      motions.push_back(io::loadMotion(file));
    } catch (const io::ParseError& e) {
      throw DataError(e.what());
    } catch (const std::exception& e) {
      throw DataError(file + ": " + e.what());
    }
    for (auto& f : io::motionFiles(file)) inputs.push_back(std::move(f));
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
    const Motion& motion = motions[i];
    views::CharacterStyle style;
    style.label = fs::path(file).filename().string();
    const int c = view.addCharacter(motion, style);
    if (options.showContacts) {
      try {
        view.setContacts(c, detectSteps(motion, StepConfig{}).contacts);
      } catch (const std::exception& e) {
        // Contacts are an overlay: a skeleton without recognisable feet still plays.
        std::cerr << "stepgraph render: " << file << ": no contacts shown (" << e.what() << ")\n";
      }
    }
  }
  const views::ExportOptions exportOpts = exportOptions(args, {1280, 720});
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
  const auto files = views::exportFrameSequence(view, args.out, *range, exportOpts);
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

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto* render = app.add_subcommand("render", "Render figures (PNG, SVG, PDF) and skeleton frames");
  render->require_subcommand(1);

  auto bars = std::make_shared<ChartArgs>();
  auto* barsCmd = render->add_subcommand("bars", "Steps per take before/after alignment (Fig. 2)");
  addChartOptions(barsCmd, *bars);
  barsCmd->add_option("--panels", bars->panels, "before, after or both (default both)");
  addCommon(barsCmd, *bars, "Output .png, .svg or .pdf", "from the number of takes");
  barsCmd->callback([bars, &exitCode] { exitCode = guarded("bars", [&] { runBars(*bars); }); });

  auto bands = std::make_shared<ChartArgs>();
  auto* bandsCmd = render->add_subcommand("bands", "Velocity graph with min/max band (Fig. 3)");
  addChartOptions(bandsCmd, *bands);
  bandsCmd->add_option("--overlay", bands->overlay, "Synthesis report JSON to draw over the graph");
  bandsCmd->add_flag("--no-std", bands->noStd, "Hide the +-1 std band");
  bandsCmd->add_flag("--no-takes", bands->noTakes, "Hide the per-take lines");
  bandsCmd->add_flag("--no-minmax", bands->noMinMax, "Hide the min/max band");
  addCommon(bandsCmd, *bands, "Output .png, .svg or .pdf",
            std::to_string(views::VelocityBandView::kPreferredWidthPx) + "x" +
                std::to_string(views::VelocityBandView::kPreferredHeightPx));
  bandsCmd->callback(
      [bands, &exitCode] { exitCode = guarded("bands", [&] { runBands(*bands); }); });

  auto skel = std::make_shared<SkeletonArgs>();
  auto* skelCmd = render->add_subcommand("skeleton", "3D skeleton frames with contacts");
  skelCmd->add_option("files", skel->files, "Motion files (BVH, AMC); several play side by side")
      ->required()
      ->check(CLI::ExistingFile);
  skelCmd->add_option("--frame", skel->frame, "Timeline frame to render (default 0)");
  skelCmd->add_option("--frames", skel->frames, "A:B:STEP, a PNG sequence into the --out folder");
  skelCmd->add_flag("--no-contacts", skel->noContacts, "Do not detect and show foot contacts");
  skelCmd->add_flag("--no-trail", skel->noTrail, "Hide the root trail");
  skelCmd->add_flag("--no-grid", skel->noGrid, "Hide the ground grid");
  skelCmd->add_flag("--fixed-camera", skel->fixedCamera, "Frame the whole path, do not follow");
  skelCmd->add_option("--azimuth", skel->azimuthDeg, "Camera azimuth from the side view (deg)");
  skelCmd->add_option("--lane", skel->laneM, "Spacing of side-by-side motions (m, default 1.2)");
  skelCmd->add_flag("--no-align", skel->noAlign,
                    "Keep each motion where it was captured (default: start them together)");
  addCommon(skelCmd, *skel, "Output .png (with --frame) or folder/ (with --frames)", "1280x720");
  skelCmd->callback([skel, skelCmd, &exitCode] {
    exitCode = guarded("skeleton", [&] { runSkeleton(*skel, skelCmd); });
  });
}

#else

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("render", "(render: this build has no VTK views)");
  cmd->allow_extras();
  cmd->callback([&exitCode] {
    std::cerr << "stepgraph render: this build has no VTK views (configure with "
                 "-DSTEPGRAPH_BUILD_GUI=ON)\n";
    exitCode = 2;
  });
}

#endif

}  // namespace stepgraph::cli
