// QTest of the studio on lab captures (C3D marker takes, docs/c3d.md, docs/user-guide.md "Lab
// captures"): through the real MainWindow, on the shared files of ../shared/c3d (Qualisys and
// OMCS walks, never copied into the repository). It checks what a lab user relies on: every
// valid marker drawn as a point and no gap drawn, the pelvis and foot markers told apart, the
// links toggled from the View menu, one tick per lab event on the contact track, the keys that
// step from event to event, the contact editor on a marker take (the edit saved under the
// take's identity and applied by the next analysis) and the sessions grouped per participant.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMouseEvent>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>

#include "ChartPanels.h"
#include "ContactTrack.h"
#include "GaitPanel.h"
#include "MainWindow.h"
#include "PlaybackPanel.h"
#include "Session.h"
#include "SessionBrowser.h"
#include "StudioTestMain.h"
#include "TestData.h"
#include "Timeline.h"
#include "VtkHost.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/views/Display.h"

using namespace stepgraph;
using namespace stepgraph::studio;

namespace {

constexpr int kTimeoutMs = 180000;
// Opened as files, a take's id is its file name.
const TakeRef kQualisys{"Qualisys.c3d", false};
const TakeRef kOmcs{"exampleOverground.c3d", false};

QString c3d(const char* relative) {
  return QString::fromStdString((test::c3dDir() / relative).string());
}

std::unique_ptr<MainWindow> window(const QStringList& inputs, const QString& annotations) {
  auto w = std::make_unique<MainWindow>(false);
  w->resize(1280, 800);
  w->show();
  w->activateWindow();
  if (!QTest::qWaitForWindowActive(w.get())) return nullptr;
  w->controller()->setAnnotationsSource(annotations, false);
  w->controller()->openInputs(inputs);
  if (!w->controller()->waitForIdle(kTimeoutMs) || !w->controller()->session()) return nullptr;
  return w;
}

bool show(MainWindow& w, const TakeRef& take) {
  if (!w.controller()->selectTake(take, {}, {})) return false;
  QApplication::processEvents();
  return w.playback()->hasCharacters() && w.playback()->contactTrack()->hasContent();
}

QAction* action(MainWindow& w, const char* name) {
  return w.findChild<QAction*>(name);
}

// Clicks the centre of a drawn step of the step bars (a take's row, its step slot).
bool clickStep(MainWindow& w, int takeIndex, int slot) {
  VtkHost* host = w.stepBars()->host();
  host->refresh();
  QApplication::processEvents();
  const auto centre =
      w.stepBars()->view().stepCentreInScene(views::StepPanel::Before, takeIndex, slot);
  if (!centre) return false;
  const double ratio = host->devicePixelRatioF();
  const QPoint pos(static_cast<int>(centre->first / ratio),
                   host->height() - 1 - static_cast<int>(centre->second / ratio));
  QTest::mouseClick(host, Qt::LeftButton, Qt::NoModifier, pos);
  return true;
}

// Every analysed take (and mirrored copy) with steps is a row of the unaligned step bars,
// with all its steps in take order, none a key step; the others are not.
void checkTakeSteps(const Session& session, const views::StepBarsView& view) {
  int rows = 0;
  for (const TakeAnalysis& t : session.result.takes) {
    const int i = findTake(view.graph(), t.take);
    if (t.failed || t.steps.steps.empty()) {
      QCOMPARE(i, -1);
      continue;
    }
    QVERIFY2(i >= 0, t.take.name().c_str());
    ++rows;
    const TakeAlignment& a = view.graph().takes[static_cast<size_t>(i)];
    QCOMPARE(a.keyStepIndex, -1);
    QCOMPARE(a.participant, t.participant);
    QCOMPARE(a.steps.size(), t.steps.steps.size());
    for (size_t k = 0; k < a.steps.size(); ++k) {
      const Step& step = t.steps.steps[k];
      QCOMPARE(a.steps[k].stepIndex, step.index);
      QCOMPARE(a.steps[k].alignedIndex, step.index);
      QCOMPARE(a.steps[k].startFrame, step.startFrame);
      QCOMPARE(a.steps[k].speedMps, step.speedMps);
      QCOMPARE(a.steps[k].foot, step.foot);
      QVERIFY(a.steps[k].kept);
    }
  }
  QCOMPARE(static_cast<size_t>(rows), view.graph().takes.size());
}

// The analysis frame of a lab event, from the file's numbers alone: its stored frame (file
// frame minus the file's first) less the frames loading cropped, at the analysis frame rate.
int expectedFrame(const TakeEvent& e, const MarkerTake& file, const SourceFrames& frames) {
  const int stored = e.fileFrame - file.firstFileFrame();
  return static_cast<int>(std::lround((stored - frames.firstFileFrame) * frames.fileFrameTimeS /
                                      frames.analysisFrameTimeS));
}

}  // namespace

class MarkerStudioTest : public QObject {
  Q_OBJECT

 private slots:
  void markersAreDrawnAsPointsWithoutGaps();
  void markerLinksFollowTheViewMenu();
  void labEventsAreTicksOnTheContactTrack();
  void eventKeysMoveToTheNextAndPreviousEvent();
  void contactEditOnAMarkerTakeRoundTrips();
  void markerTakesGroupPerParticipant();
  void labSessionGivesTheRoomToThe3DView();
  void labSessionShowsItsFirstTake();
  void labSessionStepBarsShowEveryTakesSteps();
  void mixedSessionShowsMarkerAndSkeletonTakes();
  void graphDocksReturnWithASessionThatHasGraphs();
  void badC3dFileFailsAloneAndTheRestLoad();

 private:
  QTemporaryDir dir_;
  QString file(const QString& name) const { return dir_.filePath(name); }
};

void MarkerStudioTest::markersAreDrawnAsPointsWithoutGaps() {
  auto w =
      window({c3d("ezc3d/Qualisys.c3d"), c3d("omcs/exampleOverground.c3d")}, file("none.json"));
  QVERIFY(w);
  for (const auto& [take, path] : {std::pair{kQualisys, "ezc3d/Qualisys.c3d"},
                                   std::pair{kOmcs, "omcs/exampleOverground.c3d"}}) {
    QVERIFY2(show(*w, take), take.id.c_str());
    // The file read on its own: what the view must draw at each frame.
    const MarkerTake read = io::readC3d(test::c3dDir() / path);
    const SourceFrames& frames = w->controller()->session()->analysis(take)->sourceFrames;
    const views::SkeletonView& view = w->playback()->view();
    const PlaybackCharacter& shown = w->playback()->characters().front();
    QVERIFY(shown.markers);
    QCOMPARE(shown.markers->markerCount(), static_cast<int>(read.markerIndices().size()));
    int framesWithGaps = 0;
    for (int f = 0; f < view.frameCount(); f += 3) {
      w->playback()->timeline()->setFrame(f);
      const int stored = frames.toFile(f);
      int valid = 0;
      for (const int m : read.markerIndices()) valid += read.valid(stored, m) ? 1 : 0;
      QCOMPARE(view.markerPointCount(0), valid);
      framesWithGaps += valid < static_cast<int>(read.markerIndices().size()) ? 1 : 0;
      // A gap is never drawn at the origin (the reader's (0, 0, 0) of an absent marker).
      for (int i = 0; i < view.markerPointCount(0); ++i)
        QVERIFY(view.drawnMarkerM(0, i).norm() > 1e-6);
    }
    // OMCS' markers have gaps (PELO 439 of 459 frames valid): some frames draw fewer points.
    if (take == kOmcs) QVERIFY(framesWithGaps > 0);
    // The markers the analysis reads are told apart: the pelvis and each foot's heel and toe.
    const auto count = [&](MarkerRoleKind kind) {
      return std::count(shown.markers->roles.begin(), shown.markers->roles.end(), kind);
    };
    QCOMPARE(count(MarkerRoleKind::Pelvis), 4);
    QCOMPARE(count(MarkerRoleKind::LeftFoot), take == kQualisys ? 3 : 2);   // FCC, FM1, FM5
    QCOMPARE(count(MarkerRoleKind::RightFoot), take == kQualisys ? 3 : 2);  // HEE, TOE
  }
  // The mirrored copy's markers are the take's reflected, its feet swapped.
  QVERIFY(show(*w, TakeRef{kQualisys.id, true}));
  const std::shared_ptr<const MarkerCloud> mirroredCloud =
      w->playback()->characters().front().markers;
  QVERIFY(show(*w, kQualisys));
  const std::shared_ptr<const MarkerCloud> takeCloud = w->playback()->characters().front().markers;
  QVERIFY(mirroredCloud && takeCloud);
  const MarkerCloud& mirrored = *mirroredCloud;
  const MarkerCloud& take = *takeCloud;
  const int heel = static_cast<int>(std::find(take.names.begin(), take.names.end(), "L_FCC") -
                                    take.names.begin());
  QCOMPARE(take.roles[static_cast<size_t>(heel)], MarkerRoleKind::LeftFoot);
  QCOMPARE(mirrored.roles[static_cast<size_t>(heel)], MarkerRoleKind::RightFoot);
  const Eigen::Vector3d a = take.position(10, heel), b = mirrored.position(10, heel);
  QCOMPARE(a.x(), -b.x());
  QCOMPARE(a.y(), b.y());
}

void MarkerStudioTest::markerLinksFollowTheViewMenu() {
  auto w = window({c3d("ezc3d/Qualisys.c3d")}, file("none.json"));
  QVERIFY(w);
  QVERIFY(show(*w, kQualisys));
  w->playback()->timeline()->setFrame(20);
  const views::SkeletonView& view = w->playback()->view();
  QAction* links = action(*w, "markerLinksAction");
  QVERIFY(links && links->isCheckable() && links->isChecked());
  // The pelvis loop (4), per leg FTC-FLE-FAL-FCC-FM1-FM5-FAL (6), FLE-FME and FAL-TAM: 20,
  // every marker of them valid in this file.
  QCOMPARE(view.markerLinkCount(0), 20);
  links->trigger();
  QVERIFY(!w->playback()->markerLinks());
  QCOMPARE(view.markerLinkCount(0), 0);
  QVERIFY(view.markerPointCount(0) > 0);  // the markers stay
  links->trigger();
  QCOMPARE(view.markerLinkCount(0), 20);
}

void MarkerStudioTest::labEventsAreTicksOnTheContactTrack() {
  auto w =
      window({c3d("ezc3d/Qualisys.c3d"), c3d("omcs/exampleOverground.c3d")}, file("none.json"));
  QVERIFY(w);
  for (const auto& [take, path] : {std::pair{kQualisys, "ezc3d/Qualisys.c3d"},
                                   std::pair{kOmcs, "omcs/exampleOverground.c3d"}}) {
    QVERIFY(show(*w, take));
    const MarkerTake read = io::readC3d(test::c3dDir() / path);
    QVERIFY(!read.events.empty());  // 7 and 5
    ContactTrack* track = w->playback()->contactTrack();
    const ContactTrackContent content = *track->content();
    // Every event of the file lies in the analysed frames of these two, and each is a tick.
    QCOMPARE(content.events.size() + static_cast<size_t>(content.eventsOutside),
             read.events.size());
    QCOMPARE(content.eventsOutside, 0);
    track->repaint();
    QCOMPARE(track->paintedEventTicks(), static_cast<int>(read.events.size()));
    // Each on its frame and foot, with its kind; its tooltip names it in words.
    const SourceFrames& frames = w->controller()->session()->analysis(take)->sourceFrames;
    int strikes = 0, offs = 0;
    for (const TakeEvent& e : read.events) {
      const int frame = expectedFrame(e, read, frames);
      const auto tick =
          std::find_if(content.events.begin(), content.events.end(), [&](const LabEventTick& t) {
            return t.frame == frame && t.side == e.side && t.kind == e.kind;
          });
      QVERIFY2(tick != content.events.end(), e.label.c_str());
      const Foot foot = e.side == EventSide::Left ? Foot::Left : Foot::Right;
      const QString tip = track->toolTipAt({track->xForFrame(frame), track->rowY(foot)});
      const bool strike = e.kind == GaitEventKind::FootStrike;
      QVERIFY2(tip.contains(strike ? "foot strike" : "foot off"), qPrintable(tip));
      QVERIFY2(tip.contains(QString::fromStdString(e.label)), qPrintable(tip));
      QVERIFY2(tip.contains("detected"), qPrintable(tip));
      (strike ? strikes : offs)++;
    }
    QVERIFY(strikes > 0 && offs > 0);
  }
  // The mirrored copy has its feet swapped, and so the events' sides.
  QVERIFY(show(*w, TakeRef{kQualisys.id, true}));
  const ContactTrackContent mirrored = *w->playback()->contactTrack()->content();
  QVERIFY(show(*w, kQualisys));
  const ContactTrackContent own = *w->playback()->contactTrack()->content();
  QCOMPARE(mirrored.events.size(), own.events.size());
  for (size_t i = 0; i < own.events.size(); ++i) {
    QCOMPARE(mirrored.events[i].frame, own.events[i].frame);
    QVERIFY(mirrored.events[i].side != own.events[i].side);
  }
}

void MarkerStudioTest::eventKeysMoveToTheNextAndPreviousEvent() {
  auto w = window({c3d("omcs/exampleOverground.c3d")}, file("none.json"));
  QVERIFY(w);
  QVERIFY(show(*w, kOmcs));
  std::vector<int> frames;
  for (const LabEventTick& t : w->playback()->contactTrack()->content()->events)
    frames.push_back(t.frame);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  QVERIFY(frames.size() >= 3);
  QCOMPARE(action(*w, "nextEventAction")->shortcut(), QKeySequence(Qt::ALT | Qt::Key_Right));
  QCOMPARE(action(*w, "previousEventAction")->shortcut(), QKeySequence(Qt::ALT | Qt::Key_Left));
  Timeline* timeline = w->playback()->timeline();
  timeline->setFrame(0);
  w->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(w.get()));
  // The keys, as the user presses them, whichever panel has focus.
  for (const int expected : frames) {
    QTest::keyClick(w.get(), Qt::Key_Right, Qt::AltModifier);
    QTRY_COMPARE(timeline->frame(), expected);
  }
  // Past the last event nothing moves; back, event by event.
  QTest::keyClick(w.get(), Qt::Key_Right, Qt::AltModifier);
  QApplication::processEvents();
  QCOMPARE(timeline->frame(), frames.back());
  for (auto it = frames.rbegin() + 1; it != frames.rend(); ++it) {
    QTest::keyClick(w.get(), Qt::Key_Left, Qt::AltModifier);
    QTRY_COMPARE(timeline->frame(), *it);
  }
  // From between two events, the previous key goes to the one before.
  timeline->setFrame(frames[1] + 1);
  QTest::keyClick(w.get(), Qt::Key_Left, Qt::AltModifier);
  QTRY_COMPARE(timeline->frame(), frames[1]);
  // The Keyboard Shortcuts help lists them (it reads the menus).
  const QString help = w->shortcutsHtml();
  QVERIFY(help.contains("Next Lab Event") && help.contains("Previous Lab Event"));
}

void MarkerStudioTest::contactEditOnAMarkerTakeRoundTrips() {
  const QString path = file("markers.json");
  QFile::remove(path);
  const QStringList inputs{c3d("ezc3d/Qualisys.c3d")};
  ContactInterval moved;
  int fileOn = 0, fileOff = 0;
  {
    auto w = window(inputs, path);
    QVERIFY(w);
    QVERIFY(show(*w, kQualisys));
    ContactTrack* track = w->playback()->contactTrack();
    QVERIFY(track->editable());
    const TakeAnalysis before = *w->controller()->session()->analysis(kQualisys);
    // The right foot's middle contact: its strike two frames later, dragged on the track.
    const auto& right = before.steps.contacts.rightIntervals;
    QVERIFY(!right.empty());
    const ContactInterval c = right[right.size() / 2];
    QVERIFY(c.last - c.first > 6);
    moved = {c.first + 2, c.last, 0.0};
    const QPoint from = track->endPoint(Foot::Right, c, false);
    const QPoint to = track->endPoint(Foot::Right, moved, false);
    QTest::mousePress(track, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, to, track->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(track, &move);
    QTest::mouseRelease(track, Qt::LeftButton, {}, to);
    QVERIFY(w->controller()->waitForIdle(kTimeoutMs));
    // The edit, in the file's own frames (200 Hz), under the take's identity.
    const TakeAnnotation* note = w->controller()->annotations()->take(kQualisys.id);
    QVERIFY(note);
    QCOMPARE(note->contacts.size(), size_t(1));
    fileOn = before.sourceFrames.toFile(moved.first);
    fileOff = before.sourceFrames.toFile(moved.last);
    QCOMPARE(note->contacts[0].onFrame, fileOn);
    QCOMPARE(note->contacts[0].offFrame, fileOff);
    // The analysis re-ran on the marker take: the contact starts later and its step is edited.
    const TakeAnalysis& after = *w->controller()->session()->analysis(kQualisys);
    const auto& now = after.steps.contacts.rightIntervals;
    QVERIFY(std::any_of(now.begin(), now.end(), [&](const ContactInterval& x) {
      return x.first == moved.first && x.last == moved.last;
    }));
    QVERIFY(std::any_of(after.steps.steps.begin(), after.steps.steps.end(),
                        [](const Step& s) { return s.edited; }));
    // The 3D view still draws the markers, and the track still its lab events.
    QVERIFY(w->playback()->characters().front().markers);
    QVERIFY(!track->content()->events.empty());
    QString error;
    QVERIFY2(w->controller()->saveAnnotations({}, error), qPrintable(error));
    QVERIFY(w->controller()->waitForIdle(kTimeoutMs));
    QVERIFY(w->close());
  }
  // The saved file names the take as the session does, with the edit in file frames.
  const io::AnnotationsRead read = io::readAnnotations(path.toStdString());
  QVERIFY(read.ok());
  const TakeAnnotation* saved = read.annotations.find(kQualisys.id);
  QVERIFY(saved);
  QCOMPARE(saved->contacts.size(), size_t(1));
  QCOMPARE(saved->contacts[0].foot, Foot::Right);
  QCOMPARE(saved->contacts[0].onFrame, fileOn);
  QCOMPARE(saved->contacts[0].offFrame, fileOff);
  // A new session of the same file reads it: the analysis applies the edit, nothing unsaved.
  auto w = window(inputs, path);
  QVERIFY(w);
  QVERIFY(w->controller()->annotationProblems().isEmpty());
  QVERIFY(!w->controller()->annotations()->modified());
  const TakeAnalysis& again = *w->controller()->session()->analysis(kQualisys);
  const auto& now = again.steps.contacts.rightIntervals;
  QVERIFY(std::any_of(now.begin(), now.end(), [&](const ContactInterval& x) {
    return x.first == moved.first && x.last == moved.last;
  }));
  QVERIFY(show(*w, kQualisys));
  QCOMPARE(w->playback()->contactTrack()->content()->editedRight.size(), size_t(1));
}

void MarkerStudioTest::markerTakesGroupPerParticipant() {
  // OMCS names its subject (BObv), CMU 07_01 its labels' prefix (liu:), Qualisys none: the
  // participant is then the folder, as for skeleton files opened on their own.
  auto w = window(
      {c3d("omcs/exampleOverground.c3d"), c3d("cmu/07/07_01.c3d"), c3d("ezc3d/Qualisys.c3d")},
      file("none.json"));
  QVERIFY(w);
  const SessionTree tree = sessionTree(*w->controller()->session());
  std::map<std::string, std::vector<std::string>> byParticipant;
  for (const ParticipantRow& p : tree.participants) {
    for (const TakeRow& t : p.otherTakes) byParticipant[p.name].push_back(t.take.name());
    for (const TransitionRow& r : p.transitions)
      for (const TakeRow& t : r.takes) byParticipant[p.name].push_back(t.take.name());
  }
  QCOMPARE(static_cast<int>(byParticipant.size()), 3);
  const auto holds = [&](const std::string& participant, const std::string& take) {
    const auto& takes = byParticipant[participant];
    return std::find(takes.begin(), takes.end(), take) != takes.end();
  };
  QVERIFY(holds("BObv", "exampleOverground.c3d"));
  QVERIFY(holds("BObv", "exampleOverground.c3d#mirror"));
  QVERIFY(holds("liu", "07_01.c3d"));
  QVERIFY(holds("ezc3d", "Qualisys.c3d"));
  // The tree shows them so: a participant row per subject, the takes under it.
  QTreeWidget* t = w->browser()->tree();
  QStringList names;
  for (int i = 0; i < t->topLevelItemCount(); ++i) names << t->topLevelItem(i)->text(0);
  QVERIFY2(names.contains("BObv") && names.contains("liu") && names.contains("ezc3d"),
           qPrintable(names.join(", ")));
}

void MarkerStudioTest::labSessionGivesTheRoomToThe3DView() {
  // Lab captures of steady walking make no transition graph: the one chart, the takes' steps,
  // is shown whole in a large window (it scrolls in a short one), and the 3D view keeps the
  // larger share, from the smallest supported window to a large one.
  auto w =
      window({c3d("omcs/exampleOverground.c3d"), c3d("ezc3d/Qualisys.c3d")}, file("none.json"));
  QVERIFY(w);
  QVERIFY(w->controller()->session()->table().graphs.empty());
  QVERIFY(w->stepBars()->showsTakeSteps());
  QWidget* bars = w->stepBars();
  QWidget* barsDock = w->dock("bars");
  auto* scroll = qobject_cast<QScrollArea*>(w->dock("bars")->widget());
  QVERIFY(scroll);
  QWidget* view = w->playback()->host();
  for (const QSize size : {QSize(1024, 700), QSize(1920, 1080)}) {
    w->resize(size);
    QTRY_VERIFY(w->size() == size);
    QApplication::processEvents();
    const QString sizes = QString("%1x%2: 3D view %3 px, step bars dock %4 px, shown %5 of %6 px")
                              .arg(size.width())
                              .arg(size.height())
                              .arg(view->height())
                              .arg(barsDock->height())
                              .arg(scroll->viewport()->height())
                              .arg(bars->minimumHeight());
    QTRY_VERIFY2(view->height() > barsDock->height(), qPrintable(sizes));
    // From 1080 px up the steps' panel is shown whole; below, it scrolls.
    if (size.height() >= 1080)
      QTRY_VERIFY2(scroll->viewport()->height() >= bars->minimumHeight(), qPrintable(sizes));
    qInfo("%s", qPrintable(sizes));
  }
}

void MarkerStudioTest::labSessionShowsItsFirstTake() {
  // No transition to select: the session's first take plays at once (as a click on it would),
  // so the 3D view, the contact track and the gait table do not start empty.
  auto w =
      window({c3d("ezc3d/Qualisys.c3d"), c3d("omcs/exampleOverground.c3d")}, file("none.json"));
  QVERIFY(w);
  const std::shared_ptr<const Session> session = w->controller()->session();
  QVERIFY(session->table().graphs.empty());
  const std::optional<TakeRef> selected = w->controller()->selectedTake();
  QVERIFY(selected);
  // The session tree's first row of a take, the original rather than its mirrored copy.
  const SessionTree tree = sessionTree(*session);
  QVERIFY(!tree.participants.empty() && !tree.participants.front().otherTakes.empty());
  QCOMPARE(*selected, tree.participants.front().otherTakes.front().take);
  QVERIFY(!selected->mirrored);
  const QTreeWidgetItem* current = w->browser()->tree()->currentItem();
  QVERIFY(current && SessionBrowser::takeOf(current) == selected);
  // The 3D view plays its markers, the track has its contacts and lab events, the gait table
  // its steps.
  QVERIFY(w->playback()->hasCharacters());
  QVERIFY(w->playback()->characters().front().markers);
  QVERIFY(w->playback()->contactTrack()->hasContent());
  QVERIFY(!w->playback()->contactTrack()->content()->events.empty());
  QVERIFY(w->gaitPanel()->table()->rowCount() > 0);
  // A take chosen after loading replaces it.
  const TakeRef other = selected->id == kQualisys.id ? kOmcs : kQualisys;
  QVERIFY(show(*w, other));
  QCOMPARE(*w->controller()->selectedTake(), other);
}

void MarkerStudioTest::labSessionStepBarsShowEveryTakesSteps() {
  auto w =
      window({c3d("ezc3d/Qualisys.c3d"), c3d("omcs/exampleOverground.c3d")}, file("none.json"));
  QVERIFY(w);
  const std::shared_ptr<const Session> session = w->controller()->session();
  StepBarsPanel* bars = w->stepBars();
  QVERIFY(bars->hasGraph());
  QVERIFY(bars->showsTakeSteps());
  const views::StepBarsView& view = bars->view();
  checkTakeSteps(*session, view);
  // Both files and their mirrored copies have steps; merged, one row per capture.
  QCOMPARE(view.graph().takes.size(), size_t(4));
  QCOMPARE(view.rows().size(), size_t(2));
  // One panel, the steps in take order: no aligned panel, no key step, the panels box off.
  bars->host()->refresh();
  QApplication::processEvents();
  QVERIFY(view.stepCentreInScene(views::StepPanel::Before, 0, 0));
  QVERIFY(!view.stepCentreInScene(views::StepPanel::After, 0, 0));
  const std::string csv = view.plottedCsv();
  // take,label,mirrored,step_index,aligned_step,kept,key,...: every step kept, none the key.
  const QStringList lines = QString::fromStdString(csv).split('\n', Qt::SkipEmptyParts);
  QVERIFY(lines.size() > 1);
  for (int i = 1; i < lines.size(); ++i) {
    const QStringList cols = lines[i].split(',');
    QVERIFY2(cols.size() >= 7 && cols[5] == "1" && cols[6] == "0", qPrintable(lines[i]));
  }
  QComboBox* panels = bars->findChild<QComboBox*>("panelsBox");
  QVERIFY(panels && !panels->isEnabled());
  // The figures of a transition graph cannot be exported: their actions are off.
  QVERIFY(!action(*w, "exportBarsAction")->isEnabled());
  QVERIFY(!action(*w, "exportBandAction")->isEnabled());
  // The selected take's row is marked.
  QCOMPARE(view.highlightedTakeRef(), w->controller()->selectedTake());
  // The velocity band and the synthesis have nothing to do without a transition: their docks
  // give their room to the 3D view and the steps. Shown from the View menu, the band says why
  // it is empty.
  VelocityBandPanel* band = w->velocityBand();
  QVERIFY(!band->hasGraph());
  QVERIFY(w->dock("band")->isHidden() && w->dock("synthesis")->isHidden());
  QVERIFY(!w->dock("bars")->isHidden() && !w->dock("session")->isHidden());
  w->dock("band")->toggleViewAction()->trigger();
  QVERIFY(!w->dock("band")->isHidden());
  QVERIFY2(band->placeholder().contains("No transition graph"), qPrintable(band->placeholder()));
  QLabel* note = band->findChild<QLabel*>("placeholder");
  QTRY_VERIFY(note && note->isVisible());

  // A click on a step of the other take seeks the 3D view to it.
  const TakeRef other = w->controller()->selectedTake()->id == kQualisys.id ? kOmcs : kQualisys;
  const int row = findTake(view.graph(), other);
  QVERIFY(row >= 0);
  w->dock("band")->toggleViewAction()->trigger();
  QSignalSpy spy(bars, &StepBarsPanel::stepClicked);
  QVERIFY(clickStep(*w, row, 2));
  QCOMPARE(spy.count(), 1);
  QTRY_COMPARE(*w->controller()->selectedTake(), other);
  const TakeAnalysis* analysis = session->analysis(other);
  QCOMPARE(w->playback()->timeline()->frame(), analysis->steps.steps[2].startFrame);
  QCOMPARE(view.highlightedTakeRef(), std::optional<TakeRef>(other));
  QCOMPARE(view.highlightedStep(), 2);

  // A transition's graph is drawn aligned again, both panels (the session's own graph, its
  // first take made the key step: what setGraph gets for a transition).
  TransitionGraph aligned = view.graph();
  aligned.origin = "walk", aligned.target = "run";
  for (TakeAlignment& a : aligned.takes) a.keyStepIndex = a.steps.front().stepIndex;
  bars->setGraph(&aligned);
  QVERIFY(bars->hasGraph() && !bars->showsTakeSteps());
  QVERIFY(!view.options().unaligned && view.options().title.empty());
  QVERIFY(panels->isEnabled());
  bars->setPanels(views::StepPanels::Both);
  bars->host()->refresh();
  QApplication::processEvents();
  QVERIFY(view.stepCentreInScene(views::StepPanel::After, 0, 0));
}

void MarkerStudioTest::graphDocksReturnWithASessionThatHasGraphs() {
  if (test::mocapDir().empty()) {
    if (test::dataRequired()) QFAIL(test::missingDataMessage().c_str());
    QSKIP("the shared mocap takes are absent");
  }
  auto w = window({c3d("omcs/exampleOverground.c3d")}, file("none.json"));
  QVERIFY(w);
  QVERIFY(w->dock("band")->isHidden() && w->dock("synthesis")->isHidden());
  // A mixed session whose skeleton take makes transition graphs (127_04, opened alone, is
  // labelled from its step classes): the docks are back, a transition is selected as in any
  // session with graphs, and the lab take sits among the takes in no transition.
  const QString amc =
      QString::fromStdString((test::mocapDir() / "cmu_asfamc/127/127_04.amc").string());
  w->controller()->openInputs({amc, c3d("omcs/exampleOverground.c3d")});
  QVERIFY(w->controller()->waitForIdle(kTimeoutMs));
  QVERIFY(!w->controller()->session()->table().graphs.empty());
  QVERIFY(!w->dock("band")->isHidden() && !w->dock("synthesis")->isHidden());
  QVERIFY(w->controller()->selectedGraph());
  QVERIFY(w->stepBars()->hasGraph() && !w->stepBars()->showsTakeSteps());
  QVERIFY(w->velocityBand()->hasGraph());
  QVERIFY(!w->velocityBand()->placeholder().contains("No transition graph"));
  QVERIFY(action(*w, "exportBarsAction")->isEnabled());
  QVERIFY(action(*w, "exportBandAction")->isEnabled());
  // The marker take plays when clicked; the charts keep the transition, marking no take.
  QVERIFY(show(*w, kOmcs));
  QVERIFY(w->playback()->characters().front().markers);
  QVERIFY(w->controller()->selectedGraph());
  QCOMPARE(w->stepBars()->view().highlightedTake(), -1);
}

void MarkerStudioTest::mixedSessionShowsMarkerAndSkeletonTakes() {
  // The same performance as markers (C3D) and as a skeleton (BVH): CMU 07_01 "walk".
  if (test::mocapDir().empty()) {
    if (test::dataRequired()) QFAIL(test::missingDataMessage().c_str());
    QSKIP("the shared mocap takes are absent");
  }
  const QString bvh = QString::fromStdString((test::mocapDir() / "cmu_bvh/07/07_01.bvh").string());
  auto w = window({c3d("cmu/07/07_01.c3d"), bvh}, file("none.json"));
  QVERIFY(w);
  const std::shared_ptr<const Session> session = w->controller()->session();
  QCOMPARE(session->takes.size(), size_t(2));
  QVERIFY(session->failures.empty());
  QVERIFY(session->table().graphs.empty());  // two steady walks
  const TakeRef markers{"07_01.c3d", false}, skeleton{"07_01.bvh", false};
  // Both kinds in the step bars, each with its own steps.
  QVERIFY(w->stepBars()->showsTakeSteps());
  checkTakeSteps(*session, w->stepBars()->view());
  const views::StepBarsView& view = w->stepBars()->view();
  QVERIFY(findTake(view.graph(), markers) >= 0 && findTake(view.graph(), skeleton) >= 0);
  // The same walk: as many steps within one, at the same pace within 0.1 m/s (median).
  const auto medianSpeed = [&](const TakeRef& take) {
    std::vector<double> v;
    for (const Step& s : session->analysis(take)->steps.steps) v.push_back(s.speedMps);
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const int markerSteps = static_cast<int>(session->analysis(markers)->steps.steps.size());
  const int skeletonSteps = static_cast<int>(session->analysis(skeleton)->steps.steps.size());
  qInfo("07_01: %d steps at a median %.5f m/s from the markers, %d at %.5f m/s from the skeleton",
        markerSteps, medianSpeed(markers), skeletonSteps, medianSpeed(skeleton));
  QVERIFY2(std::abs(markerSteps - skeletonSteps) <= 1,
           qPrintable(QString("%1 vs %2 steps").arg(markerSteps).arg(skeletonSteps)));
  QVERIFY2(
      std::abs(medianSpeed(markers) - medianSpeed(skeleton)) < 0.1,
      qPrintable(QString("%1 vs %2 m/s").arg(medianSpeed(markers)).arg(medianSpeed(skeleton))));
  // A take plays at once; each kind shows as itself: markers, or a skeleton without them.
  QVERIFY(w->controller()->selectedTake());
  QVERIFY(show(*w, markers));
  QVERIFY(w->playback()->characters().front().markers);
  QVERIFY(show(*w, skeleton));
  QVERIFY(!w->playback()->characters().front().markers);
  QCOMPARE(view.highlightedTakeRef(), std::optional<TakeRef>(skeleton));
}

void MarkerStudioTest::badC3dFileFailsAloneAndTheRestLoad() {
  // A file named .c3d that holds no C3D: the header's first two bytes, then 300 bytes in all
  // (a header is 512).
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString broken = dir.filePath("broken.c3d");
  {
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QByteArray bytes(300, '\0');
    bytes[0] = 2;
    bytes[1] = 0x50;
    f.write(bytes);
  }
  auto w = window({broken, c3d("ezc3d/Qualisys.c3d")}, file("none.json"));
  QVERIFY(w);
  const std::shared_ptr<const Session> session = w->controller()->session();
  QCOMPARE(session->takes.size(), size_t(1));
  QCOMPARE(session->failures.size(), size_t(1));
  // The error is in the tree, naming the file; the status bar counts it.
  const QList<QTreeWidgetItem*> failures = w->browser()->failureItems();
  QCOMPARE(failures.size(), 1);
  QVERIFY(failures.front()->text(0).contains("broken.c3d"));
  // The reader's error: where in the file, and what was expected.
  const QString error = failures.front()->text(1);
  QVERIFY2(error.contains("byte 0") && error.contains("expected"), qPrintable(error));
  QVERIFY2(failures.front()->toolTip(1).contains("broken.c3d"),
           qPrintable(failures.front()->toolTip(1)));
  const QLabel* status = w->findChild<QLabel*>("statusText");
  QVERIFY2(status && status->text().contains("1 failed"), qPrintable(status->text()));
  // The rest is shown as in a session without the bad file.
  QCOMPARE(*w->controller()->selectedTake(), kQualisys);
  QVERIFY(w->playback()->characters().front().markers);
  QVERIFY(w->stepBars()->showsTakeSteps());
  checkTakeSteps(*session, w->stepBars()->view());
  QCOMPARE(w->stepBars()->view().graph().takes.size(), size_t(2));
}

int main(int argc, char** argv) {
  return stepgraph::test::runStudioTests<MarkerStudioTest>(
      argc, argv, "stepgraph_marker_studio_tests",
      test::c3dDir().empty() ? test::missingC3dMessage() : std::string());
}

#include "MarkerStudioTest.moc"
