#pragma once
// Base of the 2D chart views: a vtkContextScene in the view's renderer (the same arrangement
// vtkContextView makes, but without owning a window, so the studio can put the renderer in its
// QVTKOpenGLNativeWidget). For mouse interaction the host installs a vtkContextInteractorStyle
// on its interactor with SetScene(view.scene()).

#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkNew.h>

#include "stepgraph/views/View.h"

namespace stepgraph::views {

namespace detail {
class FigureItem;
}

class ChartView : public View {
 public:
  ChartView();
  ~ChartView() override;
  bool isChart() const override { return true; }
  vtkContextScene* scene() const;

 protected:
  /// The figure's root item; subclasses add their charts to it and set its layout callbacks.
  detail::FigureItem* figure() const { return figure_; }
  /// Applies the theme's background to the renderer (call from rebuild()).
  void applyBackground();

 private:
  vtkNew<vtkContextActor> actor_;
  detail::FigureItem* figure_ = nullptr;  ///< owned by the scene
};

}  // namespace stepgraph::views
