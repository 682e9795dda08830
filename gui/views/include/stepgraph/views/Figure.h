#pragma once
// The one figure model of `stepgraph render` and of the studio's export dialog: a plain value
// that says everything about a chart figure (what it draws, its size, format, text, legend,
// font, velocity range, the CSV beside it), one function that renders it, and the command line
// that renders the same figure, so what the dialog exports can be scripted.
//
//   FigureOptions o;  o.kind = FigureKind::Bands;  o.from = "walk";  o.to = "run";
//   o.preset = "column";  o.look.showTitle = false;
//   renderFigure(o, {graph}, overlay, "fig.pdf");          // writes fig.pdf (and fig.csv)
//   figureCommandLine(o, {"out/lookup.json", "", ""}, "fig.pdf")
//     -> stepgraph render bands --table out/lookup.json --from walk --to run --out fig.pdf
//        --figure column --no-title
//
// Nothing of the GUI's state goes into a figure unless the options say so (highlight is empty
// unless the caller sets it).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/FigureLook.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/SynthesisOverlay.h"
#include "stepgraph/views/TransitionChartView.h"

namespace stepgraph::views {

enum class FigureKind { Bars, Bands, Grid };
const char* figureKindName(FigureKind kind);  ///< "bars", "bands", "grid" (render's forms)

enum class LengthUnit { Inches, Millimetres };

/// The velocity axis of a band (the colour scale of the bars): the fixed 0-5 m/s scale every
/// figure shares, a nice range around this graph's values, or one given.
enum class RangeMode { Fixed, Nice, Set };

struct FigureOptions {
  FigureKind kind = FigureKind::Bands;
  // What is drawn.
  std::string from, to;                   ///< the transition (bars, bands)
  std::vector<std::string> transitions;   ///< grid: "walk>run" each, 1..12 panels
  FigureKind gridOf = FigureKind::Bands;  ///< grid: what each panel draws (bands or bars)
  std::string highlight;                  ///< a take to highlight (TakeRef name); empty: none
  MirrorMode mirrors = MirrorMode::Merge;
  StepPanels panels = StepPanels::Both;                      ///< bars
  bool showStd = true, showTakes = true, showMinMax = true;  ///< bands

  // Size and format.
  std::string preset = "page";  ///< column, page, slide, or custom (width/height below)
  double width = 0.0;           ///< custom width in `unit` (0: the preset's)
  double height = 0.0;          ///< custom height in `unit` (0: the figure's preferred height)
  LengthUnit unit = LengthUnit::Inches;
  double dpi = 0.0;  ///< raster density (0: the preset's, 300 for column/page)
  ExportFormat format = ExportFormat::Png;

  // Text, legend, font.
  FigureLook look;
  std::string labelsFile;            ///< where look.takeLabels came from (for the command line)
  std::string font = "dejavu-sans";  ///< a figureFonts() name

  // Velocity range.
  RangeMode range = RangeMode::Fixed;
  double rangeMinMps = 0.0, rangeMaxMps = 5.0;  ///< RangeMode::Set

  /// Also write the plotted values as CSV next to the figure (F.csv beside F.png).
  bool csv = false;
};

/// Throws std::invalid_argument naming the option for a value that cannot be drawn.
void validateFigureOptions(const FigureOptions& options);
/// The export size the options give (inches, dpi, type scale).
ExportOptions figureExportOptions(const FigureOptions& options);
/// F.csv for F.png.
std::filesystem::path figureCsvPath(const std::filesystem::path& figure);

/// Renders the figure into `out` (its extension must be the format's; fixFigureExtension
/// gives one). `graphs`: the one graph of bars and bands, one per panel of a grid, in the
/// order of options.transitions. `overlay` is drawn on bands (and grid panels of its
/// transition). Writes the CSV when options.csv. Throws std::invalid_argument for bad options
/// (a usage error), std::runtime_error for data that cannot be drawn (a highlight no graph
/// holds), DisplayUnavailableError without a display. `size`, when given, replaces the
/// options' size (the CLI's older --size WxH and --scale, which the model does not spell).
void renderFigure(const FigureOptions& options, const std::vector<TransitionGraph>& graphs,
                  const std::optional<SynthesisOverlay>& overlay, const std::filesystem::path& out,
                  const ExportOptions* size = nullptr);

/// `path` with the format's extension (.png, .svg, .pdf, .eps, .tif).
std::filesystem::path fixFigureExtension(const std::filesystem::path& path, ExportFormat format);
const char* formatExtension(ExportFormat format);

/// The input files a command line names (the studio knows its table's path).
struct FigureSources {
  std::string table;    ///< lookup.json or the analyze output folder
  std::string overlay;  ///< a synthesis report, or empty
};
/// The `stepgraph render ...` arguments that write the same figure (only options that differ
/// from the defaults are spelled). figureCommandText quotes them for a POSIX shell.
std::vector<std::string> figureCommandLine(const FigureOptions& options,
                                           const FigureSources& sources,
                                           const std::filesystem::path& out);
std::string figureCommandText(const FigureOptions& options, const FigureSources& sources,
                              const std::filesystem::path& out);

}  // namespace stepgraph::views
