#include "stepgraph/views/View.h"

#include <stdexcept>

#include "stepgraph/views/Display.h"

namespace stepgraph::views {

View::View() = default;

View::~View() {
  detach();
  // Exporting a PDF leaves a reference cycle between the renderer and its context actor
  // (vtkPDFExporter renders the actor through its own device), so a view dropped after a PDF
  // export kept its whole scene alive: 150 KB to 1 MB per export in a loop test. Removing the
  // props breaks the cycle; the renderer and actors are then freed with the view.
  renderer_->RemoveAllViewProps();
}

void View::setTheme(const Theme& theme) {
  theme_ = theme;
  markDirty();
}

void View::attach(vtkRenderWindow* window) {
  if (window == window_) return;
  detach();
  window_ = window;
  if (window_ != nullptr) window_->AddRenderer(renderer_);
}

void View::detach() {
  if (window_ != nullptr) window_->RemoveRenderer(renderer_);
  window_ = nullptr;
}

void View::update() {
  if (!dirty_) return;
  rebuild();
  dirty_ = false;
}

void View::render() {
  requireDisplay("render a view");
  if (window_ == nullptr)
    throw std::logic_error("View::render: the view is not attached to a window");
  update();
  window_->Render();
}

}  // namespace stepgraph::views
