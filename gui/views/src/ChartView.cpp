#include "stepgraph/views/ChartView.h"

#include "Canvas.h"
#include "FigureItem.h"

namespace stepgraph::views {

ChartView::ChartView() {
  renderer()->AddActor(actor_);
  // vtkContextView does the same: the scene needs the renderer for sizes and picking.
  actor_->GetScene()->SetRenderer(renderer());
  vtkNew<detail::FigureItem> item;
  item->setOwner(this);
  figure_ = item;
  actor_->GetScene()->AddItem(item);
  applyBackground();
}

ChartView::~ChartView() {
  figure_->setOwner(nullptr);
}

vtkContextScene* ChartView::scene() const {
  return actor_->GetScene();
}

void ChartView::applyBackground() {
  const Rgb& bg = theme().background;
  renderer()->SetBackground(bg.r, bg.g, bg.b);
  renderer()->GradientBackgroundOff();
}

void ChartView::rebuild() {
  applyBackground();
  figure_->invalidate();
}

figure::Canvas ChartView::compose(double widthPt, double heightPt, double pxPerPt) {
  figure::Canvas canvas(widthPt, heightPt, theme().background);
  const figure::FontScope font(theme().chartFont);
  draw(canvas);
  lastReport_ = canvas.report();
  lastPxPerPt_ = pxPerPt;
  lastHeightPt_ = heightPt;
  return canvas;
}

const FigureReport& ChartView::layOut(double widthPt, double heightPt, double pxPerPt) {
  (void)compose(widthPt, heightPt, pxPerPt);
  return lastReport_;
}

bool ChartView::sceneToPoints(float xPx, float yPx, double& xPt, double& yPt) const {
  if (lastPxPerPt_ <= 0.0) return false;
  xPt = xPx / lastPxPerPt_;
  yPt = lastHeightPt_ - yPx / lastPxPerPt_;
  return true;
}

bool ChartView::pointsToScene(double xPt, double yPt, float& xPx, float& yPx) const {
  if (lastPxPerPt_ <= 0.0) return false;
  xPx = static_cast<float>(xPt * lastPxPerPt_);
  yPx = static_cast<float>((lastHeightPt_ - yPt) * lastPxPerPt_);
  return true;
}

}  // namespace stepgraph::views
