#include "RectPlot.h"

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>

#include <algorithm>
#include <limits>

namespace stepgraph::views::detail {

vtkStandardNewMacro(RectPlot);

namespace {
unsigned char byte(double c) {
  return static_cast<unsigned char>(std::clamp(c, 0.0, 1.0) * 255.0 + 0.5);
}
}  // namespace

void RectPlot::setRects(std::vector<PlotRect> rects) {
  rects_ = std::move(rects);
  Modified();
}

int RectPlot::rectAt(double x, double y) const {
  for (size_t i = rects_.size(); i-- > 0;) {
    const PlotRect& r = rects_[i];
    if (r.pickId < 0) continue;
    if (x >= std::min(r.x0, r.x1) && x <= std::max(r.x0, r.x1) && y >= std::min(r.y0, r.y1) &&
        y <= std::max(r.y0, r.y1)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool RectPlot::Paint(vtkContext2D* painter) {
  if (!GetVisible()) return false;
  for (const PlotRect& r : rects_) {
    if (r.filled) {
      painter->GetBrush()->SetColor(byte(r.fill.r), byte(r.fill.g), byte(r.fill.b), 255);
    } else {
      painter->GetBrush()->SetOpacity(0);
    }
    if (r.outlineWidthPx > 0.0f) {
      painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
      painter->GetPen()->SetColor(byte(r.outline.r), byte(r.outline.g), byte(r.outline.b), 255);
      painter->GetPen()->SetWidth(r.outlineWidthPx);
    } else {
      painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    }
    painter->DrawRect(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
  }
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  return true;
}

bool RectPlot::PaintLegend(vtkContext2D* painter, const vtkRectf& rect, int) {
  if (rects_.empty()) return false;
  const PlotRect& r = rects_.front();
  painter->GetBrush()->SetColor(byte(r.fill.r), byte(r.fill.g), byte(r.fill.b), 255);
  painter->GetPen()->SetLineType(vtkPen::NO_PEN);
  painter->DrawRect(rect[0], rect[1], rect[2], rect[3]);
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  return true;
}

void RectPlot::GetBounds(double bounds[4]) {
  if (rects_.empty()) {
    bounds[0] = bounds[2] = 0.0;
    bounds[1] = bounds[3] = 1.0;
    return;
  }
  bounds[0] = bounds[2] = std::numeric_limits<double>::max();
  bounds[1] = bounds[3] = std::numeric_limits<double>::lowest();
  for (const PlotRect& r : rects_) {
    bounds[0] = std::min({bounds[0], double(r.x0), double(r.x1)});
    bounds[1] = std::max({bounds[1], double(r.x0), double(r.x1)});
    bounds[2] = std::min({bounds[2], double(r.y0), double(r.y1)});
    bounds[3] = std::max({bounds[3], double(r.y0), double(r.y1)});
  }
}

vtkIdType RectPlot::GetNearestPoint(const vtkVector2f& point, const vtkVector2f&,
                                    vtkVector2f* location, vtkIdType* segmentId) {
  const int i = rectAt(point.GetX(), point.GetY());
  if (segmentId) *segmentId = -1;
  if (i < 0) return -1;
  const PlotRect& r = rects_[static_cast<size_t>(i)];
  if (location) location->Set(0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1));
  return i;
}

vtkStdString RectPlot::GetTooltipLabel(const vtkVector2d&, vtkIdType seriesIndex, vtkIdType) {
  if (seriesIndex < 0 || static_cast<size_t>(seriesIndex) >= rects_.size()) return {};
  return rects_[static_cast<size_t>(seriesIndex)].tooltip;
}

}  // namespace stepgraph::views::detail
