#pragma once
// The paper's Fig. 2 for one transition: one row per capture (or per clip, see MirrorMode),
// one rectangle per step in time order. Before alignment the steps sit at their raw index in
// the take; after alignment at their index relative to the key step, so every key step falls
// in one column. Steps outside the trimmed window (dropped) are faded, the key step is filled
// with a hatch and a dark border (the paper fills it; a pattern survives colour-blindness and
// greyscale), the fill encodes the step's root velocity on a fixed scale, and a step an
// annotation's contact edit changed carries a dark tab in its top-left corner.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/TransitionChartView.h"

namespace stepgraph::views {

enum class StepPanel { Before, After };
enum class StepPanels { Before, After, Both };

struct StepBarsOptions {
  StepPanels panels = StepPanels::Both;
  MirrorMode mirrors = MirrorMode::Merge;
  bool colourBySpeed = true;   ///< false: one neutral fill for kept steps
  bool showSpeedScale = true;  ///< the colour scale (only with colourBySpeed)
  bool showWindow = true;      ///< shade the kept window behind the aligned panel
  bool showLegend = true;      ///< key / kept / dropped swatches (only those drawn)
  bool showRestSteps = true;   ///< steps from or into standing drawn lighter, dashed
  /// The takes are not aligned on a transition (takeStepsGraph: a session without a transition
  /// graph, e.g. lab captures of steady walking): only the panel of the steps in take order is
  /// drawn, with no key step and no kept window, whatever `panels` says.
  bool unaligned = false;
  /// Empty: the fixed scale (Theme::kSpeedScale*), widened only to hold a faster step.
  std::optional<SpeedRange> speedRange;
  bool niceRange = false;  ///< without speedRange: a nice range around this graph's steps
  std::string title;       ///< empty: "<origin> > <target>: steps per capture"
};

/// What lies under a point of a panel.
struct StepPick {
  StepPanel panel = StepPanel::Before;
  int takeIndex = -1;  ///< index into TransitionGraph::takes (the row's drawn take)
  TakeRef take;
  int stepIndex = 0;     ///< AlignedStep::stepIndex (index in the take)
  int alignedIndex = 0;  ///< AlignedStep::alignedIndex (key = 0)
  int stepSlot = 0;      ///< index into TakeAlignment::steps
  bool kept = true;
  bool isKey = false;
  bool edited = false;  ///< its boundaries come from an annotation's contact edit
  double speedMps = 0.0;
  double startS = 0.0;
  double durationS = 0.0;
};

class StepBarsView : public TransitionChartView {
 public:
  StepBarsView();
  ~StepBarsView() override;

  // setGraph (TransitionChartView): a derived graph (no takes) draws an explanatory note
  // instead of rows; the highlighted take's row is marked in both panels.
  void setOptions(const StepBarsOptions& options);
  const StepBarsOptions& options() const { return options_; }

  /// Outlines one step of the highlighted take in both panels: the step the studio's gait panel
  /// or a click on a bar chose (AlignedStep::stepIndex, its index in the take); -1: none. A new
  /// graph clears it; without a highlighted take nothing is outlined.
  void setHighlightedStep(int stepIndex);
  int highlightedStep() const { return highlightedStep_; }

  /// The rows drawn, top to bottom, grouped by participant and in name order within a group:
  /// the take each row draws (index into graph().takes), the takes folded into it (itself and,
  /// merged, its mirrored copy) and its label (participant and take name).
  struct Row {
    int take = -1;
    std::vector<int> members;
    std::string label;
  };
  const std::vector<Row>& rows() const;
  /// The take (index into graph().takes) whose row is at a scene position, label column
  /// included (last render's layout): what a row label's tooltip names.
  std::optional<int> takeAtScene(float xPx, float yPx) const;
  /// The row that shows a take (merged: its capture's row), or -1 (a hidden mirror).
  int rowOfTake(int takeIndex) const;

  /// The step under (x, y) in a panel's data coordinates: x = step index (Before) or aligned
  /// index (After), y = row coordinate (row r is centred on y = rows - 1 - r).
  std::optional<StepPick> pick(StepPanel panel, double x, double y) const;
  /// The step under a scene position in pixels (origin bottom-left, as vtkContextMouseEvent
  /// gives it), using the layout of the last render. Empty outside every step.
  std::optional<StepPick> pickAtScene(float xPx, float yPx) const;
  /// Maps a scene position to a panel's data coordinates (last render's layout).
  std::optional<std::pair<double, double>> sceneToChart(StepPanel panel, float xPx,
                                                        float yPx) const;
  /// Scene position (pixels) of the centre of a step of a take, in its row (last render).
  std::optional<std::pair<float, float>> stepCentreInScene(StepPanel panel, int takeIndex,
                                                           int stepSlot) const;

  /// Data y of the row centre that shows a take (-1 for a take with no row).
  double rowY(int takeIndex) const;
  /// Whether a drawn step was changed by an annotation's contact edit (marked, with a legend
  /// entry).
  bool anyEdited() const;
  /// The velocity scale in use (the option, or the fixed one widened to the data).
  SpeedRange speedRange() const;
  /// A size (pixels at 96 dpi) that gives every row room for its label (the studio's export).
  static std::pair<int, int> preferredSize(int takeCount, StepPanels panels);
  double preferredHeightIn(double widthIn, double fontScale) const override;
  /// One line per drawn step: take,label,mirrored,step_index,aligned_step,kept,key,speed_mps,
  /// start_s,duration_s.
  std::string plottedCsv() const override;
  std::vector<figure::LegendItem> figureLegend() const override;

 protected:
  void draw(figure::Canvas& canvas) override;
  void graphChanged() override;

 private:
  struct Panel {
    StepPanel which = StepPanel::Before;
    int lo = 0, hi = 0;  ///< step columns
    double xPt = 0, yPt = 0, wPt = 0, hPt = 0;
    double xMin = 0, xMax = 1, yMin = 0, yMax = 1;
    bool laidOut = false;
  };
  bool shown(StepPanel panel) const;
  const Panel& panel(StepPanel which) const {
    return which == StepPanel::Before ? before_ : after_;
  }
  void buildRows() const;
  double headerHeightPt(figure::Canvas* canvas, double widthPt, const Theme& theme) const;
  std::vector<figure::LegendItem> legendItems(const Theme& theme) const;
  /// Where the legend goes: above (the default), below or off (right and inside are drawn
  /// below: the rows need the width, and a legend inside would cover steps).
  LegendPlacement barsLegend() const;
  void drawPanel(figure::Canvas& canvas, Panel& panel, double rowLabelPt, int labelEvery);

  StepBarsOptions options_;
  int highlightedStep_ = -1;
  mutable std::vector<Row> rows_;
  mutable bool rowsValid_ = false;
  Panel before_, after_;
};

}  // namespace stepgraph::views
