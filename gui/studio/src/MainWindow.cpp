#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTreeWidget>
#include <QUrl>
#include <algorithm>

#include "AnnotationActions.h"
#include "ChartPanels.h"
#include "ExportActions.h"
#include "GaitPanel.h"
#include "PlaybackPanel.h"
#include "SessionBrowser.h"
#include "SynthesisPanel.h"
#include "SynthesisSummary.h"
#include "TakeStepsGraph.h"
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
  const WindowStatus status(this, status_);
  exports_ = new ExportActions(controller_, settings_, bars_, band_, playback_, status, this);
  annotations_ = new AnnotationActions(
      this, controller_, playback_, browser_,
      [this]() -> std::optional<TakeRef> { return showingSynthesis_ ? std::nullopt : shownTake_; },
      status);
  buildActions();
  connectController();
  connect(synthPanel_, &SynthesisPanel::exportBvhRequested, exports_,
          &ExportActions::exportBvhDialog);
  connect(synthPanel_, &SynthesisPanel::exportReportRequested, exports_,
          &ExportActions::exportReportDialog);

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

  // The gait table of the take shown (View > Gait): hidden at first, so that the default
  // layout (and its screenshots) stays as it was; it floats or docks where the user puts it.
  gait_ = new GaitPanel(this);
  gaitDock_ = makeDock(tr("Gait"), "gaitDock", gait_, this);
  addDockWidget(Qt::RightDockWidgetArea, gaitDock_);
  gaitDock_->hide();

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
          [this](const TakeRef& take, const QString& o, const QString& t) {
            controller_->selectTake(take, o, t);
          });
  connect(bars_, &StepBarsPanel::stepClicked, this, &MainWindow::seekToStep);
  // A gait row seeks the 3D view and the timeline to its step; playing selects the row.
  connect(gait_, &GaitPanel::stepClicked, this, [this](int stepIndex) {
    if (shownTake_ && !showingSynthesis_) seekToStep(*shownTake_, stepIndex);
  });
  connect(playback_->timeline(), &Timeline::frameChanged, gait_, &GaitPanel::showFrame);
  connect(synthPanel_, &SynthesisPanel::synthesizeRequested, controller_,
          &StudioController::requestSynthesis);
  connect(synthPanel_, &SynthesisPanel::besideNearestChanged, this, [this] {
    if (showingSynthesis_) showSynthesisInPlayback();
  });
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
  for (QAction* a : exports_->sessionActions()) a->setEnabled(controller_->haveTakes());
  for (QAction* a : exports_->graphActions())
    a->setEnabled(controller_->haveTakes() && controller_->selectedGraph());
  for (QAction* a : exports_->synthesisActions()) a->setEnabled(controller_->haveSynthesis());
  annotations_->update();
}

void MainWindow::restoreLayout() {
  if (!settings_.enabled()) return;
  const QByteArray geometry = settings_.value("window/geometry").toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings_.value("window/state").toByteArray();
  if (!state.isEmpty()) proportionalDocks_ = !restoreState(state, kLayoutVersion);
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
  // The layout the user chose: what a session without graphs hid is not part of it.
  showGraphDocks(true);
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
  proportionalDocks_ = true;
  for (QDockWidget* d : {sessionDock_, barsDock_, bandDock_, synthDock_}) d->show();
  hiddenWithoutGraphs_.clear();
}

void MainWindow::showGraphDocks(bool haveGraphs) {
  if (haveGraphs) {
    for (QDockWidget* d : hiddenWithoutGraphs_) d->show();
    hiddenWithoutGraphs_.clear();
    return;
  }
  // Neither has anything to do without a transition graph: their room goes to the 3D view
  // and the takes' steps (View > Velocity Band shows the band's note on why it is empty).
  for (QDockWidget* d : {bandDock_, synthDock_}) {
    if (d->isHidden()) continue;
    d->hide();
    hiddenWithoutGraphs_.push_back(d);
  }
}

QDockWidget* MainWindow::dock(const QString& name) const {
  if (name == QLatin1String("session")) return sessionDock_;
  if (name == QLatin1String("bars")) return barsDock_;
  if (name == QLatin1String("band")) return bandDock_;
  if (name == QLatin1String("synthesis")) return synthDock_;
  if (name == QLatin1String("gait")) return gaitDock_;
  return nullptr;
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  sizeChartDocks();
}

void MainWindow::sizeChartDocks() {
  if (!proportionalDocks_) return;
  // A session without a transition graph (lab captures of steady walking) has one chart, the
  // takes' steps (none when no take has a step). The 3D view, what a lab session is looked at
  // for, keeps the larger share: the steps get 30 % of the height (from 200 px; in a short
  // window their panel scrolls rather than squeezing its rows), nothing but the dock's minimum
  // when there are none.
  const std::shared_ptr<const Session> session = controller_->session();
  if (session && session->table().graphs.empty()) {
    constexpr int kTakeStepsMinHeightPx = 200;
    constexpr double kTakeStepsShare = 0.3;
    resizeDocks({barsDock_},
                {bars_->showsTakeSteps()
                     ? std::max(kTakeStepsMinHeightPx, static_cast<int>(height() * kTakeStepsShare))
                     : barsDock_->minimumSizeHint().height()},
                Qt::Vertical);
    return;
  }
  // The charts grow with a tall window (in a 1920x1080 one they kept the 330 px of a small
  // one, and the 3D view took the rest); up to 825 px they keep 330.
  constexpr int kChartsMinHeightPx = 330;
  constexpr double kChartsShare = 0.4;
  resizeDocks({barsDock_},
              {std::max(kChartsMinHeightPx, static_cast<int>(height() * kChartsShare))},
              Qt::Vertical);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!annotations_->confirmUnsaved()) {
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
  browser_->setTree(sessionTree(*session), sessionTitle(*session));
  synthPanel_->setTable(&session->table());
  // [*]: the title marks unsaved annotation edits (setWindowModified).
  setWindowTitle(tr("%1[*] - stepgraph studio").arg(sessionTitle(*session)));
  if (!session->analysisError.empty()) {
    status_->setText(tr("Analysis failed: %1").arg(stdToQ(session->analysisError)));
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
  gait_->clear(tr("Select a take: its steps' gait parameters show here."));
  bars_->setGraph(nullptr);
  band_->setGraph(nullptr);
  bars_->resetPlaceholder();
  band_->resetPlaceholder();
  if (session->table().graphs.empty()) showWithoutGraphs(*session);
  showGraphDocks(!session->table().graphs.empty());
  sizeChartDocks();
  updateActions();
}

void MainWindow::showWithoutGraphs(const Session& session) {
  // No transition graph (lab captures of steady walking, takes no label puts in a transition):
  // the step bars still show each take's steps, and the band says why it is empty rather than
  // leaving a blank panel.
  const TransitionGraph steps = takeStepsGraph(session);
  if (!steps.takes.empty())
    bars_->showTakeSteps(steps);
  else
    bars_->setPlaceholder(
        tr("No steps to show: no take of this session was analysed with a "
           "step (see the session tree for why)."));
  band_->setPlaceholder(
      tr("No transition graph: these takes are not labelled with a transition (a steady walk "
         "has none), so there is no velocity band across aligned steps. The step bars show "
         "each take's steps; View > Gait gives their parameters."));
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
  // The take steps of a session without graphs hold every take: the selected one is marked.
  bars_->setHighlightedTake(bars_->showsTakeSteps() ? take : highlighted);
  band_->setHighlightedTake(highlighted);
  // The tree moves only when its current row does not show the selection already (the row
  // clicked stays, whichever participant's transition of that name it is): the take's row when
  // the take is in the transition's graph, else that row or the transition's.
  const QTreeWidgetItem* current = browser_->tree()->currentItem();
  const bool currentIsTake = current && take && SessionBrowser::takeOf(current) == take;
  const bool treeShows =
      current && !origin.isEmpty() &&
      current->data(0, SessionBrowser::OriginRole).toString() == origin &&
      current->data(0, SessionBrowser::TargetRole).toString() == target &&
      (highlighted ? currentIsTake
                   : currentIsTake || current->data(0, SessionBrowser::KindRole).toInt() ==
                                          SessionBrowser::TransitionItem);
  if (!treeShows) {
    const bool takeInTree = take && browser_->selectTake(*take, origin, target);
    if (!takeInTree && !origin.isEmpty()) browser_->selectTransition(origin, target);
  }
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
  character.markers = std::move(content->markers);
  showingSynthesis_ = false;
  shownTake_ = take;
  playback_->setCharacters({character});
  if (const TakeAnalysis* analysis = controller_->session()->analysis(take))
    gait_->setGait(analysis->gait, stdToQ(take.name()));
  if (restoreFrame_ && restoreFrame_->first == take)
    playback_->timeline()->setFrame(restoreFrame_->second);
  restoreFrame_.reset();
  annotations_->update();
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
  // The step bars outline the step the gait panel or a bar click chose.
  bars_->setHighlightedStep(stepIndex);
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
  gait_->clear(tr("The 3D view plays a synthesis: the gait table follows the takes."));
  playback_->setCharacters(std::move(characters), wasShowing);
  annotations_->update();
}

// ---------------------------------------------------------------------------------------------
// Export (ExportActions) and annotations (AnnotationActions)

void MainWindow::exportChart(Chart chart, const QString& path) {
  exports_->exportChart(chart, path);
}

FigureExportDialog::Context MainWindow::figureContext(Chart chart) const {
  return exports_->figureContext(chart);
}

void MainWindow::exportFigure(Chart chart, const views::FigureOptions& options, const QString& path,
                              bool overlay) {
  exports_->exportFigure(chart, options, path, overlay);
}

void MainWindow::exportFrame(const QString& path, std::optional<views::ImageSize> sizePx) {
  exports_->exportFrame(path, sizePx);
}

bool MainWindow::confirmUnsavedAnnotations() {
  return annotations_->confirmUnsaved();
}

void MainWindow::reportError(const QString& what, const QString& message) {
  WindowStatus(this, status_).error(what, message);
}

// ---------------------------------------------------------------------------------------------
// Opening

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

void MainWindow::openInputs(const QStringList& inputs) {
  if (!annotations_->confirmUnsaved()) return;
  controller_->openInputs(inputs);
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

QImage MainWindow::grabWindow() {
  // Render every VTK view now so the grab sees current frames, not stale buffers.
  for (VtkHost* host : findChildren<VtkHost*>()) {
    if (host->isVisible()) host->refresh();
  }
  QApplication::processEvents();
  return grab().toImage();
}

}  // namespace stepgraph::studio
