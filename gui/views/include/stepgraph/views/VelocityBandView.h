#pragma once
// The paper's Fig. 3 for one transition: mean root velocity per aligned step as a line, the
// min/max band (vtkPlotArea), optionally the +-1 std band, thin per-take lines, one highlighted
// take, and overlays of a synthesised profile and of the linear baseline.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/ChartView.h"
#include "stepgraph/views/SynthesisOverlay.h"

#include <vtkChartXY.h>

namespace stepgraph::views {

struct VelocityBandOptions {
  bool showMinMax = true;
  bool showStd = true;
  bool showMean = true;
  bool showTakes = true;      ///< thin line per take (kept steps)
  bool showSynthesis = true;  ///< overlay: achieved profile
  bool showRequested = true;  ///< overlay: requested (scaled mean) profile
  bool showLinear = true;     ///< overlay: linear baseline
  bool showLegend = true;
  std::string title;  ///< empty: "<origin> > <target>: root velocity per aligned step"
};

class VelocityBandView : public ChartView {
 public:
  VelocityBandView();
  ~VelocityBandView() override;

  void setGraph(const TransitionGraph& graph);
  const TransitionGraph& graph() const { return graph_; }
  void setOverlay(std::optional<SynthesisOverlay> overlay);
  const std::optional<SynthesisOverlay>& overlay() const { return overlay_; }
  void setOptions(const VelocityBandOptions& options);
  const VelocityBandOptions& options() const { return options_; }
  void setHighlightedTake(int takeIndex);  ///< -1: none; out of range ignored
  bool setHighlightedTake(const std::string& take);
  int highlightedTake() const { return highlighted_; }

  vtkChartXY* chart() const { return chart_; }
  /// Number of plots currently in the chart (tests check what is drawn).
  int plotCount() const;
  /// Profile of one take: (aligned step, speed) of its kept steps, in order.
  static SpeedProfile takeProfile(const TakeAlignment& take);
  /// The figure size (pixels at scale 1) `stepgraph render bands` and the studio's export use
  /// unless told otherwise: wide enough for the legend beside a ten-step band.
  static constexpr int kPreferredWidthPx = 1100;
  static constexpr int kPreferredHeightPx = 620;
  static std::pair<int, int> preferredSize() { return {kPreferredWidthPx, kPreferredHeightPx}; }

 protected:
  void rebuild() override;

 private:
  void layout(vtkContext2D* painter, float widthPx, float heightPx);
  void decorate(vtkContext2D* painter, float widthPx, float heightPx);
  std::string subtitle() const;

  TransitionGraph graph_;
  std::optional<SynthesisOverlay> overlay_;
  VelocityBandOptions options_;
  int highlighted_ = -1;
  vtkSmartPointer<vtkChartXY> chart_;
};

}  // namespace stepgraph::views
