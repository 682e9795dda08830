#pragma once
// Base of the two charts of one transition graph, the step bars (Fig. 2) and the velocity band
// (Fig. 3): the graph they draw, the take they highlight (by TakeRef, never by its spelling),
// how they fold mirrored copies and the velocity scale they share, written once.

#include <optional>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/TakeRef.h"
#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/ChartView.h"
#include "stepgraph/views/FigureLook.h"
#include "stepgraph/views/Theme.h"

namespace stepgraph::views {

namespace figure {
struct LegendItem;
}

/// Whether mirrored copies of captures get rows and lines of their own.
enum class MirrorMode {
  Show,   ///< every clip: a capture and its mirror are two rows / lines
  Hide,   ///< mirrored copies left out
  Merge,  ///< one row / line per capture, its mirror folded in (the default)
};
/// "show", "hide", "merge".
const char* mirrorModeName(MirrorMode mode);
/// The mode a name spells, or nullopt.
std::optional<MirrorMode> mirrorModeFromName(std::string_view name);

/// A velocity scale [minMps, maxMps].
struct SpeedRange {
  double minMps = Theme::kSpeedScaleMinMps;
  double maxMps = Theme::kSpeedScaleMaxMps;
};

class TransitionChartView : public ChartView {
 public:
  /// Copies the graph; a highlight beyond its takes is cleared.
  void setGraph(const TransitionGraph& graph);
  const TransitionGraph& graph() const { return graph_; }
  /// Highlights one take (index into graph().takes; -1: none). Out-of-range indices are
  /// ignored.
  void setHighlightedTake(int takeIndex);
  /// By TakeAlignment::take; returns false (and clears) when the graph does not hold it.
  bool setHighlightedTake(const TakeRef& take);
  int highlightedTake() const { return highlighted_; }
  /// The highlighted take, if any.
  std::optional<TakeRef> highlightedTakeRef() const;
  /// Title, subtitle, take labels, legend placement and panel letter (FigureLook.h).
  void setLook(const FigureLook& look);
  const FigureLook& look() const { return look_; }
  /// The values the figure plots, as CSV (a header line, then one line per value).
  virtual std::string plottedCsv() const = 0;
  /// The legend's entries as drawn (a multi-panel figure draws one legend for its panels).
  virtual std::vector<figure::LegendItem> figureLegend() const = 0;
  /// A take's label from the look's map, or empty when the map has none for it.
  std::string mappedLabel(const TakeRef& take) const;

 protected:
  /// After setGraph: what a chart derives from the graph is stale.
  virtual void graphChanged() {}

  /// The legend placement Auto resolves to at a figure width.
  LegendPlacement legendPlacement(double widthPt) const;
  /// Draws the panel letter at the top left and returns the x where the title may start.
  double drawPanelLetter(figure::Canvas& canvas, double x, double y) const;

  TransitionGraph graph_;
  int highlighted_ = -1;
  FigureLook look_;
};

}  // namespace stepgraph::views
