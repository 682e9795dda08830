#pragma once
// Hosts one stepgraph view (the same VTK views `stepgraph render` uses) in a
// QVTKOpenGLNativeWidget: the view's renderer is attached to the widget's render window. Charts
// get VTK's context interactor (pan, zoom) instead of the 3D camera interactor.

#include <QVTKOpenGLNativeWidget.h>
#include <vtkNew.h>
#include <QWidget>

class vtkGenericOpenGLRenderWindow;

namespace stepgraph::views {
class View;
class ChartView;
}  // namespace stepgraph::views

namespace stepgraph::studio {

class VtkHost : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit VtkHost(views::View& view, QWidget* parent = nullptr);
  ~VtkHost() override;

  views::View& view() const { return view_; }
  /// Rebuilds the view if its data changed and renders now (when the widget is visible; a
  /// hidden widget renders when shown).
  void refresh();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  views::View& view_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
};

}  // namespace stepgraph::studio
