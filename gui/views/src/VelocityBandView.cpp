#include "stepgraph/views/VelocityBandView.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlotArea.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ChartStyle.h"
#include "FigureItem.h"

namespace stepgraph::views {

using detail::HAlign;
using detail::TextStyle;
using detail::VAlign;

namespace {

vtkSmartPointer<vtkTable> makeTable(const std::vector<std::string>& names) {
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const std::string& name : names) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name.c_str());
    table->AddColumn(column);
  }
  return table;
}

vtkSmartPointer<vtkTable> profileTable(const SpeedProfile& profile) {
  auto table = makeTable({"aligned step", "speed"});
  table->SetNumberOfRows(static_cast<vtkIdType>(profile.alignedStep.size()));
  for (size_t i = 0; i < profile.alignedStep.size(); ++i) {
    table->SetValue(static_cast<vtkIdType>(i), 0, profile.alignedStep[i]);
    table->SetValue(static_cast<vtkIdType>(i), 1, profile.speedMps[i]);
  }
  return table;
}

/// A profile as a line, or, with a single point, as a marker: a line needs two points (VTK
/// refuses to paint one with fewer and says so on stderr).
vtkPlotPoints* addLine(vtkChartXY* chart, vtkTable* table, const std::string& label,
                       const Rgb& colour, float widthPx, int lineType, bool legend,
                       const Theme& theme) {
  const bool single = table->GetNumberOfRows() < 2;
  auto* plot =
      vtkPlotPoints::SafeDownCast(chart->AddPlot(single ? vtkChart::POINTS : vtkChart::LINE));
  plot->SetInputData(table, 0, 1);
  plot->SetLabel(label);
  detail::setPenColour(plot->GetPen(), colour);
  plot->GetPen()->SetWidth(widthPx);
  plot->GetPen()->SetLineType(lineType);
  if (single) {
    plot->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    plot->SetMarkerSize(std::max(theme.px(theme.markerSizePx * 0.6), 2.0f * widthPx));
  } else {
    plot->SetMarkerStyle(vtkPlotPoints::NONE);
  }
  plot->SetLegendVisibility(legend);
  plot->SetTooltipLabelFormat("%l: aligned step %x, %y m/s");
  return plot;
}

void addMarkers(vtkPlotPoints* line, const Theme& theme, double sizeFactor = 1.0) {
  line->SetMarkerStyle(vtkPlotPoints::CIRCLE);
  line->SetMarkerSize(theme.px(theme.markerSizePx * sizeFactor));
}

/// Half the width of the band drawn around a graph of one aligned step (a jump's single step):
/// an area needs an extent along x, and a bar this wide reads as "this step's range".
constexpr double kSinglePointHalfWidthSteps = 0.3;

}  // namespace

VelocityBandView::VelocityBandView() {
  chart_ = vtkSmartPointer<vtkChartXY>::New();
  chart_->SetLayoutStrategy(vtkChart::FILL_RECT);
  figure()->AddItem(chart_);
  figure()->layout = [this](vtkContext2D* painter, float w, float h) { layout(painter, w, h); };
  figure()->decorate = [this](vtkContext2D* painter, float w, float h) { decorate(painter, w, h); };
}

VelocityBandView::~VelocityBandView() {
  figure()->layout = nullptr;
  figure()->decorate = nullptr;
}

void VelocityBandView::setGraph(const TransitionGraph& graph) {
  graph_ = graph;
  if (highlighted_ >= static_cast<int>(graph_.takes.size())) highlighted_ = -1;
  markDirty();
}

void VelocityBandView::setOverlay(std::optional<SynthesisOverlay> overlay) {
  overlay_ = std::move(overlay);
  markDirty();
}

void VelocityBandView::setOptions(const VelocityBandOptions& options) {
  options_ = options;
  markDirty();
}

void VelocityBandView::setHighlightedTake(int takeIndex) {
  if (takeIndex < -1 || takeIndex >= static_cast<int>(graph_.takes.size())) return;
  highlighted_ = takeIndex;
  markDirty();
}

bool VelocityBandView::setHighlightedTake(const std::string& take) {
  const int index = findTake(graph_, TakeRef::fromName(take));
  setHighlightedTake(index);
  return index >= 0;
}

int VelocityBandView::plotCount() const {
  return static_cast<int>(chart_->GetNumberOfPlots());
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

void VelocityBandView::rebuild() {
  const Theme& t = theme();
  applyBackground();
  chart_->ClearPlots();
  detail::styleChart(chart_, t);

  double xLo = std::numeric_limits<double>::max(), xHi = std::numeric_limits<double>::lowest();
  double yHi = 0.0;
  const auto extend = [&](double x, double y) {
    xLo = std::min(xLo, x);
    xHi = std::max(xHi, x);
    if (std::isfinite(y)) yHi = std::max(yHi, y);
  };

  // Band table: x, min, max, mean, mean - std, mean + std.
  const std::vector<std::string> columns{"aligned step", "min",        "max",
                                         "mean",         "mean - std", "mean + std"};
  auto band = makeTable(columns);
  auto mean = makeTable(columns);  // the band's points: the band itself is wider for one step
  const auto addRow = [](vtkTable* table, double x, const GraphPoint& p) {
    const vtkIdType row = table->InsertNextBlankRow();
    table->SetValue(row, 0, x);
    table->SetValue(row, 1, p.minMps);
    table->SetValue(row, 2, p.maxMps);
    table->SetValue(row, 3, p.meanMps);
    // The std band is clipped to the min/max band: with few takes mean +/- std can reach past
    // the observed extremes, and a band outside the data would claim speeds never measured.
    table->SetValue(row, 4, std::clamp(p.meanMps - p.stdMps, p.minMps, p.maxMps));
    table->SetValue(row, 5, std::clamp(p.meanMps + p.stdMps, p.minMps, p.maxMps));
  };
  for (const GraphPoint& p : graph_.points) {
    addRow(mean, p.alignedStep, p);
    extend(p.alignedStep, std::max(p.maxMps, p.meanMps));
  }
  if (graph_.points.size() == 1) {
    // One aligned step (a jump > run graph): an area over a single x has no width, so the
    // band becomes a bar of +-kSinglePointHalfWidthSteps around it. Three rows, not two:
    // vtkPlotArea (VTK 9.1) paints a strip only when it has more than four vertices.
    const GraphPoint& p = graph_.points.front();
    addRow(band, p.alignedStep - kSinglePointHalfWidthSteps, p);
    addRow(band, p.alignedStep, p);
    addRow(band, p.alignedStep + kSinglePointHalfWidthSteps, p);
  } else {
    band = mean;
  }
  const bool haveBand = band->GetNumberOfRows() > 0;
  if (haveBand && options_.showMinMax) {
    auto* area = vtkPlotArea::SafeDownCast(chart_->AddPlot(vtkChart::AREA));
    area->SetInputData(band, "aligned step", "min");
    area->SetInputArray(2, "max");
    area->SetColor(t.band.r, t.band.g, t.band.b);
    area->GetBrush()->SetOpacityF(t.bandOpacity);
    area->SetLabel("min/max over takes");
  }
  if (haveBand && options_.showStd) {
    auto* area = vtkPlotArea::SafeDownCast(chart_->AddPlot(vtkChart::AREA));
    area->SetInputData(band, "aligned step", "mean - std");
    area->SetInputArray(2, "mean + std");
    area->SetColor(t.stdBand.r, t.stdBand.g, t.stdBand.b);
    area->GetBrush()->SetOpacityF(t.bandOpacity);
    area->SetLabel("mean +/- 1 std (within min/max)");
  }
  if (options_.showTakes) {
    bool first = true;
    for (size_t i = 0; i < graph_.takes.size(); ++i) {
      if (static_cast<int>(i) == highlighted_) continue;
      const SpeedProfile profile = takeProfile(graph_.takes[i]);
      if (profile.empty()) continue;
      for (size_t k = 0; k < profile.alignedStep.size(); ++k)
        extend(profile.alignedStep[k], profile.speedMps[k]);
      addLine(chart_, profileTable(profile), "takes (" + std::to_string(graph_.takes.size()) + ")",
              t.takeLine, t.px(t.takeLineWidthPx), vtkPen::SOLID_LINE, first, t);
      first = false;
    }
  }
  if (overlay_ && options_.showLinear && !overlay_->linear.empty()) {
    const SpeedProfile& p = overlay_->linear;
    for (size_t k = 0; k < p.alignedStep.size(); ++k) extend(p.alignedStep[k], p.speedMps[k]);
    addLine(chart_, profileTable(p), p.label, t.baseline, t.px(t.overlayLineWidthPx),
            vtkPen::DASH_LINE, true, t);
  }
  if (overlay_ && options_.showRequested && !overlay_->requested.empty()) {
    const SpeedProfile& p = overlay_->requested;
    for (size_t k = 0; k < p.alignedStep.size(); ++k) extend(p.alignedStep[k], p.speedMps[k]);
    addLine(chart_, profileTable(p), p.label, t.requested, t.px(t.overlayLineWidthPx),
            vtkPen::DOT_LINE, true, t);
  }
  if (haveBand && options_.showMean) {
    auto* line =
        addLine(chart_, mean, "mean", t.mean, t.px(t.meanLineWidthPx), vtkPen::SOLID_LINE, true, t);
    line->SetInputData(mean, "aligned step", "mean");
    addMarkers(line, t);
  }
  if (highlighted_ >= 0) {
    const TakeAlignment& take = graph_.takes[static_cast<size_t>(highlighted_)];
    const SpeedProfile profile = takeProfile(take);
    if (!profile.empty()) {
      for (size_t k = 0; k < profile.alignedStep.size(); ++k)
        extend(profile.alignedStep[k], profile.speedMps[k]);
      auto* line = addLine(chart_, profileTable(profile), "take " + take.take.name(), t.highlight,
                           t.px(t.highlightLineWidthPx), vtkPen::SOLID_LINE, true, t);
      addMarkers(line, t, 0.8);
    }
  }
  if (overlay_ && options_.showSynthesis && !overlay_->achieved.empty()) {
    const SpeedProfile& p = overlay_->achieved;
    for (size_t k = 0; k < p.alignedStep.size(); ++k) extend(p.alignedStep[k], p.speedMps[k]);
    auto* line = addLine(chart_, profileTable(p), p.label, t.synthesis, t.px(t.overlayLineWidthPx),
                         vtkPen::SOLID_LINE, true, t);
    line->SetMarkerStyle(vtkPlotPoints::DIAMOND);
    line->SetMarkerSize(t.px(t.markerSizePx * 1.2));
  }

  if (xLo > xHi) xLo = -1, xHi = 1;
  const int lo = static_cast<int>(std::floor(xLo)), hi = static_cast<int>(std::ceil(xHi));
  vtkAxis* bottom = chart_->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart_->GetAxis(vtkAxis::LEFT);
  detail::styleAxis(bottom, t, "aligned step (key step = 0)");
  detail::styleAxis(left, t, "root velocity (m/s)");
  // One step gets room on both sides, so that its bar reads as a bar, not as the whole plot.
  const double xPadSteps = graph_.points.size() == 1 && lo == hi ? 1.0 : 0.35;
  detail::setTicks(bottom, lo - xPadSteps, hi + xPadSteps, detail::integerTicks(lo, hi, 16));
  // Velocity from zero (a standing start is part of the story), rounded up to 0.5 m/s.
  const double top = std::max(0.5, std::ceil(yHi * 1.08 * 2.0) / 2.0);
  // Ticks every 0.25, 0.5 or 1 m/s: about 5 to 10 labels whatever the size or scale.
  const double tickStep = top <= 2.5 ? 0.25 : top <= 5.0 ? 0.5 : 1.0;
  std::vector<double> yTicks;
  for (double v = 0.0; v <= top + 1e-9; v += tickStep) yTicks.push_back(v);
  detail::setTicks(left, 0.0, top, yTicks);
  left->SetPrecision(tickStep < 0.5 ? 2 : 1);
  bottom->SetGridVisible(true);
  left->SetGridVisible(true);
  for (int a : {vtkAxis::TOP, vtkAxis::RIGHT}) chart_->GetAxis(a)->SetVisible(false);

  chart_->SetShowLegend(options_.showLegend && chart_->GetNumberOfPlots() > 0);
  vtkChartLegend* legend = chart_->GetLegend();
  detail::styleLegend(legend, t);
  legend->SetInline(false);
  legend->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  legend->SetVerticalAlignment(vtkChartLegend::TOP);
}

std::string VelocityBandView::subtitle() const {
  std::string text;
  if (graph_.derived) {
    text = "derived by inverting " + graph_.derivedFrom + " (no captured takes)";
  } else {
    text = std::to_string(graph_.takes.size()) + " takes";
  }
  text += ", aligned on the step of ";
  text += graph_.extreme == KeyExtreme::Max ? "maximum" : "minimum";
  text += " root velocity; window " + std::to_string(-graph_.stepsBefore) + ".." +
          std::to_string(graph_.stepsAfter);
  if (overlay_ && !overlay_->description.empty()) text += "; synthesis: " + overlay_->description;
  return text;
}

void VelocityBandView::layout(vtkContext2D* painter, float widthPx, float heightPx) {
  const Theme& t = theme();
  const float pad = t.px(14.0);
  const TextStyle title{t.titleFontPt, t.text, true};
  const TextStyle sub{t.annotationFontPt, t.text.mix(t.background, 0.3)};
  const float top = pad + detail::measureText(painter, t, title, "Mg").GetY() + t.px(6.0) +
                    detail::measureText(painter, t, sub, "Mg").GetY() + pad * 0.5f;
  chart_->SetSize(vtkRectf(pad * 0.5f, pad * 0.5f, std::max(10.0f, widthPx - pad),
                           std::max(10.0f, heightPx - top - pad * 0.5f)));
}

void VelocityBandView::decorate(vtkContext2D* painter, float widthPx, float heightPx) {
  const Theme& t = theme();
  const float pad = t.px(14.0);
  const TextStyle title{t.titleFontPt, t.text, true, HAlign::Left, VAlign::Top};
  const TextStyle sub{t.annotationFontPt, t.text.mix(t.background, 0.3), false, HAlign::Left,
                      VAlign::Top};
  std::string text = options_.title;
  if (text.empty())
    text = graph_.origin + " > " + graph_.target + ": root velocity per aligned step";
  const float y = heightPx - pad;
  detail::drawText(painter, t, title, pad, y, text);
  const float subY = y - detail::measureText(painter, t, title, "Mg").GetY() - t.px(6.0);
  // On a narrow view the synthesis description goes (the legend names the synthesis too),
  // rather than the window being cut mid-word at the edge.
  std::string subText = subtitle();
  if (overlay_ && detail::measureText(painter, t, sub, subText).GetX() > widthPx - 2.0f * pad) {
    subText = subText.substr(0, subText.find("; synthesis: "));
  }
  detail::drawText(painter, t, sub, pad, subY, subText);
}

}  // namespace stepgraph::views
