#pragma once
// The synthesis panel: origin and target from what the lookup table holds, the two velocities
// limited to each action's bounds, the profile, and the result's summary. The panel only
// collects the request; the window runs it (off the UI thread) through the analytics core's
// synthesize(), the same function `stepgraph synth` calls.

#include <QWidget>
#include <optional>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/SynthesisRequest.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTextBrowser;

namespace stepgraph::studio {

class VelocityControl;

class SynthesisPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SynthesisPanel(QWidget* parent = nullptr);

  /// The table to synthesise from (nullptr: disabled). Keeps the chosen pair when it remains.
  void setTable(const LookupTable* table);
  /// Chooses the pair (false when the table has no such graph).
  bool setTransition(const QString& origin, const QString& target);
  /// Sets either velocity (nullopt keeps it). Choosing a new pair resets both to
  /// defaultVelocityMps of its graph.
  void setVelocities(std::optional<double> vFromMps, std::optional<double> vToMps);
  bool setProfile(const QString& name);
  void setBesideNearest(bool on);
  bool besideNearest() const;
  bool liveUpdate() const;

  /// The velocity a newly chosen pair starts from: the graph's first (origin side) or last
  /// (target side) mean step velocity, what the captures measured at that end of the
  /// transition, clamped into that action's bounds.
  static double defaultVelocityMps(const LookupTable& table, const TransitionGraph& graph,
                                   bool originSide);

  /// The request as currently entered (nullopt without a valid pair).
  std::optional<SynthesisRequest> request() const;
  QString origin() const;
  QString target() const;
  VelocityControl* fromControl() const { return from_; }
  VelocityControl* toControl() const { return to_; }

  /// Shows a finished synthesis (summary, export enabled) or an error.
  void showResult(const QString& summaryHtml);
  void showError(const QString& message);
  void setBusy(bool busy);

 signals:
  /// `final` is false while a slider is dragged (a live preview).
  void synthesizeRequested(const SynthesisRequest& request, bool final);
  void besideNearestChanged(bool on);
  void exportBvhRequested();
  void exportReportRequested();

 public slots:
  void synthesize();

 private:
  void fillOrigins();
  void fillTargets();
  void updateBounds();
  void onVelocityChanged(bool final);

  const LookupTable* table_ = nullptr;
  QComboBox* originBox_ = nullptr;
  QComboBox* targetBox_ = nullptr;
  QLabel* pairNote_ = nullptr;
  VelocityControl* from_ = nullptr;
  VelocityControl* to_ = nullptr;
  QComboBox* profileBox_ = nullptr;
  QCheckBox* live_ = nullptr;
  QCheckBox* beside_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* exportBvh_ = nullptr;
  QPushButton* exportReport_ = nullptr;
  QTextBrowser* summary_ = nullptr;
  bool hasResult_ = false;
  QString defaultsOrigin_, defaultsTarget_;  ///< the pair the velocities were last reset for
};

}  // namespace stepgraph::studio
