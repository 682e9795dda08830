// QTest suite of stepgraph-studio: drives the real MainWindow (the same object the executable
// shows) on the shared real takes (../shared/mocap) under an X display (xvfb-run in CI).
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QAbstractTextDocumentLayout>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QScrollBar>
#include <QSet>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextLayout>
#include <QThreadPool>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>

#include "AnalysisDialog.h"
#include "ChartPanels.h"
#include "FigureExportDialog.h"
#include "GaitPanel.h"
#include "MainWindow.h"
#include "PlaybackPanel.h"
#include "SessionBrowser.h"
#include "StudioArgs.h"
#include "StudioTestMain.h"
#include "SynthesisPanel.h"
#include "SynthesisRunner.h"
#include "Timeline.h"
#include "VelocityControl.h"
#include "VtkHost.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/frontend/TableOptions.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/Manifest.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/pipeline/WrittenQuality.h"
#include "stepgraph/views/Display.h"

using namespace stepgraph;
using namespace stepgraph::studio;

namespace {

constexpr int kLoadTimeoutMs = 180000;

// The shared real takes (../shared/mocap, or STEPGRAPH_DATA): the studio is tested on the
// corpus its users analyse, never on copies of it.
QString samplesDir() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  return QDir(env && *env ? env : STEPGRAPH_DATA_DIR).absolutePath();
}
QString samplesManifest() {
  return QDir(samplesDir()).filePath("MANIFEST.tsv");
}

/// A main window, shown, with the shared real takes loaded and analysed.
std::unique_ptr<MainWindow> loadedWindow(const QStringList& inputs = {samplesManifest()}) {
  auto window = std::make_unique<MainWindow>(false);
  window->resize(1280, 800);
  window->show();
  // Window-wide shortcuts (Space, arrows) need the window to be the active one.
  window->activateWindow();
  if (!QTest::qWaitForWindowActive(window.get())) return nullptr;
  window->controller()->openInputs(inputs);
  if (!window->controller()->waitForIdle(kLoadTimeoutMs)) return nullptr;
  return window;
}

QTreeWidgetItem* findItem(QTreeWidget* tree, const QString& text, int kind) {
  for (QTreeWidgetItemIterator it(tree); *it; ++it) {
    if ((*it)->text(0) == text && (*it)->data(0, SessionBrowser::KindRole).toInt() == kind)
      return *it;
  }
  return nullptr;
}

const QString kWalkRun = QStringLiteral("walk \u2192 run");

/// cmu127's walk > run (127_04 and its copy; other participants have one too).
QTreeWidgetItem* cmu127WalkRun(QTreeWidget* tree) {
  for (QTreeWidgetItemIterator it(tree); *it; ++it) {
    if ((*it)->text(0) == kWalkRun &&
        (*it)->data(0, SessionBrowser::KindRole).toInt() == SessionBrowser::TransitionItem &&
        (*it)->parent() && (*it)->parent()->text(0) == QLatin1String("cmu127"))
      return *it;
  }
  return nullptr;
}
const QString kTake = QStringLiteral("cmu_asfamc/127/127_04.amc");

TakeRef ref(const QString& name) {
  return TakeRef::fromName(name.toStdString());
}

QString takeName(const std::optional<TakeRef>& take) {
  return take ? QString::fromStdString(take->name()) : QString();
}

bool copyFile(const QString& from, const QString& to) {
  QFile::remove(to);
  return QFile::copy(from, to);
}

}  // namespace

class StudioTest : public QObject {
  Q_OBJECT

 private slots:
  void parsesArguments();
  void viewFlagsAreTheOptionTablesRows();
  void loadsSamplesAndBuildsTree();
  void selectingTransitionUpdatesChartsAndTree();
  void selectingTakePlaysTenFrames();
  void clickingStepSeeksPlayback();
  void speedKeysMatchSpeedBox();
  void cameraFollowsOrStaysFree();
  void followMenuActionTracksCheckBox();
  void synthesisShowsOverlayAndPlays();
  void synthesisStartsFromSelectedGraph();
  void nearestTakePlaysItsWindowAligned();
  void synthesisSummaryFitsThePanel();
  void synthesisPanelShowsTheQualityAsWritten();
  void sliderDragUpdatesPreviewLive();
  void exportsChartsTableFrameBvhAndReport();
  void badFileIsListedOthersLoad();
  void skippedTPoseIsHandledNotAWarning();
  void missingManifestEntryIsListed();
  void analysisParametersRerun();
  void loadingConfigRerunsOrReportsLine();
  void exportsAnalysisOutputsLikeTheCli();
  void cancelKeepsWindowResponsive();
  void settingsPersistLayoutAndRecentSessions();
  void noDisplayExitsWithCode2();
  void screenshotOptionWritesPng();
  void layoutHoldsOnRealDataAtThreeSizes();
  void mirrorsMenuAndOptionDriveBothCharts();
  void helpMenuListsShortcutsAndFindsTheGuide();
  void stepBarRowsAreShortAndGroupedByParticipant();
  void startupTakeAndSelectShowTheirTransitionEverywhere();
  void filterShowsAndExpandsWhatMatches();
  void figureDialogBuildsTheFigureItsCommandWrites();
  void gaitPanelFollowsTheTakeAndSeeksToAStep();
};

void StudioTest::parsesArguments() {
  ParsedArgs p = parseStudioArgs({"stepgraph-studio", "a.tsv", "--select", "walk>run", "--frame",
                                  "12", "--synthesize", "walk>run:1.2:3.8:linear", "--size",
                                  "1280x800", "--screenshot", "x.png"});
  QVERIFY(!p.exit);
  QCOMPARE(p.args.inputs, QStringList{"a.tsv"});
  QCOMPARE(p.args.select, QString("walk>run"));
  QCOMPARE(*p.args.frame, 12);
  QVERIFY(p.args.synth.has_value());
  QCOMPARE(p.args.synth->origin, QString("walk"));
  QCOMPARE(*p.args.synth->vToMps, 3.8);
  QCOMPARE(p.args.synth->profile, QString("linear"));
  QCOMPARE(p.args.windowSize, QSize(1280, 800));
  QVERIFY(p.args.noSettings);  // screenshots never touch saved settings
  // A take and a way of drawing arrive typed: the spelling is read back once, here.
  const ParsedArgs typed =
      parseStudioArgs({"s", "a.tsv", "--take", "cmu/16/16_15.amc#mirror", "--mirrors", "show"});
  QVERIFY(!typed.exit);
  QVERIFY(typed.args.take == (TakeRef{"cmu/16/16_15.amc", true}));
  QVERIFY(typed.args.mirrors == views::MirrorMode::Show);
  QVERIFY(!p.args.take && !p.args.mirrors);

  for (const QStringList& bad :
       {QStringList{"s", "--select", "walk"}, QStringList{"s", "--frame", "-3"},
        QStringList{"s", "--size", "12x12"}, QStringList{"s", "--synthesize", "walk>run:fast"},
        QStringList{"s", "--bars", "sideways"}, QStringList{"s", "--screenshot", "x.png"},
        QStringList{"s", "--screenshot", "x.jpg", "a.tsv"}, QStringList{"s", "--mirrors", "twice"},
        QStringList{"s", "--no-such-option"}}) {
    const ParsedArgs e = parseStudioArgs(bad);
    QVERIFY2(e.exit && e.exitCode == 2, qPrintable(bad.join(' ')));
    QVERIFY(!e.message.isEmpty());
  }
  const ParsedArgs help = parseStudioArgs({"s", "--help"});
  QVERIFY(help.exit);
  QCOMPARE(help.exitCode, 0);
  QVERIFY(help.message.contains("--screenshot"));
}

namespace {
// What a command-line front end that binds row `key` (as `stepgraph render` does) says of
// `flag value`: CLI11's error through the table's own check.
std::string tableError(const char* key, const char* value) {
  CLI::App app;
  std::string bound;
  int number = 0;
  if (option(key).type == OptionType::Integer)
    stepgraph::cli::addTableOption(&app, key, number);
  else
    stepgraph::cli::addTableOption(&app, key, bound);
  try {
    app.parse(std::vector<std::string>{value, option(key).flag});
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

void StudioTest::viewFlagsAreTheOptionTablesRows() {
  // The flags the studio shares with `stepgraph render` are the option table's view rows: the
  // row's flag (--panels, with the studio's older --bars), its choices and its range, and the
  // very error a render command gives for the same bad value.
  QCOMPARE(parseStudioArgs({"s", "--panels", "after"}).args.barsMode, QString("after"));
  QCOMPARE(parseStudioArgs({"s", "--bars", "before"}).args.barsMode, QString("before"));
  QVERIFY(parseStudioArgs({"s"}).args.barsMode.isEmpty());  // unset: as the panel last was
  QVERIFY(parseStudioArgs({"s", "--mirrors", "hide"}).args.mirrors == views::MirrorMode::Hide);
  QCOMPARE(*parseStudioArgs({"s", "--frame", "0"}).args.frame, 0);
  struct Bad {
    QStringList args;
    const char* key;
    const char* value;
  };
  for (const Bad& bad : {Bad{{"s", "--mirrors", "twice"}, "view.mirrors", "twice"},
                         Bad{{"s", "--panels", "sideways"}, "view.panels", "sideways"},
                         Bad{{"s", "--frame", "-3"}, "view.frame", "-3"},
                         Bad{{"s", "--frame", "1.5"}, "view.frame", "1.5"}}) {
    const ParsedArgs e = parseStudioArgs(bad.args);
    QVERIFY2(e.exit && e.exitCode == 2, qPrintable(bad.args.join(' ')));
    const std::string expected = tableError(bad.key, bad.value);
    QVERIFY(!expected.empty());
    QCOMPARE(e.message.split('\n').first(), QString::fromStdString(expected));
  }
  // --help lists the rows' flags with the table's choices.
  const QString help = parseStudioArgs({"s", "--help"}).message;
  for (const char* text : {"--panels", "--bars", "--mirrors", "merge|show|hide",
                           "before|after|both", "--frame", "--config"})
    QVERIFY2(help.contains(text), text);
}

void StudioTest::loadsSamplesAndBuildsTree() {
  auto window = loadedWindow();
  QVERIFY(window);
  const auto session = window->controller()->session();
  QVERIFY(session);
  // Every take of the shared manifest (its skeleton and doc rows are not takes), counted by the
  // product's own manifest parser so the test follows the corpus as it grows.
  QFile manifestFile(samplesManifest());
  QVERIFY(manifestFile.open(QIODevice::ReadOnly));
  const QByteArray manifestText = manifestFile.readAll();
  const auto manifest = stepgraph::io::parseManifest(
      std::string_view(manifestText.constData(), static_cast<size_t>(manifestText.size())),
      samplesManifest().toStdString());
  QVERIFY(manifest.errors.empty());
  QVERIFY(manifest.rows.size() >= 97);  // the corpus as of 2026-12 (CMU 104 and 143 added)
  QCOMPARE(session->takes.size(), manifest.rows.size());
  QVERIFY(session->failures.empty());
  QVERIFY(session->analysisError.empty());
  QVERIFY(session->table().findGraph("walk", "run"));

  QTreeWidget* tree = window->browser()->tree();
  for (const char* participant :
       {"cmu127", "cmu16", "cmu09", "cmu02", "accad-male1", "accad-female1"})
    QVERIFY2(findItem(tree, participant, SessionBrowser::ParticipantItem), participant);
  QTreeWidgetItem* walkRun = cmu127WalkRun(tree);
  QVERIFY(walkRun);
  QCOMPARE(walkRun->parent()->text(0), QString("cmu127"));
  // Both the take and its mirrored copy, each with a status.
  QCOMPARE(walkRun->childCount(), 2);
  for (int i = 0; i < walkRun->childCount(); ++i) {
    QVERIFY(!walkRun->child(i)->text(1).isEmpty());
    QVERIFY(walkRun->child(i)->data(0, SessionBrowser::TakeRole).toString().startsWith(kTake));
  }
  // Participants in natural order: cmu09 before cmu14 before cmu127 (numbers by value).
  QStringList cmu;
  for (int i = 0; i < tree->topLevelItemCount(); ++i) {
    const QString name = tree->topLevelItem(i)->text(0);
    if (name.startsWith("cmu") &&
        tree->topLevelItem(i)->data(0, SessionBrowser::KindRole) == SessionBrowser::ParticipantItem)
      cmu << name;
  }
  QVERIFY(cmu.size() >= 3);
  for (int i = 1; i < cmu.size(); ++i)
    QVERIFY2(cmu[i - 1].mid(3).toInt() < cmu[i].mid(3).toInt(), qPrintable(cmu.join(", ")));
  QVERIFY(cmu.indexOf("cmu09") < cmu.indexOf("cmu16") &&
          cmu.indexOf("cmu16") < cmu.indexOf("cmu127"));
  // Derived transitions are listed too.
  QVERIFY(findItem(tree, "Derived transitions", SessionBrowser::GroupItem));
  QVERIFY(window->browser()->failureItems().isEmpty());
  // A transition is selected on load so the charts are never empty.
  QVERIFY(window->stepBars()->hasGraph());
  QVERIFY(window->velocityBand()->hasGraph());
}

void StudioTest::selectingTransitionUpdatesChartsAndTree() {
  auto window = loadedWindow();
  QVERIFY(window);
  QTreeWidget* tree = window->browser()->tree();
  QTreeWidgetItem* item = cmu127WalkRun(tree);
  QVERIFY(item);
  QSignalSpy spy(window->controller(), &StudioController::selectionChanged);
  tree->setCurrentItem(item);  // as a click does
  QVERIFY(spy.count() >= 1);
  QCOMPARE(window->controller()->selectedOrigin(), QString("walk"));
  QCOMPARE(window->controller()->selectedTarget(), QString("run"));
  const TransitionGraph& bars = window->stepBars()->view().graph();
  const TransitionGraph& band = window->velocityBand()->view().graph();
  QCOMPARE(QString::fromStdString(bars.origin), QString("walk"));
  QCOMPARE(QString::fromStdString(bars.target), QString("run"));
  QCOMPARE(QString::fromStdString(band.origin), QString("walk"));
  QCOMPARE(QString::fromStdString(band.target), QString("run"));
  QCOMPARE(bars.takes.size(),
           window->controller()->session()->table().findGraph("walk", "run")->takes.size());
  QVERIFY(window->velocityBand()->view().plotCount() > 0);
  QCOMPARE(tree->currentItem(), item);

  // Selecting another transition through the window moves the tree's selection.
  QVERIFY(window->controller()->selectTransition("run", "stop"));
  QCOMPARE(tree->currentItem()->data(0, SessionBrowser::OriginRole).toString(), QString("run"));
  QCOMPARE(QString::fromStdString(window->stepBars()->view().graph().target), QString("stop"));
  QVERIFY(!window->controller()->selectTransition("fly", "swim"));
}

void StudioTest::selectingTakePlaysTenFrames() {
  auto window = loadedWindow();
  QVERIFY(window);
  QTreeWidget* tree = window->browser()->tree();
  QTreeWidgetItem* walkRun = cmu127WalkRun(tree);
  QVERIFY(walkRun);
  QTreeWidgetItem* takeItem = nullptr;
  for (int i = 0; i < walkRun->childCount(); ++i) {
    if (walkRun->child(i)->data(0, SessionBrowser::TakeRole).toString() == kTake)
      takeItem = walkRun->child(i);
  }
  QVERIFY(takeItem);
  tree->setCurrentItem(takeItem);
  QCOMPARE(takeName(window->controller()->selectedTake()), kTake);
  // Both charts highlight the take's row / profile.
  QVERIFY(window->stepBars()->view().highlightedTake() >= 0);
  QVERIFY(window->velocityBand()->view().highlightedTake() >= 0);

  PlaybackPanel* playback = window->playback();
  QVERIFY(playback->hasCharacters());
  Timeline* timeline = playback->timeline();
  const auto prepared = window->controller()->session()->prepared({kTake.toStdString()});
  QCOMPARE(timeline->frameCount(), prepared->frameCount());
  QCOMPARE(timeline->frame(), 0);
  const Eigen::Vector3d rootAt0 = playback->view().jointPositionM(0, 0);

  // Space plays (a window-wide shortcut), Space again pauses.
  window->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window.get()));
  tree->setFocus();
  QTest::keyClick(window.get(), Qt::Key_Space);
  QVERIFY(timeline->isPlaying());
  QTRY_VERIFY_WITH_TIMEOUT(timeline->frame() >= 10, 20000);
  QTest::keyClick(window.get(), Qt::Key_Space);
  QVERIFY(!timeline->isPlaying());
  const int reached = timeline->frame();
  QVERIFY(reached >= 10);
  // The 3D view shows exactly the timeline's frame, and the skeleton moved.
  QCOMPARE(playback->view().frame(), reached);
  QVERIFY((playback->view().jointPositionM(0, 0) - rootAt0).norm() > 1e-4);

  // Frame step, first and last.
  QTest::keyClick(window.get(), Qt::Key_Right);
  QCOMPARE(timeline->frame(), reached + 1);
  QTest::keyClick(window.get(), Qt::Key_Left);
  QTest::keyClick(window.get(), Qt::Key_Left);
  QCOMPARE(timeline->frame(), reached - 1);
  QTest::keyClick(window.get(), Qt::Key_End);
  QCOMPARE(timeline->frame(), prepared->frameCount() - 1);
  QTest::keyClick(window.get(), Qt::Key_Home);
  QCOMPARE(timeline->frame(), 0);

  // Speed is limited to 0.25x - 2x; the read-out names the step under the frame.
  timeline->setSpeed(8.0);
  QCOMPARE(timeline->speed(), 2.0);
  timeline->setSpeed(0.1);
  QCOMPARE(timeline->speed(), 0.25);
  const TakeAnalysis* analysis = window->controller()->session()->analysis({kTake.toStdString()});
  QVERIFY(analysis && analysis->steps.steps.size() > 2);
  const Step& step = analysis->steps.steps[2];
  timeline->setFrame(step.startFrame);
  QCOMPARE(playback->currentStep(), 2);
  QVERIFY(playback->findChild<QLabel*>("stepReadout")->text().startsWith("step 2:"));
  // Contacts are shown for the take (flags from the analysis, one per frame).
  QVERIFY(playback->characters().front().contacts.has_value());
}

void StudioTest::speedKeysMatchSpeedBox() {
  auto window = loadedWindow();
  QVERIFY(window);
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  Timeline* timeline = window->playback()->timeline();
  auto* box = timeline->findChild<QComboBox*>("speedBox");
  QVERIFY(box);
  auto boxShowsSpeed = [&] {
    return box->currentData().toDouble() == timeline->speed() &&
           box->currentText() == QString::number(timeline->speed()) + "x";
  };
  window->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window.get()));
  QCOMPARE(timeline->speed(), 1.0);
  // ] and [ walk through the listed speeds, and the box follows every step.
  QList<double> up;
  for (int i = 0; i < 4; ++i) {
    QTest::keyClick(window.get(), Qt::Key_BracketRight);
    QVERIFY2(boxShowsSpeed(), qPrintable(QString::number(timeline->speed())));
    up << timeline->speed();
  }
  QCOMPARE(up, (QList<double>{1.5, 2.0, 2.0, 2.0}));
  QList<double> down;
  for (int i = 0; i < 7; ++i) {
    QTest::keyClick(window.get(), Qt::Key_BracketLeft);
    QVERIFY2(boxShowsSpeed(), qPrintable(QString::number(timeline->speed())));
    down << timeline->speed();
  }
  QCOMPARE(down, (QList<double>{1.5, 1.0, 0.75, 0.5, 0.25, 0.25, 0.25}));
  // A speed the box does not list (an old saved setting) plays as the nearest listed one.
  timeline->setSpeed(1.4);
  QCOMPARE(timeline->speed(), 1.5);
  QVERIFY(boxShowsSpeed());
  // Choosing in the box sets the speed.
  box->setCurrentIndex(box->findData(0.75));
  QCOMPARE(timeline->speed(), 0.75);
}

void StudioTest::clickingStepSeeksPlayback() {
  auto window = loadedWindow();
  QVERIFY(window);
  QVERIFY(window->controller()->selectTransition("walk", "run"));
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  window->stepBars()->setPanels(views::StepPanels::Before);
  VtkHost* host = window->stepBars()->host();
  host->refresh();
  QApplication::processEvents();
  const views::StepBarsView& view = window->stepBars()->view();
  const int row = view.highlightedTake();
  QVERIFY(row >= 0);
  const TakeAlignment& alignment = view.graph().takes[static_cast<size_t>(row)];
  QVERIFY(alignment.steps.size() >= 2);
  const int slot = 1;
  const auto centre = view.stepCentreInScene(views::StepPanel::Before, row, slot);
  QVERIFY(centre.has_value());
  const double ratio = host->devicePixelRatioF();
  const QPoint pos(static_cast<int>(centre->first / ratio),
                   host->height() - 1 - static_cast<int>(centre->second / ratio));
  QSignalSpy spy(window->stepBars(), &StepBarsPanel::stepClicked);
  QTest::mouseClick(host, Qt::LeftButton, Qt::NoModifier, pos);
  QCOMPARE(spy.count(), 1);
  const int stepIndex = alignment.steps[slot].stepIndex;
  QCOMPARE(spy.front().at(1).toInt(), stepIndex);
  const TakeAnalysis* analysis = window->controller()->session()->analysis(alignment.take);
  QVERIFY(analysis);
  QCOMPARE(window->playback()->timeline()->frame(),
           analysis->steps.steps[static_cast<size_t>(stepIndex)].startFrame);
  QCOMPARE(window->playback()->currentStep(), stepIndex);
}

void StudioTest::cameraFollowsOrStaysFree() {
  auto window = loadedWindow();
  QVERIFY(window);
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  PlaybackPanel* playback = window->playback();
  Timeline* timeline = playback->timeline();
  vtkCamera* camera = playback->view().renderer()->GetActiveCamera();
  auto focal = [camera] {
    double p[3];
    camera->GetFocalPoint(p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  auto position = [camera] {
    double p[3];
    camera->GetPosition(p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  // Following: the focal point moves with the root between a standing and a running frame.
  playback->setFollowRoot(true);
  timeline->setFrame(0);
  const Eigen::Vector3d focalStart = focal();
  timeline->setFrame(timeline->frameCount() - 1);
  QVERIFY((focal() - focalStart).norm() > 1.0);

  // Free: the view frames the whole path once, then the user's camera stays put.
  playback->setFollowRoot(false);
  timeline->setFrame(10);
  camera->Azimuth(35.0);
  camera->Zoom(1.4);
  const Eigen::Vector3d userPosition = position();
  const Eigen::Vector3d userFocal = focal();
  timeline->setFrame(120);
  QVERIFY((position() - userPosition).norm() < 1e-9);
  QVERIFY((focal() - userFocal).norm() < 1e-9);
  playback->findChild<QCheckBox*>("showTrail")->setChecked(false);  // an option toggle too
  QVERIFY((position() - userPosition).norm() < 1e-9);
  QCOMPARE(playback->view().frame(), 120);
}

void StudioTest::followMenuActionTracksCheckBox() {
  auto findControls = [](MainWindow& window) {
    return std::make_pair(window.findChild<QAction*>("followRootAction"),
                          window.playback()->findChild<QCheckBox*>("followRoot"));
  };
  {
    auto window = loadedWindow();
    QVERIFY(window);
    const auto [action, box] = findControls(*window);
    QVERIFY(action && box);
    QVERIFY(action->isChecked() && box->isChecked());
    box->setChecked(false);  // as a click on the check box does
    QVERIFY(!action->isChecked());
    QVERIFY(!window->playback()->followRoot());
    action->trigger();  // the menu
    QVERIFY(box->isChecked());
    QVERIFY(window->playback()->followRoot());
    window->playback()->setFollowRoot(false);
    QVERIFY(!action->isChecked());
  }
  {
    // --follow off
    MainWindow window(false);
    StudioArgs args;
    args.inputs = QStringList{samplesManifest()};
    args.follow = "off";
    QString error;
    QVERIFY2(window.applyArgsAndWait(args, error), qPrintable(error));
    const auto [action, box] = findControls(window);
    QVERIFY(!box->isChecked());
    QVERIFY(!action->isChecked());
  }
  {
    // The saved setting.
    StudioSettings settings(true);
    const QVariant before = settings.value("playback/follow", true);
    settings.setValue("playback/follow", false);
    MainWindow window(true);
    const auto [action, box] = findControls(window);
    QVERIFY(!box->isChecked());
    QVERIFY(!action->isChecked());
    settings.setValue("playback/follow", before);
  }
}

void StudioTest::synthesisShowsOverlayAndPlays() {
  auto window = loadedWindow();
  QVERIFY(window);
  SynthesisPanel* panel = window->synthesisPanel();
  QVERIFY(panel->setTransition("walk", "run"));
  // Bounds come from the table: the spin boxes are limited to them.
  const VelocityBounds& walk = window->controller()->session()->table().bounds.at("walk");
  QVERIFY(std::abs(panel->fromControl()->spinBox()->minimum() - walk.minMps) < 0.006);
  QVERIFY(std::abs(panel->fromControl()->spinBox()->maximum() - walk.maxMps) < 0.006);
  panel->fromControl()->setValueMps(walk.maxMps + 5.0);  // clamped to the bound
  QVERIFY(panel->fromControl()->valueMps() <= walk.maxMps + 0.005);
  panel->setVelocities(1.2, 3.6);
  QVERIFY(window->controller()->selectTransition("walk", "run"));
  const int plotsBefore = window->velocityBand()->view().plotCount();
  QVERIFY(!window->velocityBand()->view().overlay().has_value());

  QTest::mouseClick(panel->findChild<QPushButton*>("synthesizeButton"), Qt::LeftButton);
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  const auto outcome = window->controller()->synthesis();
  QVERIFY2(outcome && outcome->result, outcome ? qPrintable(outcome->error) : "no outcome");
  QCOMPARE(outcome->request.vFromMps, 1.2);
  QCOMPARE(outcome->request.vToMps, 3.6);
  // The overlay is on the band chart (the selected transition follows the synthesis).
  QCOMPARE(window->controller()->selectedOrigin(), QString("walk"));
  const auto& overlay = window->velocityBand()->view().overlay();
  QVERIFY(overlay.has_value());
  QCOMPARE(static_cast<size_t>(overlay->achieved.speedMps.size()), outcome->result->steps.size());
  QVERIFY(window->velocityBand()->view().plotCount() > plotsBefore);
  // The 3D view plays the synthesised motion.
  PlaybackPanel* playback = window->playback();
  QCOMPARE(playback->characters().size(), size_t{1});
  QCOMPARE(playback->characters().front().motion->frameCount(),
           outcome->result->motion.frameCount());
  QCOMPARE(playback->timeline()->frameCount(), outcome->result->motion.frameCount());
  // Beside the nearest real take: a second character.
  panel->setBesideNearest(true);
  QCOMPARE(playback->characters().size(), size_t{2});
  QVERIFY(playback->characters()[1].label.contains("nearest"));
  QVERIFY(panel->findChild<QPushButton*>("exportBvhButton")->isEnabled());

  // A request the table cannot serve comes back as an error naming what it holds.
  SynthesisRequest unknown;
  unknown.origin = "fly";
  unknown.target = "swim";
  unknown.vFromMps = 1.0;
  unknown.vToMps = 2.0;
  const auto failed = runSynthesis(window->controller()->session(), unknown);
  QVERIFY(!failed->result);
  QVERIFY2(failed->error.contains("walk>run"), qPrintable(failed->error));
}

void StudioTest::synthesisStartsFromSelectedGraph() {
  auto window = loadedWindow();
  QVERIFY(window);
  const LookupTable& table = window->controller()->session()->table();
  const TransitionGraph* runStop = table.findGraph("run", "stop");
  const TransitionGraph* runJump = table.findGraph("run", "jump");
  QVERIFY(runStop && runJump);
  // The two run pairs start at different velocities (3.85 and 2.41 m/s on the shared takes):
  // the origin velocity must follow the pair, not the first pair chosen with that origin.
  // The graph's mean at that end, clamped into the action's bounds.
  auto expected = [&table](const TransitionGraph& g, bool originSide) {
    const GraphPoint& p = originSide ? g.points.front() : g.points.back();
    const auto it = table.bounds.find(originSide ? g.origin : g.target);
    return it == table.bounds.end() ? p.meanMps
                                    : std::clamp(p.meanMps, it->second.minMps, it->second.maxMps);
  };
  const double runStopFrom = expected(*runStop, true);
  const double runStopTo = expected(*runStop, false);
  const double runJumpFrom = expected(*runJump, true);
  QVERIFY(std::abs(runStopFrom - runJumpFrom) > 0.5);
  QCOMPARE(SynthesisPanel::defaultVelocityMps(table, *runStop, true), runStopFrom);

  SynthesisPanel* panel = window->synthesisPanel();
  QVERIFY(window->controller()->selectTransition("run", "jump"));
  QVERIFY(std::abs(panel->fromControl()->valueMps() - runJumpFrom) < 0.006);
  QVERIFY(window->controller()->selectTransition("run", "stop"));
  QVERIFY(std::abs(panel->fromControl()->valueMps() - runStopFrom) < 0.006);
  QVERIFY(std::abs(panel->toControl()->valueMps() - runStopTo) < 0.006);
  // The same pair chosen again keeps what the user entered.
  panel->setVelocities(4.0, std::nullopt);
  QVERIFY(panel->setTransition("run", "stop"));
  QVERIFY(std::abs(panel->fromControl()->valueMps() - 4.0) < 0.006);

  // --synthesize without velocities, on a fresh window (run > jump is not the first graph).
  auto fresh = std::make_unique<MainWindow>(false);
  StudioArgs args;
  args.inputs = QStringList{samplesManifest()};
  SynthRequest request;
  request.origin = "run";
  request.target = "stop";
  args.synth = request;
  QString error;
  QVERIFY2(fresh->applyArgsAndWait(args, error), qPrintable(error));
  QVERIFY(fresh->controller()->synthesis() && fresh->controller()->synthesis()->result);
  QVERIFY(std::abs(fresh->controller()->synthesis()->request.vFromMps - runStopFrom) < 0.006);
  QVERIFY(std::abs(fresh->controller()->synthesis()->request.vToMps - runStopTo) < 0.006);
}

void StudioTest::nearestTakePlaysItsWindowAligned() {
  auto window = loadedWindow();
  QVERIFY(window);
  SynthesisPanel* panel = window->synthesisPanel();
  QVERIFY(panel->setTransition("walk", "run"));
  panel->setVelocities(1.2, 3.6);
  panel->setBesideNearest(true);
  window->synthesize();
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(window->controller()->synthesis() && window->controller()->synthesis()->result);
  const SynthesisResult& result = *window->controller()->synthesis()->result;
  PlaybackPanel* playback = window->playback();
  QCOMPARE(playback->characters().size(), size_t{2});

  // The real take plays only the steps of the synthesis' window: from the strike of its first
  // step there to the end of its last one.
  const TransitionGraph* graph = window->controller()->session()->table().findGraph("walk", "run");
  QVERIFY(graph);
  const TakeAlignment* alignment = nullptr;
  for (const TakeAlignment& a : graph->takes) {
    if (result.window.nearestTake && a.take == *result.window.nearestTake) alignment = &a;
  }
  QVERIFY2(alignment,
           result.window.nearestTake ? result.window.nearestTake->name().c_str() : "none");
  int first = -1, last = -1;
  for (const AlignedStep& step : alignment->steps) {
    if (!step.kept || step.alignedIndex < result.window.firstAligned ||
        step.alignedIndex > result.window.lastAligned)
      continue;
    if (first < 0) first = step.startFrame;
    last = step.endFrame;
  }
  QVERIFY(first > 0);  // 127_04 and its kin stand or walk first: the crop matters
  const auto prepared = window->controller()->session()->prepared(alignment->take);
  last = std::min(last, prepared->frameCount() - 1);
  const PlaybackCharacter& real = playback->characters()[1];
  QCOMPARE(real.motion->frameCount(), last - first + 1);
  QVERIFY((real.motion->rootTranslationM(0) - prepared->rootTranslationM(first)).norm() < 1e-9);
  QVERIFY(real.contacts.has_value());
  QCOMPARE(static_cast<int>(real.contacts->left.size()), real.motion->frameCount());

  // Both start at one place (a lane apart) and set off the same way.
  QVERIFY(playback->view().options().alignStarts);
  auto horizontal = [](Eigen::Vector3d v) {
    v.y() = 0.0;
    return v;
  };
  playback->timeline()->setFrame(0);
  const Eigen::Vector3d synthStart = horizontal(playback->view().jointPositionM(0, 0));
  const Eigen::Vector3d realStart = horizontal(playback->view().jointPositionM(1, 0));
  QVERIFY2(std::abs((realStart - synthStart).norm() - PlaybackPanel::kLaneSpacingM) < 0.1,
           qPrintable(QString::number((realStart - synthStart).norm())));
  playback->timeline()->setFrame(45);
  const Eigen::Vector3d synthTravel =
      horizontal(playback->view().jointPositionM(0, 0)) - synthStart;
  const Eigen::Vector3d realTravel = horizontal(playback->view().jointPositionM(1, 0)) - realStart;
  QVERIFY(synthTravel.norm() > 0.3 && realTravel.norm() > 0.3);
  const double cosAngle = synthTravel.normalized().dot(realTravel.normalized());
  QVERIFY2(cosAngle > std::cos(25.0 * M_PI / 180.0), qPrintable(QString::number(cosAngle)));
}

void StudioTest::synthesisSummaryFitsThePanel() {
  auto window = loadedWindow();
  QVERIFY(window);
  SynthesisPanel* panel = window->synthesisPanel();
  QVERIFY(panel->setTransition("run", "stop"));
  panel->setVelocities(4.2, 0.6);
  window->synthesize();
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(window->controller()->synthesis() && window->controller()->synthesis()->result);
  auto* summary = panel->findChild<QTextBrowser*>("synthesisSummary");
  QVERIFY(summary && summary->isVisible());
  QApplication::processEvents();
  QTextDocument* doc = summary->document();
  doc->documentLayout()->documentSize();  // lays the whole document out
  // At the panel's default width nothing scrolls sideways...
  QCOMPARE(summary->horizontalScrollBar()->maximum(), 0);
  // ... and no word is broken: every wrapped line starts after a space (or a slash of a path),
  // not in the middle of a heading or a clip's name.
  int tableRows = 0;
  for (QTextBlock block = doc->begin(); block.isValid(); block = block.next()) {
    const QTextLayout* layout = block.layout();
    if (!layout) continue;
    if (block.text() == "achieved") ++tableRows;
    for (int i = 1; i < layout->lineCount(); ++i) {
      const int at = layout->lineAt(i).textStart();
      const QChar before = block.text().at(at - 1);
      QVERIFY2(
          before.isSpace() || before == '/' || before == '-',
          qPrintable(QString("'%1' breaks after '%2'").arg(block.text(), block.text().left(at))));
    }
  }
  QCOMPARE(tableRows, 1);  // the table is there (its header cell "achieved")
  // The clips and the warnings' takes are named by file (only the nearest take keeps its
  // folder, in the text above).
  QVERIFY(doc->toPlainText().contains("127_"));
  QVERIFY(doc->toPlainText().count("cmu_asfamc/") <= 1);
  QVERIFY(!doc->toPlainText().contains("accad_CC-BY-3.0/"));
}

void StudioTest::synthesisPanelShowsTheQualityAsWritten() {
  auto window = loadedWindow();
  QVERIFY(window);
  SynthesisPanel* panel = window->synthesisPanel();
  QVERIFY(panel->setTransition("walk", "run"));
  panel->setVelocities(1.2, 3.4);
  window->synthesize();
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  const auto outcome = window->controller()->synthesis();
  QVERIFY(outcome && outcome->result);
  QVERIFY2(outcome->quality.has_value(), qPrintable(outcome->qualityError));
  // The panel's figures are the written file's: the motion exported as BVH and measured on its
  // own gives the same numbers (a figure copied from the plan would not).
  QTemporaryDir dir;
  const std::string bvh = (dir.path() + "/synthesis.bvh").toStdString();
  io::writeBvh(outcome->result->motion, bvh);
  QualityOptions options;
  options.steps = pipeline::tableStepConfig(window->controller()->session()->table());
  const MotionQuality written = pipeline::measureWrittenFile(bvh, outcome->expectations, options);
  QCOMPARE(outcome->quality->lock.plantedFrames, written.lock.plantedFrames);
  QCOMPARE(outcome->quality->lock.missedFrames, written.lock.missedFrames);
  QCOMPARE(outcome->quality->flights.size(), written.flights.size());
  QVERIFY(std::abs(outcome->quality->headingDriftDeg - written.headingDriftDeg) < 1e-9);
  QVERIFY(std::abs(outcome->quality->maxSeamAccelerationRatio - written.maxSeamAccelerationRatio) <
          1e-9);
  const QString text =
      panel->findChild<QTextBrowser*>("synthesisSummary")->document()->toPlainText();
  QVERIFY2(text.contains("As written"), qPrintable(text));
  QVERIFY2(text.contains(QString("heading drifts %1").arg(written.headingDriftDeg, 0, 'f', 1)),
           qPrintable(text));
  QVERIFY2(text.contains(QString("foot lock missed %1 of %2 frames")
                             .arg(written.lock.missedFrames)
                             .arg(written.lock.plantedFrames)),
           qPrintable(text));
  QVERIFY2(
      text.contains(QString("roughest seam %1").arg(written.maxSeamAccelerationRatio, 0, 'f', 2)),
      qPrintable(text));
  // Accepted or not, it says which.
  QVERIFY(text.contains("Meets every acceptance threshold") || text.contains("Not accepted:"));
}

void StudioTest::sliderDragUpdatesPreviewLive() {
  auto window = loadedWindow();
  QVERIFY(window);
  SynthesisPanel* panel = window->synthesisPanel();
  QVERIFY(panel->setTransition("walk", "run"));
  panel->setVelocities(1.2, 3.4);
  window->synthesize();
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(window->controller()->synthesis() && window->controller()->synthesis()->result);
  QSignalSpy spy(window->controller(), &StudioController::synthesisChanged);
  QSlider* slider = panel->toControl()->slider();
  // A drag: the slider is down while its value moves.
  slider->setSliderDown(true);
  slider->setValue(slider->maximum());
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(spy.count() >= 1);
  QVERIFY(!window->controller()->synthesis()->final);  // a live preview
  // The request is the control's value (two decimals), clamped into the action's bounds.
  QVERIFY(std::abs(window->controller()->synthesis()->request.vToMps -
                   panel->toControl()->maxMps()) < 0.006);
  slider->setSliderDown(false);
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(window->controller()->synthesis()->final);
  const auto& overlay = window->velocityBand()->view().overlay();
  QVERIFY(overlay.has_value());
  QVERIFY(std::abs(overlay->requested.speedMps.back() - panel->toControl()->maxMps()) < 0.05);
}

void StudioTest::exportsChartsTableFrameBvhAndReport() {
  auto window = loadedWindow();
  QVERIFY(window);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  window->synthesisPanel()->setVelocities(1.2, 3.6);
  window->synthesize();
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(window->controller()->synthesis() && window->controller()->synthesis()->result);

  const QString svg = dir.filePath("bands.svg");
  window->exportChart(MainWindow::Chart::VelocityBand, svg);
  QFile svgFile(svg);
  QVERIFY(svgFile.open(QIODevice::ReadOnly));
  const QByteArray svgText = svgFile.readAll();
  QVERIFY(svgText.contains("<svg"));
  QVERIFY2(svgText.contains("aligned step"), "the axis title is text in the SVG");
  // Nothing of the selection in the figure unless asked: 127_04 is selected (and highlighted
  // on screen), the exported band does not name it.
  QVERIFY(window->velocityBand()->view().highlightedTake() >= 0);
  QVERIFY2(!svgText.contains("127_04"), "the GUI's selection went into the figure");
  // What `stepgraph render bands` writes by default, from the session's table: same size.
  const QString bandPng = dir.filePath("bands.png");
  window->exportChart(MainWindow::Chart::VelocityBand, bandPng);
  const QString cliTable = dir.filePath("cli-lookup.json");
  window->controller()->exportLookupTable(cliTable);
  const QString cliPng = dir.filePath("cli-bands.png");
  QProcess cli;
  cli.start(STEPGRAPH_CLI_PATH, {"render", "bands", "--table", cliTable, "--from", "walk", "--to",
                                 "run", "--out", cliPng});
  QVERIFY(cli.waitForFinished(120000));
  QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
  QCOMPARE(QImage(bandPng).size(), QImage(cliPng).size());
  QCOMPARE(QImage(bandPng).size().width(), 2100);  // the page preset: 7 in at 300 dpi
  const QString pdf = dir.filePath("bars.pdf");
  window->exportChart(MainWindow::Chart::StepBars, pdf);
  QFile pdfFile(pdf);
  QVERIFY(pdfFile.open(QIODevice::ReadOnly));
  QVERIFY(pdfFile.read(5) == "%PDF-");
  const QString png = dir.filePath("bars.png");
  window->exportChart(MainWindow::Chart::StepBars, png);
  QImage barsImage(png);
  QVERIFY(!barsImage.isNull());
  // The on-screen chart survives the export (it is re-attached to its widget).
  QCOMPARE(window->stepBars()->view().window(), window->stepBars()->host()->renderWindow());

  // Asked for: the highlighted take goes into the figure.
  views::FigureOptions highlighted = window->figureContext(MainWindow::Chart::VelocityBand).options;
  highlighted.highlight = kTake.toStdString();
  highlighted.format = views::ExportFormat::Svg;
  const QString withTake = dir.filePath("bands-highlight.svg");
  window->exportFigure(MainWindow::Chart::VelocityBand, highlighted, withTake, false);
  QFile withTakeFile(withTake);
  QVERIFY(withTakeFile.open(QIODevice::ReadOnly));
  QVERIFY(withTakeFile.readAll().contains("127_04"));

  const QString bvh = dir.filePath("synth.bvh");
  window->controller()->exportSynthesisBvh(bvh);
  const Motion reread = io::readBvh(bvh.toStdString());
  QCOMPARE(reread.frameCount(), window->controller()->synthesis()->result->motion.frameCount());
  QCOMPARE(reread.jointCount(), window->controller()->synthesis()->result->motion.jointCount());

  const QString report = dir.filePath("synth.json");
  window->controller()->exportSynthesisReport(report);
  QFile reportFile(report);
  QVERIFY(reportFile.open(QIODevice::ReadOnly));
  const QJsonObject json = QJsonDocument::fromJson(reportFile.readAll()).object();
  QCOMPARE(json.value("schema").toString(), QString("stepgraph.synthesis/1"));
  QCOMPARE(json.value("origin").toString(), QString("walk"));
  QVERIFY(json.value("motion_path").toString().isEmpty() ||
          json.value("motion_path").toString().endsWith("synth.bvh"));

  const QString table = dir.filePath("lookup.json");
  window->controller()->exportLookupTable(table);
  const LookupTable back = io::readLookupTable(table.toStdString());
  QCOMPARE(back.graphs.size(), window->controller()->session()->table().graphs.size());

  const QString frame = dir.filePath("frame.png");
  window->playback()->timeline()->setFrame(20);
  window->exportFrame(frame);
  const QImage frameImage(frame);
  QVERIFY(!frameImage.isNull());
  QCOMPARE(frameImage.size(),
           window->playback()->host()->size() * window->playback()->host()->devicePixelRatioF());
  // At a chosen size (File > Export > Current 3D Frame asks for one), not only the view's.
  const QString sized = dir.filePath("frame-1600x900.png");
  window->exportFrame(sized, views::ImageSize{1600, 900});
  const QImage sizedImage(sized);
  QCOMPARE(sizedImage.size(), QSize(1600, 900));
  // The skeleton is drawn, not only the background: many distinct colours.
  QSet<QRgb> colours;
  for (int y = 0; y < sizedImage.height(); y += 7)
    for (int x = 0; x < sizedImage.width(); x += 7) colours.insert(sizedImage.pixel(x, y));
  QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
}

void StudioTest::badFileIsListedOthersLoad() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  QVERIFY(copyFile(QDir(samplesDir()).filePath("cmu_bvh/02/02_01.bvh"), dir.filePath("02_01.bvh")));
  QVERIFY(copyFile(QDir(samplesDir()).filePath("cmu_bvh/09/09_01.bvh"), dir.filePath("09_01.bvh")));
  {
    std::ofstream bad(dir.filePath("broken.bvh").toStdString());
    bad << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n";
  }
  auto window = loadedWindow({dir.path()});
  QVERIFY(window);
  const auto session = window->controller()->session();
  QVERIFY(session);
  QCOMPARE(static_cast<int>(session->takes.size()), 2);
  QCOMPARE(static_cast<int>(session->failures.size()), 1);
  const QList<QTreeWidgetItem*> failures = window->browser()->failureItems();
  QCOMPARE(failures.size(), 1);
  QVERIFY(failures.front()->text(0).contains("broken.bvh"));
  // The status column starts with the error (the file is in the first column); the tooltip
  // has the whole "file:line: message".
  const QString status = failures.front()->text(1);
  QVERIFY2(status.startsWith("line 4: "), qPrintable(status));
  QVERIFY2(!status.contains(dir.path()), qPrintable(status));
  QVERIFY2(status.contains("expected"), qPrintable(status));
  QVERIFY2(failures.front()->toolTip(1).contains("broken.bvh:4: "),
           qPrintable(failures.front()->toolTip(1)));
  QVERIFY(failures.front()->toolTip(1).endsWith(status.mid(QString("line 4: ").size())));
  // The good takes are analysed and in the tree.
  QVERIFY(window->browser()->findTake(ref("02_01.bvh")));
  QVERIFY(window->browser()->findTake(ref("09_01.bvh")));
  QVERIFY(window->controller()->selectTake(ref("02_01.bvh")));
  QVERIFY(window->playback()->hasCharacters());

  // Files opened one by one: the same.
  window->controller()->openInputs({dir.filePath("broken.bvh"), dir.filePath("02_01.bvh")});
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QCOMPARE(static_cast<int>(window->controller()->session()->takes.size()), 1);
  QCOMPARE(window->browser()->failureItems().size(), 1);
}

void StudioTest::skippedTPoseIsHandledNotAWarning() {
  // cmu_bvh/02/02_01.bvh starts with a synthetic T-pose, skipped on load (no skip_frames in the
  // manifest; always for a file opened on its own): handled, so no warning advises the skip.
  const QString bvh = QDir(samplesDir()).filePath("cmu_bvh/02/02_01.bvh");
  for (const QStringList& inputs : {QStringList{samplesManifest()}, QStringList{bvh}}) {
    auto window = loadedWindow(inputs);
    QVERIFY(window);
    const QString take = inputs.front() == bvh ? "02_01.bvh" : "cmu_bvh/02/02_01.bvh";
    QTreeWidgetItem* item = window->browser()->findTake(ref(take));
    QVERIFY2(item, qPrintable(take));
    QVERIFY2(!item->text(1).contains("warning"), qPrintable(item->text(1)));
    QVERIFY2(item->text(1).startsWith("loaded"), qPrintable(item->text(1)));
    const QString tip = item->toolTip(1);
    QVERIFY2(tip.contains("file frame 0 skipped automatically") && tip.contains("T-pose"),
             qPrintable(tip));
    QVERIFY2(!tip.contains("--skip-frames"), qPrintable(tip));
    const TakeAnalysis* analysis = window->controller()->session()->analysis(ref(take));
    QVERIFY(analysis);
    QVERIFY(analysis->warnings.empty());
    QCOMPARE(analysis->firstFileFrame, 1);
  }
}

void StudioTest::missingManifestEntryIsListed() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  QDir(dir.path()).mkpath("127");
  for (const char* f : {"127.asf", "127_04.amc"})
    QVERIFY(copyFile(QDir(samplesDir()).filePath(QString("cmu_asfamc/127/") + f),
                     dir.filePath(QString("127/") + f)));
  {
    std::ofstream manifest(dir.filePath("MANIFEST.tsv").toStdString());
    manifest << "file\tsubject\tactions\n"
             << "127/127_04.amc\tcmu127\tstand>walk>run\n"
             << "127/127_99.amc\tcmu127\twalk>run\n"
             << "127/127_04.amc\tcmu127\tfly>\n";
  }
  auto window = loadedWindow({dir.filePath("MANIFEST.tsv")});
  QVERIFY(window);
  QCOMPARE(static_cast<int>(window->controller()->session()->takes.size()), 1);
  QCOMPARE(static_cast<int>(window->controller()->session()->failures.size()), 2);
  QCOMPARE(window->browser()->failureItems().size(), 2);
  QVERIFY(window->controller()->session()->table().findGraph("walk", "run"));
}

void StudioTest::analysisParametersRerun() {
  const AnalysisOptions defaults;
  AnalysisOptions edited;
  QString error;
  QVERIFY(!AnalysisDialog::applyValues(defaults, {{"contact.on_speed_mps", "fast"}}, true, true,
                                       60.0, edited, error));
  QVERIFY2(error.contains("contact.on_speed_mps"), qPrintable(error));
  QVERIFY(AnalysisDialog::applyValues(defaults, {{"contact.on_speed_mps", "0.5"}}, false, true,
                                      60.0, edited, error));
  QCOMPARE(edited.steps.contact.onSpeedMps, 0.5);
  QVERIFY(!edited.mirror);

  auto window = loadedWindow();
  QVERIFY(window);
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  const size_t takesBefore = window->controller()->session()->result.takes.size();
  window->controller()->reanalyse(edited);
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QVERIFY(!window->controller()->session()->options.mirror);
  QCOMPARE(window->controller()->session()->result.takes.size(),
           takesBefore / 2);  // no mirrored copies
  QCOMPARE(window->controller()->session()->options.steps.contact.onSpeedMps, 0.5);
  // The selection survives a re-run.
  QCOMPARE(takeName(window->controller()->selectedTake()), kTake);
  QCOMPARE(window->controller()->selectedOrigin(), QString("walk"));

  // The dialog itself edits the same options.
  AnalysisDialog dialog(window->controller()->analysisOptions());
  QVERIFY(!dialog.findChild<QCheckBox*>("mirror")->isChecked());
  QVERIFY(dialog.findChild<QLineEdit*>("contact.on_speed_mps"));
  // Numbers as people read them (issue 23: the dialog showed 0.0333333333333333), and a field
  // left as shown keeps its exact value: accepting the dialog untouched changes no option.
  QCOMPARE(dialog.findChild<QLineEdit*>("contact.speed_span_s")->text(), QString("0.0333333"));
  dialog.accept();
  QCOMPARE(dialog.result(), int(QDialog::Accepted));
  QCOMPARE(dialog.options().steps.contact.speedSpanS, 1.0 / 30.0);
  QCOMPARE(dialog.options().steps.contact.onSpeedMps, 0.5);
}

void StudioTest::loadingConfigRerunsOrReportsLine() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  auto writeText = [](const QString& path, const QByteArray& text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
  };
  const QString good = dir.filePath("no_mirror.json");
  QVERIFY(writeText(good,
                    "{\n  \"schema\": \"stepgraph.config/1\",\n"
                    "  \"analysis\": { \"mirror\": false },\n"
                    "  \"contact\": { \"on_speed_mps\": 0.5 }\n}\n"));
  // A syntax error on line 3.
  const QString bad = dir.filePath("broken.json");
  QVERIFY(writeText(bad, "{\n  \"contact\": {\n    \"on_speed_mps\": ,\n  }\n}\n"));
  QCOMPARE(parseStudioArgs({"s", "--config", good}).args.configPath, good);

  auto window = loadedWindow();
  QVERIFY(window);
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  const size_t takesBefore = window->controller()->session()->result.takes.size();
  QString error;
  QVERIFY2(window->controller()->loadAnalysisConfig(good, error), qPrintable(error));
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QCOMPARE(window->controller()->session()->result.takes.size(),
           takesBefore / 2);  // no mirrored copies
  QCOMPARE(window->controller()->session()->options.steps.contact.onSpeedMps, 0.5);
  QCOMPARE(takeName(window->controller()->selectedTake()), kTake);
  QCOMPARE(window->controller()->analysisConfigPath(), QFileInfo(good).absoluteFilePath());
  // The parameters dialog shows the loaded values.
  {
    AnalysisDialog dialog(window->controller()->analysisOptions());
    QVERIFY(!dialog.findChild<QCheckBox*>("mirror")->isChecked());
    QCOMPARE(dialog.findChild<QLineEdit*>("contact.on_speed_mps")->text().toDouble(), 0.5);
  }

  // A malformed file: the io error names the file and line, and nothing changes.
  const std::shared_ptr<const Session> before = window->controller()->session();
  QVERIFY(!window->controller()->loadAnalysisConfig(bad, error));
  QVERIFY2(error.contains("broken.json:3"), qPrintable(error));
  QVERIFY(!window->controller()->busy());
  QVERIFY(window->controller()->waitForIdle(kLoadTimeoutMs));
  QCOMPARE(window->controller()->session(), before);
  QCOMPARE(window->controller()->analysisOptions().steps.contact.onSpeedMps, 0.5);
  QVERIFY(!window->controller()->analysisOptions().mirror);
  QCOMPARE(window->controller()->analysisConfigPath(), QFileInfo(good).absoluteFilePath());

  // --config with --screenshot: the same error on stderr, exit code 1, no picture.
  const QString shot = dir.filePath("shot.png");
  QProcess process;
  process.start(STEPGRAPH_STUDIO_PATH, {samplesManifest(), "--config", bad, "--screenshot", shot});
  QVERIFY(process.waitForFinished(kLoadTimeoutMs));
  QCOMPARE(process.exitCode(), 1);
  const QString err = QString::fromLocal8Bit(process.readAllStandardError());
  QVERIFY2(err.contains("--config") && err.contains("broken.json:3"), qPrintable(err));
  QVERIFY(!QFile::exists(shot));
}

void StudioTest::exportsAnalysisOutputsLikeTheCli() {
  auto window = loadedWindow();
  QVERIFY(window);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QDir studioOut(dir.filePath("studio"));
  QVERIFY(QDir().mkpath(studioOut.path()));
  window->controller()->exportAnalysisOutputs(studioOut.path());

  const LookupTable table = io::readLookupTable(studioOut.filePath("lookup.json").toStdString());
  QCOMPARE(table.graphs.size(), window->controller()->session()->table().graphs.size());
  QVERIFY(table.findGraph("walk", "run"));
  auto readAll = [](const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  };
  const QByteArray steps = readAll(studioOut.filePath("steps.csv"));
  QCOMPARE(steps.left(steps.indexOf('\n')), QByteArray(io::kStepsCsvHeader));
  QVERIFY(readAll(studioOut.filePath("graphs.csv")).startsWith("origin,target,aligned_step"));
  QVERIFY(readAll(studioOut.filePath("report.md")).startsWith("# stepgraph analysis report"));
  // No temporary file is left beside the outputs (atomic writes rename theirs), and the set's
  // manifest is written as the CLI writes it.
  QCOMPARE(studioOut.entryList(QDir::Files),
           QStringList({"clips.bin", "gait.csv", "graphs.csv", "lookup.json", "outputs.json",
                        "report.md", "steps.csv"}));

  // The CSVs are byte for byte what `stepgraph analyze --out` writes for the same takes.
  const QString cliOut = dir.filePath("cli");
  QProcess cli;
  cli.start(STEPGRAPH_CLI_PATH, {"analyze", samplesManifest(), "--out", cliOut});
  QVERIFY(cli.waitForFinished(kLoadTimeoutMs));
  QCOMPARE(cli.exitCode(), 0);
  QCOMPARE(steps, readAll(QDir(cliOut).filePath("steps.csv")));
  QCOMPARE(readAll(studioOut.filePath("graphs.csv")), readAll(QDir(cliOut).filePath("graphs.csv")));
  QCOMPARE(readAll(studioOut.filePath("gait.csv")), readAll(QDir(cliOut).filePath("gait.csv")));
  // So is the clip database the studio bakes from its takes in memory.
  QVERIFY(readAll(studioOut.filePath("clips.bin")) == readAll(QDir(cliOut).filePath("clips.bin")));
}

void StudioTest::cancelKeepsWindowResponsive() {
  auto window = loadedWindow();
  QVERIFY(window);
  const auto before = window->controller()->session();
  QSignalSpy changed(window->controller(), &StudioController::sessionChanged);
  window->controller()->reanalyse(window->controller()->analysisOptions());
  QVERIFY(window->controller()->busy());
  QPushButton* cancel = window->findChild<QPushButton*>("cancelButton");
  QVERIFY(cancel && cancel->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  QVERIFY(!window->controller()->busy());  // at once, without waiting for the worker
  // The abandoned worker stops at its next checkpoint and leaves the thread pool; delivering
  // its queued finished() must then drop the result.
  QTRY_COMPARE_WITH_TIMEOUT(QThreadPool::globalInstance()->activeThreadCount(), 0, kLoadTimeoutMs);
  QCoreApplication::processEvents();
  QCOMPARE(changed.count(), 0);
  QCOMPARE(window->controller()->session(), before);
}

void StudioTest::settingsPersistLayoutAndRecentSessions() {
  {
    MainWindow window(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.controller()->openInputs({samplesManifest()});
    QVERIFY(window.controller()->waitForIdle(kLoadTimeoutMs));
    window.playback()->timeline()->setSpeed(0.5);
    window.dock("band")->hide();
    // Every kind of analysis setting survives a restart: a scalar option, a choice, a Table I
    // cell and a per-take override, all saved as the one config JSON.
    AnalysisOptions edited = window.controller()->analysisOptions();
    setAnalysisOption(edited, "rest.min_s", "0.2");
    setAnalysisOption(edited, "analysis.inverse_mode", "reverse");
    edited.tableI.set({"walk", "run", KeyExtreme::Min, false});
    edited.takeOverrides[kTake.toStdString()] = {{"contact.on_height_m", "0.07"}};
    window.controller()->reanalyse(edited);
    QVERIFY(window.controller()->waitForIdle(kLoadTimeoutMs));
    window.close();
  }
  MainWindow again(true);
  again.show();
  QVERIFY(QTest::qWaitForWindowExposed(&again));
  {
    AnalysisOptions expected;
    setAnalysisOption(expected, "rest.min_s", "0.2");
    setAnalysisOption(expected, "analysis.inverse_mode", "reverse");
    expected.tableI.set({"walk", "run", KeyExtreme::Min, false});
    expected.takeOverrides[kTake.toStdString()] = {{"contact.on_height_m", "0.07"}};
    QCOMPARE(optionsToParameters(again.controller()->analysisOptions()),
             optionsToParameters(expected));
  }
  QCOMPARE(again.playback()->timeline()->speed(), 0.5);
  QVERIFY(!again.dock("band")->isVisible());
  StudioSettings settings(true);
  QVERIFY(!settings.recentSessions().isEmpty());
  QCOMPARE(settings.recentSessions().front(),
           QStringList{QFileInfo(samplesManifest()).absoluteFilePath()});
}

void StudioTest::noDisplayExitsWithCode2() {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  env.remove("WAYLAND_DISPLAY");
  process.setProcessEnvironment(env);
  process.start(STEPGRAPH_STUDIO_PATH, {samplesManifest()});
  QVERIFY(process.waitForFinished(60000));
  QCOMPARE(process.exitStatus(), QProcess::NormalExit);
  QCOMPARE(process.exitCode(), 2);
  const QString err = QString::fromLocal8Bit(process.readAllStandardError());
  QVERIFY2(err.contains("no X display") && err.contains("xvfb-run"), qPrintable(err));
}

void StudioTest::screenshotOptionWritesPng() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString out = dir.filePath("shot.png");
  QProcess process;
  process.start(STEPGRAPH_STUDIO_PATH, {samplesManifest(), "--select", "walk>run", "--size",
                                        "1024x700", "--screenshot", out});
  QVERIFY(process.waitForFinished(kLoadTimeoutMs));
  QCOMPARE(process.exitCode(), 0);
  const QImage image(out);
  QCOMPARE(image.size(), QSize(1024, 700));
  // A selection that does not exist fails with a message, and writes nothing.
  const QString bad = dir.filePath("bad.png");
  process.start(STEPGRAPH_STUDIO_PATH,
                {samplesManifest(), "--select", "fly>swim", "--screenshot", bad});
  QVERIFY(process.waitForFinished(kLoadTimeoutMs));
  QCOMPARE(process.exitCode(), 1);
  QVERIFY(QString::fromLocal8Bit(process.readAllStandardError()).contains("fly>swim"));
  QVERIFY(!QFile::exists(bad));
  // Nothing loaded (a wrong path): fails, naming the path, and writes nothing.
  const QString missing = dir.filePath("no/such/MANIFEST.tsv");
  const QString empty = dir.filePath("empty.png");
  process.start(STEPGRAPH_STUDIO_PATH, {missing, "--screenshot", empty});
  QVERIFY(process.waitForFinished(kLoadTimeoutMs));
  QCOMPARE(process.exitCode(), 1);
  const QString err = QString::fromLocal8Bit(process.readAllStandardError());
  QVERIFY2(err.contains("nothing loaded") && err.contains(missing), qPrintable(err));
  QVERIFY(!QFile::exists(empty));
}

namespace {

/// What is wrong with a chart as the studio shows it: a text off its canvas, two texts on
/// each other, a text under 9 px on screen, or a title cut with an ellipsis.
QString chartLayoutProblems(const char* chart, const views::FigureReport& r) {
  QStringList problems;
  constexpr double kMinTextPx = 9.0;
  for (size_t i = 0; i < r.texts.size(); ++i) {
    const views::FigureBox& a = r.texts[i];
    const QString what =
        QStringLiteral("%1 %2 '%3'")
            .arg(chart, QString::fromStdString(a.role), QString::fromStdString(a.text));
    if (!a.inside(r.widthPt, r.heightPt)) problems << what + " leaves the chart";
    if (a.sizePt * views::ChartView::kScreenPxPerPt < kMinTextPx - 1e-6)
      problems << what +
                      QStringLiteral(" is %1 px").arg(a.sizePt * views::ChartView::kScreenPxPerPt);
    if ((a.role == "title" || a.role == "panel-title" || a.role == "axis-title") &&
        a.text.find("\xe2\x80\xa6") != std::string::npos)
      problems << what + " is cut";
    for (size_t j = i + 1; j < r.texts.size(); ++j) {
      if (a.overlaps(r.texts[j], 0.05))
        problems << what + " overlaps '" + QString::fromStdString(r.texts[j].text) + "'";
    }
  }
  return problems.join('\n');
}

}  // namespace

void StudioTest::layoutHoldsOnRealDataAtThreeSizes() {
  // The whole shared manifest, with the transitions of the most takes and the longest names
  // (run > stop: 8 captures; stand > walk: ACCAD and Bandai names, 15 steps).
  auto window = loadedWindow();
  QVERIFY(window);
  const QDir out(QStringLiteral(STEPGRAPH_BINARY_DIR "/Testing/Temporary"));
  QDir().mkpath(out.path());
  for (const QSize size : {QSize(1024, 700), QSize(1280, 800), QSize(1920, 1080)}) {
    window->resize(size);
    for (const auto& [origin, target] : {std::pair{"run", "stop"}, std::pair{"stand", "walk"}}) {
      window->controller()->selectTransition(origin, target);
      QApplication::processEvents();
      const QImage shot = window->grabWindow();
      const QString name = QStringLiteral("studio-layout-%1x%2-%3-%4.png")
                               .arg(size.width())
                               .arg(size.height())
                               .arg(origin, target);
      QVERIFY(shot.save(out.filePath(name)));
      const QString at = QStringLiteral(" at %1x%2, %3>%4: ")
                             .arg(size.width())
                             .arg(size.height())
                             .arg(origin, target);
      // The window is the size asked for: the panels' minimums fit even 1024 px.
      QCOMPARE(window->size(), size);
      // Both charts laid out at their on-screen size, every text readable and whole.
      for (auto [chart, view] :
           {std::pair<const char*, const views::ChartView*>{"bars", &window->stepBars()->view()},
            std::pair<const char*, const views::ChartView*>{"band",
                                                            &window->velocityBand()->view()}}) {
        const views::FigureReport& report = view->lastReport();
        QVERIFY2(report.widthPt > 0 && !report.texts.empty(), qPrintable(chart + at + "not drawn"));
        const QString problems = chartLayoutProblems(chart, report);
        QVERIFY2(problems.isEmpty(), qPrintable(at + problems));
      }
      // The charts are not squeezed into a strip, and the session tree names its transitions.
      QVERIFY2(window->stepBars()->height() >= 250, qPrintable(at + "bars squeezed"));
      QVERIFY2(window->velocityBand()->height() >= 250, qPrintable(at + "band squeezed"));
      QTreeWidget* tree = window->browser()->tree();
      QVERIFY2(tree->columnWidth(0) >= 120, qPrintable(at + QString::number(tree->columnWidth(0))));
      QTreeWidgetItem* item = findItem(tree, QString("%1 \u2192 %2").arg(origin, target),
                                       SessionBrowser::TransitionItem);
      QVERIFY(item);
      const int nameWidth =
          tree->fontMetrics().horizontalAdvance(item->text(0)) + tree->indentation() * 2;
      QVERIFY2(nameWidth <= tree->columnWidth(0), qPrintable(at + "transition name cut"));
      // The band's plot area keeps a readable height (it was about 120 px at 1024x700).
      double plotPx = 0.0;
      for (const views::FigureBox& e : window->velocityBand()->view().lastReport().elements)
        if (e.role == "plot")
          plotPx = std::max(plotPx, e.heightPt * views::ChartView::kScreenPxPerPt);
      QVERIFY2(plotPx >= 140.0, qPrintable(at + "band plot " + QString::number(plotPx) + " px"));
    }
    // A take and its step read-out, with the synthesis panel as a user meets it.
    QVERIFY(window->controller()->selectTake(ref("cmu_asfamc/127/127_05.amc"), "run", "stop"));
    QApplication::processEvents();
    window->playback()->timeline()->setFrame(129);
    QApplication::processEvents();
    const QString at = QStringLiteral(" at %1x%2: ").arg(size.width()).arg(size.height());
    // The frame slider has the width to be dragged (it was about 15 px beside the buttons).
    auto* slider = window->playback()->findChild<QSlider*>("frameSlider");
    QVERIFY(slider);
    QVERIFY2(slider->width() >= 300, qPrintable(at + "slider " + QString::number(slider->width())));
    // The step read-out is whole.
    auto* readout = window->playback()->findChild<QLabel*>("stepReadout");
    QVERIFY(readout && readout->text().startsWith("step "));
    QVERIFY2(readout->fontMetrics().horizontalAdvance(readout->text()) <=
                 readout->contentsRect().width(),
             qPrintable(at + "step read-out cut: " + readout->text()));
    // The take and its mirrored copy read differently in the tree, as drawn (elided).
    QTreeWidget* tree = window->browser()->tree();
    QStringList shown;
    for (const TakeRef& take :
         {ref("cmu_asfamc/127/127_05.amc"), ref("cmu_asfamc/127/127_05.amc#mirror")}) {
      const QTreeWidgetItem* item = window->browser()->findTake(take, "run", "stop");
      QVERIFY(item);
      int depth = 0;
      for (const QTreeWidgetItem* p = item->parent(); p; p = p->parent()) ++depth;
      const int available = tree->columnWidth(0) - tree->indentation() * (depth + 1) - 8;
      shown << tree->fontMetrics().elidedText(item->text(0), tree->textElideMode(), available);
    }
    QVERIFY2(shown[0] != shown[1], qPrintable(at + shown.join(" | ")));
    // The Synthesize button whole on screen, and some lines of the summary under it.
    auto* run = window->synthesisPanel()->findChild<QPushButton*>("synthesizeButton");
    QVERIFY(run);
    QCOMPARE(run->visibleRegion().boundingRect().size(), run->size());
    auto* summary = window->synthesisPanel()->findChild<QWidget*>("synthesisSummary");
    QVERIFY(summary);
    QVERIFY2(summary->visibleRegion().boundingRect().height() >= 40,
             qPrintable(at + "summary " +
                        QString::number(summary->visibleRegion().boundingRect().height())));
    // At 1920x1080 the charts' text grows with them (it stayed about 9 px).
    const double scale = window->stepBars()->textScale();
    if (size.width() >= 1920) {
      QVERIFY2(scale >= 1.2, qPrintable(at + QString::number(scale)));
      QVERIFY(window->velocityBand()->textScale() >= 1.2);
    } else if (size.width() <= 1280) {
      QCOMPARE(scale, 1.0);  // the screenshots' baselines are at 1280x800
    }
  }
  // Below the minimum the panels scroll: their contents keep their minimum size.
  window->resize(800, 560);
  QApplication::processEvents();
  QVERIFY(window->stepBars()->width() >= 460);
  QVERIFY(window->stepBars()->height() >= 250);
}

void StudioTest::mirrorsMenuAndOptionDriveBothCharts() {
  auto window = loadedWindow();
  QVERIFY(window);
  window->controller()->selectTransition("walk", "run");
  QApplication::processEvents();
  const views::StepBarsView& bars = window->stepBars()->view();
  const size_t captures = bars.rows().size();
  QVERIFY(captures > 0);
  QCOMPARE(window->mirrorMode(), views::MirrorMode::Merge);  // the default: folded in
  QMenu* menu = window->findChild<QMenu*>("mirrorsMenu");
  QVERIFY(menu);
  QAction* shown = nullptr;
  for (QAction* a : menu->actions())
    if (a->data().toInt() == static_cast<int>(views::MirrorMode::Show)) shown = a;
  QVERIFY(shown);
  shown->trigger();
  QCOMPARE(window->mirrorMode(), views::MirrorMode::Show);
  QCOMPARE(window->velocityBand()->view().options().mirrors, views::MirrorMode::Show);
  QCOMPARE(bars.rows().size(), 2 * captures);  // every walk>run take has its mirror
  bool mirrorLabel = false;
  for (const auto& row : bars.rows())
    mirrorLabel |= row.label.find("(mirror)") != std::string::npos;
  QVERIFY(mirrorLabel);

  StudioArgs args;
  args.mirrors = views::MirrorMode::Hide;
  window->applyStartupArgs(args);
  QCOMPARE(window->mirrorMode(), views::MirrorMode::Hide);
  QVERIFY(shown->isChecked() == false);
  QCOMPARE(bars.rows().size(), captures);
  for (const auto& row : bars.rows()) QCOMPARE(row.members.size(), size_t{1});
}

void StudioTest::helpMenuListsShortcutsAndFindsTheGuide() {
  auto window = std::make_unique<MainWindow>(false);
  const QString guide = MainWindow::userGuidePath();
  QVERIFY2(!guide.isEmpty() && QFileInfo(guide).fileName() == "user-guide.md", qPrintable(guide));
  const QString html = window->shortcutsHtml();
  // Every menu action with a shortcut is listed, under its menu.
  int withShortcut = 0;
  for (QAction* top : window->menuBar()->actions()) {
    if (!top->menu()) continue;
    for (QAction* a : top->menu()->actions()) {
      if (a->shortcut().isEmpty()) continue;
      ++withShortcut;
      QVERIFY2(html.contains(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped()),
               qPrintable(a->text()));
    }
  }
  QVERIFY(withShortcut >= 10);
  QVERIFY(html.contains("Playback &gt; Play / Pause"));
  QVERIFY(html.contains("Space"));
  QStringList helpItems;
  for (QAction* top : window->menuBar()->actions())
    if (top->text() == "&Help")
      for (QAction* a : top->menu()->actions()) helpItems << a->text();
  QVERIFY(helpItems.contains("&User Guide"));
  QVERIFY(helpItems.contains("&Keyboard Shortcuts"));
  QVERIFY(helpItems.contains("&About"));
}

void StudioTest::stepBarRowsAreShortAndGroupedByParticipant() {
  auto window = loadedWindow();
  QVERIFY(window);
  window->controller()->selectTransition("stand", "walk");
  QApplication::processEvents();
  const views::StepBarsView& bars = window->stepBars()->view();
  const TransitionGraph& graph = bars.graph();
  QString previousParticipant;
  QStringList seen;
  for (const auto& row : bars.rows()) {
    const TakeAlignment& take = graph.takes[static_cast<size_t>(row.take)];
    const QString label = QString::fromStdString(row.label);
    // Participant and take name, no folders, no extension.
    QVERIFY2(!label.contains('/') && !label.endsWith(".bvh") && !label.endsWith(".amc"),
             qPrintable(label));
    const QString participant =
        QString::fromStdString(take.participant).section('(', 0, 0).trimmed();
    QVERIFY2(label.startsWith(participant + QString::fromUtf8(" \xc2\xb7 ")), qPrintable(label));
    // Grouped: a participant's rows are contiguous.
    if (participant != previousParticipant) {
      QVERIFY2(!seen.contains(participant), qPrintable(participant + " split"));
      seen << participant;
      previousParticipant = participant;
    }
  }
  QVERIFY(seen.size() >= 3);  // ACCAD, Bandai and CMU participants
}

namespace {

/// What every panel of the window shows as the transition: "origin>target" per panel, so a
/// failure names the panel that disagrees.
QStringList panelTransitions(MainWindow& w) {
  auto pair = [](const std::string& o, const std::string& t) {
    return QString::fromStdString(o) + ">" + QString::fromStdString(t);
  };
  QStringList out;
  out << "controller " + w.controller()->selectedOrigin() + ">" + w.controller()->selectedTarget();
  out << "bars " + (w.stepBars()->hasGraph() ? pair(w.stepBars()->view().graph().origin,
                                                    w.stepBars()->view().graph().target)
                                             : QStringLiteral("(none)"));
  out << "band " + (w.velocityBand()->hasGraph() ? pair(w.velocityBand()->view().graph().origin,
                                                        w.velocityBand()->view().graph().target)
                                                 : QStringLiteral("(none)"));
  out << "synthesis " + w.synthesisPanel()->origin() + ">" + w.synthesisPanel()->target();
  const QTreeWidgetItem* item = w.browser()->tree()->currentItem();
  out << "tree " + (item ? item->data(0, SessionBrowser::OriginRole).toString() + ">" +
                               item->data(0, SessionBrowser::TargetRole).toString()
                         : QStringLiteral("(none)"));
  return out;
}

QStringList expectedTransitions(const QString& transition) {
  QStringList out;
  for (const char* panel : {"controller", "bars", "band", "synthesis", "tree"})
    out << QString::fromLatin1(panel) + " " + transition;
  return out;
}

}  // namespace

void StudioTest::startupTakeAndSelectShowTheirTransitionEverywhere() {
  // As a user starts it (main(): show, then applyStartupArgs; no --screenshot, which waits
  // synchronously and so never met the bug): the default first pick (the first measured
  // transition, jog>stop on this corpus) must not replace the asked one in any panel.
  const QString take = QStringLiteral("cmu_asfamc/127/127_05.amc");
  for (const QStringList& extra :
       {QStringList{"--take", take, "--frame", "129"},
        QStringList{"--select", "run>stop", "--take", take, "--frame", "129"},
        QStringList{"--select", "run>stop"}}) {
    const ParsedArgs parsed = parseStudioArgs(
        QStringList{"stepgraph-studio", "--no-settings", samplesManifest()} + extra);
    QVERIFY2(!parsed.exit, qPrintable(parsed.message));
    QVERIFY(parsed.args.screenshotPath.isEmpty());
    MainWindow window(!parsed.args.noSettings);
    window.resize(1280, 800);
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.applyStartupArgs(parsed.args);
    QVERIFY(window.controller()->waitForIdle(kLoadTimeoutMs));
    QTRY_VERIFY_WITH_TIMEOUT(window.controller()->session() != nullptr, kLoadTimeoutMs);
    QApplication::processEvents();
    const QString what = extra.join(' ') + ": ";
    QCOMPARE(panelTransitions(window), expectedTransitions("run>stop"));
    if (!extra.contains("--take")) continue;
    QCOMPARE(takeName(window.controller()->selectedTake()), take);
    QVERIFY2(window.stepBars()->view().highlightedTake() >= 0, qPrintable(what + "bars"));
    QVERIFY2(window.velocityBand()->view().highlightedTake() >= 0, qPrintable(what + "band"));
    QCOMPARE(SessionBrowser::takeOf(window.browser()->tree()->currentItem()),
             std::optional<TakeRef>(ref(take)));
    QCOMPARE(window.playback()->timeline()->frame(), 129);
    QCOMPARE(window.playback()->timeline()->frameCount(),
             window.controller()->session()->prepared(ref(take))->frameCount());
  }
}

void StudioTest::filterShowsAndExpandsWhatMatches() {
  auto window = loadedWindow();
  QVERIFY(window);
  QTreeWidget* tree = window->browser()->tree();
  tree->collapseAll();
  auto* filter = window->browser()->findChild<QLineEdit*>("sessionFilter");
  QVERIFY(filter);
  filter->setText("disagree");
  // Every take shown matches, and every row above a shown take is expanded: what the filter
  // found is on screen, not folded inside its transition.
  int shown = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it) {
    QTreeWidgetItem* item = *it;
    if (item->isHidden() || item->data(0, SessionBrowser::KindRole) != SessionBrowser::TakeItem)
      continue;
    bool ancestorsShown = true;
    for (QTreeWidgetItem* p = item->parent(); p; p = p->parent()) ancestorsShown &= !p->isHidden();
    if (!ancestorsShown) continue;
    ++shown;
    QVERIFY2(item->text(1).contains("disagree", Qt::CaseInsensitive), qPrintable(item->text(1)));
    for (QTreeWidgetItem* p = item->parent(); p; p = p->parent())
      QVERIFY2(p->isExpanded(), qPrintable(p->text(0) + " collapsed over " + item->text(0)));
    QVERIFY(tree->visualItemRect(item).isValid());  // laid out: on screen once scrolled to
  }
  QVERIFY(shown >= 2);
  // Cleared: every take is back.
  filter->clear();
  int hidden = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it) hidden += (*it)->isHidden() ? 1 : 0;
  QCOMPARE(hidden, 0);
}

void StudioTest::figureDialogBuildsTheFigureItsCommandWrites() {
  auto window = loadedWindow();
  QVERIFY(window);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  QApplication::processEvents();
  FigureExportDialog::Context context = window->figureContext(MainWindow::Chart::VelocityBand);
  QCOMPARE(context.selectedTake, kTake);
  QVERIFY(context.options.highlight.empty());  // the selection only when asked
  const QString table = dir.filePath("lookup.json");
  window->controller()->exportLookupTable(table);
  context.tablePath = table;
  context.outputPath = dir.filePath("figure.pdf");
  FigureExportDialog dialog(context, window.get());
  // Defaults: the page preset, PDF (from the suggested name), the render command shown.
  QCOMPARE(dialog.options().format, views::ExportFormat::Pdf);
  QCOMPARE(QString::fromStdString(dialog.options().preset), QString("page"));
  auto* command = dialog.findChild<QPlainTextEdit*>("figureCommand");
  QVERIFY(command);
  QVERIFY2(command->toPlainText().startsWith("stepgraph render bands --table " + table),
           qPrintable(command->toPlainText()));
  QVERIFY(!command->toPlainText().contains("--highlight"));
  // A custom 90 mm width at 600 dpi as a PNG, without a title, the legend below.
  auto choose = [&](const char* name, const QVariant& data) {
    auto* box = dialog.findChild<QComboBox*>(name);
    QVERIFY(box);
    const int index = box->findData(data);
    QVERIFY2(index >= 0, name);
    box->setCurrentIndex(index);
  };
  choose("figurePreset", "custom");
  choose("figureUnit", static_cast<int>(views::LengthUnit::Millimetres));
  dialog.findChild<QDoubleSpinBox*>("figureWidth")->setValue(90.0);
  dialog.findChild<QDoubleSpinBox*>("figureHeight")->setValue(60.0);
  choose("figureFormat", static_cast<int>(views::ExportFormat::Png));
  dialog.findChild<QSpinBox*>("figureDpi")->setValue(600);
  dialog.findChild<QCheckBox*>("figureTitle")->setChecked(false);
  choose("figureLegend", static_cast<int>(views::LegendPlacement::Below));
  const views::FigureOptions o = dialog.options();
  QCOMPARE(o.width, 90.0);
  QCOMPARE(o.unit, views::LengthUnit::Millimetres);
  QCOMPARE(o.dpi, 600.0);
  QVERIFY(!o.look.showTitle);
  QCOMPARE(dialog.outputPath(), dir.filePath("figure.png"));
  const QString text = command->toPlainText();
  for (const char* part : {"--width-mm 90", "--height-mm 60", "--dpi 600", "--no-title",
                           "--legend below", "figure.png"})
    QVERIFY2(text.contains(part), qPrintable(text + " lacks " + part));
  // The dialog's figure and the command's are the same file, pixel for pixel in size.
  window->exportFigure(MainWindow::Chart::VelocityBand, o, dialog.outputPath(), false);
  const QImage studio(dialog.outputPath());
  QCOMPARE(studio.width(), qRound(90.0 / 25.4 * 600.0));
  QCOMPARE(studio.height(), qRound(60.0 / 25.4 * 600.0));
  views::FigureSources sources;
  sources.table = table.toStdString();
  const QString cliOut = dir.filePath("cli.png");
  std::vector<std::string> args = views::figureCommandLine(o, sources, cliOut.toStdString());
  QCOMPARE(QString::fromStdString(args.front()), QString("stepgraph"));
  QStringList cliArgs;
  for (size_t i = 1; i < args.size(); ++i) cliArgs << QString::fromStdString(args[i]);
  QProcess cli;
  cli.start(STEPGRAPH_CLI_PATH, cliArgs);
  QVERIFY(cli.waitForFinished(120000));
  QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
  const QImage fromCli(cliOut);
  QCOMPARE(fromCli.size(), studio.size());
  // Same drawing: the table written and read back holds the same graph, so nearly every pixel
  // agrees (anti-aliasing aside).
  int differ = 0;
  for (int y = 0; y < studio.height(); y += 3)
    for (int x = 0; x < studio.width(); x += 3) differ += studio.pixel(x, y) != fromCli.pixel(x, y);
  const int sampled = ((studio.height() + 2) / 3) * ((studio.width() + 2) / 3);
  QVERIFY2(differ <= sampled / 100, qPrintable(QString::number(differ) + " of " +
                                               QString::number(sampled) + " pixels differ"));
  // Highlight asked for: in the options and the command.
  dialog.findChild<QCheckBox*>("figureHighlight")->setChecked(true);
  QCOMPARE(QString::fromStdString(dialog.options().highlight), kTake);
  QVERIFY(command->toPlainText().contains("--highlight " + kTake));
}

void StudioTest::gaitPanelFollowsTheTakeAndSeeksToAStep() {
  auto window = loadedWindow();
  QVERIFY(window);
  QDockWidget* dock = window->dock("gait");
  QVERIFY(dock);
  QVERIFY(!dock->isVisible());  // View > Gait: hidden in the default layout
  dock->show();
  GaitPanel* gait = window->gaitPanel();
  QTableWidget* table = gait->table();
  // Follows the selected take: one row per step of the analysis' gait.
  QVERIFY(window->controller()->selectTake(ref(kTake), "walk", "run"));
  QApplication::processEvents();
  const TakeAnalysis* analysis = window->controller()->session()->analysis(ref(kTake));
  QVERIFY(analysis && analysis->gait.steps.size() >= 4);
  QCOMPARE(table->rowCount(), static_cast<int>(analysis->gait.steps.size()));
  const GaitStep& third = analysis->gait.steps[2];
  QCOMPARE(table->item(2, 0)->text(), QString::number(third.index));
  QVERIFY(gait->findChild<QLabel*>("gaitTitle")->text().contains("127_04"));
  // A click on a row seeks the timeline (and the 3D view) to that step.
  table->selectRow(2);
  QApplication::processEvents();
  QCOMPARE(window->playback()->timeline()->frame(),
           analysis->steps.steps[static_cast<size_t>(third.index)].startFrame);
  // ... and the step bars outline that step of the take, in both panels (#21: the panel is
  // linked to the timeline and the step bars).
  views::StepBarsView& bars = window->stepBars()->view();
  QCOMPARE(bars.highlightedStep(), third.index);
  const auto outlinedSteps = [&bars] {
    int outlined = 0;
    for (const views::FigureBox& e : bars.layOut(500.0, 320.0, 1.0).elements)
      if (e.role == "highlighted-step") ++outlined;
    return outlined;
  };
  QCOMPARE(outlinedSteps(), 2);
  bars.setHighlightedStep(-1);
  QCOMPARE(outlinedSteps(), 0);
  // (The seek above selected the row of the step its frame is in, quietly: start afresh.)
  table->clearSelection();
  table->selectRow(1);
  QApplication::processEvents();
  QCOMPARE(bars.highlightedStep(), analysis->gait.steps[1].index);
  QCOMPARE(outlinedSteps(), 2);
  // The timeline moving selects the row of the step it is in.
  const GaitStep& fourth = analysis->gait.steps[3];
  window->playback()->timeline()->setFrame((fourth.startFrame + fourth.endFrame) / 2);
  QApplication::processEvents();
  QCOMPARE(table->currentRow(), 3);
  // Another take replaces the rows.
  const TakeRef other = ref("cmu_asfamc/127/127_05.amc");
  QVERIFY(window->controller()->selectTake(other, "run", "stop"));
  QApplication::processEvents();
  QCOMPARE(table->rowCount(),
           static_cast<int>(window->controller()->session()->analysis(other)->gait.steps.size()));
}

int main(int argc, char** argv) {
  using namespace stepgraph;
  return test::runStudioTests<StudioTest>(
      argc, argv, "stepgraph_studio_tests",
      QFileInfo::exists(samplesManifest()) ? std::string() : test::missingDataMessage());
}

#include "StudioTest.moc"
