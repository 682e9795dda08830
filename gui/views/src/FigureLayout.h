#pragma once
// The layout engine of the chart figures: blocks stacked from the top (title lines, a legend
// that flows into as many rows as the width needs, the colour bar as one of its items), then
// plot frames whose margins come from the measured tick labels and axis titles. Everything is
// measured before it is placed, so nothing overlaps at any size; text is never drawn below the
// theme's minimum size (it wraps, thins out or is shortened with an ellipsis instead).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "Canvas.h"
#include "stepgraph/views/Theme.h"

namespace stepgraph::views::figure {

using Sizes = Theme::ChartSizes;

/// Splits `text` into lines no wider than `maxWidthPt` (at word boundaries; a word that does
/// not fit alone is shortened with an ellipsis). At most `maxLines` lines: the last one is
/// shortened if more would be needed.
std::vector<std::string> wrapText(const std::string& text, double maxWidthPt, double sizePt,
                                  bool bold, int maxLines);
/// `text`, shortened with an ellipsis until it fits `maxWidthPt`.
std::string ellipsize(const std::string& text, double maxWidthPt, double sizePt, bool bold);

/// A CSV field of the plotted values beside a figure: quoted, inner quotes doubled (RFC 4180).
std::string csvQuoted(const std::string& text);
/// A plotted value as the CSV gives it: 6 significant digits.
std::string csvNumber(double value);

/// Draws wrapped lines from (x, top); returns the height used.
double drawLines(Canvas& canvas, const std::vector<std::string>& lines, double x, double top,
                 const TextStyle& style, const std::string& role);

struct Axis {
  double min = 0.0, max = 1.0;
  std::vector<double> ticks;
  std::vector<std::string> labels;  ///< one per tick
  std::string title;
  bool grid = false;
  bool showLabels = true;
  double labelPt = 0.0;  ///< 0: the tick size
};

/// Most ticks integerAxis gives, for any int range.
inline constexpr long long kMaxIntegerTicks = 200;
/// Integer ticks lo..hi, every stride (a multiple of stride, so 0 stays a tick); over a range
/// too long for kMaxIntegerTicks, every 2, 5, 10, 20, ... x stride instead.
Axis integerAxis(int lo, int hi, double pad, int stride, const std::string& title);
/// Ticks from `min` to `max` every `step`, labelled with `decimals` decimals.
Axis numericAxis(double min, double max, double step, int decimals, const std::string& title);
/// Keeps every n-th tick (n from 1, 2, 5, 10, ...) so that labels along `lengthPt` have at
/// least a tick label's height (vertical) or a gap (horizontal) between them.
void thinTicks(Axis& axis, double lengthPt, bool vertical, const Sizes& sizes);

/// The plot rectangle and its data ranges.
struct Frame {
  double x = 0, y = 0, w = 0, h = 0;
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;
  double px(double v) const { return x + (v - xMin) / (xMax - xMin) * w; }
  double py(double v) const { return y + h - (v - yMin) / (yMax - yMin) * h; }
  double dataX(double xPt) const { return xMin + (xPt - x) / w * (xMax - xMin); }
  double dataY(double yPt) const { return yMin + (y + h - yPt) / h * (yMax - yMin); }
};

/// Room the left axis needs beside the plot (tick marks, labels, title).
double leftAxisWidth(const Axis& axis, const Sizes& sizes);
/// Room the bottom axis needs below the plot.
double bottomAxisHeight(const Axis& axis, const Sizes& sizes);
/// Grid lines (under the data: call before drawing it).
void drawGrid(Canvas& canvas, const Frame& frame, const Axis& left, const Axis& bottom,
              const Theme& theme);
/// Spines, ticks, tick labels and titles (over the data).
void drawAxes(Canvas& canvas, const Frame& frame, const Axis& left, const Axis& bottom,
              const Theme& theme);

/// One legend entry: a symbol drawn in a box of symbolWidthPt x symbolHeightPt, then a label.
struct LegendItem {
  using Symbol = std::function<void(Canvas&, double x, double y, double w, double h)>;
  LegendItem() = default;
  /// A swatch item: its label and how its symbol is drawn (0 width: the default swatch).
  LegendItem(std::string labelText, double symbolWidth, Symbol drawSymbol)
      : label(std::move(labelText)), symbolWidthPt(symbolWidth), symbol(std::move(drawSymbol)) {}

  std::string label;
  double symbolWidthPt = 0.0;  ///< 0: the default swatch width
  Symbol symbol;
  /// A custom item (the colour bar): its own size and drawing, no label.
  double customWidthPt = 0.0, customHeightPt = 0.0;
  std::function<void(Canvas&, double x, double y)> custom;
};

/// Lays legend items out in rows from (x, top) within `widthPt`; draws them when `canvas` is
/// given. Returns the height used (0 without items).
/// `oneColumn`: one item per row (a legend beside or inside the plot).
double layoutLegend(Canvas* canvas, const std::vector<LegendItem>& items, double x, double top,
                    double widthPt, const Theme& theme, bool oneColumn = false);
/// The width of the widest item (symbol, gap and label): what a one-column legend needs.
double legendColumnWidth(const std::vector<LegendItem>& items, const Theme& theme);

/// The velocity colour bar as a legend item: "title [bar]" with ticks under the bar.
LegendItem colourBarItem(double minMps, double maxMps, const Theme& theme);
/// The velocity colour of a speed on the scale [minMps, maxMps].
Rgb speedColour(double speedMps, double minMps, double maxMps);
/// Ticks of a velocity scale: whole m/s (or 0.5 for a narrow range).
std::vector<double> speedTicks(double minMps, double maxMps);
std::string formatNumber(double v, int decimals);
/// A tick label: formatNumber with a true minus sign (U+2212) for negative values, as print
/// typesetting has it (a hyphen is shorter and sits lower).
std::string tickNumber(double v, int decimals);
/// A "nice" velocity range around [lo, hi]: widened to the speedTicks step of its span, 0 kept
/// as the floor when the data come within a step of it.
std::pair<double, double> niceSpeedRange(double lo, double hi);

}  // namespace stepgraph::views::figure
