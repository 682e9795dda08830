#pragma once
// The studio's exports as a group of actions: File > Save Lookup Table, File > Export (the two
// charts, the 3D frame, the synthesis' BVH and report, the analysis outputs) and the
// synthesis panel's export buttons. Each asks for a path (remembering the folder per kind),
// writes through the controller or the panel that holds what is exported (so through the
// writers `stepgraph` uses, checked against the session's inputs) and reports where it wrote,
// or why it could not.

#include <QList>
#include <QObject>
#include <QString>

#include <optional>

#include "FigureExportDialog.h"
#include "WindowStatus.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/Figure.h"

class QAction;
class QMenu;

namespace stepgraph::studio {

class PlaybackPanel;
class StepBarsPanel;
class StudioController;
class StudioSettings;
class VelocityBandPanel;

class ExportActions : public QObject {
  Q_OBJECT
 public:
  enum class Chart { StepBars, VelocityBand };

  ExportActions(StudioController* controller, StudioSettings& settings, StepBarsPanel* bars,
                VelocityBandPanel* band, PlaybackPanel* playback, WindowStatus status,
                QObject* parent);

  /// File > Save Lookup Table... (needs a session).
  QAction* saveTable() const { return saveTable_; }
  /// The entries of File > Export, in order (separators between groups).
  void fillExportMenu(QMenu* menu) const;
  /// The synthesis' BVH and report (need a synthesis).
  QAction* exportBvh() const { return exportBvh_; }
  QAction* exportReport() const { return exportReport_; }
  /// Actions that need a session, and those that need a synthesis.
  QList<QAction*> sessionActions() const;
  /// Of sessionActions, those that also need a selected transition graph (the chart figures).
  QList<QAction*> graphActions() const;
  QList<QAction*> synthesisActions() const { return {exportBvh_, exportReport_}; }

  /// Without a dialog (tests, the dialogs): throws on failure.
  /// The chart as `stepgraph render bars|bands` draws it by default (the page preset, the
  /// format from the extension, no selection highlighted), with the chart's drawing options.
  void exportChart(Chart chart, const QString& path) const;
  /// The figure model of a chart as the window shows it (kind, transition, mirrors, panels,
  /// layers): the dialog's starting point. Nothing of the selection.
  views::FigureOptions figureOptions(Chart chart) const;
  /// Renders `options` through views::renderFigure (what `stepgraph render` calls), with the
  /// synthesis overlay when `overlay` (and one of this transition exists).
  void exportFigure(Chart chart, const views::FigureOptions& options, const QString& path,
                    bool overlay) const;
  /// The dialog's context for a chart: options, selection, the paths its command names.
  FigureExportDialog::Context figureContext(Chart chart) const;
  /// At `sizePx`, or at the 3D view's size on screen.
  void exportFrame(const QString& path, std::optional<views::ImageSize> sizePx = {}) const;

  void exportChartDialog(Chart chart);
  void exportTableDialog();
  void exportFrameDialog();
  void exportBvhDialog();
  void exportReportDialog();
  void exportOutputsDialog();

 private:
  QString askSavePath(const QString& title, const QString& key, const QString& suggested,
                      const QString& filters);
  /// Runs an export, reporting "Wrote PATH" or the error.
  template <typename Fn>
  void run(const QString& failure, const QString& path, Fn&& write);

  StudioController* controller_;
  StudioSettings& settings_;
  StepBarsPanel* bars_;
  VelocityBandPanel* band_;
  PlaybackPanel* playback_;
  WindowStatus status_;
  QAction* saveTable_ = nullptr;
  QAction* exportBars_ = nullptr;
  QAction* exportBand_ = nullptr;
  QAction* exportFrame_ = nullptr;
  QAction* exportBvh_ = nullptr;
  QAction* exportReport_ = nullptr;
  QAction* exportOutputs_ = nullptr;
  QString lastTablePath_;   ///< the lookup table last saved (the figure command reads it)
  QString lastReportPath_;  ///< the synthesis report last exported (the command's --overlay)
};

}  // namespace stepgraph::studio
