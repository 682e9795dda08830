#pragma once
// The common shape of every view: it owns one vtkRenderer, and a host (an offscreen window for
// export, the studio's QVTKOpenGLNativeWidget window, a test) attaches that renderer to its own
// vtkRenderWindow. Data and theme setters only mark the view dirty; update() rebuilds the VTK
// pipeline once, and render() renders the attached window.

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWeakPointer.h>

#include "stepgraph/views/Theme.h"

namespace stepgraph::views {

class View {
 public:
  View();
  virtual ~View();
  View(const View&) = delete;
  View& operator=(const View&) = delete;

  void setTheme(const Theme& theme);
  const Theme& theme() const { return theme_; }

  /// The view's renderer (add it to any vtkRenderWindow, or use attach()).
  vtkRenderer* renderer() const { return renderer_; }
  /// Moves the view's renderer into `window` (out of the window it was in, if any). Other
  /// renderers of `window` are left alone.
  void attach(vtkRenderWindow* window);
  void detach();
  vtkRenderWindow* window() const { return window_; }

  /// Rebuilds the VTK pipeline when data or theme changed since the last update. Cheap when
  /// nothing changed. Needs no display.
  void update();
  /// update() then Render() of the attached window. Throws DisplayUnavailableError without an
  /// X display and std::logic_error when not attached.
  void render();

  /// True for 2D charts (vector export possible), false for 3D scenes.
  virtual bool isChart() const = 0;

 protected:
  /// Subclasses rebuild here; called by update() when dirty.
  virtual void rebuild() = 0;
  void markDirty() { dirty_ = true; }

 private:
  Theme theme_;
  vtkNew<vtkRenderer> renderer_;
  vtkWeakPointer<vtkRenderWindow> window_;
  bool dirty_ = true;
};

}  // namespace stepgraph::views
