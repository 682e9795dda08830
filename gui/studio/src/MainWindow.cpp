#include "MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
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

#include "AnalysisDialog.h"
#include "ChartPanels.h"
#include "NearestTake.h"
#include "PlaybackPanel.h"
#include "SessionBrowser.h"
#include "SessionJob.h"
#include "SynthesisPanel.h"
#include "SynthesisSummary.h"
#include "Timeline.h"
#include "VtkHost.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/SynthesisReport.h"

namespace stepgraph::studio {

namespace {

constexpr int kLayoutVersion = 1;

QDockWidget* makeDock(const QString& title, const QString& name, QWidget* content,
                      QMainWindow* window) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);  // saveState() keys docks by object name
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  return dock;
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

  job_ = new SessionJob(this);
  synthRunner_ = new SynthesisRunner(this);
  connect(job_, &SessionJob::finished, this, &MainWindow::onSessionLoaded);
  connect(job_, &SessionJob::failed, this, &MainWindow::onJobFailed);
  connect(job_, &SessionJob::progressChanged, this, &MainWindow::onJobProgress);
  connect(job_, &SessionJob::cancelled, this, [this] {
    onJobEnded();
    status_->setText(tr("Cancelled."));
  });
  connect(synthRunner_, &SynthesisRunner::finished, this, &MainWindow::onSynthesisFinished);
  connect(synthRunner_, &SynthesisRunner::started, this, [this] { synthPanel_->setBusy(true); });

  playback_ = new PlaybackPanel(this);
  setCentralWidget(playback_);
  buildDocks();
  buildStatusBar();
  buildActions();

  // Restore the user's analysis options: the whole config (every option of the core's table,
  // Table I and per-take overrides), as `stepgraph analyze --print-config` would write it.
  if (settings_.enabled()) {
    const QString saved = settings_.value("analysis/config").toString();
    if (!saved.isEmpty()) {
      try {
        options_ = io::analysisConfigFromJson(saved.toStdString(), "saved settings");
      } catch (const std::exception&) {
        // Saved by another version and no longer valid: the defaults stand.
      }
    }
  }

  resize(1440, 900);
  defaultState_ = saveState(kLayoutVersion);
  restoreLayout();
  updateActions();
}

MainWindow::~MainWindow() = default;

// ---------------------------------------------------------------------------------------------
// Construction

void MainWindow::buildDocks() {
  browser_ = new SessionBrowser(this);
  sessionDock_ = makeDock(tr("Session"), "sessionDock", browser_, this);
  addDockWidget(Qt::LeftDockWidgetArea, sessionDock_);

  bars_ = new StepBarsPanel(this);
  barsDock_ = makeDock(tr("Step bars (click a step to seek the 3D view)"), "barsDock", bars_, this);
  barsDock_->toggleViewAction()->setText(tr("Step bars"));
  addDockWidget(Qt::BottomDockWidgetArea, barsDock_);

  band_ = new VelocityBandPanel(this);
  bandDock_ = makeDock(tr("Velocity band"), "bandDock", band_, this);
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

  connect(browser_, &SessionBrowser::transitionSelected, this,
          [this](const QString& o, const QString& t) { selectTransition(o, t); });
  connect(
      browser_, &SessionBrowser::takeSelected, this,
      [this](const QString& take, const QString& o, const QString& t) { selectTake(take, o, t); });
  connect(bars_, &StepBarsPanel::stepClicked, this, &MainWindow::seekToStep);
  connect(synthPanel_, &SynthesisPanel::synthesizeRequested, this,
          [this](const SynthesisRequest& request, bool final) {
            if (session_) synthRunner_->request(session_, request, final);
          });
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
  connect(cancel_, &QPushButton::clicked, this, &MainWindow::cancelJob);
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
  rerunAction_ = file->addAction(tr("Re-run &Analysis"), this, [this] { reanalyse(options_); });
  rerunAction_->setShortcut(QKeySequence::Refresh);
  sessionActions_ << rerunAction_;
  file->addSeparator();
  QAction* save =
      file->addAction(tr("&Save Lookup Table..."), this, &MainWindow::exportTableDialog);
  save->setShortcut(QKeySequence::Save);
  sessionActions_ << save;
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
      tr("Analysis Outputs (lookup.json, steps.csv, graphs.csv, report.md)..."), this,
      &MainWindow::exportOutputsDialog);
  sessionActions_ << exportBars << exportBand << exportFrameAction << exportOutputs;
  synthesisActions_ << exportBvh << exportReport;
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : {sessionDock_, barsDock_, bandDock_, synthDock_})
    viewMenu_->addAction(d->toggleViewAction());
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
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(
        this, tr("About stepgraph studio"),
        tr("<b>stepgraph studio %1</b><p>Step-based analysis and synthesis of locomotion "
           "transitions, after Mousas, Newbury and Anagnostopoulos, <i>Measuring the Steps: "
           "Generating Action Transitions Between Locomotion Behaviours</i>.</p>"
           "<p>Sample data: CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu), "
           "created with funding from NSF EIA-0196217.</p>")
            .arg(QStringLiteral(STEPGRAPH_VERSION)));
  });
}

void MainWindow::updateActions() {
  const bool haveSession = session_ && !session_->takes.empty();
  for (QAction* a : sessionActions_) a->setEnabled(haveSession);
  const bool haveSynthesis = synthesis_ && synthesis_->result;
  for (QAction* a : synthesisActions_) a->setEnabled(haveSynthesis);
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
  job_->cancel();
  saveLayout();
  event->accept();
}

// ---------------------------------------------------------------------------------------------
// Session

void MainWindow::openInputs(const QStringList& inputs) {
  if (inputs.isEmpty()) return;
  QStringList absolute;
  for (const QString& input : inputs) absolute << QFileInfo(input).absoluteFilePath();
  settings_.addRecentSession(absolute);
  updateRecentMenu();
  lastError_.clear();
  status_->setText(
      tr("Loading %1...")
          .arg(absolute.size() == 1 ? absolute.front() : tr("%1 inputs").arg(absolute.size())));
  progress_->setRange(0, 0);
  progress_->show();
  cancel_->show();
  job_->startLoad(absolute, options_);
}

void MainWindow::reanalyse(const AnalysisOptions& options) {
  options_ = options;
  if (!session_) return;
  lastError_.clear();
  status_->setText(tr("Re-running the analysis..."));
  progress_->setRange(0, 0);
  progress_->show();
  cancel_->show();
  job_->startReanalysis(session_, options_);
}

bool MainWindow::loadAnalysisConfig(const QString& path, QString& error) {
  AnalysisOptions loaded;
  try {
    loaded = io::readAnalysisConfig(path.toStdString(), options_);
    // Checked here, not by the re-run: a rejected file must leave the current analysis as is.
    validateAnalysisOptions(loaded);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
  reanalyse(loaded);
  configPath_ = QFileInfo(path).absoluteFilePath();
  return true;
}

void MainWindow::cancelJob() {
  job_->cancel();
}

bool MainWindow::busy() const {
  return job_->running() || synthRunner_->busy();
}

bool MainWindow::waitForIdle(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (busy() && clock.elapsed() < timeoutMs) {
    if (job_->running()) job_->waitForFinished(static_cast<int>(timeoutMs - clock.elapsed()));
    if (synthRunner_->busy())
      synthRunner_->waitForIdle(static_cast<int>(timeoutMs - clock.elapsed()));
  }
  QApplication::processEvents();
  return !busy();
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

void MainWindow::onJobFailed(const QString& message) {
  onJobEnded();
  lastError_ = message;
  status_->setText(tr("Loading failed: %1").arg(message));
}

void MainWindow::onSessionLoaded(std::shared_ptr<Session> loaded) {
  onJobEnded();
  const bool sameInputs = session_ && session_->inputs == loaded->inputs;
  session_ = std::move(loaded);
  synthesis_.reset();
  showingSynthesis_ = false;
  band_->setOverlay(std::nullopt);
  options_ = session_->options;
  if (settings_.enabled()) {
    settings_.setValue("analysis/config", stdToQ(io::analysisConfigToJson(options_)));
  }

  browser_->setTree(session_->tree(), session_->title());
  synthPanel_->setTable(&session_->table());
  setWindowTitle(tr("%1 - stepgraph studio").arg(session_->title()));
  if (!session_->analysisError.isEmpty()) {
    lastError_ = session_->analysisError;
    status_->setText(tr("Analysis failed: %1").arg(session_->analysisError));
  } else {
    status_->setText(
        tr("%1 takes loaded, %2 failed, %3 transition graphs (%4 measured)")
            .arg(session_->takes.size())
            .arg(session_->failures.size())
            .arg(session_->table().graphs.size())
            .arg(std::count_if(session_->table().graphs.begin(), session_->table().graphs.end(),
                               [](const auto& g) { return !g.second.derived; })));
  }

  // Keep the selection across a re-run; otherwise start on the first measured transition.
  const QString take = sameInputs ? take_ : QString();
  const QString origin = sameInputs ? origin_ : QString();
  const QString target = sameInputs ? target_ : QString();
  origin_.clear(), target_.clear(), take_.clear();
  playback_->clear();
  bars_->setGraph(nullptr);
  band_->setGraph(nullptr);
  bool selected = false;
  if (!take.isEmpty()) selected = selectTake(take, origin, target);
  if (!selected && !origin.isEmpty()) selected = selectTransition(origin, target);
  if (!selected) {
    for (const auto& [pair, graph] : session_->table().graphs) {
      if (!graph.derived && selectTransition(stdToQ(pair.first), stdToQ(pair.second))) break;
    }
  }
  updateActions();
  emit sessionChanged();
}

// ---------------------------------------------------------------------------------------------
// Selection

bool MainWindow::selectTransition(const QString& origin, const QString& target) {
  if (!session_) return false;
  const TransitionGraph* graph =
      session_->table().findGraph(origin.toStdString(), target.toStdString());
  if (!graph) return false;
  origin_ = origin;
  target_ = target;
  bars_->setGraph(graph);
  band_->setGraph(graph);
  const bool takeInGraph =
      !take_.isEmpty() &&
      std::any_of(graph->takes.begin(), graph->takes.end(), [this](const auto& a) {
        return a.take == TakeRef::fromName(take_.toStdString());
      });
  bars_->setHighlightedTake(takeInGraph ? take_.toStdString() : std::string());
  band_->setHighlightedTake(takeInGraph ? take_.toStdString() : std::string());
  if (synthesis_ && synthesis_->overlay && stdToQ(synthesis_->request.origin) == origin &&
      stdToQ(synthesis_->request.target) == target)
    band_->setOverlay(synthesis_->overlay);
  else
    band_->setOverlay(std::nullopt);
  if (!takeInGraph || !browser_->selectTake(take_, origin, target))
    browser_->selectTransition(origin, target);
  synthPanel_->setTransition(origin, target);
  emit selectionChanged();
  return true;
}

bool MainWindow::selectTake(const QString& take, const QString& origin, const QString& target) {
  if (!session_ || !session_->analysis(TakeRef::fromName(take.toStdString()))) return false;
  take_ = take;
  QString o = origin, t = target;
  const auto transitions = session_->transitionsOf(TakeRef::fromName(take.toStdString()));
  auto contains = [&](const QString& a, const QString& b) {
    return std::any_of(transitions.begin(), transitions.end(), [&](const auto& p) {
      return stdToQ(p.first) == a && stdToQ(p.second) == b;
    });
  };
  if (o.isEmpty() || !contains(o, t)) {
    if (contains(origin_, target_)) {
      o = origin_, t = target_;
    } else if (!transitions.empty()) {
      o = stdToQ(transitions.front().first), t = stdToQ(transitions.front().second);
    } else {
      o.clear(), t.clear();
    }
  }
  if (!o.isEmpty()) {
    selectTransition(o, t);
  } else {
    // A take in no transition: the charts keep the current transition, without highlight.
    bars_->setHighlightedTake({});
    band_->setHighlightedTake({});
  }
  browser_->selectTake(take, o, t);
  showTakeInPlayback(take);
  emit selectionChanged();
  return true;
}

void MainWindow::showTakeInPlayback(const QString& take) {
  const TakeAnalysis* analysis = session_->analysis(TakeRef::fromName(take.toStdString()));
  std::shared_ptr<const Motion> motion = session_->prepared(TakeRef::fromName(take.toStdString()));
  if (!analysis || !motion) return;
  PlaybackCharacter character;
  character.motion = motion;
  character.label = take + (analysis->participant.empty()
                                ? QString()
                                : QStringLiteral("  (%1)").arg(stdToQ(analysis->participant)));
  if (!analysis->failed) {
    character.contacts = analysis->steps.contacts;
    character.steps = analysis->steps.steps;
    for (const Step& s : character.steps)
      character.stepActions.push_back(analysis->phaseOf(s.index));
  }
  showingSynthesis_ = false;
  playback_->setCharacters({character});
}

void MainWindow::seekToStep(const QString& take, int stepIndex) {
  if (!session_) return;
  if (take != take_ || showingSynthesis_) selectTake(take, origin_, target_);
  playback_->seekToStep(stepIndex);
}

// ---------------------------------------------------------------------------------------------
// Synthesis

void MainWindow::synthesize() {
  synthPanel_->synthesize();
}

void MainWindow::onSynthesisFinished(std::shared_ptr<const SynthesisOutcome> outcome) {
  synthPanel_->setBusy(synthRunner_->busy());
  if (!session_ || outcome->session != session_) return;  // from a replaced session
  if (!outcome->result) {
    synthPanel_->showError(outcome->error);
    if (outcome->final) status_->setText(tr("Synthesis failed: %1").arg(outcome->error));
    return;
  }
  synthesis_ = outcome;
  lastBvhPath_.clear();
  synthPanel_->showResult(synthesisSummaryHtml(*outcome));
  const QString o = stdToQ(outcome->request.origin), t = stdToQ(outcome->request.target);
  if (o != origin_ || t != target_) {
    selectTransition(o, t);  // shows the overlay
  } else {
    band_->setOverlay(outcome->overlay);
  }
  showSynthesisInPlayback();
  // The time goes to the tooltip: screenshots must not depend on it.
  status_->setText(tr("Synthesised %1 > %2: %3 steps, %4 frames")
                       .arg(o, t)
                       .arg(outcome->result->steps.size())
                       .arg(outcome->result->motion.frameCount()));
  status_->setToolTip(tr("computed in %1 ms").arg(outcome->elapsedMs, 0, 'f', 0));
  updateActions();
  emit synthesisChanged();
}

void MainWindow::showSynthesisInPlayback() {
  if (!synthesis_ || !synthesis_->result) return;
  const SynthesisResult& result = *synthesis_->result;
  auto motion = std::make_shared<const Motion>(result.motion);
  PlaybackCharacter synth;
  synth.motion = motion;
  synth.label = tr("synthesis %1 %2 m/s > %3 %4 m/s (%5)")
                    .arg(stdToQ(result.request.origin))
                    .arg(result.request.vFromMps, 0, 'f', 2)
                    .arg(stdToQ(result.request.target))
                    .arg(result.request.vToMps, 0, 'f', 2)
                    .arg(QString::fromLatin1(profileKindName(result.request.profile)));
  if (result.leftContact.size() == static_cast<size_t>(motion->frameCount())) {
    try {
      const FootJoints feet = findFootJoints(motion->skeleton(), options_.steps.feet);
      FootContacts contacts;
      contacts.left = result.leftContact;
      contacts.right = result.rightContact;
      contacts.leftAnkle = feet.leftAnkle, contacts.leftToe = feet.leftToe;
      contacts.rightAnkle = feet.rightAnkle, contacts.rightToe = feet.rightToe;
      if (result.supportLevelM.size() == result.leftContact.size()) {
        contacts.supportHeightM = result.supportLevelM;
        contacts.floorHeightM =
            *std::min_element(result.supportLevelM.begin(), result.supportLevelM.end());
      }
      synth.contacts = std::move(contacts);
    } catch (const std::exception&) {
      // No recognisable feet: play without contact highlights.
    }
  }
  // The read-out follows the synthesised steps.
  for (size_t i = 0; i < result.steps.size(); ++i) {
    const SynthesizedStep& s = result.steps[i];
    Step step;
    step.index = static_cast<int>(i);
    step.foot = s.plan.foot;
    step.startFrame = s.startFrame;
    step.endFrame = s.endFrame;
    step.speedMps = s.achievedMps;
    synth.steps.push_back(step);
    synth.stepActions.push_back(s.plan.action);
  }
  std::vector<PlaybackCharacter> characters{synth};

  if (synthPanel_->besideNearest() && motion->frameCount() > 0) {
    if (std::optional<NearestTakeClip> clip = nearestTakeClip(*session_, result)) {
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

void MainWindow::exportLookupTable(const QString& path) {
  if (!session_) throw std::runtime_error("no session loaded");
  io::writeLookupTable(session_->table(), path.toStdString());
}

void MainWindow::exportFrame(const QString& path) {
  if (!playback_->hasCharacters()) throw std::runtime_error("nothing shown in the 3D view");
  playback_->exportFramePng(path.toStdString());
}

void MainWindow::exportSynthesisBvh(const QString& path) {
  if (!synthesis_ || !synthesis_->result) throw std::runtime_error("no synthesis to export");
  io::writeBvh(synthesis_->result->motion, path.toStdString());
  lastBvhPath_ = path;
}

void MainWindow::exportSynthesisReport(const QString& path) {
  if (!synthesis_ || !synthesis_->result) throw std::runtime_error("no synthesis to export");
  io::SynthesisReportContext context;
  context.motionPath = lastBvhPath_.toStdString();
  io::writeSynthesisReport(*synthesis_->result, path.toStdString(), context);
}

void MainWindow::exportAnalysisOutputs(const QString& dir) {
  if (!session_) throw std::runtime_error("no session loaded");
  // `stepgraph analyze` writes nothing when the analysis itself fails.
  if (!session_->analysisError.isEmpty())
    throw std::runtime_error("the analysis failed: " + session_->analysisError.toStdString());
  io::ReportContext context;
  context.input = session_->inputs.join(QStringLiteral(", ")).toStdString();
  context.failures = session_->failures;
  context.ignoredRows = session_->ignoredRows;
  context.configPath = configPath_.toStdString();
  io::writeAnalysisOutputs(dir.toStdString(), session_->result, context);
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

void MainWindow::exportChartDialog(Chart chart) {
  const QString base = chart == Chart::StepBars ? "bars" : "bands";
  const QString name = QStringLiteral("%1_%2_%3.svg").arg(base, origin_, target_);
  const QString path =
      askSavePath(tr("Export chart"), "export", name, tr("SVG (*.svg);;PDF (*.pdf);;PNG (*.png)"));
  if (path.isEmpty()) return;
  try {
    exportChart(chart, path);
    status_->setText(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    reportError(tr("Export failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportTableDialog() {
  const QString path =
      askSavePath(tr("Save lookup table"), "table", "lookup.json", tr("Lookup table (*.json)"));
  if (path.isEmpty()) return;
  try {
    exportLookupTable(path);
    status_->setText(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    reportError(tr("Saving the lookup table failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportFrameDialog() {
  const QString name =
      QStringLiteral("frame_%1.png").arg(playback_->timeline()->frame(), 6, 10, QLatin1Char('0'));
  const QString path = askSavePath(tr("Export 3D frame"), "export", name, tr("PNG (*.png)"));
  if (path.isEmpty()) return;
  try {
    exportFrame(path);
    status_->setText(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    reportError(tr("Export failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportBvhDialog() {
  if (!synthesis_ || !synthesis_->result) return;
  const QString name =
      QStringLiteral("synth_%1_%2.bvh")
          .arg(stdToQ(synthesis_->request.origin), stdToQ(synthesis_->request.target));
  const QString path =
      askSavePath(tr("Export synthesised motion"), "synthesis", name, tr("BVH (*.bvh)"));
  if (path.isEmpty()) return;
  try {
    exportSynthesisBvh(path);
    status_->setText(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    reportError(tr("Export failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportReportDialog() {
  if (!synthesis_ || !synthesis_->result) return;
  const QString name =
      QStringLiteral("synth_%1_%2.json")
          .arg(stdToQ(synthesis_->request.origin), stdToQ(synthesis_->request.target));
  const QString path =
      askSavePath(tr("Export synthesis report"), "synthesis", name, tr("Report (*.json)"));
  if (path.isEmpty()) return;
  try {
    exportSynthesisReport(path);
    status_->setText(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    reportError(tr("Export failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportOutputsDialog() {
  const QString start = settings_.value("dirs/outputs", QDir::homePath()).toString();
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export analysis outputs"), start);
  if (dir.isEmpty()) return;
  settings_.setValue("dirs/outputs", dir);
  try {
    exportAnalysisOutputs(dir);
    status_->setText(tr("Wrote %1/{lookup.json,steps.csv,graphs.csv,report.md}").arg(dir));
  } catch (const std::exception& e) {
    reportError(tr("Export failed"), QString::fromStdString(e.what()));
  }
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
  AnalysisDialog dialog(options_, this);
  if (dialog.exec() != QDialog::Accepted) return;
  options_ = dialog.options();
  configPath_.clear();  // the options are no longer the file's
  if (session_) reanalyse(options_);
}

void MainWindow::loadConfigDialog() {
  const QString dir = settings_.value("dirs/config", QDir::homePath()).toString();
  const QString path = QFileDialog::getOpenFileName(this, tr("Load analysis config"), dir,
                                                    tr("Analysis config (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  settings_.setValue("dirs/config", QFileInfo(path).absolutePath());
  QString error;
  if (!loadAnalysisConfig(path, error)) reportError(tr("Cannot load the config"), error);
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
  QString origin, target;
  if (!args.select.isEmpty()) {
    parseTransition(args.select, origin, target);
    if (!selectTransition(origin, target)) {
      error = tr("--select %1: the session has no such transition").arg(args.select);
      return false;
    }
  }
  if (!args.take.isEmpty() && !selectTake(args.take, origin, target)) {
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
  QString configError;
  if (!args.configPath.isEmpty() && !loadAnalysisConfig(args.configPath, configError)) {
    // The session still opens, with the saved parameters; the box waits for the window.
    QTimer::singleShot(
        0, this, [this, configError] { reportError(tr("Cannot load the config"), configError); });
  }
  if (args.inputs.isEmpty()) return;
  openInputs(args.inputs);
  // Selections apply once this session has loaded (a one-shot connection).
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = connect(this, &MainWindow::sessionChanged, this, [this, args, connection] {
    disconnect(*connection);
    QString error;
    if (!applySelections(args, error)) {
      status_->setText(error);
      return;
    }
    if (args.frame) {
      if (args.synth) {
        synthRunner_->waitForIdle(args.timeoutS * 1000);
      }
      playback_->timeline()->setFrame(*args.frame);
    }
  });
}

bool MainWindow::applyArgsAndWait(const StudioArgs& args, QString& error) {
  if (args.windowSize.isValid()) resize(args.windowSize);
  if (!args.configPath.isEmpty() && !loadAnalysisConfig(args.configPath, error)) {
    error = tr("--config: %1").arg(error);
    return false;
  }
  openInputs(args.inputs);
  const int timeoutMs = args.timeoutS * 1000;
  if (!waitForIdle(timeoutMs)) {
    error = tr("timed out after %1 s loading the session").arg(args.timeoutS);
    return false;
  }
  if (!session_) {
    error = lastError_.isEmpty() ? tr("the session did not load") : lastError_;
    return false;
  }
  // A session without takes still "loads" (the browser lists what failed), but a picture of
  // it shows nothing asked for: fail, naming what went wrong.
  if (session_->takes.empty()) {
    QStringList failed;
    for (const io::LoadFailure& f : session_->failures) failed << stdToQ(f.text());
    error = tr("nothing loaded from %1").arg(args.inputs.join(QStringLiteral(", ")));
    if (!failed.isEmpty()) error += QStringLiteral(": ") + failed.join(QStringLiteral("; "));
    return false;
  }
  if (!session_->analysisError.isEmpty()) {
    error = tr("the analysis failed: %1").arg(session_->analysisError);
    return false;
  }
  if (!applySelections(args, error)) return false;
  if (!waitForIdle(timeoutMs)) {
    error = tr("timed out after %1 s synthesising").arg(args.timeoutS);
    return false;
  }
  if (args.synth && !(synthesis_ && synthesis_->result)) {
    error = tr("synthesis failed: %1").arg(synthesis_ ? synthesis_->error : lastError_);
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
