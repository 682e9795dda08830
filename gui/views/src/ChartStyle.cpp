#include "ChartStyle.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace stepgraph::views::detail {

namespace {
unsigned char byte(double c) {
  return static_cast<unsigned char>(std::clamp(c, 0.0, 1.0) * 255.0 + 0.5);
}
}  // namespace

vtkColor4ub toColor(const Rgb& c, double opacity) {
  return vtkColor4ub(byte(c.r), byte(c.g), byte(c.b), byte(opacity));
}

void setPenColour(vtkPen* pen, const Rgb& c, double opacity) {
  pen->SetColor(byte(c.r), byte(c.g), byte(c.b), byte(opacity));
}

void styleText(vtkTextProperty* prop, const Theme& theme, double pt, const Rgb& colour, bool bold) {
  prop->SetFontFamilyAsString(theme.fontFamily.c_str());
  prop->SetFontSize(theme.fontPx(pt));
  prop->SetColor(colour.r, colour.g, colour.b);
  prop->SetOpacity(1.0);
  prop->SetBold(bold ? 1 : 0);
  prop->SetItalic(0);
  prop->SetShadow(0);
}

void styleAxis(vtkAxis* axis, const Theme& theme, const std::string& title) {
  axis->SetTitle(title);
  styleText(axis->GetTitleProperties(), theme, theme.axisTitleFontPt, theme.text, false);
  styleText(axis->GetLabelProperties(), theme, theme.tickLabelFontPt, theme.text, false);
  setPenColour(axis->GetPen(), theme.axis);
  axis->GetPen()->SetWidth(theme.px(theme.axisLineWidthPx));
  setPenColour(axis->GetGridPen(), theme.grid);
  axis->GetGridPen()->SetWidth(theme.px(theme.gridLineWidthPx));
  axis->SetTickLength(theme.px(5.0));
  axis->SetLabelOffset(theme.px(6.0));
  axis->SetMargins(static_cast<int>(theme.px(12.0)), static_cast<int>(theme.px(12.0)));
  axis->SetTitleVisible(!title.empty());
}

void setTicks(vtkAxis* axis, double minimum, double maximum, const std::vector<double>& positions,
              const std::vector<std::string>& labels) {
  vtkNew<vtkDoubleArray> pos;
  for (double p : positions) pos->InsertNextValue(p);
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(minimum, maximum);
  if (labels.empty()) {
    axis->SetNotation(vtkAxis::FIXED_NOTATION);
    axis->SetPrecision(0);
    axis->SetCustomTickPositions(pos);
  } else {
    vtkNew<vtkStringArray> text;
    for (const std::string& l : labels) text->InsertNextValue(l);
    axis->SetCustomTickPositions(pos, text);
  }
}

std::vector<double> integerTicks(int lo, int hi, int maxTicks) {
  std::vector<double> ticks;
  if (hi < lo) return ticks;
  // 64-bit, and the 1-2-5 strides go on past 100, so any int range gives at most maxTicks
  // ticks (the span of INT_MIN..INT_MAX overflowed int, and a stride capped at 100 asked for
  // millions of ticks).
  const long long span = static_cast<long long>(hi) - lo + 1;
  long long stride = 1;
  for (long long decade = 1; span / stride + 1 > std::max(2, maxTicks); decade *= 10) {
    for (long long s : {decade, 2 * decade, 5 * decade}) {
      stride = s;
      if (span / stride + 1 <= std::max(2, maxTicks)) break;
    }
  }
  // Anchor on multiples of the stride so 0 (the key step) is always a tick when in range.
  const long long first = static_cast<long long>(std::ceil(double(lo) / stride)) * stride;
  for (long long t = first; t <= hi; t += stride) ticks.push_back(static_cast<double>(t));
  return ticks;
}

void styleChart(vtkChartXY* chart, const Theme& theme) {
  chart->SetTooltip(nullptr);  // tooltips are for the studio; it installs its own
  chart->GetBackgroundBrush()->SetColor(toColor(theme.panelBackground));
  chart->SetShowLegend(false);
  chart->SetTitle("");
  styleText(chart->GetTitleProperties(), theme, theme.titleFontPt, theme.text, true);
}

void styleLegend(vtkChartLegend* legend, const Theme& theme) {
  styleText(legend->GetLabelProperties(), theme, theme.legendFontPt, theme.text, false);
  legend->SetLabelSize(theme.fontPx(theme.legendFontPt));
  legend->SetSymbolWidth(static_cast<int>(theme.px(28.0)));
  legend->SetPadding(static_cast<int>(theme.px(8.0)));
  legend->GetBrush()->SetColor(255, 255, 255, 235);
  setPenColour(legend->GetPen(), theme.grid.mix(theme.axis, 0.3));
  legend->GetPen()->SetWidth(theme.px(1.0));
}

void applyText(vtkContext2D* painter, const Theme& theme, const TextStyle& style) {
  vtkTextProperty* prop = painter->GetTextProp();
  styleText(prop, theme, style.pt, style.colour, style.bold);
  prop->SetJustification(style.h == HAlign::Left     ? VTK_TEXT_LEFT
                         : style.h == HAlign::Centre ? VTK_TEXT_CENTERED
                                                     : VTK_TEXT_RIGHT);
  prop->SetVerticalJustification(style.v == VAlign::Bottom   ? VTK_TEXT_BOTTOM
                                 : style.v == VAlign::Centre ? VTK_TEXT_CENTERED
                                                             : VTK_TEXT_TOP);
  prop->SetOrientation(style.orientationDeg);
}

vtkVector2f measureText(vtkContext2D* painter, const Theme& theme, const TextStyle& style,
                        const std::string& text) {
  if (text.empty()) return {0.0f, 0.0f};
  applyText(painter, theme, style);
  float bounds[4] = {0, 0, 0, 0};
  painter->ComputeStringBounds(text, bounds);
  return {bounds[2], bounds[3]};
}

void drawText(vtkContext2D* painter, const Theme& theme, const TextStyle& style, float x, float y,
              const std::string& text) {
  if (text.empty()) return;
  applyText(painter, theme, style);
  painter->DrawString(x, y, text);
}

}  // namespace stepgraph::views::detail
