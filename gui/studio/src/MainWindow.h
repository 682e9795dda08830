#pragma once
// The studio's main window: session browser, 3D playback, step bars, velocity band and
// synthesis, linked by one selection (a transition, a take, a step). Docks and settings persist
// through QSettings. Every heavy operation (loading, analysis, synthesis) runs off the UI
// thread; the window only shows results.

#include <QMainWindow>
#include <QPointer>
#include <memory>
#include <optional>

#include "Session.h"
#include "StudioArgs.h"
#include "StudioSettings.h"
#include "SynthesisRunner.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace stepgraph::studio {

class PlaybackPanel;
class SessionBrowser;
class SessionJob;
class StepBarsPanel;
class SynthesisPanel;
class VelocityBandPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(bool useSettings = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Session ------------------------------------------------------------------------------
  /// Starts loading (and analysing) a manifest, a folder, or motion files, replacing the
  /// session when done. Returns at once.
  void openInputs(const QStringList& inputs);
  /// Re-runs the analysis of the loaded takes with new options.
  void reanalyse(const AnalysisOptions& options);
  /// Reads an analysis config file (the io reader `stepgraph analyze --config` uses) on top of
  /// the current options and re-runs like Apply and re-run. False, with the io error
  /// ("file:line: ... (expected ...)") in `error` and nothing changed, when the file is bad.
  bool loadAnalysisConfig(const QString& path, QString& error);
  /// The config file last loaded; empty when the options did not come from one.
  QString analysisConfigPath() const { return configPath_; }
  void cancelJob();
  bool busy() const;
  /// Processes events until loading, analysis and synthesis are idle (tests, --screenshot).
  bool waitForIdle(int timeoutMs);
  std::shared_ptr<const Session> session() const { return session_; }
  const AnalysisOptions& analysisOptions() const { return options_; }
  /// The last error of a load or analysis that produced no session (shown in the status bar).
  QString lastError() const { return lastError_; }

  // Selection ----------------------------------------------------------------------------
  bool selectTransition(const QString& origin, const QString& target);
  /// Selects a take; shows its transition (the given one, else its first) in the charts.
  bool selectTake(const QString& take, const QString& origin = {}, const QString& target = {});
  QString selectedOrigin() const { return origin_; }
  QString selectedTarget() const { return target_; }
  QString selectedTake() const { return take_; }
  /// Seeks the 3D view to a step of a take (selecting the take first when needed).
  void seekToStep(const QString& take, int stepIndex);

  // Synthesis ----------------------------------------------------------------------------
  /// Runs the synthesis panel's current request (returns at once).
  void synthesize();
  std::shared_ptr<const SynthesisOutcome> synthesis() const { return synthesis_; }

  // Export (no dialogs: the menu actions ask for the path and call these) ----------------
  enum class Chart { StepBars, VelocityBand };
  void exportChart(Chart chart, const QString& path);
  void exportLookupTable(const QString& path);
  void exportFrame(const QString& path);
  void exportSynthesisBvh(const QString& path);
  void exportSynthesisReport(const QString& path);
  /// What `stepgraph analyze --out DIR` writes: lookup.json, steps.csv, graphs.csv, report.md.
  void exportAnalysisOutputs(const QString& dir);

  // Parts (tests and --screenshot drive them) --------------------------------------------
  SessionBrowser* browser() const { return browser_; }
  PlaybackPanel* playback() const { return playback_; }
  StepBarsPanel* stepBars() const { return bars_; }
  VelocityBandPanel* velocityBand() const { return band_; }
  SynthesisPanel* synthesisPanel() const { return synthPanel_; }
  QDockWidget* dock(const QString& name) const;

  /// Applies --select, --take, --frame, --bars, --follow, --synthesize and --show after the
  /// session of `args.inputs` has loaded (starts loading it).
  void applyStartupArgs(const StudioArgs& args);
  /// The same, synchronously: waits for loading and synthesis. False (with `error` naming what
  /// failed) when no take loaded, the analysis failed, a selection does not exist or the
  /// synthesis failed.
  bool applyArgsAndWait(const StudioArgs& args, QString& error);

  /// The whole window as shown, VTK views included.
  QImage grabWindow();

 signals:
  void sessionChanged();
  void selectionChanged();
  void synthesisChanged();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildDocks();
  void buildActions();
  void buildStatusBar();
  void restoreLayout();
  void saveLayout();
  void resetLayout();
  void updateRecentMenu();
  void updateActions();

  void onSessionLoaded(std::shared_ptr<Session> session);
  void onJobFailed(const QString& message);
  void onJobProgress(const QString& stage, int done, int total);
  void onJobEnded();
  void onSynthesisFinished(std::shared_ptr<const SynthesisOutcome> outcome);
  void showTakeInPlayback(const QString& take);
  void showSynthesisInPlayback();
  void showCharts();
  bool applySelections(const StudioArgs& args, QString& error);

  // Menu handlers (dialogs).
  void openDialog();
  void openFolderDialog();
  void parametersDialog();
  void loadConfigDialog();
  void exportChartDialog(Chart chart);
  void exportTableDialog();
  void exportFrameDialog();
  void exportBvhDialog();
  void exportReportDialog();
  void exportOutputsDialog();
  QString askSavePath(const QString& title, const QString& key, const QString& suggested,
                      const QString& filters);
  void reportError(const QString& what, const QString& message);

  StudioSettings settings_;
  AnalysisOptions options_;
  std::shared_ptr<const Session> session_;
  std::shared_ptr<const SynthesisOutcome> synthesis_;
  QString origin_, target_, take_;
  QString lastError_;
  QString configPath_;   ///< the config file the options came from (named in report.md)
  QString lastBvhPath_;  ///< the synthesis BVH last exported (named in the report)
  bool showingSynthesis_ = false;
  QByteArray defaultState_;

  SessionJob* job_ = nullptr;
  SynthesisRunner* synthRunner_ = nullptr;
  SessionBrowser* browser_ = nullptr;
  PlaybackPanel* playback_ = nullptr;
  StepBarsPanel* bars_ = nullptr;
  VelocityBandPanel* band_ = nullptr;
  SynthesisPanel* synthPanel_ = nullptr;
  QDockWidget* sessionDock_ = nullptr;
  QDockWidget* barsDock_ = nullptr;
  QDockWidget* bandDock_ = nullptr;
  QDockWidget* synthDock_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* status_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QList<QAction*> sessionActions_;    ///< need a session
  QList<QAction*> synthesisActions_;  ///< need a synthesis
  QAction* rerunAction_ = nullptr;
};

}  // namespace stepgraph::studio
