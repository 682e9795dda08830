#pragma once
// Base of the 2D chart views. A chart figure is laid out and drawn by the views' own layout
// engine in points at its final size (figure::Canvas, a display list); the PNG, PDF and SVG
// writers draw that list, and on screen the view paints it, rasterised at the screen's
// density, into a vtkContextScene in the view's renderer (so the studio hosts it in its
// QVTKOpenGLNativeWidget like any view). One list for every output: a figure looks the same
// on screen, in a PNG and in a PDF.

#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkNew.h>

#include "stepgraph/views/FigureReport.h"
#include "stepgraph/views/View.h"

namespace stepgraph::views {

namespace detail {
class FigureItem;
}
namespace figure {
class Canvas;
}

class ChartView : public View {
 public:
  /// Screen density the figure is laid out for when painted in a scene: 96 px per inch.
  static constexpr double kScreenPxPerPt = 96.0 / 72.0;

  ChartView();
  ~ChartView() override;
  bool isChart() const override { return true; }
  vtkContextScene* scene() const;

  /// Lays out and draws the figure at its final size (points). Records the layout for
  /// picking at `pxPerPt` (the density it will be shown at) and as lastReport().
  figure::Canvas compose(double widthPt, double heightPt, double pxPerPt);
  /// compose() without keeping the drawing: the layout's boxes at that size.
  const FigureReport& layOut(double widthPt, double heightPt, double pxPerPt);
  /// The boxes of the last compose(): every text and the main elements, in points.
  const FigureReport& lastReport() const { return lastReport_; }
  /// A height (inches) that suits the figure at `widthIn`, with the theme's type `fontScale`.
  virtual double preferredHeightIn(double widthIn, double fontScale) const = 0;

 protected:
  /// Draws the figure into `canvas` (its size is the figure's). Subclasses remember the
  /// geometry they need for picking.
  virtual void draw(figure::Canvas& canvas) = 0;
  void rebuild() override;
  /// Applies the theme's background to the renderer.
  void applyBackground();
  /// Scene pixels (origin bottom left) to figure points (origin top left), from the last
  /// compose(); false before the first one.
  bool sceneToPoints(float xPx, float yPx, double& xPt, double& yPt) const;
  bool pointsToScene(double xPt, double yPt, float& xPx, float& yPx) const;

 private:
  friend class detail::FigureItem;
  vtkNew<vtkContextActor> actor_;
  detail::FigureItem* figure_ = nullptr;  ///< owned by the scene
  FigureReport lastReport_;
  double lastPxPerPt_ = 0.0, lastHeightPt_ = 0.0;
};

}  // namespace stepgraph::views
