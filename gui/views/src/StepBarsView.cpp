#include "stepgraph/views/StepBarsView.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkPen.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ChartStyle.h"
#include "FigureItem.h"
#include "RectPlot.h"

namespace stepgraph::views {

using detail::HAlign;
using detail::PlotRect;
using detail::TextStyle;
using detail::VAlign;

namespace {

constexpr double kHalfWidth = 0.42;   // of a step rectangle, in steps
constexpr double kHalfHeight = 0.36;  // of a step rectangle, in rows
// The mark of an edited step: a tab a quarter of the step wide and half its height, so that
// the speed colour still shows around it.
constexpr float kEditedMarkWidth = 0.22f;
constexpr float kEditedMarkHeight = 0.34f;

int encodePick(int take, int slot) {
  return take * 65536 + slot;
}

std::string formatSpeed(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string stepTooltip(const TakeAlignment& take, const AlignedStep& step) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s, step %d (aligned %+d)%s%s: %.2f m/s, %.2f s",
                take.take.name().c_str(), step.stepIndex, step.alignedIndex,
                step.kept ? "" : " dropped", step.edited ? ", edited (annotations)" : "",
                step.speedMps, step.durationS);
  return buffer;
}

bool isKeyStep(const TakeAlignment& take, const AlignedStep& step) {
  return step.stepIndex == take.keyStepIndex;
}

}  // namespace

StepBarsView::StepBarsView() {
  before_.which = StepPanel::Before;
  after_.which = StepPanel::After;
  for (Panel* p : {&before_, &after_}) {
    p->chart = vtkSmartPointer<vtkChartXY>::New();
    p->plot = vtkSmartPointer<detail::RectPlot>::New();
    p->chart->AddPlot(p->plot);
    p->chart->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
  }
  figure()->layout = [this](vtkContext2D* painter, float w, float h) {
    layoutPanels(painter, w, h);
  };
  figure()->decorate = [this](vtkContext2D* painter, float w, float h) { decorate(painter, w, h); };
}

StepBarsView::~StepBarsView() {
  figure()->layout = nullptr;
  figure()->decorate = nullptr;
}

void StepBarsView::setGraph(const TransitionGraph& graph) {
  graph_ = graph;
  if (highlighted_ >= static_cast<int>(graph_.takes.size())) highlighted_ = -1;
  markDirty();
}

void StepBarsView::setOptions(const StepBarsOptions& options) {
  options_ = options;
  markDirty();
}

void StepBarsView::setHighlightedTake(int takeIndex) {
  if (takeIndex < -1 || takeIndex >= static_cast<int>(graph_.takes.size())) return;
  highlighted_ = takeIndex;
  markDirty();
}

bool StepBarsView::setHighlightedTake(const std::string& take) {
  const int index = findTake(graph_, TakeRef::fromName(take));
  setHighlightedTake(index);
  return index >= 0;
}

bool StepBarsView::anyEdited() const {
  for (const TakeAlignment& take : graph_.takes) {
    for (const AlignedStep& step : take.steps) {
      if (step.edited) return true;
    }
  }
  return false;
}

bool StepBarsView::shown(StepPanel which) const {
  if (graph_.takes.empty()) return false;
  return options_.panels == StepPanels::Both ||
         (options_.panels == StepPanels::Before) == (which == StepPanel::Before);
}

StepBarsView::Panel& StepBarsView::panel(StepPanel which) {
  return which == StepPanel::Before ? before_ : after_;
}
const StepBarsView::Panel& StepBarsView::panel(StepPanel which) const {
  return which == StepPanel::Before ? before_ : after_;
}

vtkChartXY* StepBarsView::chart(StepPanel which) const {
  return shown(which) ? panel(which).chart.Get() : nullptr;
}

double StepBarsView::rowY(int takeIndex) const {
  return static_cast<double>(graph_.takes.size()) - 1.0 - takeIndex;
}

std::pair<int, int> StepBarsView::preferredSize(int takeCount, StepPanels panels) {
  const int width = panels == StepPanels::Both ? 1200 : 760;
  const int height = std::clamp(150 + 26 * std::max(1, takeCount), 360, 4000);
  return {width, height};
}

void StepBarsView::rebuild() {
  applyBackground();
  speedMinMps_ = std::numeric_limits<double>::max();
  speedMaxMps_ = std::numeric_limits<double>::lowest();
  for (const TakeAlignment& take : graph_.takes) {
    for (const AlignedStep& step : take.steps) {
      speedMinMps_ = std::min(speedMinMps_, step.speedMps);
      speedMaxMps_ = std::max(speedMaxMps_, step.speedMps);
    }
  }
  if (speedMinMps_ > speedMaxMps_) speedMinMps_ = 0.0, speedMaxMps_ = 1.0;
  // Round the scale outward to 0.5 m/s so the colour bar has readable end labels.
  speedMinMps_ = std::floor(speedMinMps_ * 2.0) / 2.0;
  speedMaxMps_ = std::max(speedMinMps_ + 0.5, std::ceil(speedMaxMps_ * 2.0) / 2.0);

  figure()->ClearItems();
  for (Panel* p : {&before_, &after_}) {
    p->laidOut = false;
    if (!shown(p->which)) continue;
    buildPanel(*p);
    figure()->AddItem(p->chart);
  }
}

void StepBarsView::buildPanel(Panel& p) {
  const Theme& t = theme();
  const bool aligned = p.which == StepPanel::After;
  vtkChartXY* chart = p.chart;
  detail::styleChart(chart, t);

  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::lowest();
  for (const TakeAlignment& take : graph_.takes) {
    for (const AlignedStep& step : take.steps) {
      const int x = aligned ? step.alignedIndex : step.stepIndex;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (lo > hi) lo = hi = 0;
  if (aligned) {  // keep the whole kept window visible even if no take reaches its edge
    lo = std::min(lo, -graph_.stepsBefore);
    hi = std::max(hi, graph_.stepsAfter);
  }
  p.xMin = lo - 0.6;
  p.xMax = hi + 0.6;
  const int rows = static_cast<int>(graph_.takes.size());
  const double yMin = -0.6, yMax = rows - 0.4;

  std::vector<PlotRect> rects;
  if (aligned && options_.showWindow) {
    PlotRect window;
    window.x0 = static_cast<float>(-graph_.stepsBefore - 0.5);
    window.x1 = static_cast<float>(graph_.stepsAfter + 0.5);
    window.y0 = static_cast<float>(yMin);
    window.y1 = static_cast<float>(yMax);
    window.fill = t.window;
    rects.push_back(window);
    PlotRect keyColumn = window;
    keyColumn.x0 = -0.5f;
    keyColumn.x1 = 0.5f;
    keyColumn.fill = t.window.mix(t.highlight, 0.12);
    rects.push_back(keyColumn);
  }
  if (highlighted_ >= 0) {
    PlotRect row;
    row.x0 = static_cast<float>(p.xMin);
    row.x1 = static_cast<float>(p.xMax);
    row.y0 = static_cast<float>(rowY(highlighted_) - 0.5);
    row.y1 = static_cast<float>(rowY(highlighted_) + 0.5);
    row.fill = t.highlight.mix(t.background, 0.8);
    rects.push_back(row);
  }
  const double speedSpan = std::max(1e-9, speedMaxMps_ - speedMinMps_);
  const Rgb neutral = t.mean.mix(t.background, 0.35);
  std::vector<PlotRect> keys;
  std::vector<PlotRect> marks;  // edited steps: a dark tab in the top-left corner, over all
  for (int ti = 0; ti < rows; ++ti) {
    const TakeAlignment& take = graph_.takes[static_cast<size_t>(ti)];
    const double y = rowY(ti);
    for (size_t si = 0; si < take.steps.size(); ++si) {
      const AlignedStep& step = take.steps[si];
      const double x = aligned ? step.alignedIndex : step.stepIndex;
      PlotRect r;
      r.x0 = static_cast<float>(x - kHalfWidth);
      r.x1 = static_cast<float>(x + kHalfWidth);
      r.y0 = static_cast<float>(y - kHalfHeight);
      r.y1 = static_cast<float>(y + kHalfHeight);
      Rgb fill = options_.colourBySpeed
                     ? Theme::velocityColour((step.speedMps - speedMinMps_) / speedSpan)
                     : neutral;
      if (!step.kept) fill = fill.mix(t.background, t.droppedFade);
      r.fill = fill;
      r.outline = step.kept ? t.stepOutline : t.axis.mix(t.background, 0.55);
      r.outlineWidthPx = t.px(t.stepOutlineWidthPx);
      r.pickId = encodePick(ti, static_cast<int>(si));
      r.tooltip = stepTooltip(take, step);
      if (step.edited) {
        PlotRect mark;
        mark.x0 = r.x0;
        mark.x1 = r.x0 + kEditedMarkWidth;
        mark.y0 = r.y1 - kEditedMarkHeight;
        mark.y1 = r.y1;
        mark.fill = t.text;
        marks.push_back(mark);
      }
      if (isKeyStep(take, step)) {
        r.outline = t.highlight;
        r.outlineWidthPx = t.px(t.keyStepOutlineWidthPx);
        keys.push_back(r);  // painted last so neighbours never cover the outline
      } else {
        rects.push_back(r);
      }
    }
  }
  rects.insert(rects.end(), keys.begin(), keys.end());
  rects.insert(rects.end(), marks.begin(), marks.end());
  p.plot->setRects(std::move(rects));

  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  detail::styleAxis(bottom, t, aligned ? "aligned step (key step = 0)" : "step index in the take");
  detail::styleAxis(left, t, "");
  detail::setTicks(bottom, p.xMin, p.xMax, detail::integerTicks(lo, hi, 16));
  std::vector<double> rowTicks;
  std::vector<std::string> names;
  for (int ti = 0; ti < rows; ++ti) {
    rowTicks.push_back(rowY(ti));
    names.push_back(graph_.takes[static_cast<size_t>(ti)].take.name());
  }
  detail::setTicks(left, yMin, yMax, rowTicks, names);
  // Take names only on the leftmost panel: rows line up, so one set of labels serves both.
  const bool leftmost = p.which == StepPanel::Before || !shown(StepPanel::Before);
  left->SetLabelsVisible(leftmost);
  left->SetTicksVisible(leftmost);
  bottom->SetGridVisible(false);
  left->SetGridVisible(false);
  for (int a : {vtkAxis::TOP, vtkAxis::RIGHT}) chart->GetAxis(a)->SetVisible(false);
}

void StepBarsView::layoutPanels(vtkContext2D* painter, float widthPx, float heightPx) {
  const Theme& t = theme();
  const float pad = t.px(14.0);
  const TextStyle title{t.titleFontPt, t.text, true};
  const TextStyle panelTitle{t.axisTitleFontPt, t.text, true};
  const TextStyle tick{t.tickLabelFontPt, t.text};
  const TextStyle axisTitle{t.axisTitleFontPt, t.text};
  const TextStyle legend{t.legendFontPt, t.text};

  float top = pad + detail::measureText(painter, t, title, "Mg").GetY() + pad * 0.6f;
  if (options_.showLegend || (options_.showSpeedScale && options_.colourBySpeed)) {
    top += detail::measureText(painter, t, legend, "Mg").GetY() * 2.4f + pad * 0.4f;
  }
  top += detail::measureText(painter, t, panelTitle, "Mg").GetY() + pad * 0.5f;
  float labelWidth = 0.0f;
  for (const TakeAlignment& take : graph_.takes) {
    labelWidth =
        std::max(labelWidth, detail::measureText(painter, t, tick, take.take.name()).GetX());
  }
  const float left = pad + labelWidth + t.px(5.0) + t.px(6.0) + t.px(6.0);
  const float tickHeight = detail::measureText(painter, t, tick, "0").GetY();
  const float bottom = pad + tickHeight + t.px(11.0) +
                       detail::measureText(painter, t, axisTitle, "Mg").GetY() + t.px(10.0);
  const float right = pad * 1.4f;
  const float gap = t.px(28.0);

  const bool both = shown(StepPanel::Before) && shown(StepPanel::After);
  const float plotHeight = std::max(10.0f, heightPx - top - bottom);
  const float plotWidth = std::max(10.0f, widthPx - left - right - (both ? gap : 0.0f));
  // Both panels get the same width per step column, so rectangles look the same in each.
  double spanBefore = before_.xMax - before_.xMin, spanAfter = after_.xMax - after_.xMin;
  float widthBefore = plotWidth, widthAfter = plotWidth;
  if (both) {
    const double share = std::clamp(spanBefore / (spanBefore + spanAfter), 0.3, 0.7);
    widthBefore = static_cast<float>(plotWidth * share);
    widthAfter = plotWidth - widthBefore;
  }
  // Many takes in a short view: shrink the take names until a row holds one (down to 60 %),
  // rather than let neighbouring names overprint each other.
  const int rows = static_cast<int>(graph_.takes.size());
  double namePt = t.tickLabelFontPt;
  if (rows > 0) {
    const float rowPitch = plotHeight / static_cast<float>(rows);
    const float needed = tickHeight * 1.1f;
    if (rowPitch < needed) namePt = std::max(0.6 * namePt, namePt * rowPitch / needed);
  }
  float x = left;
  for (Panel* p : {&before_, &after_}) {
    if (!shown(p->which)) continue;
    p->chart->GetAxis(vtkAxis::LEFT)->GetLabelProperties()->SetFontSize(t.fontPx(namePt));
    const float w = p->which == StepPanel::Before ? widthBefore : widthAfter;
    p->plotRect[0] = x;
    p->plotRect[1] = bottom;
    p->plotRect[2] = w;
    p->plotRect[3] = plotHeight;
    p->chart->SetSize(vtkRectf(x, bottom, w, plotHeight));
    p->laidOut = true;
    x += w + gap;
  }
}

void StepBarsView::decorate(vtkContext2D* painter, float widthPx, float heightPx) {
  const Theme& t = theme();
  const float pad = t.px(14.0);
  const TextStyle title{t.titleFontPt, t.text, true, HAlign::Left, VAlign::Top};
  std::string text = options_.title;
  if (text.empty()) {
    text = graph_.origin + " > " + graph_.target + ": steps per take";
    if (!graph_.takes.empty()) text += " (" + std::to_string(graph_.takes.size()) + " takes)";
  }
  const float titleY = heightPx - pad;
  detail::drawText(painter, t, title, pad, titleY, text);
  float rowY = titleY - detail::measureText(painter, t, title, "Mg").GetY() - pad * 0.6f;

  if (graph_.takes.empty()) {
    std::string note = "No takes to draw: ";
    note += graph_.derived ? "this graph is derived from " + graph_.derivedFrom +
                                 " (Table I), it has no captured takes."
                           : "the transition has no aligned takes.";
    const TextStyle body{t.axisTitleFontPt, t.text, false, HAlign::Centre, VAlign::Centre};
    detail::drawText(painter, t, body, widthPx / 2, heightPx / 2, note);
    return;
  }

  // Legend swatches (left) and the velocity colour scale (right), on one row below the title.
  const TextStyle legend{t.legendFontPt, t.text, false, HAlign::Left, VAlign::Centre};
  const float textH = detail::measureText(painter, t, legend, "Mg").GetY();
  const float swatchW = t.px(22.0), swatchH = textH * 1.0f;
  const float rowCentre = rowY - textH * 1.2f;
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  if (options_.showLegend) {
    float x = pad;
    const auto swatch = [&](const Rgb& fill, const Rgb& outline, float outlineW,
                            const std::string& label) {
      painter->GetBrush()->SetColor(detail::toColor(fill));
      detail::setPenColour(painter->GetPen(), outline);
      painter->GetPen()->SetWidth(outlineW);
      painter->DrawRect(x, rowCentre - swatchH / 2, swatchW, swatchH);
      x += swatchW + t.px(6.0);
      detail::drawText(painter, t, legend, x, rowCentre, label);
      x += detail::measureText(painter, t, legend, label).GetX() + t.px(18.0);
    };
    const Rgb keptFill =
        options_.colourBySpeed ? Theme::velocityColour(0.55) : t.mean.mix(t.background, 0.35);
    swatch(keptFill, t.highlight, t.px(t.keyStepOutlineWidthPx), "key step");
    swatch(keptFill, t.stepOutline.mix(t.axis, 0.2), t.px(t.stepOutlineWidthPx), "kept step");
    swatch(keptFill.mix(t.background, t.droppedFade), t.axis.mix(t.background, 0.55),
           t.px(t.stepOutlineWidthPx), "dropped step");
    if (options_.showWindow && shown(StepPanel::After)) {
      swatch(t.window, t.window.mix(t.axis, 0.2), t.px(1.0),
             "kept window (" + std::to_string(graph_.stepsBefore) + " before, " +
                 std::to_string(graph_.stepsAfter) + " after)");
    }
    if (anyEdited()) {
      // The swatch shows the mark as it sits on a step: a dark tab in its top-left corner.
      const float markX = x;
      swatch(keptFill, t.stepOutline.mix(t.axis, 0.2), t.px(t.stepOutlineWidthPx),
             "edited step (annotations)");
      painter->GetBrush()->SetColor(detail::toColor(t.text));
      painter->GetPen()->SetLineType(vtkPen::NO_PEN);
      painter->DrawRect(markX, rowCentre + swatchH / 2 - swatchH * 0.45f, swatchW * 0.3f,
                        swatchH * 0.45f);
      painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
    }
    if (highlighted_ >= 0) {
      swatch(t.highlight.mix(t.background, 0.8), t.highlight.mix(t.background, 0.5), t.px(1.0),
             "selected: " + graph_.takes[static_cast<size_t>(highlighted_)].take.name());
    }
  }
  if (options_.showSpeedScale && options_.colourBySpeed) {
    const TextStyle scaleLabel{t.tickLabelFontPt, t.text, false, HAlign::Centre, VAlign::Top};
    const TextStyle scaleTitle{t.legendFontPt, t.text, false, HAlign::Right, VAlign::Centre};
    const float barW = t.px(170.0), barH = swatchH * 0.8f;
    const float x1 = widthPx - pad * 1.4f - t.px(8.0), x0 = x1 - barW;
    const float y0 = rowCentre - barH / 2;
    const int pieces = 48;
    painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    for (int i = 0; i < pieces; ++i) {
      painter->GetBrush()->SetColor(detail::toColor(Theme::velocityColour((i + 0.5) / pieces)));
      // Overlap by a pixel so no seams show in rasterised output.
      painter->DrawRect(x0 + barW * i / pieces, y0, barW / pieces + 0.6f, barH);
    }
    painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
    detail::setPenColour(painter->GetPen(), t.axis);
    painter->GetPen()->SetWidth(t.px(1.0));
    painter->GetBrush()->SetOpacity(0);
    painter->DrawRect(x0, y0, barW, barH);
    const double mid = 0.5 * (speedMinMps_ + speedMaxMps_);
    int i = 0;
    for (double v : {speedMinMps_, mid, speedMaxMps_}) {
      const float x = x0 + barW * static_cast<float>(i++) / 2.0f;
      painter->DrawLine(x, y0, x, y0 - t.px(3.0));
      detail::drawText(painter, t, scaleLabel, x, y0 - t.px(4.0), formatSpeed(v));
    }
    detail::drawText(painter, t, scaleTitle, x0 - t.px(8.0), rowCentre, "step velocity (m/s)");
  }

  const TextStyle panelTitle{t.axisTitleFontPt, t.text, true, HAlign::Left, VAlign::Bottom};
  for (const Panel* p : {&before_, &after_}) {
    if (!shown(p->which) || !p->laidOut) continue;
    const std::string label =
        p->which == StepPanel::Before ? "Before alignment" : "After alignment on the key step";
    detail::drawText(painter, t, panelTitle, p->plotRect[0],
                     p->plotRect[1] + p->plotRect[3] + t.px(8.0), label);
  }
}

std::optional<StepPick> StepBarsView::pick(StepPanel which, double x, double y) const {
  if (!shown(which)) return std::nullopt;
  const int rows = static_cast<int>(graph_.takes.size());
  const int row = static_cast<int>(std::lround(rows - 1.0 - y));
  if (row < 0 || row >= rows || std::abs(y - rowY(row)) > 0.5) return std::nullopt;
  const TakeAlignment& take = graph_.takes[static_cast<size_t>(row)];
  const int column = static_cast<int>(std::lround(x));
  if (std::abs(x - column) > 0.5) return std::nullopt;
  for (size_t si = 0; si < take.steps.size(); ++si) {
    const AlignedStep& step = take.steps[si];
    const int sx = which == StepPanel::Before ? step.stepIndex : step.alignedIndex;
    if (sx != column) continue;
    StepPick pick;
    pick.panel = which;
    pick.takeIndex = row;
    pick.take = take.take.name();
    pick.stepIndex = step.stepIndex;
    pick.alignedIndex = step.alignedIndex;
    pick.stepSlot = static_cast<int>(si);
    pick.kept = step.kept;
    pick.isKey = isKeyStep(take, step);
    pick.speedMps = step.speedMps;
    pick.startS = step.startS;
    pick.durationS = step.durationS;
    return pick;
  }
  return std::nullopt;
}

std::optional<std::pair<double, double>> StepBarsView::sceneToChart(StepPanel which, float xPx,
                                                                    float yPx) const {
  if (!shown(which) || !panel(which).laidOut) return std::nullopt;
  // The axes know where they were drawn and what range they show, which stays right when the
  // studio pans or zooms a chart.
  vtkChartXY* chart = panel(which).chart;
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  const float* bx0 = bottom->GetPoint1();
  const float* bx1 = bottom->GetPoint2();
  const float* ly0 = left->GetPoint1();
  const float* ly1 = left->GetPoint2();
  const float spanX = bx1[0] - bx0[0], spanY = ly1[1] - ly0[1];
  if (spanX <= 0.0f || spanY <= 0.0f) return std::nullopt;
  if (xPx < bx0[0] || xPx > bx1[0] || yPx < ly0[1] || yPx > ly1[1]) return std::nullopt;
  const double x =
      bottom->GetMinimum() + (xPx - bx0[0]) / spanX * (bottom->GetMaximum() - bottom->GetMinimum());
  const double y =
      left->GetMinimum() + (yPx - ly0[1]) / spanY * (left->GetMaximum() - left->GetMinimum());
  return std::make_pair(x, y);
}

std::optional<StepPick> StepBarsView::pickAtScene(float xPx, float yPx) const {
  for (StepPanel which : {StepPanel::Before, StepPanel::After}) {
    const auto xy = sceneToChart(which, xPx, yPx);
    if (xy) return pick(which, xy->first, xy->second);
  }
  return std::nullopt;
}

std::optional<std::pair<float, float>> StepBarsView::stepCentreInScene(StepPanel which,
                                                                       int takeIndex,
                                                                       int stepSlot) const {
  if (!shown(which) || !panel(which).laidOut) return std::nullopt;
  if (takeIndex < 0 || takeIndex >= static_cast<int>(graph_.takes.size())) return std::nullopt;
  const TakeAlignment& take = graph_.takes[static_cast<size_t>(takeIndex)];
  if (stepSlot < 0 || stepSlot >= static_cast<int>(take.steps.size())) return std::nullopt;
  const AlignedStep& step = take.steps[static_cast<size_t>(stepSlot)];
  vtkChartXY* chart = panel(which).chart;
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  const double x = which == StepPanel::Before ? step.stepIndex : step.alignedIndex;
  const double y = rowY(takeIndex);
  const float px = static_cast<float>(bottom->GetPoint1()[0] +
                                      (x - bottom->GetMinimum()) /
                                          (bottom->GetMaximum() - bottom->GetMinimum()) *
                                          (bottom->GetPoint2()[0] - bottom->GetPoint1()[0]));
  const float py = static_cast<float>(
      left->GetPoint1()[1] + (y - left->GetMinimum()) / (left->GetMaximum() - left->GetMinimum()) *
                                 (left->GetPoint2()[1] - left->GetPoint1()[1]));
  return std::make_pair(px, py);
}

}  // namespace stepgraph::views
