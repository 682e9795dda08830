#pragma once
// The gait panel (issue 21): the spatiotemporal parameters of the take shown in the 3D view,
// one row per step (the analysis' TakeAnalysis::gait, what gait.csv and `stepgraph inspect
// --gait` print), partial steps greyed. A click on a row asks the window to seek the 3D view
// and the timeline to that step.

#include <QWidget>

#include "stepgraph/analytics/Gait.h"

class QLabel;
class QTableWidget;

namespace stepgraph::studio {

class GaitPanel : public QWidget {
  Q_OBJECT
 public:
  explicit GaitPanel(QWidget* parent = nullptr);

  /// The take's gait, `title` naming it; an empty gait (or a synthesis) shows why there is none.
  void setGait(const TakeGait& gait, const QString& title);
  void clear(const QString& why);
  QTableWidget* table() const { return table_; }
  /// The row of a step index (-1 when the take has no such step).
  int rowOfStep(int stepIndex) const;
  /// Selects a step's row without emitting stepClicked (the timeline moved).
  void showStep(int stepIndex);
  /// Selects the row of the step at an analysis frame (none between steps).
  void showFrame(int frame);

 signals:
  /// A row was clicked: the step's index in the take (Step::index).
  void stepClicked(int stepIndex);

 private:
  QLabel* title_ = nullptr;
  QTableWidget* table_ = nullptr;
  bool quiet_ = false;
  TakeGait gait_;  ///< what the rows show
};

}  // namespace stepgraph::studio
