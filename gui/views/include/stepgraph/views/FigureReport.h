#pragma once
// What the figure layout engine placed, in points at the figure's final (printed) size, with
// the origin at the top left. Tests read it instead of guessing layout from pixels: every text
// box must lie on the canvas, no two text boxes may overlap, and no text may be smaller than
// the print minimum.

#include <string>
#include <vector>

namespace stepgraph::views {

struct FigureBox {
  std::string role;  ///< "title", "tick", "axis-title", "legend", "key-step", "plot", ...
  std::string text;  ///< the text drawn (text boxes), or what the element is
  double xPt = 0.0, yPt = 0.0, widthPt = 0.0, heightPt = 0.0;
  double sizePt = 0.0;  ///< font size at the final size (text boxes)
  bool overlaps(const FigureBox& other, double tolerancePt = 0.0) const {
    return xPt + tolerancePt < other.xPt + other.widthPt &&
           other.xPt + tolerancePt < xPt + widthPt &&
           yPt + tolerancePt < other.yPt + other.heightPt &&
           other.yPt + tolerancePt < yPt + heightPt;
  }
  bool inside(double widthPtOuter, double heightPtOuter, double tolerancePt = 0.01) const {
    return xPt >= -tolerancePt && yPt >= -tolerancePt &&
           xPt + widthPt <= widthPtOuter + tolerancePt &&
           yPt + heightPt <= heightPtOuter + tolerancePt;
  }
};

struct FigureReport {
  double widthPt = 0.0, heightPt = 0.0;
  std::vector<FigureBox> texts;     ///< every text drawn, with its font-extent box
  std::vector<FigureBox> elements;  ///< plot areas, colour bar, legend swatches, key steps
};

}  // namespace stepgraph::views
