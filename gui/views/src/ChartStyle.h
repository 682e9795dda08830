#pragma once
// Theme application shared by the chart views: text properties, axes, legends and text drawn
// by hand. Everything goes through the theme so PNG and vector exports match.

#include <vtkColor.h>
#include <vtkVector.h>

#include <string>
#include <vector>

#include "stepgraph/views/Theme.h"

class vtkAxis;
class vtkChartLegend;
class vtkChartXY;
class vtkContext2D;
class vtkPen;
class vtkTextProperty;

namespace stepgraph::views::detail {

vtkColor4ub toColor(const Rgb& c, double opacity = 1.0);
void setPenColour(vtkPen* pen, const Rgb& c, double opacity = 1.0);

void styleText(vtkTextProperty* prop, const Theme& theme, double pt, const Rgb& colour,
               bool bold = false);

/// Fonts, pens and title of one axis; grid lines in the theme's grid colour.
void styleAxis(vtkAxis* axis, const Theme& theme, const std::string& title);
/// Fixed range with ticks at the given positions and labels (labels may be empty: numbers).
void setTicks(vtkAxis* axis, double minimum, double maximum, const std::vector<double>& positions,
              const std::vector<std::string>& labels = {});
/// Integer ticks between lo and hi with a stride that keeps at most `maxTicks` labels.
std::vector<double> integerTicks(int lo, int hi, int maxTicks);
/// Chart-wide settings: no interaction artefacts in exports, themed background brush.
void styleChart(vtkChartXY* chart, const Theme& theme);
void styleLegend(vtkChartLegend* legend, const Theme& theme);

enum class HAlign { Left, Centre, Right };
enum class VAlign { Bottom, Centre, Top };
struct TextStyle {
  double pt = 12.0;
  Rgb colour;
  bool bold = false;
  HAlign h = HAlign::Left;
  VAlign v = VAlign::Bottom;
  double orientationDeg = 0.0;
};
/// Applies a text style to the painter's text property.
void applyText(vtkContext2D* painter, const Theme& theme, const TextStyle& style);
/// Width and height in pixels of `text` in `style`.
vtkVector2f measureText(vtkContext2D* painter, const Theme& theme, const TextStyle& style,
                        const std::string& text);
void drawText(vtkContext2D* painter, const Theme& theme, const TextStyle& style, float x, float y,
              const std::string& text);

}  // namespace stepgraph::views::detail
