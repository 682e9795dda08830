#pragma once
// The paper's Fig. 2 for one transition: one row per take, one rectangle per step in time order.
// Before alignment the steps sit at their raw index in the take; after alignment at their
// index relative to the key step, so every take's key step falls in one column. Steps outside
// the trimmed window (dropped) are drawn faded, the key step is outlined in the highlight
// colour, the fill encodes the step's root velocity (with a colour scale), and a step an
// annotation's contact edit changed carries a dark tab in its top-left corner.

#include <optional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/ChartView.h"

#include <vtkChartXY.h>

namespace stepgraph::views {

namespace detail {
class RectPlot;
}

enum class StepPanel { Before, After };
enum class StepPanels { Before, After, Both };

struct StepBarsOptions {
  StepPanels panels = StepPanels::Both;
  bool colourBySpeed = true;   ///< false: one neutral fill for kept steps
  bool showSpeedScale = true;  ///< the colour scale (only with colourBySpeed)
  bool showWindow = true;      ///< shade the kept window behind the aligned panel
  bool showLegend = true;      ///< key / kept / dropped swatches
  std::string title;           ///< empty: "<origin> > <target>: steps per take"
};

/// What lies under a point of a panel.
struct StepPick {
  StepPanel panel = StepPanel::Before;
  int takeIndex = -1;  ///< index into TransitionGraph::takes (= row from the top)
  std::string take;
  int stepIndex = 0;     ///< AlignedStep::stepIndex (index in the take)
  int alignedIndex = 0;  ///< AlignedStep::alignedIndex (key = 0)
  int stepSlot = 0;      ///< index into TakeAlignment::steps
  bool kept = true;
  bool isKey = false;
  double speedMps = 0.0;
  double startS = 0.0;
  double durationS = 0.0;
};

class StepBarsView : public ChartView {
 public:
  StepBarsView();
  ~StepBarsView() override;

  /// Copies the graph. A derived graph (no takes) draws an explanatory note instead of rows.
  void setGraph(const TransitionGraph& graph);
  const TransitionGraph& graph() const { return graph_; }
  void setOptions(const StepBarsOptions& options);
  const StepBarsOptions& options() const { return options_; }
  /// Highlights one take's row in both panels (-1: none). Out-of-range indices are ignored.
  void setHighlightedTake(int takeIndex);
  /// By TakeAlignment::take; returns false (and clears) when no take has that name.
  bool setHighlightedTake(const std::string& take);
  int highlightedTake() const { return highlighted_; }

  /// The step under (x, y) in a panel's chart (data) coordinates: x = step index (Before) or
  /// aligned index (After), y = row coordinate (take i's row is centred on y = takes - 1 - i).
  std::optional<StepPick> pick(StepPanel panel, double x, double y) const;
  /// The step under a scene position in pixels (origin bottom-left, as vtkContextMouseEvent
  /// gives it), using the layout of the last render. Empty outside every step.
  std::optional<StepPick> pickAtScene(float xPx, float yPx) const;
  /// Maps a scene position to a panel's data coordinates (last render's layout).
  std::optional<std::pair<double, double>> sceneToChart(StepPanel panel, float xPx,
                                                        float yPx) const;
  /// Scene position (pixels) of the centre of a step (last render's layout): tests use it to
  /// check pickAtScene.
  std::optional<std::pair<float, float>> stepCentreInScene(StepPanel panel, int takeIndex,
                                                           int stepSlot) const;

  /// The panel's chart (nullptr when the panel is not shown).
  vtkChartXY* chart(StepPanel panel) const;
  /// Row coordinate of a take (data y of its row centre).
  double rowY(int takeIndex) const;
  /// Whether any step was changed by an annotation's contact edit (marked, with a legend entry).
  bool anyEdited() const;
  /// A size (pixels at scale 1) that gives every row room for its label.
  static std::pair<int, int> preferredSize(int takeCount, StepPanels panels);

 protected:
  void rebuild() override;

 private:
  struct Panel;
  void buildPanel(Panel& panel);
  void layoutPanels(vtkContext2D* painter, float widthPx, float heightPx);
  void decorate(vtkContext2D* painter, float widthPx, float heightPx);
  bool shown(StepPanel panel) const;
  Panel& panel(StepPanel which);
  const Panel& panel(StepPanel which) const;

  TransitionGraph graph_;
  StepBarsOptions options_;
  int highlighted_ = -1;
  double speedMinMps_ = 0.0, speedMaxMps_ = 1.0;

  struct Panel {
    StepPanel which = StepPanel::Before;
    vtkSmartPointer<vtkChartXY> chart;
    vtkSmartPointer<detail::RectPlot> plot;
    double xMin = 0, xMax = 1;
    float plotRect[4] = {0, 0, 0, 0};  ///< x, y, w, h of the plot area in the last layout
    bool laidOut = false;
  };
  Panel before_, after_;
};

}  // namespace stepgraph::views
