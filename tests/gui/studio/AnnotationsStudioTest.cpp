// QTest of the studio's annotation editing (docs/annotations.md, docs/user-guide.md): on the
// shared real takes, through the real MainWindow, one test per action: drag a contact's end,
// add a contact on a selected range, remove a contact, exclude a take from the session tree,
// undo and redo, save (and the unsaved-edits prompt on quit), and reload. Each checks what the
// analyst relies on: the annotation written, the steps re-analysed, the charts updated.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>

#include "AnnotationEditing.h"
#include "ChartPanels.h"
#include "ContactTrack.h"
#include "MainWindow.h"
#include "PlaybackPanel.h"
#include "SessionBrowser.h"
#include "StudioArgs.h"
#include "StudioTestMain.h"
#include "Timeline.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/views/Display.h"

using namespace stepgraph;
using namespace stepgraph::studio;

namespace {

constexpr int kTimeoutMs = 180000;
const TakeRef kWalk{"cmu_asfamc/16/16_15.amc", false};   // a steady walk: 5 steps
const TakeRef kRun{"cmu_asfamc/127/127_04.amc", false};  // stand > walk > run, in walk>run

QString samplesManifest() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  return QDir(env && *env ? env : STEPGRAPH_DATA_DIR).absoluteFilePath("MANIFEST.tsv");
}

// A window on the shared takes whose annotations live in `annotationsFile` (never in the
// shared folder, which the tests only read).
std::unique_ptr<MainWindow> window(const QString& annotationsFile) {
  auto w = std::make_unique<MainWindow>(false);
  w->resize(1280, 800);
  w->show();
  w->activateWindow();
  if (!QTest::qWaitForWindowActive(w.get())) return nullptr;
  w->controller()->setAnnotationsSource(annotationsFile, false);
  w->controller()->openInputs({samplesManifest()});
  if (!w->controller()->waitForIdle(kTimeoutMs) || !w->controller()->session()) return nullptr;
  return w;
}

bool idle(MainWindow& w) {
  return w.controller()->waitForIdle(kTimeoutMs);
}

const TakeAnalysis* analysis(MainWindow& w, const TakeRef& take) {
  return w.controller()->session()->analysis(take);
}

// Shows a take in the 3D view (and its contact track), as a click in the tree does.
bool show(MainWindow& w, const TakeRef& take, const QString& origin = {},
          const QString& target = {}) {
  if (!w.controller()->selectTake(take, origin, target)) return false;
  QApplication::processEvents();
  return w.playback()->contactTrack()->hasContent();
}

int editedSteps(const TakeAnalysis& t) {
  return static_cast<int>(std::count_if(t.steps.steps.begin(), t.steps.steps.end(),
                                        [](const Step& s) { return s.edited; }));
}

QAction* action(MainWindow& w, const char* name) {
  return w.findChild<QAction*>(name);
}

// Runs `answer` on the next modal dialog (a message box, an input dialog) once it is open.
void whenModal(std::function<void(QWidget*)> answer) {
  auto poll = std::make_shared<std::function<void()>>();
  *poll = [answer, poll] {
    if (QWidget* modal = QApplication::activeModalWidget()) {
      answer(modal);
      return;
    }
    QTimer::singleShot(20, *poll);
  };
  QTimer::singleShot(20, *poll);
}

// A press, a move with the button held and a release, as a mouse drag delivers them. The move
// is sent to the widget itself: QTest::mouseMove moves the X pointer, whose motion event may
// arrive after the release.
void drag(QWidget* widget, const QPoint& from, const QPoint& to) {
  QTest::mousePress(widget, Qt::LeftButton, {}, from);
  QMouseEvent move(QEvent::MouseMove, to, widget->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(widget, &move);
  QTest::mouseRelease(widget, Qt::LeftButton, {}, to);
}

void clickButton(QWidget* box, QMessageBox::StandardButton which) {
  auto* m = qobject_cast<QMessageBox*>(box);
  if (m && m->button(which)) m->button(which)->click();
}

}  // namespace

class AnnotationsStudioTest : public QObject {
  Q_OBJECT

 private slots:
  void parsesAnnotationOptions();
  void dragMovesAContactEnd();
  void addSetsAContactOnTheSelectedRange();
  void removeDeletesTheSelectedContact();
  void excludeLeavesATakeOutOfEveryGraph();
  void undoAndRedoRestoreTheAnalysis();
  void saveWritesTheFileAndQuitAsksFirst();
  void reloadAppliesTheSavedFile();
  void exportsNeverReplaceTheAnnotationsFile();

 private:
  QTemporaryDir dir_;
  QString file(const QString& name) const { return dir_.filePath(name); }
};

void AnnotationsStudioTest::parsesAnnotationOptions() {
  ParsedArgs p = parseStudioArgs({"s", "a.tsv", "--annotations", "fix.json"});
  QVERIFY(!p.exit);
  QCOMPARE(p.args.annotationsPath, QString("fix.json"));
  QVERIFY(parseStudioArgs({"s", "a.tsv", "--no-annotations"}).args.noAnnotations);
  const ParsedArgs both =
      parseStudioArgs({"s", "a.tsv", "--no-annotations", "--annotations", "fix.json"});
  QVERIFY(both.exit);
  QCOMPARE(both.exitCode, 2);
}

void AnnotationsStudioTest::dragMovesAContactEnd() {
  auto w = window(file("drag.json"));
  QVERIFY(w);
  QVERIFY(show(*w, kRun, "walk", "run"));
  const TakeAnalysis before = *analysis(*w, kRun);
  ContactTrack* track = w->playback()->contactTrack();
  QVERIFY(track->editable());
  // A right contact in the middle of the take: its strike moves 3 frames later.
  const auto& right = before.steps.contacts.rightIntervals;
  QVERIFY(right.size() >= 3);
  const ContactInterval c = right[right.size() / 2];
  QVERIFY(c.last - c.first > 6);
  const QPoint from = track->endPoint(Foot::Right, c, false);
  const QPoint to = track->endPoint(Foot::Right, {c.first + 3, c.last, 0.0}, false);
  drag(track, from, to);
  QVERIFY(idle(*w));

  // The annotation: one set interval of the right foot, in file frames (120 Hz: twice ours).
  const TakeAnnotation* note = w->controller()->annotations()->take(kRun.id);
  QVERIFY(note);
  QCOMPARE(note->contacts.size(), size_t(1));
  QCOMPARE(note->contacts[0].kind, ContactEdit::Kind::Set);
  QCOMPARE(note->contacts[0].foot, Foot::Right);
  QCOMPARE(note->contacts[0].onFrame, before.sourceFrames.toFile(c.first + 3));
  QCOMPARE(note->contacts[0].offFrame, before.sourceFrames.toFile(c.last));
  QVERIFY(w->controller()->annotations()->modified());
  // The analysis re-ran: the contact and the step it strikes start 3 frames later, marked.
  const TakeAnalysis after = *analysis(*w, kRun);
  const auto moved = std::find_if(
      after.steps.contacts.rightIntervals.begin(), after.steps.contacts.rightIntervals.end(),
      [&](const ContactInterval& x) { return x.first == c.first + 3 && x.last == c.last; });
  QVERIFY(moved != after.steps.contacts.rightIntervals.end());
  QVERIFY(std::any_of(after.steps.steps.begin(), after.steps.steps.end(),
                      [&](const Step& s) { return s.startFrame == c.first + 3 && s.edited; }));
  QVERIFY(editedSteps(after) >= 1);
  // The charts show the new analysis, and the step bars mark the edited steps of 127_04.
  const TransitionGraph& bars = w->stepBars()->view().graph();
  QCOMPARE(QString::fromStdString(bars.origin + ">" + bars.target), QString("walk>run"));
  bool marked = false;
  for (const TakeAlignment& a : bars.takes) {
    if (a.take != kRun) continue;
    for (const AlignedStep& s : a.steps) marked |= s.edited;
  }
  QVERIFY2(marked, "the edited steps of 127_04 reach the step bars");
  QVERIFY(w->stepBars()->view().anyEdited());
  // ... and draws them: the panel's figure, composed again, has the edited-step tabs on 127_04.
  const auto markedInFigure = [&w] {
    const auto& elements = w->stepBars()->view().lastReport().elements;
    return std::any_of(elements.begin(), elements.end(), [](const views::FigureBox& e) {
      return e.role == "edited-step" && e.text == kRun.name();
    });
  };
  QTRY_VERIFY_WITH_TIMEOUT(markedInFigure(), 10000);
  // The take stays in the 3D view, at the frame it showed; its track shows the edit.
  QCOMPARE(w->controller()->selectedTake().value(), kRun);
  QVERIFY(track->content()->editedRight.size() == 1);

  // Dragging the edited contact again updates its one edit (no second, contradicting one).
  const ContactInterval edited{c.first + 3, c.last, 0.0};
  const QPoint end = track->endPoint(Foot::Right, edited, true);
  const QPoint shorter = track->endPoint(Foot::Right, {c.first + 3, c.last - 2, 0.0}, true);
  drag(track, end, shorter);
  QVERIFY(idle(*w));
  const TakeAnnotation* again = w->controller()->annotations()->take(kRun.id);
  QCOMPARE(again->contacts.size(), size_t(1));
  QCOMPARE(again->contacts[0].onFrame, before.sourceFrames.toFile(c.first + 3));
  QCOMPARE(again->contacts[0].offFrame, before.sourceFrames.toFile(c.last - 2));
  QVERIFY(w->controller()->annotationProblems().isEmpty());
  QCOMPARE(w->controller()->annotations()->undoStack()->count(), 2);
}

void AnnotationsStudioTest::addSetsAContactOnTheSelectedRange() {
  auto w = window(file("add.json"));
  QVERIFY(w);
  QVERIFY(show(*w, kWalk));
  const TakeAnalysis before = *analysis(*w, kWalk);
  ContactTrack* track = w->playback()->contactTrack();
  // Drag across the left foot's swing between two contacts: a range with no contact in it.
  const auto& left = before.steps.contacts.leftIntervals;
  const size_t k = left.size() / 2;
  const int first = left[k].last + 6, last = left[k + 1].first - 6;
  QVERIFY(last - first > 4);
  const QPoint a(track->xForFrame(first), track->rowY(Foot::Left));
  const QPoint b(track->xForFrame(last), track->rowY(Foot::Left));
  drag(track, a, b);
  QVERIFY(track->selectedRange());
  QCOMPARE(track->selectedRange()->first, first);
  QCOMPARE(track->selectedRange()->last, last);
  QVERIFY(action(*w, "addContactAction")->isEnabled());
  QTest::keyClick(w.get(), Qt::Key_A);  // Edit > Add Contact
  QVERIFY(idle(*w));
  const TakeAnnotation* note = w->controller()->annotations()->take(kWalk.id);
  QVERIFY(note);
  QCOMPARE(note->contacts.size(), size_t(1));
  QCOMPARE(note->contacts[0].onFrame, before.sourceFrames.toFile(first));
  QCOMPARE(note->contacts[0].offFrame, before.sourceFrames.toFile(last));
  // The step it implies: one more, starting at the new strike.
  const TakeAnalysis after = *analysis(*w, kWalk);
  QCOMPARE(after.steps.steps.size(), before.steps.steps.size() + 1);
  QVERIFY(std::any_of(after.steps.steps.begin(), after.steps.steps.end(), [&](const Step& s) {
    return s.startFrame == first && s.foot == Foot::Left && s.edited;
  }));
}

void AnnotationsStudioTest::removeDeletesTheSelectedContact() {
  auto w = window(file("remove.json"));
  QVERIFY(w);
  QVERIFY(show(*w, kWalk));
  const TakeAnalysis before = *analysis(*w, kWalk);
  ContactTrack* track = w->playback()->contactTrack();
  const auto& left = before.steps.contacts.leftIntervals;
  const ContactInterval c = left[left.size() / 2];
  const QPoint body(track->xForFrame((c.first + c.last) / 2), track->rowY(Foot::Left));
  QTest::mouseClick(track, Qt::LeftButton, {}, body);
  QVERIFY(track->selectedContact());
  QCOMPARE(track->selectedContact()->contact.first, c.first);
  // The click also seeks the 3D view there.
  QCOMPARE(w->playback()->timeline()->frame(), (c.first + c.last) / 2);
  QTest::keyClick(w.get(), Qt::Key_Delete);  // Edit > Remove Contact
  QVERIFY(idle(*w));
  const TakeAnnotation* note = w->controller()->annotations()->take(kWalk.id);
  QVERIFY(note);
  QCOMPARE(note->contacts.size(), size_t(1));
  QCOMPARE(note->contacts[0].kind, ContactEdit::Kind::Remove);
  const int at = before.sourceFrames.toAnalysis(note->contacts[0].atFrame);
  QVERIFY(at >= c.first && at <= c.last);
  const TakeAnalysis after = *analysis(*w, kWalk);
  QCOMPARE(after.steps.steps.size() + 1, before.steps.steps.size());
  QCOMPARE(after.steps.contacts.leftIntervals.size() + 1, left.size());
  // The removed contact is drawn as a ghost on the track.
  QCOMPARE(track->content()->removedLeft.size(), size_t(1));
  // Removing a contact an edit set (here: after adding one) drops that edit instead.
  const ContactInterval next = after.steps.contacts.rightIntervals[1];
  QVERIFY(w->controller()->addContact(kWalk, Foot::Right, next.first + 2, next.last));
  QVERIFY(idle(*w));
  QCOMPARE(w->controller()->annotations()->take(kWalk.id)->contacts.size(), size_t(2));
  const ContactInterval set{next.first + 2, next.last, 0.0};
  QVERIFY(w->controller()->removeContact(kWalk, Foot::Right, set));
  QVERIFY(idle(*w));
  // The set edit is gone and the detected contact it had replaced stays removed.
  const auto& edits = w->controller()->annotations()->take(kWalk.id)->contacts;
  QCOMPARE(edits.size(), size_t(2));
  QVERIFY(std::all_of(edits.begin(), edits.end(),
                      [](const ContactEdit& e) { return e.kind == ContactEdit::Kind::Remove; }));
  QCOMPARE(analysis(*w, kWalk)->steps.contacts.rightIntervals.size(),
           after.steps.contacts.rightIntervals.size() - 1);
  QVERIFY(w->controller()->annotationProblems().isEmpty());
}

void AnnotationsStudioTest::excludeLeavesATakeOutOfEveryGraph() {
  auto w = window(file("exclude.json"));
  QVERIFY(w);
  // The take selected under walk>run, as a click in the tree does.
  QVERIFY(show(*w, kRun, "walk", "run"));
  QCOMPARE(w->controller()->selectedOrigin(), QString("walk"));
  const size_t takesBefore = w->controller()->selectedGraph()->takes.size();
  // The session tree's context menu asks the reason.
  whenModal([](QWidget* modal) {
    auto* input = qobject_cast<QInputDialog*>(modal);
    if (!input) return;
    input->setTextValue("walk phase of one step");
    input->accept();
  });
  emit w->browser()->excludeRequested(kRun);
  QVERIFY(idle(*w));
  QApplication::processEvents();
  // The charts and the tree stay on walk>run (the take is in no graph now): neither blank
  // charts ("Select a transition...") nor the take's row under another transition.
  QCOMPARE(w->controller()->selectedOrigin() + ">" + w->controller()->selectedTarget(),
           QString("walk>run"));
  QVERIFY(w->stepBars()->hasGraph() && w->velocityBand()->hasGraph());
  QCOMPARE(QString::fromStdString(w->stepBars()->view().graph().origin + ">" +
                                  w->stepBars()->view().graph().target),
           QString("walk>run"));
  QCOMPARE(QString::fromStdString(w->velocityBand()->view().graph().origin + ">" +
                                  w->velocityBand()->view().graph().target),
           QString("walk>run"));
  QCOMPARE(w->stepBars()->view().graph().takes.size(), takesBefore - 2);
  QVERIFY(w->stepBars()->view().highlightedTake() < 0);  // out of the graph: no highlight
  const QTreeWidgetItem* current = w->browser()->tree()->currentItem();
  QVERIFY(current);
  QCOMPARE(current->data(0, SessionBrowser::OriginRole).toString() + ">" +
               current->data(0, SessionBrowser::TargetRole).toString(),
           QString("walk>run"));
  QVERIFY(w->controller()->selectedTake() == kRun);
  const TakeAnnotation* note = w->controller()->annotations()->take(kRun.id);
  QVERIFY(note && note->excludeReason);
  QCOMPARE(QString::fromStdString(*note->excludeReason), QString("walk phase of one step"));
  const LookupTable& table = w->controller()->session()->table();
  for (const auto& kv : table.graphs) {
    for (const TakeAlignment& a : kv.second.takes) QVERIFY(a.take.id != kRun.id);
  }
  QVERIFY(std::none_of(table.clips.begin(), table.clips.end(),
                       [](const StepClip& c) { return c.take.id == kRun.id; }));
  // The charts follow (the take and its mirrored copy are out of walk>run).
  QVERIFY(w->controller()->selectTransition("walk", "run"));
  QCOMPARE(w->stepBars()->view().graph().takes.size(), takesBefore - 2);
  // The tree says so, with the reason.
  QTreeWidgetItem* item = w->browser()->findTake(kRun, "stand", "walk");
  QVERIFY(item);
  QVERIFY(item->text(1).contains("excluded: walk phase of one step"));
  QVERIFY(item->data(0, SessionBrowser::ExcludedRole).toBool());
  // Included again: back in the graph.
  emit w->browser()->includeRequested(kRun);
  QVERIFY(idle(*w));
  QVERIFY(!w->controller()->annotations()->take(kRun.id));
  QVERIFY(w->controller()->selectTransition("walk", "run"));
  QCOMPARE(w->stepBars()->view().graph().takes.size(), takesBefore);
}

void AnnotationsStudioTest::undoAndRedoRestoreTheAnalysis() {
  auto w = window(file("undo.json"));
  QVERIFY(w);
  QVERIFY(show(*w, kWalk));
  const size_t steps = analysis(*w, kWalk)->steps.steps.size();
  const ContactInterval c = analysis(*w, kWalk)->steps.contacts.leftIntervals[2];
  QVERIFY(w->controller()->removeContact(kWalk, Foot::Left, c));
  QVERIFY(idle(*w));
  QCOMPARE(analysis(*w, kWalk)->steps.steps.size(), steps - 1);
  QUndoStack* stack = w->controller()->annotations()->undoStack();
  QCOMPARE(stack->undoText(), QString("Remove left contact"));
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(idle(*w));
  QCOMPARE(analysis(*w, kWalk)->steps.steps.size(), steps);
  QVERIFY(!w->controller()->annotations()->take(kWalk.id));
  QVERIFY(!w->controller()->annotations()->modified());
  QVERIFY2(!w->controller()->annotations()->annotations().active(), "no edit, no annotations");
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QVERIFY(idle(*w));
  QCOMPARE(analysis(*w, kWalk)->steps.steps.size(), steps - 1);
  QVERIFY(w->controller()->annotations()->modified());
}

void AnnotationsStudioTest::saveWritesTheFileAndQuitAsksFirst() {
  const QString path = file("save.json");
  QFile::remove(path);
  auto w = window(path);
  QVERIFY(w);
  QVERIFY(show(*w, kWalk));
  const ContactInterval c = analysis(*w, kWalk)->steps.contacts.leftIntervals[2];
  QVERIFY(w->controller()->removeContact(kWalk, Foot::Left, c));
  QVERIFY(idle(*w));
  QVERIFY(w->isWindowModified());
  // Quitting with unsaved edits asks; Cancel keeps the window.
  whenModal([](QWidget* box) { clickButton(box, QMessageBox::Cancel); });
  QVERIFY(!w->close());
  QVERIFY(w->isVisible());
  // Ctrl+S (File > Save Annotations) writes the session's file in the schema: the user's
  // edits, not the lookup table (an export, in File > Export).
  QCOMPARE(action(*w, "saveAnnotationsAction")->shortcut(), QKeySequence(QKeySequence::Save));
  for (QAction* a : w->findChildren<QAction*>()) {
    if (a != action(*w, "saveAnnotationsAction"))
      QVERIFY2(a->shortcut() != QKeySequence(QKeySequence::Save), qPrintable(a->text()));
  }
  w->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(w.get()));
  QTest::keyClick(w.get(), Qt::Key_S, Qt::ControlModifier);
  QTRY_VERIFY(QFileInfo::exists(path));
  QVERIFY(!w->controller()->annotations()->modified());
  QVERIFY(!w->isWindowModified());
  const io::AnnotationsRead read = io::readAnnotations(path.toStdString());
  QVERIFY(read.ok());
  const TakeAnnotation* saved = read.annotations.find(kWalk.id);
  QVERIFY(saved);
  QCOMPARE(saved->contacts.size(), size_t(1));
  QCOMPARE(saved->contacts[0].kind, ContactEdit::Kind::Remove);
  // The analysis now names the file and its hash (what `sha256sum` prints).
  QVERIFY(idle(*w));
  const Annotations& applied = w->controller()->session()->options.annotations;
  QCOMPARE(QString::fromStdString(applied.source), path);
  QCOMPARE(applied.sha256, read.annotations.sha256);
  QCOMPARE(w->controller()->session()->table().provenance.parameters.at("annotations.sha256"),
           read.annotations.sha256);
  // Saved: quitting asks nothing.
  QVERIFY(w->close());
  // Another edit, then quit: Discard closes without writing.
  auto again = window(path);
  QVERIFY(again);
  QVERIFY(again->controller()->excludeTake(kRun.id, "testing"));
  QVERIFY(idle(*again));
  whenModal([](QWidget* box) { clickButton(box, QMessageBox::Discard); });
  QVERIFY(again->close());
  QVERIFY(!io::readAnnotations(path.toStdString()).annotations.find(kRun.id));
}

void AnnotationsStudioTest::reloadAppliesTheSavedFile() {
  const QString path = file("reload.json");
  QFile::remove(path);
  size_t steps = 0;
  {
    auto w = window(path);
    QVERIFY(w);
    QVERIFY(show(*w, kWalk));
    steps = analysis(*w, kWalk)->steps.steps.size();
    const ContactInterval c = analysis(*w, kWalk)->steps.contacts.leftIntervals[2];
    QVERIFY(w->controller()->removeContact(kWalk, Foot::Left, c));
    QVERIFY(idle(*w));
    QString error;
    QVERIFY2(w->controller()->saveAnnotations({}, error), qPrintable(error));
    QVERIFY(idle(*w));
    QVERIFY(w->close());
  }
  // A new session on the same dataset reads the file: the edit is applied, nothing unsaved.
  auto w = window(path);
  QVERIFY(w);
  QCOMPARE(analysis(*w, kWalk)->steps.steps.size(), steps - 1);
  QVERIFY(!w->controller()->annotations()->modified());
  QVERIFY(w->controller()->annotationProblems().isEmpty());
  // An unsaved change, then File > Reload Annotations: back to the file.
  QVERIFY(w->controller()->excludeTake(kRun.id, "testing"));
  QVERIFY(idle(*w));
  QVERIFY(analysis(*w, kRun)->excluded);
  whenModal([](QWidget* box) { clickButton(box, QMessageBox::Yes); });
  action(*w, "reloadAnnotationsAction")->trigger();
  QVERIFY(idle(*w));
  QVERIFY(!analysis(*w, kRun)->excluded);
  QCOMPARE(analysis(*w, kWalk)->steps.steps.size(), steps - 1);
  QVERIFY(!w->controller()->annotations()->modified());
  // A file with an error is reported (with its JSON path) and not applied.
  QFile bad(file("bad.json"));
  QVERIFY(bad.open(QIODevice::WriteOnly));
  bad.write(R"({"schema": "stepgraph.annotations/1", "takes": {"nosuch.bvh": {"exclude": "x"},
    "cmu_asfamc/16/16_15.amc": {"contacts": [{"foot": "left", "remove_at_frame": "x"}]}}})");
  bad.close();
  auto broken = window(file("bad.json"));
  QVERIFY(broken);
  const QStringList problems = broken->controller()->annotationProblems();
  QVERIFY2(
      !problems.isEmpty() && problems.join("\n").contains(
                                 R"(takes["cmu_asfamc/16/16_15.amc"].contacts[0].remove_at_frame)"),
      qPrintable(problems.join("\n")));
  QCOMPARE(analysis(*broken, kWalk)->steps.steps.size(), steps);
}

// Every export refuses to replace what the session read, the annotations file among them (the
// studio's own list used to leave it out): an annotations file named report.md survives an
// export of the analysis outputs into its folder, and a table or a chart saved over it.
void AnnotationsStudioTest::exportsNeverReplaceTheAnnotationsFile() {
  QDir(dir_.path()).mkpath("outputs");
  const QString path = QDir(dir_.path()).filePath("outputs/report.md");
  const QByteArray content = "{\"schema\": \"stepgraph.annotations/1\", \"takes\": {}}\n";
  {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
  }
  auto w = window(path);
  QVERIFY(w);
  QCOMPARE(w->controller()->annotations()->path(), path);
  auto refused = [&](const std::function<void()>& exportIt) {
    try {
      exportIt();
    } catch (const io::OutputError& e) {
      return QString::fromStdString(e.what()).contains(path);
    }
    return false;
  };
  QVERIFY(refused([&] { w->controller()->exportAnalysisOutputs(QFileInfo(path).absolutePath()); }));
  QVERIFY(refused([&] { w->controller()->exportLookupTable(path); }));
  QVERIFY(w->controller()->selectTransition("walk", "run"));
  QVERIFY(refused([&] { w->exportChart(MainWindow::Chart::StepBars, path); }));
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadOnly));
  QCOMPARE(f.readAll(), content);
  QVERIFY(!QFileInfo::exists(QDir(dir_.path()).filePath("outputs/lookup.json")));
}

int main(int argc, char** argv) {
  using namespace stepgraph;
  return test::runStudioTests<AnnotationsStudioTest>(
      argc, argv, "stepgraph_annotations_studio_tests",
      QFileInfo::exists(samplesManifest()) ? std::string() : test::missingDataMessage());
}

#include "AnnotationsStudioTest.moc"
