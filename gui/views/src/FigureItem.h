#pragma once
// The root item of a chart view's scene: on every paint it composes the figure for the scene's
// size at screen density, rasterises it and draws the image (re-composed only when the size or
// the view changed).

#include <vtkContextItem.h>
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace stepgraph::views {
class ChartView;
}

namespace stepgraph::views::detail {

class FigureItem : public vtkContextItem {
 public:
  static FigureItem* New();
  vtkTypeMacro(FigureItem, vtkContextItem)

      void setOwner(ChartView* owner) {
    owner_ = owner;
  }
  /// Forget the cached image (the figure changed).
  void invalidate() { cachedWidth_ = cachedHeight_ = -1; }
  bool Paint(vtkContext2D* painter) override;

 protected:
  FigureItem() = default;
  ~FigureItem() override = default;

 private:
  FigureItem(const FigureItem&) = delete;
  void operator=(const FigureItem&) = delete;
  ChartView* owner_ = nullptr;
  vtkSmartPointer<vtkImageData> image_;
  int cachedWidth_ = -1, cachedHeight_ = -1;
};

}  // namespace stepgraph::views::detail
