#pragma once
// The studio's main window: session browser, 3D playback, step bars, velocity band and
// synthesis panels, laid out in docks and connected to one StudioController, which owns the
// session, the jobs, the selection and the synthesis. The window shows what the controller
// holds and turns user input into controller calls; docks and layout persist through
// QSettings.

#include <QMainWindow>
#include <memory>
#include <vector>

#include "ExportActions.h"
#include "StudioArgs.h"
#include "StudioController.h"
#include "StudioSettings.h"
#include "stepgraph/views/ChartView.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace stepgraph::studio {

class AnnotationActions;
class GaitPanel;
class PlaybackPanel;
class SessionBrowser;
class StepBarsPanel;
class SynthesisPanel;
class VelocityBandPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(bool useSettings = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The state the window shows (session, selection, synthesis, jobs).
  StudioController* controller() const { return controller_; }

  /// Seeks the 3D view to a step of a take (selecting and showing the take first when needed).
  void seekToStep(const TakeRef& take, int stepIndex);
  /// Runs the synthesis panel's current request (returns at once).
  void synthesize();
  /// How both charts draw mirrored copies (View > Mirrored Copies, --mirrors).
  void setMirrorMode(views::MirrorMode mode);
  views::MirrorMode mirrorMode() const;

  // Exports that need a view (ExportActions; the controller has the others) --------------
  using Chart = ExportActions::Chart;
  void exportChart(Chart chart, const QString& path);
  /// The export dialog's figure (File > Export > ... Figure) and its export, without the dialog.
  FigureExportDialog::Context figureContext(Chart chart) const;
  void exportFigure(Chart chart, const views::FigureOptions& options, const QString& path,
                    bool overlay);
  /// At `sizePx` (pixels), or at the 3D view's size on screen.
  void exportFrame(const QString& path, std::optional<views::ImageSize> sizePx = {});

  // Parts (tests and --screenshot drive them) --------------------------------------------
  SessionBrowser* browser() const { return browser_; }
  PlaybackPanel* playback() const { return playback_; }
  StepBarsPanel* stepBars() const { return bars_; }
  VelocityBandPanel* velocityBand() const { return band_; }
  SynthesisPanel* synthesisPanel() const { return synthPanel_; }
  GaitPanel* gaitPanel() const { return gait_; }
  QDockWidget* dock(const QString& name) const;
  /// Whether the 3D view shows the synthesis (rather than a take).
  bool showingSynthesis() const { return showingSynthesis_; }

  /// Applies --select, --take, --frame, --bars, --follow, --synthesize and --show after the
  /// session of `args.inputs` has loaded (starts loading it).
  void applyStartupArgs(const StudioArgs& args);
  /// The same, synchronously: waits for loading and synthesis. False (with `error` naming what
  /// failed) when no take loaded, the analysis failed, a selection does not exist or the
  /// synthesis failed.
  bool applyArgsAndWait(const StudioArgs& args, QString& error);

  /// docs/user-guide.md installed beside the program or in the source tree ("" if neither).
  static QString userGuidePath();
  /// Help > Keyboard Shortcuts: every menu action with a shortcut, read from the menus.
  QString shortcutsHtml() const;

  /// The whole window as shown, VTK views included.
  QImage grabWindow();

  // Annotations (AnnotationActions) ------------------------------------------------------
  /// With unsaved annotation edits, asks whether to save them (Save, Discard, Cancel); false
  /// when the user cancels (or saving failed). True at once without unsaved edits.
  bool confirmUnsavedAnnotations();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  /// The charts' share of the height in the default layout (kept while the user has not
  /// moved the docks): 40 % (at least 330 px), or their minimum for a session without graphs.
  void sizeChartDocks();
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildDocks();
  /// The menus (MainWindowMenus.cpp).
  void buildActions();
  /// Opens inputs after confirmUnsavedAnnotations().
  void openInputs(const QStringList& inputs);
  void buildStatusBar();
  void connectController();
  void restoreLayout();
  void saveLayout();
  void resetLayout();
  void updateRecentMenu();
  void updateActions();

  // What the controller's signals change.
  void showSession();
  /// The chart docks of a session without a transition graph.
  void showWithoutGraphs(const Session& session);
  /// Hides (a session without graphs) or shows again the docks that need a graph.
  void showGraphDocks(bool haveGraphs);
  void showSelection();
  void showSynthesis();
  void showTakeInPlayback(const TakeRef& take);
  void showSynthesisInPlayback();
  void onJobStarted(const QString& what);
  void onJobProgress(const QString& stage, int done, int total);
  void onJobEnded();
  bool applySelections(const StudioArgs& args, QString& error);

  // Menu handlers (dialogs, MainWindowMenus.cpp).
  void openDialog();
  void openFolderDialog();
  void parametersDialog();
  void loadConfigDialog();
  void reportError(const QString& what, const QString& message);

  StudioSettings settings_;
  StudioController* controller_ = nullptr;
  std::optional<TakeRef> shownTake_;  ///< the take in the 3D view (when not the synthesis)
  bool showingSynthesis_ = false;
  QByteArray defaultState_;
  /// The default layout (no saved one restored): the chart docks keep a share of the height.
  bool proportionalDocks_ = true;
  /// The docks a session without a transition graph hid (the velocity band, the synthesis):
  /// shown again by the next session that has one, and in the layout saved on close.
  std::vector<QDockWidget*> hiddenWithoutGraphs_;

  SessionBrowser* browser_ = nullptr;
  PlaybackPanel* playback_ = nullptr;
  StepBarsPanel* bars_ = nullptr;
  VelocityBandPanel* band_ = nullptr;
  SynthesisPanel* synthPanel_ = nullptr;
  GaitPanel* gait_ = nullptr;
  QDockWidget* gaitDock_ = nullptr;
  QDockWidget* sessionDock_ = nullptr;
  QDockWidget* barsDock_ = nullptr;
  QDockWidget* bandDock_ = nullptr;
  QDockWidget* synthDock_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* status_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QActionGroup* mirrorActions_ = nullptr;
  QList<QAction*> sessionActions_;  ///< need a session (besides the exports')
  ExportActions* exports_ = nullptr;
  AnnotationActions* annotations_ = nullptr;
  /// A re-run of the session (an edit) keeps the take shown at its frame.
  std::optional<std::pair<TakeRef, int>> restoreFrame_;
};

}  // namespace stepgraph::studio
