#include "stepgraph/views/VelocityBandView.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "Canvas.h"
#include "FigureLayout.h"

namespace stepgraph::views {

using figure::Canvas;
using figure::Dash;
using figure::HAlign;
using figure::Marker;
using figure::Point;
using figure::Stroke;
using figure::TextStyle;
using figure::VAlign;

namespace {

/// Half the width of the band drawn around a graph of one aligned step (a jump's single step):
/// an area needs an extent along x, and a bar this wide reads as "this step's range".
constexpr double kSinglePointHalfWidthSteps = 0.3;
/// A data marker: filled, filled with a light edge (outlined), or hollow (the background
/// inside a ring of the colour).
void drawMarker(Canvas& canvas, Point at, Marker marker, double sizePt, const Rgb& colour,
                bool hollow, bool outlined, const Rgb& background, double edgePt) {
  if (hollow) {
    canvas.marker(at, marker, sizePt, background, Stroke{colour, 1.6 * edgePt});
  } else if (outlined) {
    canvas.marker(at, marker, sizePt, colour, Stroke{background, edgePt});
  } else {
    canvas.marker(at, marker, sizePt, colour);
  }
}

/// The std band is drawn only when it covers less than this share of the min/max band.
constexpr double kStdBandMaxShare = 0.85;

}  // namespace

struct VelocityBandView::Layer {
  enum Kind { MinMax, Std, Line } kind = Line;
  std::string label;  ///< legend label (empty: not in the legend)
  std::vector<SpeedProfile> profiles;
  Rgb colour;
  double widthPt = 1.0;
  Dash dash = Dash::Solid;
  std::optional<Marker> marker;
  double markerPt = 0.0;
  std::string csvName;    ///< the CSV's layer column: take, mean, highlight, synthesised, ...
  bool hollow = false;    ///< markers filled with the background, outlined in the colour
  bool outlined = false;  ///< filled markers with a thin background-coloured edge
};

VelocityBandView::VelocityBandView() = default;
VelocityBandView::~VelocityBandView() = default;

void VelocityBandView::setOverlay(std::optional<SynthesisOverlay> overlay) {
  overlay_ = std::move(overlay);
  markDirty();
}

void VelocityBandView::setOptions(const VelocityBandOptions& options) {
  options_ = options;
  markDirty();
}

SpeedProfile VelocityBandView::takeProfile(const TakeAlignment& take) {
  SpeedProfile profile;
  profile.label = take.take.name();
  for (const AlignedStep& step : take.steps) {
    if (!step.kept) continue;
    profile.alignedStep.push_back(step.alignedIndex);
    profile.speedMps.push_back(step.speedMps);
  }
  return profile;
}

bool VelocityBandView::overlayDrawn() const {
  return overlay_ && overlayMatches(*overlay_, graph_.origin, graph_.target);
}

std::vector<SpeedProfile> VelocityBandView::captureProfiles() const {
  std::vector<SpeedProfile> out;
  if (options_.mirrors == MirrorMode::Show) {
    for (size_t i = 0; i < graph_.takes.size(); ++i) {
      if (static_cast<int>(i) != highlighted_) out.push_back(takeProfile(graph_.takes[i]));
    }
    return out;
  }
  // One line per capture: merged, the mean of the capture's clips at each aligned step (a
  // mirror adds a clip, not a measurement); hidden, the captured clip alone.
  std::map<std::string, std::vector<size_t>> byCapture;
  std::vector<std::string> order;
  for (size_t i = 0; i < graph_.takes.size(); ++i) {
    const std::string c = graph_.takes[i].take.id;
    if (byCapture.find(c) == byCapture.end()) order.push_back(c);
    byCapture[c].push_back(i);
  }
  const std::string highlightCapture =
      highlighted_ >= 0 ? graph_.takes[static_cast<size_t>(highlighted_)].take.id : "";
  for (const std::string& c : order) {
    if (c == highlightCapture) continue;
    std::vector<size_t> members = byCapture[c];
    if (options_.mirrors == MirrorMode::Hide) {
      std::vector<size_t> captured;
      for (size_t m : members)
        if (!graph_.takes[m].take.mirrored) captured.push_back(m);
      if (!captured.empty()) members = captured;
      members.resize(1);
    }
    std::map<double, std::pair<double, int>> sum;
    for (size_t m : members) {
      const SpeedProfile p = takeProfile(graph_.takes[m]);
      for (size_t k = 0; k < p.alignedStep.size(); ++k) {
        auto& s = sum[p.alignedStep[k]];
        s.first += p.speedMps[k];
        s.second += 1;
      }
    }
    SpeedProfile profile;
    profile.label = c;
    for (const auto& [x, s] : sum) {
      profile.alignedStep.push_back(x);
      profile.speedMps.push_back(s.first / s.second);
    }
    if (!profile.empty()) out.push_back(profile);
  }
  return out;
}

std::vector<VelocityBandView::Layer> VelocityBandView::layers() const {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  std::vector<Layer> out;
  bool bandHasArea = false;
  for (const GraphPoint& p : graph_.points) bandHasArea |= p.maxMps > p.minMps + 1e-9;
  const bool single = graph_.points.size() == 1;
  if (!graph_.points.empty() && options_.showMinMax && (bandHasArea || single)) {
    Layer l;
    l.kind = Layer::MinMax;
    l.label = "min/max over clips";
    l.colour = t.band;
    out.push_back(l);
  }
  if (stdBandDrawn()) {
    Layer l;
    l.kind = Layer::Std;
    l.label = "mean \xc2\xb1 1 std";
    l.colour = t.stdBand;
    out.push_back(l);
  }
  if (options_.showTakes) {
    Layer l;
    l.profiles = captureProfiles();
    if (!l.profiles.empty()) {
      const bool clips = options_.mirrors == MirrorMode::Show;
      const size_t n = l.profiles.size() + (highlighted_ >= 0 ? 1 : 0);
      l.label = std::to_string(n) + (clips ? " clips" : n == 1 ? " capture" : " captures");
      if (!options_.countInLegend) l.label = clips ? "clips" : "captures";
      l.colour = t.takeLine;
      l.csvName = "take";
      l.widthPt = s.takeLinePt;
      out.push_back(l);
    }
  }
  const bool overlay = overlayDrawn();
  if (overlay && options_.showLinear && !overlay_->linear.empty()) {
    Layer l;
    l.profiles = {overlay_->linear};
    l.label = overlay_->linear.label;
    l.colour = t.baseline;
    l.csvName = "linear";
    l.widthPt = s.overlayLinePt;
    l.dash = Dash::Dashed;
    out.push_back(l);
  }
  if (!graph_.points.empty() && options_.showMean) {
    Layer l;
    SpeedProfile mean;
    for (const GraphPoint& p : graph_.points) {
      mean.alignedStep.push_back(p.alignedStep);
      mean.speedMps.push_back(p.meanMps);
    }
    l.profiles = {mean};
    l.label = "mean";
    l.colour = t.mean;
    l.csvName = "mean";
    l.widthPt = s.meanLinePt;
    l.marker = Marker::Circle;
    l.markerPt = s.markerPt;
    out.push_back(l);
  }
  if (highlighted_ >= 0) {
    const TakeAlignment& take = graph_.takes[static_cast<size_t>(highlighted_)];
    Layer l;
    l.profiles = {takeProfile(take)};
    if (!l.profiles.front().empty()) {
      const std::string mapped = mappedLabel(take.take);
      l.label = "take " + (mapped.empty() ? take.take.name() : mapped);
      l.colour = t.highlight;
      l.csvName = "highlight";
      l.widthPt = s.highlightLinePt;
      l.marker = Marker::Circle;
      l.markerPt = s.markerPt * 0.8;
      out.push_back(l);
    }
  }
  // What the synthesis asked for lies on or near the achieved line: drawn under it, dotted,
  // with hollow squares larger than the synthesis's diamonds, so that with no error at all
  // each diamond sits inside a square and both read.
  if (overlay && options_.showRequested && !overlay_->requested.empty()) {
    Layer l;
    l.profiles = {overlay_->requested};
    l.label = overlay_->requested.label;
    l.colour = t.requested;
    l.csvName = "requested";
    l.widthPt = s.requestedLinePt;
    l.dash = Dash::Dotted;
    l.marker = Marker::Square;
    l.markerPt = s.markerPt * 1.45;
    l.hollow = true;
    out.push_back(l);
  }
  // The synthesised profile on top of everything: it is what the figure is about.
  if (overlay && options_.showSynthesis && !overlay_->achieved.empty()) {
    Layer l;
    l.profiles = {overlay_->achieved};
    l.label = overlay_->achieved.label;
    l.colour = t.synthesis;
    l.csvName = "synthesised";
    l.widthPt = s.overlayLinePt;
    l.marker = Marker::Diamond;
    l.markerPt = s.markerPt * 1.15;
    l.outlined = true;  // a light edge keeps it apart from the mean's dark line
    out.push_back(l);
  }
  return out;
}

int VelocityBandView::plotCount() const {
  int count = 0;
  for (const Layer& l : layers()) {
    count += l.kind == Layer::Line ? static_cast<int>(l.profiles.size()) : 1;
  }
  return count;
}

std::vector<std::string> VelocityBandView::legendLabels() const {
  std::vector<std::string> labels;
  if (!options_.showLegend) return labels;
  for (const Layer& l : layers())
    if (!l.label.empty()) labels.push_back(l.label);
  return labels;
}

bool VelocityBandView::stdBandDrawn() const {
  if (graph_.points.empty() || !options_.showStd) return false;
  // The std band is clipped to min/max: it tells something only where it is visibly narrower
  // than that band. Compare their areas (sums of heights over the steps).
  double bandArea = 0.0, stdArea = 0.0;
  for (const GraphPoint& p : graph_.points) {
    const double lo = std::clamp(p.meanMps - p.stdMps, p.minMps, p.maxMps);
    const double hi = std::clamp(p.meanMps + p.stdMps, p.minMps, p.maxMps);
    bandArea += p.maxMps - p.minMps;
    stdArea += hi - lo;
  }
  return stdArea > 1e-9 && stdArea < kStdBandMaxShare * bandArea;
}

SpeedRange VelocityBandView::speedRange() const {
  if (options_.speedRange) return *options_.speedRange;
  SpeedRange range;
  double top = 0.0, bottom = std::numeric_limits<double>::max();
  const auto see = [&](double v) {
    if (!std::isfinite(v)) return;
    top = std::max(top, v);
    bottom = std::min(bottom, v);
  };
  for (const GraphPoint& p : graph_.points) see(p.maxMps), see(p.minMps), see(p.meanMps);
  if (options_.showTakes || highlighted_ >= 0)
    for (const TakeAlignment& take : graph_.takes)
      for (const AlignedStep& s : take.steps)
        if (s.kept) see(s.speedMps);
  if (overlayDrawn())
    for (const SpeedProfile* p : {&overlay_->achieved, &overlay_->requested, &overlay_->linear})
      for (double v : p->speedMps) see(v);
  if (options_.niceRange && bottom <= top) {
    const auto [lo, hi] = figure::niceSpeedRange(std::max(0.0, bottom), top);
    range.minMps = lo;
    range.maxMps = hi;
    return range;
  }
  if (top > range.maxMps) range.maxMps = std::ceil(top);
  return range;
}

double VelocityBandView::preferredHeightIn(double widthIn, double fontScale) const {
  // The header and a legend above or below are measured; the plot gets a height of its own
  // (about half the width, within 1.4-3.6 in) so that no header squeezes it at column width.
  Theme t = theme();
  t.scale *= fontScale;
  VelocityBandView probe;
  probe.setTheme(t);
  probe.setGraph(graph_);
  probe.setOptions(options_);
  probe.setLook(look_);
  probe.setOverlay(overlay_);
  probe.highlighted_ = highlighted_;
  const figure::FontScope font(t.chartFont);
  const double widthPt = widthIn * 72.0;
  const Theme::ChartSizes s = t.chartSizes();
  double headerPt = probe.headerPt(nullptr, widthPt);
  const LegendPlacement placement = probe.legendPlacement(widthPt);
  if (options_.showLegend &&
      (placement == LegendPlacement::Above || placement == LegendPlacement::Below)) {
    const auto items = probe.legendItems(probe.layers());
    const double h = figure::layoutLegend(nullptr, items, 0, 0, widthPt - 2 * s.padPt, t);
    if (h > 0) headerPt += h + 0.8 * s.padPt;
  }
  headerPt += 0.6 * figure::measureText("0", s.tickPt).heightPt();
  const double axisPt = s.tickLengthPt + s.tickGapPt * 2.2 + 1.2 * (s.tickPt + s.axisTitlePt);
  const double plotPt = std::clamp(0.5 * widthIn, 1.4, 3.6) * 72.0 * (fontScale > 1.0 ? 1.1 : 1.0);
  return std::min(40.0, (headerPt + plotPt + axisPt + s.padPt) / 72.0);
}

std::string VelocityBandView::subtitle() const {
  if (!look_.subtitle.empty()) return look_.subtitle;
  std::string text;
  if (graph_.derived) {
    text = "derived by inverting " + graph_.derivedFrom + " (no captured takes)";
  } else {
    std::map<std::string, int> captures;
    int mirrors = 0;
    for (const TakeAlignment& take : graph_.takes) {
      captures[take.take.id] += 1;
      mirrors += take.take.mirrored ? 1 : 0;
    }
    text = std::to_string(captures.size()) + (captures.size() == 1 ? " capture" : " captures");
    if (mirrors > 0) {
      text += options_.mirrors == MirrorMode::Merge ? " (mirrored copies folded in)"
              : options_.mirrors == MirrorMode::Hide
                  ? " (mirrored copies hidden)"
                  : " (" + std::to_string(graph_.takes.size()) + " clips with mirrors)";
    }
  }
  text += ", aligned on the step of ";
  text += graph_.extreme == KeyExtreme::Max ? "maximum" : "minimum";
  text += " root velocity; window " + figure::tickNumber(-graph_.stepsBefore, 0) + ".." +
          figure::tickNumber(graph_.stepsAfter, 0);
  if (overlay_ && !overlayDrawn()) {
    text += "; overlay " + overlay_->origin + " > " + overlay_->target +
            " not drawn: this chart is " + graph_.origin + " > " + graph_.target;
  } else if (overlay_ && !overlay_->description.empty()) {
    text += "; synthesis: " + overlay_->description;
  }
  return text;
}

double VelocityBandView::headerPt(Canvas* canvas, double widthPt) const {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  const double pad = s.padPt;
  double y = pad;
  const double titleX =
      canvas ? drawPanelLetter(*canvas, pad, y)
             : pad + (look_.panelLetter.empty()
                          ? 0.0
                          : figure::measureText(look_.panelLetter, s.titlePt * 1.2, true).widthPt +
                                0.6 * s.titlePt);
  const double inner = widthPt - pad - titleX;
  double textH = 0.0;
  if (look_.showTitle) {
    std::string title = !look_.title.empty() ? look_.title : options_.title;
    if (title.empty())
      title = graph_.origin + " > " + graph_.target + ": root velocity per aligned step";
    const auto lines = figure::wrapText(title, inner, s.titlePt, true, 2);
    const TextStyle style{s.titlePt, true, t.text, HAlign::Left, VAlign::Top};
    textH += canvas ? figure::drawLines(*canvas, lines, titleX, y + textH, style, "title")
                    : lines.size() * figure::measureText("Mg", s.titlePt, true).heightPt() * 1.05;
    textH += 0.15 * s.subtitlePt;
  }
  if (look_.showSubtitle) {
    const auto lines = figure::wrapText(subtitle(), inner, s.subtitlePt, false, 3);
    const TextStyle style{s.subtitlePt, false, t.text.mix(t.background, 0.25), HAlign::Left,
                          VAlign::Top};
    textH += canvas ? figure::drawLines(*canvas, lines, titleX, y + textH, style, "subtitle")
                    : lines.size() * figure::measureText("Mg", s.subtitlePt).heightPt() * 1.05;
  }
  if (textH == 0.0 && !look_.panelLetter.empty()) {
    textH = figure::measureText("Mg", s.titlePt * 1.2, true).heightPt();
  }
  return textH > 0.0 ? y + textH + 0.5 * pad : y;
}

std::vector<figure::LegendItem> VelocityBandView::legendItems(
    const std::vector<Layer>& drawn) const {
  std::vector<figure::LegendItem> items;
  const Rgb background = theme().background;
  const double edgePt = theme().chartSizes().stepOutlinePt;
  for (const Layer& l : drawn) {
    if (l.label.empty()) continue;
    figure::LegendItem item;
    item.label = l.label;
    if (l.kind != Layer::Line) {
      item.symbol = [c = l.colour](Canvas& cv, double x, double yy, double w, double h) {
        cv.rect(x, yy, w, h, c);
      };
    } else {
      item.symbol = [l, background, edgePt](Canvas& cv, double x, double yy, double w, double h) {
        cv.line({x, yy + h / 2}, {x + w, yy + h / 2}, Stroke{l.colour, l.widthPt, l.dash});
        if (l.marker)
          drawMarker(cv, {x + w / 2, yy + h / 2}, *l.marker, l.markerPt, l.colour, l.hollow,
                     l.outlined, background, edgePt);
      };
    }
    items.push_back(item);
  }
  return items;
}

void VelocityBandView::draw(Canvas& canvas) {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  const double W = canvas.widthPt(), H = canvas.heightPt(), pad = s.padPt;
  const double inner = W - 2 * pad;
  double y = headerPt(&canvas, W);

  const std::vector<Layer> drawn = layers();
  const std::vector<figure::LegendItem> items =
      options_.showLegend ? legendItems(drawn) : std::vector<figure::LegendItem>{};
  LegendPlacement placement = items.empty() ? LegendPlacement::Off : legendPlacement(W);
  double legendW = 0.0, legendBelowH = 0.0;
  if (placement == LegendPlacement::Above) {
    const double h = figure::layoutLegend(&canvas, items, pad, y, inner, t);
    if (h > 0) y += h + 0.8 * pad;
  } else if (placement == LegendPlacement::Right) {
    legendW = std::min(figure::legendColumnWidth(items, t), 0.4 * inner);
  } else if (placement == LegendPlacement::Below) {
    legendBelowH = figure::layoutLegend(nullptr, items, pad, 0, inner, t);
  }
  // The top tick label is centred on the plot's top edge: room for its upper half.
  y += 0.6 * figure::measureText("0", s.tickPt).heightPt();

  // Axes.
  double xLo = std::numeric_limits<double>::max(), xHi = std::numeric_limits<double>::lowest();
  for (const GraphPoint& p : graph_.points)
    xLo = std::min(xLo, double(p.alignedStep)), xHi = std::max(xHi, double(p.alignedStep));
  for (const Layer& l : drawn)
    for (const SpeedProfile& p : l.profiles)
      for (double x : p.alignedStep) xLo = std::min(xLo, x), xHi = std::max(xHi, x);
  if (xLo > xHi) xLo = -1, xHi = 1;
  if (options_.stepRange) {
    xLo = options_.stepRange->first;
    xHi = options_.stepRange->second;
  }
  const int lo = static_cast<int>(std::floor(xLo)), hi = static_cast<int>(std::ceil(xHi));
  const double xPad = graph_.points.size() == 1 && lo == hi ? 1.0 : 0.35;
  const SpeedRange range = speedRange();
  figure::Axis bottom = figure::integerAxis(lo, hi, xPad, 1, "aligned step (key step = 0)");
  bottom.grid = true;
  const auto ticks = figure::speedTicks(range.minMps, range.maxMps);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  const int decimals = step < 0.5 - 1e-9 ? 2 : step < 1.0 ? 1 : 0;
  figure::Axis left =
      figure::numericAxis(range.minMps, range.maxMps, step, decimals, "root velocity (m/s)");
  left.grid = true;
  const double legendBelowPt = legendBelowH > 0 ? legendBelowH + 0.8 * pad : 0.0;
  const double plotBottom = H - pad - legendBelowPt - figure::bottomAxisHeight(bottom, s);
  const double plotH = std::max(10.0, plotBottom - y);
  // A short plot takes a shorter axis title rather than a cut one.
  for (const char* axisTitle : {"root velocity (m/s)", "velocity (m/s)", "m/s"}) {
    left.title = axisTitle;
    if (figure::measureText(axisTitle, s.axisTitlePt).widthPt <= plotH) break;
  }
  figure::thinTicks(left, plotH, true, s);
  const double plotX = pad + figure::leftAxisWidth(left, s);
  const double legendGap = legendW > 0 ? 1.2 * pad : 0.0;
  const double plotW = std::max(10.0, W - pad - legendW - legendGap - plotX);
  // And a narrow one a shorter step title (--width-in 2).
  for (const char* stepTitle :
       {"aligned step (key step = 0)", "aligned step (key = 0)", "aligned step", "step"}) {
    bottom.title = stepTitle;
    if (figure::measureText(stepTitle, s.axisTitlePt).widthPt <= plotW) break;
  }
  figure::thinTicks(bottom, plotW, false, s);
  const figure::Frame f{plotX, y, plotW, plotH, bottom.min, bottom.max, left.min, left.max};
  figure::drawGrid(canvas, f, left, bottom, t);

  canvas.pushClip(f.x, f.y, f.w, f.h);
  for (const Layer& l : drawn) {
    if (l.kind != Layer::Line) {
      // The band's outline: upper edge left to right, lower edge back (one step: a bar).
      std::vector<Point> upper, lower;
      const auto add = [&](double x, const GraphPoint& p) {
        double a = p.minMps, b = p.maxMps;
        if (l.kind == Layer::Std) {
          // Clipped to min/max: with few captures mean +/- std can leave the observed range.
          a = std::clamp(p.meanMps - p.stdMps, p.minMps, p.maxMps);
          b = std::clamp(p.meanMps + p.stdMps, p.minMps, p.maxMps);
        }
        upper.push_back({f.px(x), f.py(b)});
        lower.push_back({f.px(x), f.py(a)});
      };
      if (graph_.points.size() == 1) {
        const GraphPoint& p = graph_.points.front();
        add(p.alignedStep - kSinglePointHalfWidthSteps, p);
        add(p.alignedStep + kSinglePointHalfWidthSteps, p);
      } else {
        for (const GraphPoint& p : graph_.points) add(p.alignedStep, p);
      }
      std::vector<Point> outline = upper;
      outline.insert(outline.end(), lower.rbegin(), lower.rend());
      canvas.polygon(outline, l.colour);
      canvas.element(l.kind == Layer::Std ? "std-band" : "minmax-band", l.label, f.x, f.y, f.w,
                     f.h);
      continue;
    }
    for (const SpeedProfile& p : l.profiles) {
      std::vector<Point> pts;
      for (size_t k = 0; k < p.alignedStep.size(); ++k)
        pts.push_back({f.px(p.alignedStep[k]), f.py(p.speedMps[k])});
      canvas.polyline(pts, Stroke{l.colour, l.widthPt, l.dash});
      // A one-point profile has no line: it shows as its marker.
      const bool markers = l.marker || pts.size() == 1;
      if (!markers) continue;
      const Marker m = l.marker.value_or(Marker::Circle);
      const double size = l.marker ? l.markerPt : s.markerPt * 0.7;
      for (const Point& q : pts)
        drawMarker(canvas, q, m, size, l.colour, l.hollow, l.outlined, t.background,
                   s.stepOutlinePt);
    }
  }
  canvas.popClip();
  figure::drawAxes(canvas, f, left, bottom, t);

  if (placement == LegendPlacement::Right) {
    figure::layoutLegend(&canvas, items, W - pad - legendW, f.y, legendW, t, true);
  } else if (placement == LegendPlacement::Below) {
    figure::layoutLegend(&canvas, items, pad, H - pad - legendBelowH, inner, t);
  } else if (placement == LegendPlacement::Inside) {
    // One column on a white box in the top right corner of the plot.
    const double boxPad = 0.4 * s.legendPt;
    const double w = std::min(figure::legendColumnWidth(items, t), 0.6 * f.w - 2 * boxPad);
    const double h = figure::layoutLegend(nullptr, items, 0, 0, w, t, true);
    const double bx = f.x + f.w - w - 2 * boxPad - 0.5 * pad, by = f.y + 0.5 * pad;
    canvas.rect(bx, by, w + 2 * boxPad, h + 2 * boxPad, t.background,
                Stroke{t.axis.mix(t.background, 0.5), s.gridLinePt});
    figure::layoutLegend(&canvas, items, bx + boxPad, by + boxPad, w, t, true);
  }
}

std::vector<figure::LegendItem> VelocityBandView::figureLegend() const {
  return legendItems(layers());
}

std::string VelocityBandView::plottedCsv() const {
  std::string out = "layer,label,aligned_step,value_mps\n";
  const auto quoted = [](const std::string& text) { return figure::csvQuoted(text); };
  const auto number = [](double v) { return figure::csvNumber(v); };
  for (const Layer& l : layers()) {
    if (l.kind == Layer::MinMax || l.kind == Layer::Std) {
      const bool stdBand = l.kind == Layer::Std;
      for (const GraphPoint& p : graph_.points) {
        const double a = stdBand ? std::clamp(p.meanMps - p.stdMps, p.minMps, p.maxMps) : p.minMps;
        const double b = stdBand ? std::clamp(p.meanMps + p.stdMps, p.minMps, p.maxMps) : p.maxMps;
        const std::string name = stdBand ? "std" : "minmax";
        out += name + "_low," + quoted(l.label) + "," + std::to_string(p.alignedStep) + "," +
               number(a) + "\n";
        out += name + "_high," + quoted(l.label) + "," + std::to_string(p.alignedStep) + "," +
               number(b) + "\n";
      }
      continue;
    }
    for (const SpeedProfile& p : l.profiles) {
      const std::string label = p.label.empty() ? l.label : p.label;
      for (size_t k = 0; k < p.alignedStep.size(); ++k) {
        out += l.csvName + "," + quoted(label) + "," + number(p.alignedStep[k]) + "," +
               number(p.speedMps[k]) + "\n";
      }
    }
  }
  return out;
}

}  // namespace stepgraph::views
