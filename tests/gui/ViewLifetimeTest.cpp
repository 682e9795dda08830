// Exported views are freed with the view: a PDF export once left a reference cycle between the
// renderer and its context actor, so every chart exported and then dropped (the studio makes
// a view per export) kept its whole scene alive, 150 KB to 1 MB each (docs/reliability.md).
#include <gtest/gtest.h>

#include <vtkContextScene.h>
#include <vtkRenderer.h>
#include <vtkWeakPointer.h>

#include "GuiScenes.h"
#include "GuiTestSupport.h"
#include "TestData.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {
namespace {

template <typename ViewType>
void expectFreedAfterExport(const std::string& extension) {
  const auto dir = test::tempDir();
  vtkWeakPointer<vtkRenderer> renderer;
  vtkWeakPointer<vtkContextScene> scene;
  {
    ViewType view;
    view.setGraph(test::sampleWalkRunGraph());
    ExportOptions options;
    options.size = {400, 300};
    exportFigure(view, dir / ("figure" + extension), options);
    renderer = view.renderer();
    scene = view.scene();
    ASSERT_NE(renderer, nullptr);
  }
  EXPECT_EQ(renderer, nullptr) << extension << ": the view's renderer outlived the view";
  EXPECT_EQ(scene, nullptr) << extension << ": the view's scene outlived the view";
}

TEST(ViewLifetime, ChartsAreFreedAfterEveryKindOfExport) {
  STEPGRAPH_REQUIRE_DISPLAY();
  for (const char* extension : {".pdf", ".svg", ".png"}) {
    expectFreedAfterExport<VelocityBandView>(extension);
    expectFreedAfterExport<StepBarsView>(extension);
  }
}

}  // namespace
}  // namespace stepgraph::views
