#pragma once
// `render grid`: several transitions' charts in one figure (a paper's figure of four
// transitions), in rows of two or three panels that share their axes (one velocity range,
// one aligned-step range), lettered a, b, c ..., with one legend for all of them.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/views/ChartView.h"
#include "stepgraph/views/Figure.h"

namespace stepgraph::views {

class StepBarsView;
class VelocityBandView;

/// The options of a figure applied to one chart view (Figure.cpp).
void configureBars(StepBarsView& view, const FigureOptions& options);
void configureBands(VelocityBandView& view, const FigureOptions& options);

class GridFigure : public ChartView {
 public:
  GridFigure(const FigureOptions& options, const std::vector<TransitionGraph>& graphs,
             const std::optional<SynthesisOverlay>& overlay);
  ~GridFigure() override;
  double preferredHeightIn(double widthIn, double fontScale) const override;
  /// The panels' CSV, each line prefixed by its panel's transition.
  std::string plottedCsv() const;
  int columns() const;
  int rowCount() const;

 protected:
  void draw(figure::Canvas& canvas) override;

 private:
  double headerPt(figure::Canvas* canvas, double widthPt) const;
  double legendPt(figure::Canvas* canvas, double x, double y, double widthPt) const;
  void syncTheme() const;

  FigureOptions options_;
  std::vector<std::unique_ptr<TransitionChartView>> panels_;
};

}  // namespace stepgraph::views
