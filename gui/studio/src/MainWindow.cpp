#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDebug>
#include <QDesktopServices>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <functional>

#include "AnalysisDialog.h"
#include "ChartPanels.h"
#include "PlaybackPanel.h"
#include "SessionBrowser.h"
#include "SynthesisPanel.h"
#include "SynthesisSummary.h"
#include "Timeline.h"
#include "VtkHost.h"

namespace stepgraph::studio {

namespace {

constexpr int kLayoutVersion = 2;  // 2: the chart docks hold scroll areas
constexpr int kSessionMinWidthPx = 230;
constexpr QSize kBarsMinSizePx{460, 250};
constexpr QSize kBandMinSizePx{380, 250};

QDockWidget* makeDock(const QString& title, const QString& name, QWidget* content,
                      QMainWindow* window) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);  // saveState() keys docks by object name
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  return dock;
}

/// `content` in a scroll area that scrolls once the dock is smaller than `minimum`: below the
/// size at which a chart's labels or the session tree still read, the panel scrolls rather
/// than squeezing them into an unreadable strip.
QScrollArea* scrolling(QWidget* content, QSize minimum, QWidget* parent) {
  auto* area = new QScrollArea(parent);
  // Never below what the content's own controls need (a toolbar row).
  content->setMinimumSize(minimum.expandedTo(content->minimumSizeHint()));
  area->setWidget(content);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  return area;
}

QString stdToQ(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

MainWindow::MainWindow(bool useSettings, QWidget* parent)
    : QMainWindow(parent), settings_(useSettings) {
  setObjectName("stepgraphStudio");
  setWindowTitle(tr("stepgraph studio"));
  setAcceptDrops(true);
  setDockNestingEnabled(true);

  controller_ = new StudioController(settings_, this);
  playback_ = new PlaybackPanel(this);
  setCentralWidget(playback_);
  buildDocks();
  buildStatusBar();
  buildActions();
  connectController();
  connectAnnotations();

  resize(1440, 900);
  defaultState_ = saveState(kLayoutVersion);
  restoreLayout();
  updateActions();
}

MainWindow::~MainWindow() = default;

// ---------------------------------------------------------------------------------------------
// Construction

void MainWindow::buildDocks() {
  // Minimum sizes (px at 96 dpi): the session tree shows a transition's name and status; the
  // charts keep 9 px labels and their panel titles whole (tests/gui/studio: the layout test
  // at 1024x700, 1280x800 and 1920x1080).
  browser_ = new SessionBrowser(this);
  browser_->setMinimumWidth(kSessionMinWidthPx);
  sessionDock_ = makeDock(tr("Session"), "sessionDock", browser_, this);
  addDockWidget(Qt::LeftDockWidgetArea, sessionDock_);

  bars_ = new StepBarsPanel(this);
  barsDock_ = makeDock(tr("Step bars (click a step to seek the 3D view)"), "barsDock",
                       scrolling(bars_, kBarsMinSizePx, this), this);
  barsDock_->toggleViewAction()->setText(tr("Step bars"));
  addDockWidget(Qt::BottomDockWidgetArea, barsDock_);

  band_ = new VelocityBandPanel(this);
  bandDock_ =
      makeDock(tr("Velocity band"), "bandDock", scrolling(band_, kBandMinSizePx, this), this);
  splitDockWidget(barsDock_, bandDock_, Qt::Horizontal);

  synthPanel_ = new SynthesisPanel(this);
  // Scrolls rather than squeezes its controls on a short window.
  auto* synthScroll = new QScrollArea(this);
  synthScroll->setWidget(synthPanel_);
  synthScroll->setWidgetResizable(true);
  synthScroll->setFrameShape(QFrame::NoFrame);
  synthScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  synthScroll->setMinimumWidth(synthPanel_->minimumSizeHint().width() +
                               synthScroll->verticalScrollBar()->sizeHint().width());
  synthDock_ = makeDock(tr("Synthesis"), "synthesisDock", synthScroll, this);
  addDockWidget(Qt::RightDockWidgetArea, synthDock_);

  // The charts span the whole width (they need it more than the side panels need height),
  // the step bars (two panels) wider than the band.
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
  resizeDocks({sessionDock_, synthDock_}, {360, 330}, Qt::Horizontal);
  resizeDocks({barsDock_, bandDock_}, {3000, 2000}, Qt::Horizontal);
  resizeDocks({barsDock_}, {330}, Qt::Vertical);

  connect(browser_, &SessionBrowser::transitionSelected, controller_,
          &StudioController::selectTransition);
  connect(browser_, &SessionBrowser::takeSelected, this,
          [this](const QString& take, const QString& o, const QString& t) {
            controller_->selectTake(TakeRef::fromName(take.toStdString()), o, t);
          });
  connect(bars_, &StepBarsPanel::stepClicked, this, [this](const QString& take, int step) {
    seekToStep(TakeRef::fromName(take.toStdString()), step);
  });
  connect(synthPanel_, &SynthesisPanel::synthesizeRequested, controller_,
          &StudioController::requestSynthesis);
  connect(synthPanel_, &SynthesisPanel::besideNearestChanged, this, [this] {
    if (showingSynthesis_) showSynthesisInPlayback();
  });
  connect(synthPanel_, &SynthesisPanel::exportBvhRequested, this, &MainWindow::exportBvhDialog);
  connect(synthPanel_, &SynthesisPanel::exportReportRequested, this,
          &MainWindow::exportReportDialog);
}

void MainWindow::buildStatusBar() {
  status_ = new QLabel(this);
  status_->setObjectName("statusText");
  progress_ = new QProgressBar(this);
  progress_->setObjectName("jobProgress");
  progress_->setMaximumWidth(260);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName("cancelButton");
  cancel_->hide();
  connect(cancel_, &QPushButton::clicked, controller_, &StudioController::cancelJob);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  status_->setText(tr("Open a manifest, a folder or motion files to start."));
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, &MainWindow::openDialog);
  open->setShortcut(QKeySequence::Open);
  open->setStatusTip(tr("Open a manifest (.tsv) or motion files (.bvh, .amc)"));
  QAction* openFolder = file->addAction(tr("Open &Folder..."), this, &MainWindow::openFolderDialog);
  openFolder->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  updateRecentMenu();
  file->addSeparator();
  QAction* params =
      file->addAction(tr("Analysis &Parameters..."), this, &MainWindow::parametersDialog);
  params->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
  file->addAction(tr("&Load Analysis Config..."), this, &MainWindow::loadConfigDialog);
  QAction* rerun = file->addAction(tr("Re-run &Analysis"), this, [this] {
    controller_->reanalyse(controller_->analysisOptions());
  });
  rerun->setShortcut(QKeySequence::Refresh);
  sessionActions_ << rerun;
  file->addSeparator();
  QAction* save =
      file->addAction(tr("&Save Lookup Table..."), this, &MainWindow::exportTableDialog);
  save->setShortcut(QKeySequence::Save);
  sessionActions_ << save;
  buildAnnotationFileActions(file);
  QMenu* exportMenu = file->addMenu(tr("&Export"));
  QAction* exportBars = exportMenu->addAction(tr("Step Bars Chart (PNG, SVG, PDF)..."), this,
                                              [this] { exportChartDialog(Chart::StepBars); });
  QAction* exportBand = exportMenu->addAction(tr("Velocity Band Chart (PNG, SVG, PDF)..."), this,
                                              [this] { exportChartDialog(Chart::VelocityBand); });
  QAction* exportFrameAction =
      exportMenu->addAction(tr("Current 3D Frame (PNG)..."), this, &MainWindow::exportFrameDialog);
  exportMenu->addSeparator();
  QAction* exportBvh =
      exportMenu->addAction(tr("Synthesised Motion (BVH)..."), this, &MainWindow::exportBvhDialog);
  QAction* exportReport = exportMenu->addAction(tr("Synthesis Report (JSON)..."), this,
                                                &MainWindow::exportReportDialog);
  QAction* exportOutputs = exportMenu->addAction(
      tr("Analysis Outputs (lookup.json, steps.csv, graphs.csv, gait.csv, report.md)..."), this,
      &MainWindow::exportOutputsDialog);
  sessionActions_ << exportBars << exportBand << exportFrameAction << exportOutputs;
  synthesisActions_ << exportBvh << exportReport;
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  buildEditMenu();
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : {sessionDock_, barsDock_, bandDock_, synthDock_})
    viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addSeparator();
  // One choice for both charts, as --mirrors is one flag for both figures of the CLI.
  QMenu* mirrors = viewMenu_->addMenu(tr("&Mirrored Copies"));
  mirrors->setObjectName("mirrorsMenu");
  auto* mirrorGroup = new QActionGroup(this);
  for (const auto& [text, mode] :
       {std::pair{tr("&Folded into Their Captures"), views::MirrorMode::Merge},
        std::pair{tr("&Shown Apart"), views::MirrorMode::Show},
        std::pair{tr("&Hidden"), views::MirrorMode::Hide}}) {
    QAction* action = mirrors->addAction(text);
    action->setCheckable(true);
    action->setChecked(mode == bars_->mirrorMode());
    action->setData(static_cast<int>(mode));
    mirrorGroup->addAction(action);
    connect(action, &QAction::triggered, this, [this, m = mode] { setMirrorMode(m); });
  }
  mirrorActions_ = mirrorGroup;
  viewMenu_->addSeparator();
  viewMenu_->addAction(tr("&Reset Layout"), this, &MainWindow::resetLayout);

  QMenu* play = menuBar()->addMenu(tr("&Playback"));
  Timeline* timeline = playback_->timeline();
  // Window-wide shortcuts: the keys work whichever panel has focus (text fields keep their
  // own editing keys through Qt's shortcut override).
  auto addPlay = [this, play](const QString& text, const QKeySequence& key, auto slot) {
    QAction* action = play->addAction(text, this, slot);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
    return action;
  };
  addPlay(tr("Play / Pause"), QKeySequence(Qt::Key_Space), [timeline] { timeline->togglePlay(); });
  addPlay(tr("Previous Frame"), QKeySequence(Qt::Key_Left),
          [timeline] { timeline->stepBackward(); });
  addPlay(tr("Next Frame"), QKeySequence(Qt::Key_Right), [timeline] { timeline->stepForward(); });
  addPlay(tr("First Frame"), QKeySequence(Qt::Key_Home), [timeline] { timeline->goFirst(); });
  addPlay(tr("Last Frame"), QKeySequence(Qt::Key_End), [timeline] { timeline->goLast(); });
  play->addSeparator();
  addPlay(tr("Slower"), QKeySequence(Qt::Key_BracketLeft), [timeline] { timeline->slower(); });
  addPlay(tr("Faster"), QKeySequence(Qt::Key_BracketRight), [timeline] { timeline->faster(); });
  QAction* follow = play->addAction(tr("Camera Follows Root"));
  follow->setObjectName("followRootAction");
  follow->setCheckable(true);
  follow->setChecked(playback_->followRoot());
  // One setting, two controls: the menu and the panel's check box (and --follow, the saved
  // setting, which set the box) follow each other. setChecked does not re-emit an unchanged
  // state, so the pair does not loop.
  connect(follow, &QAction::toggled, playback_, &PlaybackPanel::setFollowRoot);
  connect(playback_, &PlaybackPanel::followRootChanged, follow, &QAction::setChecked);

  QMenu* synth = menuBar()->addMenu(tr("&Synthesis"));
  QAction* run = synth->addAction(tr("&Synthesize"), this, &MainWindow::synthesize);
  run->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
  sessionActions_ << run;
  synth->addAction(exportBvh);
  synth->addAction(exportReport);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* guide = help->addAction(tr("&User Guide"), this, [this] {
    const QString path = userGuidePath();
    if (path.isEmpty() || !QDesktopServices::openUrl(QUrl::fromLocalFile(path))) {
      QMessageBox::information(
          this, tr("User guide"),
          path.isEmpty() ? tr("The user guide (docs/user-guide.md) is not installed beside this "
                              "program or in its source tree (%1).")
                               .arg(QStringLiteral(STEPGRAPH_SOURCE_DOCS_DIR))
                         : tr("No program opens %1 here; read it in a text editor.").arg(path));
    }
  });
  guide->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&Keyboard Shortcuts"), this, [this] {
    QMessageBox box(this);
    box.setObjectName("shortcutsBox");
    box.setWindowTitle(tr("Keyboard shortcuts"));
    box.setTextFormat(Qt::RichText);
    box.setText(shortcutsHtml());
    box.exec();
  });
  help->addSeparator();
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(
        this, tr("About stepgraph studio"),
        tr("<b>stepgraph studio %1</b><p>Step-based analysis and synthesis of locomotion "
           "transitions, after Mousas, Newbury and Anagnostopoulos, <i>Measuring the Steps: "
           "Generating Action Transitions Between Locomotion Behaviours</i>.</p>"
           "<p>Data shown in the documentation: the CMU Graphics Lab Motion Capture Database "
           "(mocap.cs.cmu.edu), created with funding from NSF EIA-0196217; the Advanced "
           "Computing Center for the Arts and Design (ACCAD) motion capture collection, The "
           "Ohio State University (CC BY 3.0); the Bandai Namco Research Motion Dataset (CC "
           "BY-NC 4.0).</p>")
            .arg(QStringLiteral(STEPGRAPH_VERSION)));
  });
}

QString MainWindow::userGuidePath() {
  const QString besideProgram = QCoreApplication::applicationDirPath() +
                                QStringLiteral("/../share/doc/stepgraph/user-guide.md");
  for (const QString& candidate :
       {besideProgram, QStringLiteral(STEPGRAPH_SOURCE_DOCS_DIR "/user-guide.md")}) {
    if (QFileInfo(candidate).isFile()) return QFileInfo(candidate).canonicalFilePath();
  }
  return {};
}

QString MainWindow::shortcutsHtml() const {
  // Read from the menus themselves, so the list is never out of date.
  QString rows;
  std::function<void(const QMenu*, const QString&)> walk = [&](const QMenu* menu,
                                                               const QString& path) {
    for (const QAction* action : menu->actions()) {
      const QString name = path + action->text().remove(QLatin1Char('&'));
      if (action->menu() != nullptr) {
        walk(action->menu(), name + QStringLiteral(" > "));
      } else if (!action->shortcut().isEmpty()) {
        rows += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(action->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                         name.toHtmlEscaped());
      }
    }
  };
  for (const QAction* top : menuBar()->actions()) {
    if (top->menu() != nullptr) walk(top->menu(), top->text().remove(QLatin1Char('&')) + " > ");
  }
  return tr("<table cellspacing='6'>%1</table><p>In the 3D view: drag to orbit (with the camera "
            "not following the root), scroll to zoom. In the step bars: click a step to seek the "
            "3D view to it; hover a row for its take's path.</p>")
      .arg(rows);
}

void MainWindow::setMirrorMode(views::MirrorMode mode) {
  bars_->setMirrorMode(mode);
  band_->setMirrorMode(mode);
  for (QAction* action : mirrorActions_->actions())
    action->setChecked(action->data().toInt() == static_cast<int>(mode));
}

views::MirrorMode MainWindow::mirrorMode() const {
  return bars_->mirrorMode();
}

void MainWindow::connectController() {
  connect(controller_, &StudioController::jobStarted, this, &MainWindow::onJobStarted);
  connect(controller_, &StudioController::jobProgress, this, &MainWindow::onJobProgress);
  connect(controller_, &StudioController::jobFailed, this, [this](const QString& message) {
    onJobEnded();
    status_->setText(tr("Loading failed: %1").arg(message));
  });
  connect(controller_, &StudioController::jobCancelled, this, [this] {
    onJobEnded();
    status_->setText(tr("Cancelled."));
  });
  connect(controller_, &StudioController::sessionChanged, this, &MainWindow::showSession);
  connect(controller_, &StudioController::selectionChanged, this, &MainWindow::showSelection);
  connect(controller_, &StudioController::synthesisChanged, this, &MainWindow::showSynthesis);
  connect(controller_, &StudioController::synthesisStarted, this,
          [this] { synthPanel_->setBusy(true); });
  connect(controller_, &StudioController::synthesisEnded, this,
          [this] { synthPanel_->setBusy(controller_->synthesisRunning()); });
  connect(controller_, &StudioController::synthesisFailed, this,
          [this](const QString& message, bool final) {
            synthPanel_->showError(message);
            if (final) status_->setText(tr("Synthesis failed: %1").arg(message));
          });
}

void MainWindow::updateActions() {
  for (QAction* a : sessionActions_) a->setEnabled(controller_->haveTakes());
  for (QAction* a : synthesisActions_) a->setEnabled(controller_->haveSynthesis());
  updateAnnotationActions();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QList<QStringList> sessions = settings_.recentSessions();
  for (const QStringList& inputs : sessions) {
    QString text = inputs.size() == 1
                       ? inputs.front()
                       : tr("%1 and %2 more").arg(inputs.front()).arg(inputs.size() - 1);
    QAction* action = recentMenu_->addAction(text, this, [this, inputs] { openInputs(inputs); });
    action->setToolTip(inputs.join(QLatin1Char('\n')));
  }
  if (sessions.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_->addAction(tr("Clear Recent Sessions"), this, [this] {
    settings_.clearRecentSessions();
    updateRecentMenu();
  });
}

void MainWindow::restoreLayout() {
  if (!settings_.enabled()) return;
  const QByteArray geometry = settings_.value("window/geometry").toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings_.value("window/state").toByteArray();
  if (!state.isEmpty()) restoreState(state, kLayoutVersion);
  playback_->setFollowRoot(settings_.value("playback/follow", true).toBool());
  playback_->timeline()->setLoop(settings_.value("playback/loop", true).toBool());
  playback_->timeline()->setSpeed(settings_.value("playback/speed", 1.0).toDouble());
  const QString panels = settings_.value("bars/panels", "both").toString();
  bars_->setPanels(panels == "before"  ? views::StepPanels::Before
                   : panels == "after" ? views::StepPanels::After
                                       : views::StepPanels::Both);
  synthPanel_->setBesideNearest(settings_.value("synthesis/besideNearest", false).toBool());
}

void MainWindow::saveLayout() {
  if (!settings_.enabled()) return;
  settings_.setValue("window/geometry", saveGeometry());
  settings_.setValue("window/state", saveState(kLayoutVersion));
  settings_.setValue("playback/follow", playback_->followRoot());
  settings_.setValue("playback/loop", playback_->timeline()->loops());
  settings_.setValue("playback/speed", playback_->timeline()->speed());
  const views::StepPanels panels = bars_->panels();
  settings_.setValue("bars/panels", panels == views::StepPanels::Before  ? "before"
                                    : panels == views::StepPanels::After ? "after"
                                                                         : "both");
  settings_.setValue("synthesis/besideNearest", synthPanel_->besideNearest());
}

void MainWindow::resetLayout() {
  restoreState(defaultState_, kLayoutVersion);
  for (QDockWidget* d : {sessionDock_, barsDock_, bandDock_, synthDock_}) d->show();
}

QDockWidget* MainWindow::dock(const QString& name) const {
  if (name == QLatin1String("session")) return sessionDock_;
  if (name == QLatin1String("bars")) return barsDock_;
  if (name == QLatin1String("band")) return bandDock_;
  if (name == QLatin1String("synthesis")) return synthDock_;
  return nullptr;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmUnsavedAnnotations()) {
    event->ignore();
    return;
  }
  controller_->cancelJob();
  saveLayout();
  event->accept();
}

// ---------------------------------------------------------------------------------------------
// Jobs and the session

void MainWindow::onJobStarted(const QString& what) {
  updateRecentMenu();
  status_->setText(what);
  progress_->setRange(0, 0);
  progress_->show();
  cancel_->show();
}

void MainWindow::onJobProgress(const QString& stage, int done, int total) {
  if (total > 0) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    progress_->setFormat(stage + QStringLiteral(" %v/%m"));
  } else {
    progress_->setRange(0, 0);
  }
  status_->setText(stage + QStringLiteral("..."));
}

void MainWindow::onJobEnded() {
  progress_->hide();
  cancel_->hide();
}

void MainWindow::showSession() {
  onJobEnded();
  const std::shared_ptr<const Session> session = controller_->session();
  restoreFrame_.reset();
  if (controller_->sessionRerun() && shownTake_ && !showingSynthesis_)
    restoreFrame_ = std::make_pair(*shownTake_, playback_->timeline()->frame());
  showingSynthesis_ = false;
  shownTake_.reset();
  band_->setOverlay(std::nullopt);
  browser_->setTree(session->tree(), session->title());
  synthPanel_->setTable(&session->table());
  // [*]: the title marks unsaved annotation edits (setWindowModified).
  setWindowTitle(tr("%1[*] - stepgraph studio").arg(session->title()));
  if (!session->analysisError.isEmpty()) {
    status_->setText(tr("Analysis failed: %1").arg(session->analysisError));
  } else {
    status_->setText(
        tr("%1 takes loaded, %2 failed, %3 transition graphs (%4 measured)")
            .arg(session->takes.size())
            .arg(session->failures.size())
            .arg(session->table().graphs.size())
            .arg(std::count_if(session->table().graphs.begin(), session->table().graphs.end(),
                               [](const auto& g) { return !g.second.derived; })));
  }
  playback_->clear();
  bars_->setGraph(nullptr);
  band_->setGraph(nullptr);
  updateActions();
}

// ---------------------------------------------------------------------------------------------
// Selection

void MainWindow::showSelection() {
  const QString origin = controller_->selectedOrigin(), target = controller_->selectedTarget();
  const std::optional<TakeRef> take = controller_->selectedTake();
  if (const TransitionGraph* graph = controller_->selectedGraph()) {
    bars_->setGraph(graph);
    band_->setGraph(graph);
    const std::shared_ptr<const SynthesisOutcome> synthesis = controller_->synthesis();
    if (synthesis && synthesis->overlay && stdToQ(synthesis->request.origin) == origin &&
        stdToQ(synthesis->request.target) == target)
      band_->setOverlay(synthesis->overlay);
    else
      band_->setOverlay(std::nullopt);
    synthPanel_->setTransition(origin, target);
  }
  const std::optional<TakeRef> highlighted = controller_->highlightedTake();
  bars_->setHighlightedTake(highlighted ? highlighted->name() : std::string());
  band_->setHighlightedTake(highlighted ? highlighted->name() : std::string());
  const bool takeInTree = take && browser_->selectTake(stdToQ(take->name()), origin, target);
  if (!takeInTree && !origin.isEmpty()) browser_->selectTransition(origin, target);
  // A newly selected take plays in the 3D view (a click on a step of the shown take seeks).
  if (take && (take != shownTake_ || showingSynthesis_)) showTakeInPlayback(*take);
  updateActions();
}

void MainWindow::showTakeInPlayback(const TakeRef& take) {
  std::optional<PlaybackContent> content = controller_->takePlayback(take);
  if (!content) return;
  PlaybackCharacter character;
  character.motion = std::move(content->motion);
  character.contacts = std::move(content->contacts);
  character.steps = std::move(content->steps);
  character.stepActions = std::move(content->stepActions);
  character.label = content->label;
  character.track = std::move(content->track);
  showingSynthesis_ = false;
  shownTake_ = take;
  playback_->setCharacters({character});
  if (restoreFrame_ && restoreFrame_->first == take)
    playback_->timeline()->setFrame(restoreFrame_->second);
  restoreFrame_.reset();
  updateAnnotationActions();
}

void MainWindow::seekToStep(const TakeRef& take, int stepIndex) {
  if (!controller_->session()) return;
  if (take != shownTake_ || showingSynthesis_) {
    if (!controller_->selectTake(take, controller_->selectedOrigin(),
                                 controller_->selectedTarget()))
      return;
    showTakeInPlayback(take);
  }
  playback_->seekToStep(stepIndex);
}

// ---------------------------------------------------------------------------------------------
// Synthesis

void MainWindow::synthesize() {
  synthPanel_->synthesize();
}

void MainWindow::showSynthesis() {
  const std::shared_ptr<const SynthesisOutcome> outcome = controller_->synthesis();
  synthPanel_->showResult(synthesisSummaryHtml(*outcome));
  const QString o = stdToQ(outcome->request.origin), t = stdToQ(outcome->request.target);
  if (o == controller_->selectedOrigin() && t == controller_->selectedTarget())
    band_->setOverlay(outcome->overlay);
  showSynthesisInPlayback();
  // The time goes to the tooltip: screenshots must not depend on it.
  status_->setText(tr("Synthesised %1 > %2: %3 steps, %4 frames")
                       .arg(o, t)
                       .arg(outcome->result->steps.size())
                       .arg(outcome->result->motion.frameCount()));
  status_->setToolTip(tr("computed in %1 ms").arg(outcome->elapsedMs, 0, 'f', 0));
  updateActions();
}

void MainWindow::showSynthesisInPlayback() {
  std::optional<PlaybackContent> content = controller_->synthesisPlayback();
  if (!content) return;
  PlaybackCharacter synth;
  synth.motion = std::move(content->motion);
  synth.contacts = std::move(content->contacts);
  synth.steps = std::move(content->steps);
  synth.stepActions = std::move(content->stepActions);
  synth.label = content->label;
  std::vector<PlaybackCharacter> characters{synth};
  if (synthPanel_->besideNearest() && characters.front().motion->frameCount() > 0) {
    if (std::optional<NearestTakeClip> clip = controller_->nearestTake()) {
      // Only the steps the synthesis follows, so both play the same transition in sync; the
      // playback panel starts it where the synthesis starts, on its heading, one lane aside.
      PlaybackCharacter beside;
      beside.motion = clip->motion;
      beside.label = clip->cropped ? tr("nearest real take: %1 (frames %2-%3)")
                                         .arg(stdToQ(clip->take.name()))
                                         .arg(clip->firstFrame)
                                         .arg(clip->lastFrame)
                                   : tr("nearest real take: %1").arg(stdToQ(clip->take.name()));
      beside.contacts = std::move(clip->contacts);
      characters.push_back(std::move(beside));
    }
  }
  // A new preview of the same synthesis keeps the frame the user is looking at.
  const bool wasShowing = showingSynthesis_;
  showingSynthesis_ = true;
  playback_->setCharacters(std::move(characters), wasShowing);
  updateAnnotationActions();
}

// ---------------------------------------------------------------------------------------------
// Export

void MainWindow::exportChart(Chart chart, const QString& path) {
  ChartPanel* panel =
      chart == Chart::StepBars ? static_cast<ChartPanel*>(bars_) : static_cast<ChartPanel*>(band_);
  if (!panel->hasGraph()) throw std::runtime_error("no transition selected: nothing to export");
  views::ExportOptions options;
  options.size = panel->defaultExportSize();
  panel->exportFigure(path.toStdString(), options);
}

void MainWindow::exportFrame(const QString& path) {
  if (!playback_->hasCharacters()) throw std::runtime_error("nothing shown in the 3D view");
  playback_->exportFramePng(path.toStdString());
}

QString MainWindow::askSavePath(const QString& title, const QString& key, const QString& suggested,
                                const QString& filters) {
  const QString dir = settings_.value("dirs/" + key, QDir::homePath()).toString();
  const QString path =
      QFileDialog::getSaveFileName(this, title, QDir(dir).filePath(suggested), filters);
  if (!path.isEmpty()) settings_.setValue("dirs/" + key, QFileInfo(path).absolutePath());
  return path;
}

void MainWindow::reportError(const QString& what, const QString& message) {
  status_->setText(what + QStringLiteral(": ") + message);
  QMessageBox::warning(this, what, message);
}

template <typename Fn>
void MainWindow::runExport(const QString& failure, const QString& path, Fn&& write) {
  try {
    write();
    status_->setText(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    reportError(failure, QString::fromStdString(e.what()));
  }
}

void MainWindow::exportChartDialog(Chart chart) {
  const QString base = chart == Chart::StepBars ? "bars" : "bands";
  const QString name = QStringLiteral("%1_%2_%3.svg")
                           .arg(base, controller_->selectedOrigin(), controller_->selectedTarget());
  const QString path =
      askSavePath(tr("Export chart"), "export", name, tr("SVG (*.svg);;PDF (*.pdf);;PNG (*.png)"));
  if (path.isEmpty()) return;
  runExport(tr("Export failed"), path, [&] { exportChart(chart, path); });
}

void MainWindow::exportTableDialog() {
  const QString path =
      askSavePath(tr("Save lookup table"), "table", "lookup.json", tr("Lookup table (*.json)"));
  if (path.isEmpty()) return;
  runExport(tr("Saving the lookup table failed"), path,
            [&] { controller_->exportLookupTable(path); });
}

void MainWindow::exportFrameDialog() {
  const QString name =
      QStringLiteral("frame_%1.png").arg(playback_->timeline()->frame(), 6, 10, QLatin1Char('0'));
  const QString path = askSavePath(tr("Export 3D frame"), "export", name, tr("PNG (*.png)"));
  if (path.isEmpty()) return;
  runExport(tr("Export failed"), path, [&] { exportFrame(path); });
}

void MainWindow::exportBvhDialog() {
  if (!controller_->haveSynthesis()) return;
  const SynthesisRequest& request = controller_->synthesis()->request;
  const QString name =
      QStringLiteral("synth_%1_%2.bvh").arg(stdToQ(request.origin), stdToQ(request.target));
  const QString path =
      askSavePath(tr("Export synthesised motion"), "synthesis", name, tr("BVH (*.bvh)"));
  if (path.isEmpty()) return;
  runExport(tr("Export failed"), path, [&] { controller_->exportSynthesisBvh(path); });
}

void MainWindow::exportReportDialog() {
  if (!controller_->haveSynthesis()) return;
  const SynthesisRequest& request = controller_->synthesis()->request;
  const QString name =
      QStringLiteral("synth_%1_%2.json").arg(stdToQ(request.origin), stdToQ(request.target));
  const QString path =
      askSavePath(tr("Export synthesis report"), "synthesis", name, tr("Report (*.json)"));
  if (path.isEmpty()) return;
  runExport(tr("Export failed"), path, [&] { controller_->exportSynthesisReport(path); });
}

void MainWindow::exportOutputsDialog() {
  const QString start = settings_.value("dirs/outputs", QDir::homePath()).toString();
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export analysis outputs"), start);
  if (dir.isEmpty()) return;
  settings_.setValue("dirs/outputs", dir);
  runExport(tr("Export failed"),
            dir + QStringLiteral("/{lookup.json,steps.csv,graphs.csv,report.md}"),
            [&] { controller_->exportAnalysisOutputs(dir); });
}

// ---------------------------------------------------------------------------------------------
// Opening

void MainWindow::openDialog() {
  const QString dir = settings_.value("dirs/open", QDir::homePath()).toString();
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open session"), dir,
      tr("Sessions and motions (*.tsv *.bvh *.amc);;Manifests (*.tsv);;Motions (*.bvh *.amc);;"
         "All files (*)"));
  if (paths.isEmpty()) return;
  settings_.setValue("dirs/open", QFileInfo(paths.front()).absolutePath());
  openInputs(paths);
}

void MainWindow::openFolderDialog() {
  const QString dir = settings_.value("dirs/open", QDir::homePath()).toString();
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Open folder"), dir);
  if (folder.isEmpty()) return;
  settings_.setValue("dirs/open", folder);
  openInputs({folder});
}

void MainWindow::parametersDialog() {
  AnalysisDialog dialog(controller_->analysisOptions(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  controller_->setEditedOptions(dialog.options());
}

void MainWindow::loadConfigDialog() {
  const QString dir = settings_.value("dirs/config", QDir::homePath()).toString();
  const QString path = QFileDialog::getOpenFileName(this, tr("Load analysis config"), dir,
                                                    tr("Analysis config (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  settings_.setValue("dirs/config", QFileInfo(path).absolutePath());
  QString error;
  if (!controller_->loadAnalysisConfig(path, error))
    reportError(tr("Cannot load the config"), error);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) {
    for (const QUrl& url : event->mimeData()->urls()) {
      if (url.isLocalFile()) {
        event->acceptProposedAction();
        return;
      }
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (url.isLocalFile()) paths << url.toLocalFile();
  }
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  openInputs(paths);
}

// ---------------------------------------------------------------------------------------------
// Command line

bool MainWindow::applySelections(const StudioArgs& args, QString& error) {
  if (!args.barsMode.isEmpty())
    bars_->setPanels(args.barsMode == "before"  ? views::StepPanels::Before
                     : args.barsMode == "after" ? views::StepPanels::After
                                                : views::StepPanels::Both);
  if (!args.follow.isEmpty()) playback_->setFollowRoot(args.follow == "on");
  if (!args.mirrors.isEmpty())
    setMirrorMode(args.mirrors == "show"   ? views::MirrorMode::Show
                  : args.mirrors == "hide" ? views::MirrorMode::Hide
                                           : views::MirrorMode::Merge);
  QString origin, target;
  if (!args.select.isEmpty()) {
    parseTransition(args.select, origin, target);
    if (!controller_->selectTransition(origin, target)) {
      error = tr("--select %1: the session has no such transition").arg(args.select);
      return false;
    }
  }
  if (!args.take.isEmpty() &&
      !controller_->selectTake(TakeRef::fromName(args.take.toStdString()), origin, target)) {
    error = tr("--take %1: the session has no such take").arg(args.take);
    return false;
  }
  if (args.synth) {
    const SynthRequest& s = *args.synth;
    if (!synthPanel_->setTransition(s.origin, s.target)) {
      error = tr("--synthesize: the lookup table has no %1>%2 graph").arg(s.origin, s.target);
      return false;
    }
    synthPanel_->setVelocities(s.vFromMps, s.vToMps);
    if (!s.profile.isEmpty() && !synthPanel_->setProfile(s.profile)) {
      error = tr("--synthesize: unknown profile '%1' (endpoint, literal, linear)").arg(s.profile);
      return false;
    }
    synthPanel_->setBesideNearest(args.besideNearest);
    synthesize();
  } else if (args.besideNearest) {
    synthPanel_->setBesideNearest(true);
  }
  if (!args.raiseDock.isEmpty()) {
    if (QDockWidget* d = dock(args.raiseDock)) {
      d->show();
      d->raise();
    }
  }
  return true;
}

void MainWindow::applyStartupArgs(const StudioArgs& args) {
  if (args.windowSize.isValid()) resize(args.windowSize);
  // A way of drawing, not a selection: it holds from the start, for every session.
  if (!args.mirrors.isEmpty())
    setMirrorMode(args.mirrors == "show"   ? views::MirrorMode::Show
                  : args.mirrors == "hide" ? views::MirrorMode::Hide
                                           : views::MirrorMode::Merge);

  QString configError;
  if (!args.configPath.isEmpty() &&
      !controller_->loadAnalysisConfig(args.configPath, configError)) {
    // The session still opens, with the saved parameters; the box waits for the window.
    QTimer::singleShot(
        0, this, [this, configError] { reportError(tr("Cannot load the config"), configError); });
  }
  if (args.inputs.isEmpty()) return;
  controller_->setAnnotationsSource(args.annotationsPath, args.noAnnotations);
  controller_->openInputs(args.inputs);
  // Selections apply once this session has loaded (a one-shot connection).
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection =
      connect(controller_, &StudioController::sessionChanged, this, [this, args, connection] {
        disconnect(*connection);
        QString error;
        if (!applySelections(args, error)) {
          status_->setText(error);
          return;
        }
        if (args.frame) {
          if (args.synth) {
            controller_->waitForIdle(args.timeoutS * 1000);
          }
          playback_->timeline()->setFrame(*args.frame);
        }
      });
}

bool MainWindow::applyArgsAndWait(const StudioArgs& args, QString& error) {
  if (args.windowSize.isValid()) resize(args.windowSize);
  if (!args.configPath.isEmpty() && !controller_->loadAnalysisConfig(args.configPath, error)) {
    error = tr("--config: %1").arg(error);
    return false;
  }
  controller_->setAnnotationsSource(args.annotationsPath, args.noAnnotations);
  controller_->openInputs(args.inputs);
  const int timeoutMs = args.timeoutS * 1000;
  if (!controller_->waitForIdle(timeoutMs)) {
    error = tr("timed out after %1 s loading the session").arg(args.timeoutS);
    return false;
  }
  const std::shared_ptr<const Session> session = controller_->session();
  if (!session) {
    error = controller_->lastError().isEmpty() ? tr("the session did not load")
                                               : controller_->lastError();
    return false;
  }
  // A session without takes still "loads" (the browser lists what failed), but a picture of
  // it shows nothing asked for: fail, naming what went wrong.
  if (session->takes.empty()) {
    QStringList failed;
    for (const io::LoadFailure& f : session->failures) failed << stdToQ(f.text());
    error = tr("nothing loaded from %1").arg(args.inputs.join(QStringLiteral(", ")));
    if (!failed.isEmpty()) error += QStringLiteral(": ") + failed.join(QStringLiteral("; "));
    return false;
  }
  if (!session->analysisError.isEmpty()) {
    error = tr("the analysis failed: %1").arg(session->analysisError);
    return false;
  }
  // As `stepgraph analyze`: a picture of annotations not all applied would pass for a correct one.
  if (const QStringList problems = controller_->annotationProblems(); !problems.isEmpty()) {
    error = tr("annotations: %1").arg(problems.join(QStringLiteral("; ")));
    return false;
  }
  if (!applySelections(args, error)) return false;
  if (!controller_->waitForIdle(timeoutMs)) {
    error = tr("timed out after %1 s synthesising").arg(args.timeoutS);
    return false;
  }
  if (args.synth && !controller_->haveSynthesis()) {
    const std::shared_ptr<const SynthesisOutcome> outcome = controller_->synthesis();
    error = tr("synthesis failed: %1").arg(outcome ? outcome->error : controller_->lastError());
    return false;
  }
  if (args.frame) playback_->timeline()->setFrame(*args.frame);
  return true;
}

QImage MainWindow::grabWindow() {
  // Render every VTK view now so the grab sees current frames, not stale buffers.
  for (VtkHost* host : findChildren<VtkHost*>()) {
    if (host->isVisible()) host->refresh();
  }
  QApplication::processEvents();
  return grab().toImage();
}

}  // namespace stepgraph::studio
