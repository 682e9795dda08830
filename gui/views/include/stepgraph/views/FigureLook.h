#pragma once
// What a journal asks of a chart figure beyond its data, shared by the step bars and the
// velocity band: title and subtitle (automatic, set or off), take labels renamed from a map,
// where the legend goes, a panel letter, and the font. Plain values: the figure model
// (Figure.h) fills them from the command line or the studio's export dialog.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph::views {

/// Where a chart's legend goes.
enum class LegendPlacement {
  Auto,    ///< right of the plot on wide figures (>= 5 in), below it on narrower ones
  Above,   ///< between the title and the plot (the studio's screen layout)
  Below,   ///< under the plot's axis
  Right,   ///< one column right of the plot
  Inside,  ///< one column in the plot's top right corner, on a white box
  Off,
};
const char* legendPlacementName(LegendPlacement placement);
std::optional<LegendPlacement> legendPlacementFromName(std::string_view name);

/// The fonts a figure may use: Debian packages, embedded in the PDF and EPS.
struct FigureFont {
  std::string name;     ///< the command line's name: dejavu-sans, liberation-sans, ...
  std::string family;   ///< the fontconfig family
  std::string package;  ///< the Debian package that has it
};
const std::vector<FigureFont>& figureFonts();
/// By name (dejavu-sans) or family ("DejaVu Sans"), case-insensitive.
std::optional<FigureFont> findFigureFont(std::string_view name);

struct FigureLook {
  bool showTitle = true;
  std::string title;  ///< empty: the view's automatic title
  bool showSubtitle = true;
  std::string subtitle;  ///< empty: the automatic one (captures, alignment, synthesis)
  /// Take labels: key = a take's name (TakeRef::name), its file path (TakeRef::id), its file
  /// name or stem (16_35.amc, 16_35). A mirrored copy without a key of its own takes its
  /// capture's label with " (mirror)".
  std::map<std::string, std::string> takeLabels;
  LegendPlacement legend = LegendPlacement::Auto;
  std::string panelLetter;  ///< drawn bold at the top left ("a", "(b)"); empty: none
};

/// A take label map file: one "take<TAB>label" per line; blank lines and lines starting with #
/// are skipped. Throws std::runtime_error "file:line: ... (expected ...)" on anything else.
std::map<std::string, std::string> readTakeLabels(const std::string& path);
std::map<std::string, std::string> parseTakeLabels(std::string_view text,
                                                   const std::string& displayName);

}  // namespace stepgraph::views
