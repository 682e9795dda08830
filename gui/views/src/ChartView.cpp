#include "stepgraph/views/ChartView.h"

#include "FigureItem.h"

namespace stepgraph::views {

ChartView::ChartView() {
  renderer()->AddActor(actor_);
  // vtkContextView does the same: the scene needs the renderer for sizes and picking.
  actor_->GetScene()->SetRenderer(renderer());
  vtkNew<detail::FigureItem> item;
  figure_ = item;
  actor_->GetScene()->AddItem(item);
  applyBackground();
}

ChartView::~ChartView() = default;

vtkContextScene* ChartView::scene() const {
  return actor_->GetScene();
}

void ChartView::applyBackground() {
  const Rgb& bg = theme().background;
  renderer()->SetBackground(bg.r, bg.g, bg.b);
  renderer()->GradientBackgroundOff();
}

}  // namespace stepgraph::views
