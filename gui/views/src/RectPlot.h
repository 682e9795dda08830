#pragma once
// A vtkPlot that draws arbitrary rectangles in data coordinates, each with its own fill and
// outline. VTK's vtkPlotBar cannot place bars freely per row (the step bars need one rectangle
// per step at (step index, take row)), so the step bars draw through this. It paints through
// vtkContext2D only, so PNG, GL2PS (SVG/PDF) and vtkPDFExporter see the same shapes.

#include <vtkPlot.h>

#include <string>
#include <vector>

#include "stepgraph/views/Theme.h"

namespace stepgraph::views::detail {

struct PlotRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< data coordinates
  Rgb fill;
  bool filled = true;
  Rgb outline;
  float outlineWidthPx = 0.0f;  ///< 0: no outline
  int pickId = -1;              ///< >= 0: reported by pick() and tooltips
  std::string tooltip;
};

class RectPlot : public vtkPlot {
 public:
  static RectPlot* New();
  vtkTypeMacro(RectPlot, vtkPlot)

      /// Drawn in order: later rectangles paint over earlier ones.
      void setRects(std::vector<PlotRect> rects);
  const std::vector<PlotRect>& rects() const { return rects_; }
  /// Index into rects() of the topmost pickable rectangle containing (x, y), or -1.
  int rectAt(double x, double y) const;

  bool Paint(vtkContext2D* painter) override;
  bool PaintLegend(vtkContext2D* painter, const vtkRectf& rect, int legendIndex) override;
  void GetBounds(double bounds[4]) override;
  vtkIdType GetNearestPoint(const vtkVector2f& point, const vtkVector2f& tolerance,
                            vtkVector2f* location, vtkIdType* segmentId) override;
  using vtkPlot::GetNearestPoint;
  vtkStdString GetTooltipLabel(const vtkVector2d& plotPos, vtkIdType seriesIndex,
                               vtkIdType segmentIndex) override;

 protected:
  RectPlot() = default;
  ~RectPlot() override = default;

 private:
  RectPlot(const RectPlot&) = delete;
  void operator=(const RectPlot&) = delete;
  std::vector<PlotRect> rects_;
};

}  // namespace stepgraph::views::detail
