#pragma once
// The two linked charts of the selected transition, each a stepgraph view (the very code that
// `stepgraph render bars|bands` draws with) hosted in a QVTKOpenGLNativeWidget, with the
// options an analyst toggles while looking.

#include <QWidget>
#include <filesystem>
#include <memory>
#include <optional>

#include "stepgraph/views/Export.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/Theme.h"
#include "stepgraph/views/VelocityBandView.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QStackedWidget;

namespace stepgraph::studio {

class VtkHost;

/// Shared shape: a toolbar row, the VTK chart, and a placeholder while nothing is selected.
class ChartPanel : public QWidget {
  Q_OBJECT
 public:
  ChartPanel(std::unique_ptr<views::ChartView> view, const QString& placeholder, QWidget* parent);
  ~ChartPanel() override;

  VtkHost* host() const { return host_; }
  views::ChartView& chart() const { return *chart_; }
  bool hasGraph() const { return hasGraph_; }
  /// What the panel says while it draws nothing (the constructor's text by default; a session
  /// without a transition graph says why there is nothing to draw).
  void setPlaceholder(const QString& text);
  QString placeholder() const;
  void resetPlaceholder() { setPlaceholder(defaultPlaceholder_); }
  /// How much larger than the theme's the chart's type is drawn: 1 up to the size the chart
  /// has in a 1280x800 window, growing with the panel beyond it (up to 1.6), so that a large
  /// window shows larger text rather than 9 px text on a wide canvas.
  double textScale() const { return textScale_; }
  /// The text scale for a chart of `sizePx` on screen (steps of 0.05).
  static double textScaleFor(QSize sizePx);

 protected:
  QWidget* toolbar() const { return toolbar_; }
  void showChart(bool show);
  void refresh();
  void resizeEvent(QResizeEvent* event) override;
  /// After textScale() changed (the view's theme is already the new one).
  virtual void textScaleChanged() {}

 private:
  std::unique_ptr<views::ChartView> chart_;
  QWidget* toolbar_ = nullptr;
  QStackedWidget* stack_ = nullptr;
  QLabel* placeholder_ = nullptr;
  QString defaultPlaceholder_;
  VtkHost* host_ = nullptr;
  bool hasGraph_ = false;
  views::Theme baseTheme_;  ///< the view's theme before the text scale
  double textScale_ = 1.0;
};

/// A ChartPanel over one view of the selected transition (the step bars or the velocity band):
/// what both do with the selection, written once.
template <typename View>
class TransitionChartPanel : public ChartPanel {
 public:
  View& view() const { return *view_; }
  /// nullptr: nothing selected (the placeholder shows).
  void setGraph(const TransitionGraph* graph) {
    graphChanging(graph);
    if (graph == nullptr) {
      showChart(false);
      return;
    }
    view_->setGraph(*graph);
    showChart(true);
    refresh();
  }
  /// Mirrored copies folded into their captures' rows and lines, shown apart, or hidden
  /// (the --mirrors of `stepgraph render`).
  void setMirrorMode(views::MirrorMode mode) {
    auto options = view_->options();
    options.mirrors = mode;
    view_->setOptions(options);
    refresh();
  }
  views::MirrorMode mirrorMode() const { return view_->options().mirrors; }
  /// A take of the graph (TakeAlignment::take); none: no highlight.
  void setHighlightedTake(const std::optional<TakeRef>& take) {
    if (take)
      view_->setHighlightedTake(*take);
    else
      view_->setHighlightedTake(-1);
    refresh();
  }

 protected:
  TransitionChartPanel(std::unique_ptr<View> view, const QString& placeholder, QWidget* parent)
      : ChartPanel(std::move(view), placeholder, parent), view_(static_cast<View*>(&chart())) {}
  /// Before setGraph shows a graph (or none): what a panel resets for a transition's graph.
  virtual void graphChanging(const TransitionGraph* /*graph*/) {}

  View* view_;  ///< owned by ChartPanel
};

class StepBarsPanel : public TransitionChartPanel<views::StepBarsView> {
  Q_OBJECT
 public:
  explicit StepBarsPanel(QWidget* parent = nullptr);
  ~StepBarsPanel() override;

  void setPanels(views::StepPanels panels);
  views::StepPanels panels() const { return view_->options().panels; }
  /// A session without a transition graph: every take's steps in take order (takeStepsGraph),
  /// unaligned (StepBarsOptions::unaligned; the panels box is off). setGraph returns to a
  /// transition's graph, aligned.
  void showTakeSteps(const TransitionGraph& steps);
  bool showsTakeSteps() const { return hasGraph() && view_->options().unaligned; }
  /// Outlines a step of the highlighted take (its index in the take; -1: none).
  void setHighlightedStep(int stepIndex) {
    view_->setHighlightedStep(stepIndex);
    refresh();
  }

 signals:
  /// A step was clicked: the take (TakeAlignment::take) and the step's index in that take.
  void stepClicked(const stepgraph::TakeRef& take, int stepIndex);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::optional<views::StepPick> pickAt(const QPoint& widgetPos) const;
  /// The tooltip of the row under a point: the take's path and participant ("" off the rows).
  QString rowToolTipAt(const QPoint& widgetPos) const;
  void fitLegend();
  void textScaleChanged() override { fitLegend(); }
  void graphChanging(const TransitionGraph* graph) override;

  QComboBox* panelsBox_ = nullptr;
  QCheckBox* colourBox_ = nullptr;
  QPoint pressPos_;
  bool pressed_ = false;
};

class VelocityBandPanel : public TransitionChartPanel<views::VelocityBandView> {
  Q_OBJECT
 public:
  explicit VelocityBandPanel(QWidget* parent = nullptr);
  ~VelocityBandPanel() override;

  void setOverlay(std::optional<views::SynthesisOverlay> overlay);

 private:
  void applyOptions();

  QCheckBox* minMax_ = nullptr;
  QCheckBox* std_ = nullptr;
  QCheckBox* takes_ = nullptr;
  QCheckBox* synthesis_ = nullptr;
  QCheckBox* linear_ = nullptr;
};

}  // namespace stepgraph::studio
