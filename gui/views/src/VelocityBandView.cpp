#include "stepgraph/views/VelocityBandView.h"

#include <algorithm>
#include <cmath>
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
  bool bandHasArea = false, stdHasArea = false;
  for (const GraphPoint& p : graph_.points) {
    bandHasArea |= p.maxMps > p.minMps + 1e-9;
    stdHasArea |= p.stdMps > 1e-9;
  }
  const bool single = graph_.points.size() == 1;
  if (!graph_.points.empty() && options_.showMinMax && (bandHasArea || single)) {
    Layer l;
    l.kind = Layer::MinMax;
    l.label = "min/max over clips";
    l.colour = t.band;
    out.push_back(l);
  }
  if (!graph_.points.empty() && options_.showStd && stdHasArea) {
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
      l.colour = t.takeLine;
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
      l.label = "take " + take.take.name();
      l.colour = t.highlight;
      l.widthPt = s.highlightLinePt;
      l.marker = Marker::Circle;
      l.markerPt = s.markerPt * 0.8;
      out.push_back(l);
    }
  }
  if (overlay && options_.showSynthesis && !overlay_->achieved.empty()) {
    Layer l;
    l.profiles = {overlay_->achieved};
    l.label = overlay_->achieved.label;
    l.colour = t.synthesis;
    l.widthPt = s.overlayLinePt;
    l.marker = Marker::Diamond;
    l.markerPt = s.markerPt * 1.15;
    out.push_back(l);
  }
  // What the synthesis asked for lies on or near the achieved line: drawn last, as dots
  // with gaps, so both stay visible.
  if (overlay && options_.showRequested && !overlay_->requested.empty()) {
    Layer l;
    l.profiles = {overlay_->requested};
    l.label = overlay_->requested.label;
    l.colour = t.requested;
    l.widthPt = s.requestedLinePt;
    l.dash = Dash::Dotted;
    l.marker = Marker::Square;
    l.markerPt = s.markerPt * 0.55;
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

SpeedRange VelocityBandView::speedRange() const {
  if (options_.speedRange) return *options_.speedRange;
  SpeedRange range;
  double top = 0.0;
  for (const GraphPoint& p : graph_.points) top = std::max({top, p.maxMps, p.meanMps});
  for (const TakeAlignment& take : graph_.takes)
    for (const AlignedStep& s : take.steps) top = std::max(top, s.speedMps);
  if (overlay_)
    for (const SpeedProfile* p : {&overlay_->achieved, &overlay_->requested, &overlay_->linear})
      for (double v : p->speedMps) top = std::max(top, v);
  if (top > range.maxMps) range.maxMps = std::ceil(top);
  return range;
}

double VelocityBandView::preferredHeightIn(double widthIn, double fontScale) const {
  // Wide figures get relatively less height (a page-wide figure of column proportions would
  // fill the page); the type scale adds room for its larger header.
  const double h = 1.25 + 0.42 * widthIn;
  return std::clamp(h, 2.4, 7.5) * (fontScale > 1.0 ? 1.0 + 0.15 * (fontScale - 1.0) : 1.0);
}

std::string VelocityBandView::subtitle() const {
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
  text += " root velocity; window " + std::to_string(-graph_.stepsBefore) + ".." +
          std::to_string(graph_.stepsAfter);
  if (overlay_ && !overlayDrawn()) {
    text += "; overlay " + overlay_->origin + " > " + overlay_->target +
            " not drawn: this chart is " + graph_.origin + " > " + graph_.target;
  } else if (overlay_ && !overlay_->description.empty()) {
    text += "; synthesis: " + overlay_->description;
  }
  return text;
}

void VelocityBandView::draw(Canvas& canvas) {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  const double W = canvas.widthPt(), H = canvas.heightPt(), pad = s.padPt;
  const double inner = W - 2 * pad;
  double y = pad;
  std::string title = options_.title;
  if (title.empty())
    title = graph_.origin + " > " + graph_.target + ": root velocity per aligned step";
  const auto titleLines = figure::wrapText(title, inner, s.titlePt, true, 2);
  y += figure::drawLines(canvas, titleLines, pad, y,
                         {s.titlePt, true, t.text, HAlign::Left, VAlign::Top}, "title");
  y += 0.15 * s.subtitlePt;
  const auto subLines = figure::wrapText(subtitle(), inner, s.subtitlePt, false, 3);
  y += figure::drawLines(
      canvas, subLines, pad, y,
      {s.subtitlePt, false, t.text.mix(t.background, 0.25), HAlign::Left, VAlign::Top}, "subtitle");
  y += 0.5 * pad;

  const std::vector<Layer> drawn = layers();
  if (options_.showLegend) {
    std::vector<figure::LegendItem> items;
    for (const Layer& l : drawn) {
      if (l.label.empty()) continue;
      figure::LegendItem item;
      item.label = l.label;
      if (l.kind != Layer::Line) {
        item.symbol = [c = l.colour](Canvas& cv, double x, double yy, double w, double h) {
          cv.rect(x, yy, w, h, c);
        };
      } else {
        item.symbol = [l](Canvas& cv, double x, double yy, double w, double h) {
          cv.line({x, yy + h / 2}, {x + w, yy + h / 2}, Stroke{l.colour, l.widthPt, l.dash});
          if (l.marker) cv.marker({x + w / 2, yy + h / 2}, *l.marker, l.markerPt, l.colour);
        };
      }
      items.push_back(item);
    }
    const double h = figure::layoutLegend(&canvas, items, pad, y, inner, t);
    if (h > 0) y += h + 0.8 * pad;
  }

  // Axes.
  double xLo = std::numeric_limits<double>::max(), xHi = std::numeric_limits<double>::lowest();
  for (const GraphPoint& p : graph_.points)
    xLo = std::min(xLo, double(p.alignedStep)), xHi = std::max(xHi, double(p.alignedStep));
  for (const Layer& l : drawn)
    for (const SpeedProfile& p : l.profiles)
      for (double x : p.alignedStep) xLo = std::min(xLo, x), xHi = std::max(xHi, x);
  if (xLo > xHi) xLo = -1, xHi = 1;
  const int lo = static_cast<int>(std::floor(xLo)), hi = static_cast<int>(std::ceil(xHi));
  const double xPad = graph_.points.size() == 1 && lo == hi ? 1.0 : 0.35;
  const SpeedRange range = speedRange();
  figure::Axis bottom = figure::integerAxis(lo, hi, xPad, 1, "aligned step (key step = 0)");
  bottom.grid = true;
  const auto ticks = figure::speedTicks(range.minMps, range.maxMps);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  figure::Axis left = figure::numericAxis(range.minMps, range.maxMps, step, step < 1.0 ? 1 : 0,
                                          "root velocity (m/s)");
  left.grid = true;
  const double plotBottom = H - pad - figure::bottomAxisHeight(bottom, s);
  const double plotH = std::max(10.0, plotBottom - y);
  // A short plot takes a shorter axis title rather than a cut one.
  for (const char* axisTitle : {"root velocity (m/s)", "velocity (m/s)", "m/s"}) {
    left.title = axisTitle;
    if (figure::measureText(axisTitle, s.axisTitlePt).widthPt <= plotH) break;
  }
  figure::thinTicks(left, plotH, true, s);
  const double plotX = pad + figure::leftAxisWidth(left, s);
  const double plotW = std::max(10.0, W - pad - plotX);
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
      for (const Point& q : pts) canvas.marker(q, m, size, l.colour);
    }
  }
  canvas.popClip();
  figure::drawAxes(canvas, f, left, bottom, t);
}

}  // namespace stepgraph::views
