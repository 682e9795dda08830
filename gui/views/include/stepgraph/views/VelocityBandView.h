#pragma once
// The paper's Fig. 3 for one transition: mean root velocity per aligned step as a line, the
// min/max band, optionally the +-1 std band, thin lines per capture, one highlighted take,
// and overlays of a synthesised profile, of what the synthesis requested and of the linear
// baseline. The velocity axis is the fixed scale of every chart (0-5 m/s) so figures compare.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/SynthesisOverlay.h"
#include "stepgraph/views/TransitionChartView.h"

namespace stepgraph::views {

struct VelocityBandOptions {
  bool showMinMax = true;
  bool showStd = true;
  bool showMean = true;
  bool showTakes = true;      ///< thin line per capture (per clip with MirrorMode::Show)
  bool showSynthesis = true;  ///< overlay: achieved profile
  bool showRequested = true;  ///< overlay: requested (scaled mean) profile
  bool showLinear = true;     ///< overlay: linear baseline
  bool showLegend = true;
  MirrorMode mirrors = MirrorMode::Merge;
  /// Empty: the fixed scale, widened only to hold a faster point (or, with niceRange, a nice
  /// range around this graph's values).
  std::optional<SpeedRange> speedRange;
  bool niceRange = false;
  /// Aligned steps lo..hi on the x axis (empty: this graph's): panels of a grid share one.
  std::optional<std::pair<int, int>> stepRange;
  bool countInLegend = true;  ///< "8 captures" (false: "captures", for a grid's one legend)
  std::string title;          ///< empty: "<origin> > <target>: root velocity per aligned step"
};

class VelocityBandView : public TransitionChartView {
 public:
  VelocityBandView();
  ~VelocityBandView() override;

  /// An overlay of another transition than the graph's is kept but not drawn (the figure
  /// says so); overlayMatches() tells callers that want to refuse it.
  void setOverlay(std::optional<SynthesisOverlay> overlay);
  const std::optional<SynthesisOverlay>& overlay() const { return overlay_; }
  void setOptions(const VelocityBandOptions& options);
  const VelocityBandOptions& options() const { return options_; }

  /// Number of data layers drawn (bands, lines, marker series): tests check what is drawn.
  int plotCount() const;
  /// Labels of the legend entries, in order: exactly the layers drawn.
  std::vector<std::string> legendLabels() const;
  /// Profile of one take: (aligned step, speed) of its kept steps, in order.
  static SpeedProfile takeProfile(const TakeAlignment& take);
  /// The velocity axis in use.
  SpeedRange speedRange() const;
  /// The studio's default export size (pixels at 96 dpi).
  static constexpr int kPreferredWidthPx = 1100;
  static constexpr int kPreferredHeightPx = 620;
  static std::pair<int, int> preferredSize() { return {kPreferredWidthPx, kPreferredHeightPx}; }
  double preferredHeightIn(double widthIn, double fontScale) const override;
  /// layer,label,aligned_step,value_mps: every value drawn (bands as their low and high edge).
  std::string plottedCsv() const override;
  std::vector<figure::LegendItem> figureLegend() const override;
  /// Whether the +-1 std band is drawn: asked for, and narrower than the min/max band (with
  /// two or three captures it covers it, and a fill nobody can see is not legend material).
  bool stdBandDrawn() const;

 protected:
  void draw(figure::Canvas& canvas) override;

 private:
  struct Layer;
  std::vector<Layer> layers() const;
  std::vector<figure::LegendItem> legendItems(const std::vector<Layer>& drawn) const;
  /// Draws (canvas) or measures (nullptr) the title, subtitle and panel letter; returns the
  /// y below them.
  double headerPt(figure::Canvas* canvas, double widthPt) const;
  std::vector<SpeedProfile> captureProfiles() const;
  bool overlayDrawn() const;
  std::string subtitle() const;

  std::optional<SynthesisOverlay> overlay_;
  VelocityBandOptions options_;
};

}  // namespace stepgraph::views
