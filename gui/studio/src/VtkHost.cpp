#include "VtkHost.h"

#include <vtkContextInteractorStyle.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <QShowEvent>

#include "stepgraph/views/ChartView.h"
#include "stepgraph/views/View.h"

namespace stepgraph::studio {

VtkHost::VtkHost(views::View& view, QWidget* parent) : QVTKOpenGLNativeWidget(parent), view_(view) {
  setRenderWindow(window_.Get());
  view_.attach(window_);
  vtkRenderWindowInteractor* interactor = window_->GetInteractor();
  if (auto* chart = dynamic_cast<views::ChartView*>(&view_)) {
    vtkNew<vtkContextInteractorStyle> style;
    style->SetScene(chart->scene());
    interactor->SetInteractorStyle(style);
  } else {
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor->SetInteractorStyle(style);
  }
  setMinimumSize(160, 120);
}

VtkHost::~VtkHost() {
  view_.detach();
}

void VtkHost::refresh() {
  view_.update();
  if (isVisible()) window_->Render();
}

void VtkHost::showEvent(QShowEvent* event) {
  QVTKOpenGLNativeWidget::showEvent(event);
  view_.update();
}

}  // namespace stepgraph::studio
