#include "FigureLayout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "stepgraph/analytics/Text.h"

namespace stepgraph::views::figure {

namespace {

constexpr const char* kEllipsis = "\xe2\x80\xa6";  // U+2026

double width(const std::string& text, double sizePt, bool bold) {
  return measureText(text, sizePt, bold).widthPt;
}

double lineHeight(double sizePt) {
  return measureText("Mg", sizePt).heightPt();
}

}  // namespace

std::string formatNumber(double v, int decimals) {
  // The numbers' one fixed-point spelling (analytics/Text.h), without the sign of a rounded -0.
  const std::string s = fixedText(v, decimals);
  return s == "-0" ? "0" : s;
}

std::string tickNumber(double v, int decimals) {
  std::string s = formatNumber(v, decimals);
  if (!s.empty() && s.front() == '-') s = "\xe2\x88\x92" + s.substr(1);  // U+2212
  return s;
}

std::pair<double, double> niceSpeedRange(double lo, double hi) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double span = hi - lo;
  const double step = span <= 1.0 ? 0.25 : span <= 2.0 ? 0.5 : span <= 8.0 ? 1.0 : 2.0;
  double a = std::floor(lo / step + 1e-9) * step;
  const double b = std::ceil(hi / step - 1e-9) * step;
  if (a > 0.0 && a <= step) a = 0.0;
  return {a, b > a ? b : a + step};
}

std::string ellipsize(const std::string& text, double maxWidthPt, double sizePt, bool bold) {
  if (width(text, sizePt, bold) <= maxWidthPt) return text;
  std::string s = text;
  while (!s.empty()) {
    s.pop_back();
    // Do not cut a UTF-8 sequence in two.
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0x80) s.pop_back();
    if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0xc0) s.pop_back();
    if (width(s + kEllipsis, sizePt, bold) <= maxWidthPt) return s + kEllipsis;
  }
  return {};
}

std::vector<std::string> wrapText(const std::string& text, double maxWidthPt, double sizePt,
                                  bool bold, int maxLines) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<std::string> lines;
  std::string line;
  size_t i = 0;
  for (; i < words.size(); ++i) {
    const std::string candidate = line.empty() ? words[i] : line + " " + words[i];
    if (width(candidate, sizePt, bold) <= maxWidthPt || line.empty()) {
      line = candidate;
      continue;
    }
    lines.push_back(line);
    line = words[i];
    if (static_cast<int>(lines.size()) == maxLines) break;
  }
  if (static_cast<int>(lines.size()) < maxLines && !line.empty()) {
    lines.push_back(line);
    line.clear();
    ++i;
  }
  // Words left over: the last line says so with an ellipsis.
  if (i < words.size() && !lines.empty()) lines.back() += std::string(" ") + kEllipsis;
  for (std::string& l : lines) l = ellipsize(l, maxWidthPt, sizePt, bold);
  return lines;
}

double drawLines(Canvas& canvas, const std::vector<std::string>& lines, double x, double top,
                 const TextStyle& style, const std::string& role) {
  const double h = lineHeight(style.sizePt);
  double y = top;
  for (const std::string& line : lines) {
    canvas.text(line, x, y, style, role);
    y += h * 1.05;
  }
  return y - top;
}

Axis integerAxis(int lo, int hi, double pad, int stride, const std::string& title) {
  Axis axis;
  axis.min = lo - pad;
  axis.max = hi + pad;
  axis.title = title;
  if (hi < lo) return axis;
  // 64-bit, and the stride grows along 1-2-5 past `stride` until at most kMaxIntegerTicks
  // remain: a hostile table's aligned steps span millions (INT_MIN..INT_MAX overflowed int,
  // and a tick at every step asked for gigabytes).
  const long long span = static_cast<long long>(hi) - lo;
  long long step = std::max(1, stride);
  for (long long decade = 1; span / step + 1 > kMaxIntegerTicks; decade *= 10) {
    for (long long m : {1LL, 2LL, 5LL}) {
      step = std::max<long long>(stride, m * decade);
      if (span / step + 1 <= kMaxIntegerTicks) break;
    }
  }
  // Multiples of the step, so 0 (the key step) stays a tick when in range.
  const long long first = static_cast<long long>(std::ceil(double(lo) / double(step))) * step;
  for (long long t = first; t <= hi; t += step) {
    axis.ticks.push_back(static_cast<double>(t));
    axis.labels.push_back(tickNumber(static_cast<double>(t), 0));
  }
  return axis;
}

Axis numericAxis(double min, double max, double step, int decimals, const std::string& title) {
  Axis axis;
  axis.min = min;
  axis.max = max;
  axis.title = title;
  for (int k = 0;; ++k) {
    const double v = std::ceil(min / step - 1e-9) * step + k * step;
    if (v > max + 1e-9) break;
    axis.ticks.push_back(v);
    axis.labels.push_back(tickNumber(v, decimals));
  }
  return axis;
}

void thinTicks(Axis& axis, double lengthPt, bool vertical, const Sizes& sizes) {
  if (axis.ticks.size() < 2 || lengthPt <= 0.0) return;
  const double labelPt = axis.labelPt > 0 ? axis.labelPt : sizes.tickPt;
  double need = 0.0;
  for (const std::string& l : axis.labels) {
    need = std::max(need, vertical ? lineHeight(labelPt) : width(l, labelPt, false));
  }
  need += vertical ? 1.0 : 0.8 * labelPt;
  // Tick spacing in points (ticks are evenly spaced in every axis these figures draw).
  const double spacing = std::abs(axis.ticks[1] - axis.ticks[0]) / (axis.max - axis.min) * lengthPt;
  const double tickStep = std::abs(axis.ticks[1] - axis.ticks[0]);
  for (int n : {1, 2, 5, 10, 20, 50, 100}) {
    if (spacing * n < need && n != 100) continue;
    if (n == 1) return;
    Axis thinned = axis;
    thinned.ticks.clear();
    thinned.labels.clear();
    for (size_t i = 0; i < axis.ticks.size(); ++i) {
      // Keep multiples of n steps, so 0 stays a tick.
      const double k = axis.ticks[i] / (tickStep * n);
      if (std::abs(k - std::round(k)) < 1e-6) {
        thinned.ticks.push_back(axis.ticks[i]);
        thinned.labels.push_back(axis.labels[i]);
      }
    }
    axis = thinned;
    return;
  }
}

double leftAxisWidth(const Axis& axis, const Sizes& sizes) {
  const double labelPt = axis.labelPt > 0 ? axis.labelPt : sizes.tickPt;
  double w = sizes.tickLengthPt + sizes.tickGapPt;
  if (axis.showLabels) {
    double widest = 0.0;
    for (const std::string& l : axis.labels) widest = std::max(widest, width(l, labelPt, false));
    w += widest;
  }
  if (!axis.title.empty()) w += sizes.tickGapPt * 1.6 + lineHeight(sizes.axisTitlePt);
  return w;
}

double bottomAxisHeight(const Axis& axis, const Sizes& sizes) {
  double h = sizes.tickLengthPt + sizes.tickGapPt;
  if (axis.showLabels) h += lineHeight(axis.labelPt > 0 ? axis.labelPt : sizes.tickPt);
  if (!axis.title.empty()) h += sizes.tickGapPt * 1.2 + lineHeight(sizes.axisTitlePt);
  return h;
}

void drawGrid(Canvas& canvas, const Frame& f, const Axis& left, const Axis& bottom,
              const Theme& theme) {
  const Sizes s = theme.chartSizes();
  const Stroke grid{theme.grid, s.gridLinePt, Dash::Solid};
  if (left.grid) {
    for (double t : left.ticks) canvas.line({f.x, f.py(t)}, {f.x + f.w, f.py(t)}, grid);
  }
  if (bottom.grid) {
    for (double t : bottom.ticks) canvas.line({f.px(t), f.y}, {f.px(t), f.y + f.h}, grid);
  }
}

void drawAxes(Canvas& canvas, const Frame& f, const Axis& left, const Axis& bottom,
              const Theme& theme) {
  const Sizes s = theme.chartSizes();
  const Stroke spine{theme.axis, s.axisLinePt, Dash::Solid};
  canvas.element("plot", "plot area", f.x, f.y, f.w, f.h);
  // Spines on the left and bottom, ticks pointing out, labels a gap beyond the tick ends.
  canvas.line({f.x, f.y}, {f.x, f.y + f.h}, spine);
  canvas.line({f.x, f.y + f.h}, {f.x + f.w, f.y + f.h}, spine);
  const double leftPt = left.labelPt > 0 ? left.labelPt : s.tickPt;
  const double bottomPt = bottom.labelPt > 0 ? bottom.labelPt : s.tickPt;
  double widestLeft = 0.0;
  for (size_t i = 0; i < left.ticks.size(); ++i) {
    const double y = f.py(left.ticks[i]);
    if (!left.showLabels) continue;
    canvas.line({f.x - s.tickLengthPt, y}, {f.x, y}, spine);
    const FigureBox box =
        canvas.text(left.labels[i], f.x - s.tickLengthPt - s.tickGapPt, y,
                    {leftPt, false, theme.text, HAlign::Right, VAlign::Middle}, "tick");
    widestLeft = std::max(widestLeft, box.widthPt);
  }
  for (size_t i = 0; i < bottom.ticks.size(); ++i) {
    const double x = f.px(bottom.ticks[i]);
    canvas.line({x, f.y + f.h}, {x, f.y + f.h + s.tickLengthPt}, spine);
    if (!bottom.showLabels) continue;
    // Centred on its tick, but kept on the canvas: a wide label at either end (a hostile
    // table's aligned step 1000000) would leave the page.
    const double half = width(bottom.labels[i], bottomPt, false) / 2;
    const double at = std::max(half, std::min(x, canvas.widthPt() - half));
    canvas.text(bottom.labels[i], at, f.y + f.h + s.tickLengthPt + s.tickGapPt,
                {bottomPt, false, theme.text, HAlign::Centre, VAlign::Top}, "tick");
  }
  if (!bottom.title.empty()) {
    const double top = f.y + f.h + s.tickLengthPt + s.tickGapPt +
                       (bottom.showLabels ? lineHeight(bottomPt) : 0.0) + s.tickGapPt * 1.2;
    const std::string title = ellipsize(bottom.title, f.w, s.axisTitlePt, false);
    canvas.text(title, f.x + f.w / 2, top,
                {s.axisTitlePt, false, theme.text, HAlign::Centre, VAlign::Top}, "axis-title");
  }
  if (!left.title.empty()) {
    const double h = lineHeight(s.axisTitlePt);
    const double x = f.x - s.tickLengthPt - s.tickGapPt - widestLeft - s.tickGapPt * 1.6 - h / 2;
    const std::string title = ellipsize(left.title, f.h, s.axisTitlePt, false);
    canvas.verticalText(title, x, f.y + f.h / 2,
                        {s.axisTitlePt, false, theme.text, HAlign::Centre, VAlign::Middle},
                        "axis-title");
  }
}

double legendColumnWidth(const std::vector<LegendItem>& items, const Theme& theme) {
  const Sizes s = theme.chartSizes();
  double widest = 0.0;
  for (const LegendItem& item : items) {
    if (item.custom) {
      widest = std::max(widest, item.customWidthPt);
      continue;
    }
    const double symW = item.symbolWidthPt > 0 ? item.symbolWidthPt : 2.0 * s.legendPt;
    widest = std::max(widest, symW + 0.45 * s.legendPt + width(item.label, s.legendPt, false));
  }
  return widest;
}

double layoutLegend(Canvas* canvas, const std::vector<LegendItem>& items, double x0, double top,
                    double widthPt, const Theme& theme, bool oneColumn) {
  if (items.empty()) return 0.0;
  const Sizes s = theme.chartSizes();
  const double textH = lineHeight(s.legendPt);
  const double swatchW = 2.0 * s.legendPt, swatchH = 0.75 * textH;
  const double symbolGap = 0.45 * s.legendPt, itemGap = 1.3 * s.legendPt;
  const double rowGap = 0.35 * s.legendPt;
  struct Placed {
    const LegendItem* item;
    double x, w, h;
    std::string label;
  };
  std::vector<std::vector<Placed>> rows(1);
  double x = 0.0;
  for (const LegendItem& item : items) {
    Placed p{&item, 0, 0, 0, item.label};
    if (item.custom) {
      p.w = item.customWidthPt;
      p.h = item.customHeightPt;
    } else {
      const double symW = item.symbolWidthPt > 0 ? item.symbolWidthPt : swatchW;
      // A label longer than the whole width is shortened rather than spill over.
      p.label = ellipsize(item.label, widthPt - symW - symbolGap, s.legendPt, false);
      p.w = symW + symbolGap + width(p.label, s.legendPt, false);
      p.h = textH;
    }
    if (x > 0.0 && (oneColumn || x + p.w > widthPt)) {
      rows.emplace_back();
      x = 0.0;
    }
    p.x = x;
    x += p.w + itemGap;
    rows.back().push_back(p);
  }
  double y = top;
  for (const auto& row : rows) {
    double h = 0.0;
    for (const Placed& p : row) h = std::max(h, p.h);
    if (canvas != nullptr) {
      for (const Placed& p : row) {
        const double px = x0 + p.x;
        if (p.item->custom) {
          p.item->custom(*canvas, px, y + (h - p.h) / 2);
          canvas->element("legend-item", "colour bar", px, y + (h - p.h) / 2, p.w, p.h);
          continue;
        }
        const double symW = p.item->symbolWidthPt > 0 ? p.item->symbolWidthPt : swatchW;
        const double cy = y + h / 2;
        if (p.item->symbol) p.item->symbol(*canvas, px, cy - swatchH / 2, symW, swatchH);
        canvas->element("legend-symbol", p.label, px, cy - swatchH / 2, symW, swatchH);
        canvas->text(p.label, px + symW + symbolGap, cy,
                     {s.legendPt, false, theme.text, HAlign::Left, VAlign::Middle}, "legend");
      }
    }
    y += h + rowGap;
  }
  return y - rowGap - top;
}

Rgb speedColour(double speedMps, double minMps, double maxMps) {
  return Theme::velocityColour((speedMps - minMps) / std::max(1e-9, maxMps - minMps));
}

std::vector<double> speedTicks(double minMps, double maxMps) {
  const double span = maxMps - minMps;
  const double step = span <= 2.0 ? 0.5 : span <= 8.0 ? 1.0 : 2.0;
  std::vector<double> ticks;
  for (double v = std::ceil(minMps / step - 1e-9) * step; v <= maxMps + 1e-9; v += step)
    ticks.push_back(v);
  return ticks;
}

LegendItem colourBarItem(double minMps, double maxMps, const Theme& theme) {
  const Sizes s = theme.chartSizes();
  const std::string title = "step velocity (m/s)";
  const double titleW = width(title, s.legendPt, false);
  const double textH = lineHeight(s.legendPt), tickH = lineHeight(s.tickPt);
  const std::vector<double> ticks = speedTicks(minMps, maxMps);
  const int decimals = (maxMps - minMps) <= 2.0 ? 1 : 0;
  double widest = 0.0;
  for (double t : ticks) widest = std::max(widest, width(tickNumber(t, decimals), s.tickPt, false));
  // Wide enough that neighbouring tick labels keep a gap.
  const double barW = std::max(8.0 * s.tickPt, (widest + 0.8 * s.tickPt) * (ticks.size() + 0.5));
  const double barH = 0.7 * textH;
  const double gap = 0.6 * s.legendPt;
  const double halfLabel = widest / 2;
  LegendItem item;
  item.customWidthPt = titleW + gap + barW + halfLabel;
  item.customHeightPt = std::max(textH, barH + s.tickLengthPt * 0.7 + 1.0 + tickH);
  item.custom = [=](Canvas& canvas, double x, double y) {
    const double barX = x + titleW + gap;
    canvas.text(title, x, y + barH / 2,
                {s.legendPt, false, theme.text, HAlign::Left, VAlign::Middle}, "legend");
    const int pieces = 64;
    for (int i = 0; i < pieces; ++i) {
      const double t = (i + 0.5) / pieces;
      // Each piece reaches into the next one, which paints over it: an anti-aliased edge
      // then blends two neighbouring colours, never the background (pieces that only touch,
      // or overlap by a fraction of a pixel, leave white hairlines in SVG renderers).
      const double w = barW / pieces * (i + 1 < pieces ? 2.0 : 1.0);
      canvas.rect(barX + barW * i / pieces, y, w, barH, Theme::velocityColour(t));
    }
    canvas.rect(barX, y, barW, barH, std::nullopt, Stroke{theme.axis, s.axisLinePt * 0.8});
    canvas.element("colour-bar", "velocity scale", barX, y, barW, barH);
    for (double t : ticks) {
      const double tx = barX + (t - minMps) / (maxMps - minMps) * barW;
      canvas.line({tx, y + barH}, {tx, y + barH + s.tickLengthPt * 0.7},
                  Stroke{theme.axis, s.axisLinePt * 0.8});
      canvas.text(tickNumber(t, decimals), tx, y + barH + s.tickLengthPt * 0.7 + 1.0,
                  {s.tickPt, false, theme.text, HAlign::Centre, VAlign::Top}, "tick");
    }
  };
  return item;
}

std::string csvQuoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return std::string(buffer);
}

}  // namespace stepgraph::views::figure
