// The step bars mark the steps an annotation's contact edit changed (docs/annotations.md,
// docs/user-guide.md): a dark tab in the top-left corner of the step, in both panels, a legend
// entry, and the pick (the studio's tooltip) says so; a graph without edits has none of it.
// Read from the layout report (points at the final size), so no display is needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "GuiScenes.h"
#include "stepgraph/views/FigureReport.h"
#include "stepgraph/views/StepBarsView.h"

namespace stepgraph::views {
namespace {

constexpr const char* kLegend = "edited step (annotations)";

std::vector<FigureBox> elements(const FigureReport& r, const std::string& role) {
  std::vector<FigureBox> out;
  for (const FigureBox& e : r.elements) {
    if (e.role == role) out.push_back(e);
  }
  return out;
}

bool hasText(const FigureReport& r, const std::string& text) {
  return std::any_of(r.texts.begin(), r.texts.end(),
                     [&](const FigureBox& t) { return t.text == text; });
}

const FigureReport& layOut(StepBarsView& bars) {
  const double widthIn = 7.0;
  return bars.layOut(widthIn * 72, bars.preferredHeightIn(widthIn, 1.0) * 72, 300.0 / 72.0);
}

TEST(StepBarsEditedSteps, EditedStepsCarryATabInTheirTopLeftCornerInBothPanels) {
  TransitionGraph graph = test::sampleWalkRunGraph();
  ASSERT_GE(graph.takes.size(), 3u);
  // Two steps of the third take: one kept, one dropped (the mark does not depend on either).
  TakeAlignment& take = graph.takes[2];
  std::vector<size_t> editedSlots;
  for (bool kept : {true, false}) {
    for (size_t i = 0; i < take.steps.size(); ++i) {
      if (take.steps[i].kept == kept && take.steps[i].stepIndex != take.keyStepIndex) {
        take.steps[i].edited = true;
        editedSlots.push_back(i);
        break;
      }
    }
  }
  ASSERT_EQ(editedSlots.size(), 2u) << "the sample take has kept and dropped steps";
  StepBarsView bars;
  bars.setGraph(graph);
  EXPECT_TRUE(bars.anyEdited());
  const FigureReport& r = layOut(bars);

  // One tab per edited step and panel, each in the corner of its step's rectangle and no
  // more than half of it, so the speed colour still shows.
  const std::vector<FigureBox> marks = elements(r, "edited-step");
  ASSERT_EQ(marks.size(), 2 * editedSlots.size());
  std::vector<FigureBox> steps = elements(r, "step");
  for (const FigureBox& d : elements(r, "dropped-step")) steps.push_back(d);
  std::set<std::pair<double, double>> corners;
  for (const FigureBox& mark : marks) {
    EXPECT_EQ(mark.text, take.take.name());
    const auto under = std::find_if(steps.begin(), steps.end(), [&](const FigureBox& s) {
      return s.text == mark.text && std::abs(s.xPt - mark.xPt) < 1e-6 &&
             std::abs(s.yPt - mark.yPt) < 1e-6;
    });
    ASSERT_NE(under, steps.end()) << "a tab at " << mark.xPt << "," << mark.yPt
                                  << " is on no step's corner";
    EXPECT_GT(mark.widthPt, 0.15 * under->widthPt);
    EXPECT_LT(mark.widthPt, 0.5 * under->widthPt);
    EXPECT_GT(mark.heightPt, 0.3 * under->heightPt);
    EXPECT_LE(mark.heightPt, 0.5 * under->heightPt);
    corners.insert({mark.xPt, mark.yPt});
  }
  EXPECT_EQ(corners.size(), marks.size()) << "every tab on its own step";
  // All of them on the edited take's row: one y per panel row.
  std::set<double> rows;
  for (const FigureBox& mark : marks) rows.insert(std::round(mark.yPt * 1000.0));
  EXPECT_EQ(rows.size(), 1u);
  EXPECT_TRUE(hasText(r, kLegend));

  // The pick (the studio's tooltip) tells an edited step from the others.
  const double y = bars.rowY(2);
  for (size_t i = 0; i < take.steps.size(); ++i) {
    const auto pick = bars.pick(StepPanel::Before, take.steps[i].stepIndex, y);
    ASSERT_TRUE(pick.has_value()) << "step slot " << i;
    const bool edited = std::find(editedSlots.begin(), editedSlots.end(), i) != editedSlots.end();
    EXPECT_EQ(pick->edited, edited) << "step slot " << i;
    const auto aligned = bars.pick(StepPanel::After, take.steps[i].alignedIndex, y);
    ASSERT_TRUE(aligned.has_value());
    EXPECT_EQ(aligned->edited, edited);
  }
}

TEST(StepBarsEditedSteps, AGraphWithoutEditsHasNoMarkAndNoLegendEntry) {
  StepBarsView bars;
  bars.setGraph(test::sampleWalkRunGraph());
  EXPECT_FALSE(bars.anyEdited());
  const FigureReport& r = layOut(bars);
  EXPECT_FALSE(elements(r, "step").empty());
  EXPECT_TRUE(elements(r, "edited-step").empty());
  EXPECT_FALSE(hasText(r, kLegend));
}

TEST(StepBarsEditedSteps, AnEditedKeyStepIsMarkedOverItsHatch) {
  TransitionGraph graph = test::sampleWalkRunGraph();
  TakeAlignment& take = graph.takes.front();
  for (AlignedStep& s : take.steps) s.edited = s.stepIndex == take.keyStepIndex;
  StepBarsView bars;
  bars.setGraph(graph);
  const FigureReport& r = layOut(bars);
  const std::vector<FigureBox> marks = elements(r, "edited-step");
  ASSERT_EQ(marks.size(), 2u);
  for (const FigureBox& mark : marks) {
    const std::vector<FigureBox> keys = elements(r, "key-step");
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](const FigureBox& k) {
      return k.text == mark.text && std::abs(k.xPt - mark.xPt) < 1e-6 &&
             std::abs(k.yPt - mark.yPt) < 1e-6;
    }));
  }
}

}  // namespace
}  // namespace stepgraph::views
