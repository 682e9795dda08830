#include "FigureItem.h"

#include <vtkContextScene.h>
#include <vtkObjectFactory.h>

namespace stepgraph::views::detail {

vtkStandardNewMacro(FigureItem);

bool FigureItem::Paint(vtkContext2D* painter) {
  vtkContextScene* scene = GetScene();
  if (scene == nullptr) return false;
  width_ = static_cast<float>(scene->GetSceneWidth());
  height_ = static_cast<float>(scene->GetSceneHeight());
  if (layout) layout(painter, width_, height_);
  const bool painted = PaintChildren(painter);
  if (decorate) decorate(painter, width_, height_);
  return painted;
}

}  // namespace stepgraph::views::detail
