// The chart views rendered offscreen: picking agrees with what is drawn, highlights and
// overlays add what they should, exports honour size, scale, format and atomicity.
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPlot.h>
#include <vtkStringOutputWindow.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "GuiScenes.h"
#include "GuiTestSupport.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {
namespace {

namespace fs = std::filesystem;
using test::readText;

void collectText(vtkXMLDataElement* element, std::vector<std::string>& out) {
  if (element == nullptr) return;
  if (std::string(element->GetName()) == "text" && element->GetCharacterData()) {
    out.emplace_back(element->GetCharacterData());
  }
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i) {
    collectText(element->GetNestedElement(i), out);
  }
}

/// Every <text> element of an SVG file, parsed as XML.
std::vector<std::string> svgTexts(const fs::path& path) {
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(path.string().c_str());
  EXPECT_NE(root, nullptr) << path << " is not well-formed XML";
  std::vector<std::string> texts;
  if (root == nullptr) return texts;
  EXPECT_STREQ(root->GetName(), "svg");
  collectText(root, texts);
  root->Delete();
  return texts;
}

bool contains(const std::vector<std::string>& texts, const std::string& wanted) {
  for (const std::string& t : texts) {
    if (t.find(wanted) != std::string::npos) return true;
  }
  return false;
}

TEST(StepBarsView, PickInChartCoordinatesFindsEveryStep) {
  StepBarsView view;
  const TransitionGraph graph = test::sampleWalkRunGraph();
  view.setGraph(graph);
  int dropped = 0;
  for (size_t ti = 0; ti < graph.takes.size(); ++ti) {
    const TakeAlignment& take = graph.takes[ti];
    const double y = view.rowY(static_cast<int>(ti));
    for (size_t si = 0; si < take.steps.size(); ++si) {
      const AlignedStep& step = take.steps[si];
      for (StepPanel panel : {StepPanel::Before, StepPanel::After}) {
        const double x = panel == StepPanel::Before ? step.stepIndex : step.alignedIndex;
        const auto pick = view.pick(panel, x + 0.3, y - 0.3);  // off-centre, still inside
        ASSERT_TRUE(pick) << take.take << " step " << step.stepIndex;
        EXPECT_EQ(pick->takeIndex, static_cast<int>(ti));
        EXPECT_EQ(pick->take, take.take);
        EXPECT_EQ(pick->stepSlot, static_cast<int>(si));
        EXPECT_EQ(pick->stepIndex, step.stepIndex);
        EXPECT_EQ(pick->alignedIndex, step.alignedIndex);
        EXPECT_EQ(pick->kept, step.kept);
        EXPECT_EQ(pick->isKey, step.stepIndex == take.keyStepIndex);
        EXPECT_EQ(pick->isKey, step.alignedIndex == 0);
      }
      dropped += step.kept ? 0 : 1;
    }
  }
  EXPECT_GT(dropped, 0) << "the sample must exercise dropped steps";
  EXPECT_FALSE(view.pick(StepPanel::Before, -5.0, 0.0));                      // left of all
  EXPECT_FALSE(view.pick(StepPanel::Before, 0.0, graph.takes.size() + 1.0));  // above all
  EXPECT_FALSE(view.pick(StepPanel::After, 99.0, view.rowY(0)));
}

TEST(StepBarsView, OnlyShownPanelsPick) {
  StepBarsView view;
  view.setGraph(test::sampleWalkRunGraph());
  StepBarsOptions options;
  options.panels = StepPanels::After;
  view.setOptions(options);
  view.update();
  EXPECT_FALSE(view.pick(StepPanel::Before, 0.0, view.rowY(0)));
  EXPECT_TRUE(view.pick(StepPanel::After, 0.0, view.rowY(0)));
}

// A session without a transition graph (the studio's takeStepsGraph): the takes' steps in
// take order, no key step, whatever panels are asked for.
TEST(StepBarsView, UnalignedDrawsTheStepsInTakeOrderWithoutAKeyStep) {
  STEPGRAPH_REQUIRE_DISPLAY();
  TransitionGraph steps = test::sampleWalkRunGraph();
  for (TakeAlignment& take : steps.takes) {
    take.keyStepIndex = -1;
    for (AlignedStep& s : take.steps) s.alignedIndex = s.stepIndex;
  }
  StepBarsView view;
  view.setGraph(steps);
  StepBarsOptions options;
  options.panels = StepPanels::Both;
  options.unaligned = true;
  options.title = "Steps per take";
  view.setOptions(options);
  view.update();
  const AlignedStep& first = steps.takes[0].steps[0];
  const auto pick = view.pick(StepPanel::Before, first.stepIndex, view.rowY(0));
  ASSERT_TRUE(pick);
  EXPECT_FALSE(pick->isKey);
  EXPECT_FALSE(view.pick(StepPanel::After, first.stepIndex, view.rowY(0)));
  const fs::path dir = test::tempDir();
  exportFigure(view, dir / "steps.svg", ExportOptions{});
  const std::vector<std::string> texts = svgTexts(dir / "steps.svg");
  EXPECT_TRUE(contains(texts, "Steps in take order"));
  EXPECT_TRUE(contains(texts, "not aligned"));
  EXPECT_FALSE(contains(texts, "After alignment"));
  EXPECT_FALSE(contains(texts, "key step"));
  EXPECT_FALSE(contains(texts, "kept window"));
  // The same graph aligned again draws both panels and its key steps' legend.
  options.unaligned = false;
  view.setOptions(options);
  view.setGraph(test::sampleWalkRunGraph());
  exportFigure(view, dir / "aligned.svg", ExportOptions{});
  const std::vector<std::string> aligned = svgTexts(dir / "aligned.svg");
  EXPECT_TRUE(contains(aligned, "After alignment"));
  EXPECT_TRUE(contains(aligned, "key step"));
}

TEST(StepBarsView, HighlightByTake) {
  StepBarsView view;
  const TransitionGraph graph = test::sampleWalkRunGraph();
  view.setGraph(graph);
  EXPECT_TRUE(view.setHighlightedTake(graph.takes[5].take));
  EXPECT_EQ(view.highlightedTake(), 5);
  EXPECT_EQ(view.highlightedTakeRef(), graph.takes[5].take);
  EXPECT_FALSE(view.setHighlightedTake(TakeRef{"no such take", false}));
  EXPECT_FALSE(view.highlightedTakeRef());
  EXPECT_EQ(view.highlightedTake(), -1);
  view.setHighlightedTake(99);  // ignored
  EXPECT_EQ(view.highlightedTake(), -1);
}

TEST(StepBarsView, ScenePickMatchesTheDrawnPixels) {
  STEPGRAPH_REQUIRE_DISPLAY();
  StepBarsView view;
  const TransitionGraph graph = test::sampleWalkRunGraph();
  view.setGraph(graph);
  ExportOptions options;
  options.size = {1000, 480};
  options.multiSamples = 0;
  const auto image = renderImage(view, options);
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 1000);
  ASSERT_EQ(dims[1], 480);
  int checked = 0;
  for (StepPanel panel : {StepPanel::Before, StepPanel::After}) {
    for (int ti = 0; ti < static_cast<int>(graph.takes.size()); ++ti) {
      const TakeAlignment& take = graph.takes[static_cast<size_t>(ti)];
      for (int si = 0; si < static_cast<int>(take.steps.size()); ++si) {
        const auto centre = view.stepCentreInScene(panel, ti, si);
        ASSERT_TRUE(centre);
        const auto pick = view.pickAtScene(centre->first, centre->second);
        ASSERT_TRUE(pick) << "nothing picked at the centre of " << take.take << " slot " << si;
        EXPECT_EQ(pick->panel, panel);
        EXPECT_EQ(pick->takeIndex, ti);
        EXPECT_EQ(pick->stepSlot, si);
        // The pixel there has the step's fill on the fixed 0-5 m/s scale (key steps are
        // hatched, steps from or to standing lighter: not a plain fill).
        const AlignedStep& step = take.steps[static_cast<size_t>(si)];
        if (!step.kept || pick->isKey || step.fromRest || step.toRest) continue;
        const int px = static_cast<int>(std::lround(centre->first));
        const int py = static_cast<int>(std::lround(centre->second));
        const auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer(px, py, 0));
        const Rgb expected = Theme::velocityColour(step.speedMps / Theme::kSpeedScaleMaxMps);
        EXPECT_NEAR(rgb[0], expected.r * 255, 3) << take.take << " slot " << si;
        EXPECT_NEAR(rgb[1], expected.g * 255, 3);
        EXPECT_NEAR(rgb[2], expected.b * 255, 3);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 40);
  EXPECT_FALSE(view.pickAtScene(2.0f, 2.0f));  // the margin holds no step
}

TEST(VelocityBandView, LayersFollowTheOptions) {
  VelocityBandView view;
  const TransitionGraph graph = test::sampleWalkRunGraph();
  view.setGraph(graph);
  view.update();
  const int takes = static_cast<int>(graph.takes.size());
  EXPECT_EQ(view.plotCount(), 2 + takes + 1);  // min/max, std, takes, mean
  view.setOverlay(test::sampleOverlay(graph));
  view.update();
  EXPECT_EQ(view.plotCount(), 2 + takes + 1 + 3);  // + linear, requested, achieved
  view.setHighlightedTake(1);
  view.update();
  EXPECT_EQ(view.plotCount(), 2 + takes + 1 + 3);  // the take's line moves to the top
  VelocityBandOptions options;
  options.showTakes = false;
  options.showStd = false;
  options.showLinear = false;
  view.setOptions(options);
  view.update();
  EXPECT_EQ(view.plotCount(), 1 + 1 + 2 + 1);  // min/max, mean, requested + achieved, take
}

TEST(VelocityBandView, CliChartsDefaultToThePagePreset) {
  STEPGRAPH_REQUIRE_DISPLAY();
  // `stepgraph render bands` without a size: the page preset, 7 in wide at 300 dpi.
  const fs::path dir = test::tempDir();
  const TransitionGraph graph = test::sampleWalkRunGraph();
  io::writeLookupTable(test::sampleTable({graph}), dir / "lookup.json");
  const fs::path out = dir / "bands.png";
  const std::string command = std::string("'") + STEPGRAPH_CLI_PATH + "' render bands --table '" +
                              dir.string() + "' --from walk --to run --out '" + out.string() +
                              "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto image = test::readPng(out);
  ASSERT_NE(image, nullptr);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 2100);
  VelocityBandView view;
  view.setGraph(graph);
  EXPECT_EQ(dims[1], static_cast<int>(std::lround(view.preferredHeightIn(7.0, 1.0) * 300)));
  // The density is in the file, so print software places it at 7 in.
  const std::string png = readText(out);
  const auto phys = png.find("pHYs");
  ASSERT_NE(phys, std::string::npos);
  const auto* b = reinterpret_cast<const unsigned char*>(png.data() + phys + 4);
  const unsigned ppm = (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3];
  EXPECT_NEAR(ppm * 0.0254, 300.0, 0.1);
}

/// A graph of a single aligned step, as jump > run is in the shared takes.
TransitionGraph oneStepGraph() {
  TransitionGraph graph;
  graph.origin = "jump";
  graph.target = "run";
  graph.extreme = KeyExtreme::Min;
  const double speeds[] = {1.99, 2.15, 2.39};
  GraphPoint point;
  point.alignedStep = 0;
  point.minMps = 1.99, point.maxMps = 2.39, point.meanMps = 2.18, point.stdMps = 0.16;
  point.count = 3;
  graph.points = {point};
  for (int i = 0; i < 3; ++i) {
    TakeAlignment take;
    take.take = {"jump_run_" + std::to_string(i)};
    AlignedStep step;
    step.speedMps = speeds[i];
    take.steps = {step};
    graph.takes.push_back(take);
  }
  return graph;
}

/// Pixels that differ between two renders of the same size.
int differingPixels(vtkImageData* a, vtkImageData* b) {
  int dims[3];
  a->GetDimensions(dims);
  int count = 0;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const auto* pa = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* pb = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
      count += pa[0] != pb[0] || pa[1] != pb[1] || pa[2] != pb[2];
    }
  }
  return count;
}

TEST(VelocityBandView, OneStepGraphDrawsItsBandWithoutDegenerateLines) {
  STEPGRAPH_REQUIRE_DISPLAY();
  vtkNew<vtkStringOutputWindow> log;
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(log);
  VelocityBandView view;
  view.setGraph(oneStepGraph());
  VelocityBandOptions options;
  options.showLegend = false;
  view.setOptions(options);
  ExportOptions size;
  size.size = {600, 400};
  size.multiSamples = 0;
  const auto withBand = renderImage(view, size);
  options.showMinMax = false;
  options.showStd = false;
  view.setOptions(options);
  const auto withoutBand = renderImage(view, size);
  vtkOutputWindow::SetInstance(previous);
  // The min/max and std bands of the one step are visible: a bar +-0.3 steps wide.
  EXPECT_GT(differingPixels(withBand, withoutBand), 2000);
  // No plot asked VTK to paint a line of one point (it says so on stderr).
  const std::string messages = log->GetOutput();
  EXPECT_EQ(messages.find("<2 points"), std::string::npos) << messages;
  // The band is in the layout as a band, and every one-point profile is a marker.
  options.showMinMax = true;
  options.showLegend = true;
  view.setOptions(options);
  (void)renderImage(view, size);
  bool band = false;
  for (const FigureBox& e : view.lastReport().elements) band |= e.role == "minmax-band";
  EXPECT_TRUE(band);
  const auto labels = view.legendLabels();
  EXPECT_NE(std::find(labels.begin(), labels.end(), "min/max over clips"), labels.end());
}

TEST(VelocityBandView, TakeProfileUsesKeptStepsOnly) {
  const TransitionGraph graph = test::sampleWalkRunGraph();
  for (const TakeAlignment& take : graph.takes) {
    const SpeedProfile p = VelocityBandView::takeProfile(take);
    size_t kept = 0;
    for (const AlignedStep& s : take.steps) kept += s.kept ? 1 : 0;
    EXPECT_EQ(p.alignedStep.size(), kept);
    for (double x : p.alignedStep) {
      EXPECT_GE(x, -graph.stepsBefore);
      EXPECT_LE(x, graph.stepsAfter);
    }
  }
}

TEST(ChartExport, ScaleMultipliesPixelsNotTheLayout) {
  STEPGRAPH_REQUIRE_DISPLAY();
  VelocityBandView view;
  view.setGraph(test::sampleWalkRunGraph());
  ExportOptions options;
  options.size = {640, 360};
  (void)renderImage(view, options);
  const FigureReport once = view.lastReport();
  options.scale = 2.5;
  const auto image = renderImage(view, options);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 1600);
  EXPECT_EQ(dims[1], 900);
  EXPECT_DOUBLE_EQ(view.theme().scale, 1.0) << "export must restore the view's theme";
  // The same figure, only denser: every box in the same place at the same size.
  ASSERT_EQ(view.lastReport().texts.size(), once.texts.size());
  for (size_t i = 0; i < once.texts.size(); ++i) {
    EXPECT_DOUBLE_EQ(view.lastReport().texts[i].xPt, once.texts[i].xPt);
    EXPECT_DOUBLE_EQ(view.lastReport().texts[i].sizePt, once.texts[i].sizePt);
  }
}

TEST(ChartExport, SvgKeepsAxisTitlesAndTakeNamesAsText) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const fs::path dir = test::tempDir();
  const TransitionGraph graph = test::sampleWalkRunGraph();
  VelocityBandView bands;
  bands.setGraph(graph);
  bands.setOverlay(test::sampleOverlay(graph));
  ExportOptions options;
  options.size = {900, 520};
  exportFigure(bands, dir / "bands.svg", options);
  const auto texts = svgTexts(dir / "bands.svg");
  EXPECT_TRUE(contains(texts, "aligned step (key step = 0)"));
  EXPECT_TRUE(contains(texts, "root velocity (m/s)"));
  EXPECT_TRUE(contains(texts, "walk > run: root velocity per aligned step"));
  EXPECT_TRUE(contains(texts, "synthesised"));  // legend entries too
  EXPECT_EQ(readText(dir / "bands.svg").find("<image"), std::string::npos) << "rasterised content";

  StepBarsView bars;
  bars.setGraph(graph);
  exportFigure(bars, dir / "bars.svg", options);
  const auto barTexts = svgTexts(dir / "bars.svg");
  for (const TakeAlignment& take : graph.takes) EXPECT_TRUE(contains(barTexts, take.take.name()));
  EXPECT_TRUE(contains(barTexts, "step index in the take"));
  EXPECT_TRUE(contains(barTexts, "Before alignment"));
}

TEST(ChartExport, PdfUsesFontsNotImages) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const fs::path dir = test::tempDir();
  VelocityBandView view;
  view.setGraph(test::sampleWalkRunGraph());
  exportFigure(view, dir / "bands.pdf", ExportOptions{});
  const std::string pdf = readText(dir / "bands.pdf");
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0u);
  // The font travels with the file (a subset), so no submission check rejects it.
  EXPECT_NE(pdf.find("DejaVuSans"), std::string::npos);
  EXPECT_NE(pdf.find("/FontFile2"), std::string::npos);
  EXPECT_EQ(pdf.find("/Subtype /Image"), std::string::npos) << "text or plots were rasterised";
  // A vector has no pixel density: a scale is refused, not ignored.
  ExportOptions scaled;
  scaled.scale = 3.0;
  EXPECT_THROW(exportFigure(view, dir / "scaled.pdf", scaled), std::invalid_argument);
}

TEST(ChartExport, WritesAtomicallyAndLeavesNoTemporaries) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const fs::path dir = test::tempDir();
  VelocityBandView view;
  view.setGraph(test::sampleWalkRunGraph());
  {
    std::ofstream old(dir / "figure.png");
    old << "old content";
  }
  ExportOptions options;
  options.size = {320, 200};
  exportFigure(view, dir / "figure.png", options);
  exportFigure(view, dir / "figure.svg", options);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"figure.png", "figure.svg"}));
  EXPECT_EQ(readText(dir / "figure.png").substr(1, 3), "PNG");
  // An output folder that cannot exist: a clear error, nothing written.
  { std::ofstream blocker(dir / "file"); }
  EXPECT_THROW(exportFigure(view, dir / "file" / "x.png", options), std::runtime_error);
  EXPECT_THROW(exportFigure(view, dir / "x.gif", options), std::invalid_argument);
}

TEST(ChartExport, DerivedGraphDrawsANoteInsteadOfRows) {
  STEPGRAPH_REQUIRE_DISPLAY();
  TransitionGraph derived = test::sampleWalkRunGraph();
  derived.takes.clear();
  derived.derived = true;
  derived.derivedFrom = "run>walk";
  const fs::path dir = test::tempDir();
  StepBarsView bars;
  bars.setGraph(derived);
  exportFigure(bars, dir / "bars.svg", ExportOptions{});
  EXPECT_TRUE(contains(svgTexts(dir / "bars.svg"), "derived from run>walk"));
  VelocityBandView bands;
  bands.setGraph(derived);
  exportFigure(bands, dir / "bands.svg", ExportOptions{});
  EXPECT_TRUE(contains(svgTexts(dir / "bands.svg"), "derived by inverting run>walk"));
}

}  // namespace
}  // namespace stepgraph::views
