#pragma once
// The root item of a chart figure. On every paint it asks its owner to lay out the panels for
// the current scene size (so figures reflow when a window resizes or an export renders at
// another size), paints the owner's decorations (titles, colour scales, legends drawn by
// hand) and then its children, the vtkChartXY panels.

#include <vtkAbstractContextItem.h>

#include <functional>

class vtkContext2D;

namespace stepgraph::views::detail {

class FigureItem : public vtkAbstractContextItem {
 public:
  static FigureItem* New();
  vtkTypeMacro(FigureItem, vtkAbstractContextItem)

      using PaintFn = std::function<void(vtkContext2D* painter, float widthPx, float heightPx)>;
  /// Called before the children paint: set chart rectangles here.
  PaintFn layout;
  /// Called after the children paint: figure title, colour scales, manual legends.
  PaintFn decorate;

  bool Paint(vtkContext2D* painter) override;
  /// Scene size of the last paint (0 before the first one).
  float lastWidthPx() const { return width_; }
  float lastHeightPx() const { return height_; }

 protected:
  FigureItem() = default;
  ~FigureItem() override = default;

 private:
  FigureItem(const FigureItem&) = delete;
  void operator=(const FigureItem&) = delete;
  float width_ = 0.0f, height_ = 0.0f;
};

}  // namespace stepgraph::views::detail
