#include "GridFigure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Canvas.h"
#include "FigureLayout.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {

namespace {

/// "a".."z" then "aa": the panel letters.
std::string panelLetter(size_t i) {
  std::string s;
  do {
    s.insert(s.begin(), static_cast<char>('a' + i % 26));
    i = i / 26;
  } while (i-- > 0);
  return s;
}

}  // namespace

GridFigure::GridFigure(const FigureOptions& options, const std::vector<TransitionGraph>& graphs,
                       const std::optional<SynthesisOverlay>& overlay)
    : options_(options) {
  // Each panel: its transition as a short title, its letter, no subtitle, no legend of its own.
  FigureOptions panel = options;
  panel.look.showSubtitle = false;
  panel.look.subtitle.clear();
  panel.look.legend = LegendPlacement::Off;
  for (size_t i = 0; i < graphs.size(); ++i) {
    const TransitionGraph& graph = graphs[i];
    panel.look.showTitle = true;
    panel.look.title = graph.origin + " > " + graph.target;
    panel.look.panelLetter = panelLetter(i);
    if (options.gridOf == FigureKind::Bars) {
      auto view = std::make_unique<StepBarsView>();
      view->setGraph(graph);
      configureBars(*view, panel);
      panels_.push_back(std::move(view));
    } else {
      auto view = std::make_unique<VelocityBandView>();
      view->setGraph(graph);
      configureBands(*view, panel);
      if (overlay && overlayMatches(*overlay, graph.origin, graph.target)) {
        view->setOverlay(*overlay);
      }
      panels_.push_back(std::move(view));
    }
  }
  // Shared axes: the union of the panels' velocity ranges (and, for bands, of their aligned
  // steps) given to every panel.
  SpeedRange shared{std::numeric_limits<double>::max(), 0.0};
  int stepLo = std::numeric_limits<int>::max(), stepHi = std::numeric_limits<int>::lowest();
  for (const auto& p : panels_) {
    SpeedRange r;
    if (const auto* bands = dynamic_cast<const VelocityBandView*>(p.get())) {
      r = bands->speedRange();
    } else {
      r = static_cast<const StepBarsView*>(p.get())->speedRange();
    }
    shared.minMps = std::min(shared.minMps, r.minMps);
    shared.maxMps = std::max(shared.maxMps, r.maxMps);
    for (const GraphPoint& point : p->graph().points) {
      stepLo = std::min(stepLo, point.alignedStep);
      stepHi = std::max(stepHi, point.alignedStep);
    }
    for (const TakeAlignment& take : p->graph().takes)
      for (const AlignedStep& step : take.steps)
        if (step.kept)
          stepLo = std::min(stepLo, step.alignedIndex),
          stepHi = std::max(stepHi, step.alignedIndex);
  }
  for (const auto& p : panels_) {
    if (auto* bands = dynamic_cast<VelocityBandView*>(p.get())) {
      VelocityBandOptions o = bands->options();
      o.speedRange = shared;
      if (stepLo <= stepHi) o.stepRange = std::make_pair(stepLo, stepHi);
      o.countInLegend = false;
      bands->setOptions(o);
    } else {
      auto* bars = static_cast<StepBarsView*>(p.get());
      StepBarsOptions o = bars->options();
      o.speedRange = shared;
      bars->setOptions(o);
    }
  }
}

GridFigure::~GridFigure() = default;

int GridFigure::columns() const {
  const size_t n = panels_.size();
  return n <= 1 ? 1 : n <= 4 ? 2 : 3;
}

int GridFigure::rowCount() const {
  const int c = columns();
  return (static_cast<int>(panels_.size()) + c - 1) / c;
}

void GridFigure::syncTheme() const {
  for (const auto& p : panels_) p->setTheme(theme());
}

double GridFigure::headerPt(figure::Canvas* canvas, double widthPt) const {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  double y = s.padPt;
  // A grid has no automatic title: a paper's caption says what it shows.
  if (options_.look.showTitle && !options_.look.title.empty()) {
    const auto lines =
        figure::wrapText(options_.look.title, widthPt - 2 * s.padPt, s.titlePt, true, 2);
    if (canvas) {
      figure::drawLines(*canvas, lines, s.padPt, y,
                        {s.titlePt, true, t.text, figure::HAlign::Left, figure::VAlign::Top},
                        "title");
    }
    y += lines.size() * figure::measureText("Mg", s.titlePt, true).heightPt() * 1.05;
  }
  if (options_.look.showSubtitle && !options_.look.subtitle.empty()) {
    const auto lines =
        figure::wrapText(options_.look.subtitle, widthPt - 2 * s.padPt, s.subtitlePt, false, 3);
    if (canvas) {
      figure::drawLines(*canvas, lines, s.padPt, y,
                        {s.subtitlePt, false, t.text.mix(t.background, 0.25), figure::HAlign::Left,
                         figure::VAlign::Top},
                        "subtitle");
    }
    y += lines.size() * figure::measureText("Mg", s.subtitlePt).heightPt() * 1.05;
  }
  return y > s.padPt ? y + 0.5 * s.padPt : 0.0;
}

double GridFigure::legendPt(figure::Canvas* canvas, double x, double y, double widthPt) const {
  if (panels_.empty() || options_.look.legend == LegendPlacement::Off) return 0.0;
  // The first panel's legend stands for all: the panels draw the same layers.
  const std::vector<figure::LegendItem> items = panels_.front()->figureLegend();
  return figure::layoutLegend(canvas, items, x, y, widthPt, theme());
}

double GridFigure::preferredHeightIn(double widthIn, double fontScale) const {
  syncTheme();
  Theme t = theme();
  t.scale *= fontScale;
  const figure::FontScope font(t.chartFont);
  const Theme::ChartSizes s = t.chartSizes();
  const double widthPt = widthIn * 72.0;
  double panelIn = 0.0;
  for (const auto& p : panels_) {
    panelIn = std::max(panelIn, p->preferredHeightIn(widthIn / columns(), fontScale));
  }
  const double header = headerPt(nullptr, widthPt);
  const double legend = legendPt(nullptr, 0, 0, widthPt - 2 * s.padPt);
  return std::min(40.0, panelIn * rowCount() + (header + legend + s.padPt) / 72.0);
}

void GridFigure::draw(figure::Canvas& canvas) {
  syncTheme();
  const Theme::ChartSizes s = theme().chartSizes();
  const double W = canvas.widthPt(), H = canvas.heightPt(), pad = s.padPt;
  const double top = headerPt(&canvas, W);
  const double legendH = legendPt(nullptr, 0, 0, W - 2 * pad);
  const bool above = options_.look.legend == LegendPlacement::Above;
  double y = std::max(top, 0.0);
  if (legendH > 0 && above) {
    legendPt(&canvas, pad, std::max(y, pad), W - 2 * pad);
    y = std::max(y, pad) + legendH + 0.8 * pad;
  }
  const double legendBelow = legendH > 0 && !above ? legendH + 1.2 * pad : 0.0;
  const double panelW = W / columns();
  const double panelH = std::max(20.0, (H - y - legendBelow) / rowCount());
  for (size_t i = 0; i < panels_.size(); ++i) {
    const int col = static_cast<int>(i) % columns(), row = static_cast<int>(i) / columns();
    const figure::Canvas panel = panels_[i]->compose(panelW, panelH, 1.0);
    canvas.append(panel, col * panelW, y + row * panelH);
  }
  if (legendBelow > 0) legendPt(&canvas, pad, H - pad - legendH, W - 2 * pad);
}

std::string GridFigure::plottedCsv() const {
  std::string out;
  for (const auto& p : panels_) {
    const std::string csv = p->plottedCsv();
    const std::string prefix = p->graph().origin + ">" + p->graph().target + ",";
    size_t start = 0;
    bool header = true;
    while (start < csv.size()) {
      const size_t end = csv.find('\n', start);
      const std::string line = csv.substr(start, end - start);
      if (header) {
        if (out.empty()) out += "transition," + line + "\n";
      } else {
        out += prefix + line + "\n";
      }
      header = false;
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  return out;
}

}  // namespace stepgraph::views
