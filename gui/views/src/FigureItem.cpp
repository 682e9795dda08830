#include "FigureItem.h"

#include <vtkContext2D.h>
#include <vtkContextScene.h>
#include <vtkObjectFactory.h>

#include <cstring>

#include "Canvas.h"
#include "FigureWriters.h"
#include "stepgraph/views/ChartView.h"

namespace stepgraph::views::detail {

vtkStandardNewMacro(FigureItem);

bool FigureItem::Paint(vtkContext2D* painter) {
  vtkContextScene* scene = GetScene();
  if (scene == nullptr || owner_ == nullptr) return false;
  const int w = scene->GetSceneWidth(), h = scene->GetSceneHeight();
  if (w < 2 || h < 2) return false;
  if (w != cachedWidth_ || h != cachedHeight_ || image_ == nullptr) {
    const double pxPerPt = ChartView::kScreenPxPerPt;
    const figure::Canvas canvas = owner_->compose(w / pxPerPt, h / pxPerPt, pxPerPt);
    const figure::Raster raster = figure::rasterise(canvas, pxPerPt);
    image_ = vtkSmartPointer<vtkImageData>::New();
    image_->SetDimensions(raster.widthPx, raster.heightPx, 1);
    image_->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* out = static_cast<unsigned char*>(image_->GetScalarPointer());
    const size_t row = static_cast<size_t>(raster.widthPx) * 3;
    // VTK images start at the bottom row.
    for (int y = 0; y < raster.heightPx; ++y) {
      std::memcpy(out + static_cast<size_t>(raster.heightPx - 1 - y) * row,
                  raster.rgb.data() + static_cast<size_t>(y) * row, row);
    }
    cachedWidth_ = w;
    cachedHeight_ = h;
  }
  painter->DrawImage(0.0f, 0.0f, image_);
  return true;
}

}  // namespace stepgraph::views::detail
