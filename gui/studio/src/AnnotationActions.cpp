// The annotations' actions of the window (AnnotationActions.h).
#include "AnnotationActions.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QUndoStack>

#include "ContactTrack.h"
#include "PlaybackPanel.h"
#include "SessionBrowser.h"
#include "StudioController.h"

namespace stepgraph::studio {

AnnotationActions::AnnotationActions(QMainWindow* window, StudioController* controller,
                                     PlaybackPanel* playback, SessionBrowser* browser,
                                     std::function<std::optional<TakeRef>()> shownTake,
                                     WindowStatus status)
    : QObject(window),
      window_(window),
      controller_(controller),
      playback_(playback),
      shownTake_(std::move(shownTake)),
      status_(status) {
  AnnotationsModel* model = controller_->annotations();
  ContactTrack* track = playback_->contactTrack();
  connect(track, &ContactTrack::contactResized, this,
          [this](Foot foot, ContactInterval before, int first, int last) {
            if (const std::optional<TakeRef> take = shownTake_())
              controller_->resizeContact(*take, foot, before, first, last);
          });
  connect(track, &ContactTrack::selectionChanged, this, &AnnotationActions::update);
  connect(browser, &SessionBrowser::excludeRequested, this,
          [this](const TakeRef& take) { excludeTakeDialog(take); });
  connect(browser, &SessionBrowser::includeRequested, this,
          [this](const TakeRef& take) { controller_->includeTake(take.id); });
  connect(model, &AnnotationsModel::modifiedChanged, this, &AnnotationActions::showStatus);
  connect(model, &AnnotationsModel::changed, this, &AnnotationActions::showStatus);
  connect(controller_, &StudioController::annotationProblemsChanged, this,
          &AnnotationActions::showStatus);
  // Edits wait while the analysis re-runs (the contacts shown are about to change).
  connect(controller_, &StudioController::jobStarted, this, &AnnotationActions::update);
  connect(controller_, &StudioController::jobFailed, this, &AnnotationActions::update);
  connect(controller_, &StudioController::jobCancelled, this, &AnnotationActions::update);
  statusLabel_ = new QLabel(window);
  statusLabel_->setObjectName("annotationStatus");
  window->statusBar()->addPermanentWidget(statusLabel_);
  showStatus();
}

void AnnotationActions::addFileActions(QMenu* file) {
  save_ = file->addAction(tr("Save &Annotations"), this, [this] { save(false); });
  save_->setObjectName("saveAnnotationsAction");
  // Ctrl+S saves what the user edited (the lookup table is an export, without a shortcut).
  save_->setShortcut(QKeySequence::Save);
  save_->setStatusTip(
      tr("Write the annotations (contact edits, excluded takes) to "
         "annotations.json beside the manifest"));
  saveAs_ = file->addAction(tr("Save Annotations As..."), this, [this] { save(true); });
  saveAs_->setObjectName("saveAnnotationsAsAction");
  saveAs_->setShortcut(QKeySequence::SaveAs);
  reload_ = file->addAction(tr("Reload Annotations"), this, [this] {
    if (controller_->annotations()->modified() &&
        QMessageBox::question(window_, tr("Reload annotations"),
                              tr("Discard the unsaved annotation edits and read %1 again?")
                                  .arg(controller_->annotations()->path())) != QMessageBox::Yes)
      return;
    QStringList errors;
    if (!controller_->reloadAnnotations(errors))
      status_.error(tr("Cannot reload the annotations"), errors.join(QLatin1Char('\n')));
  });
  reload_->setObjectName("reloadAnnotationsAction");
}

void AnnotationActions::addEditMenu() {
  QMenu* edit = window_->menuBar()->addMenu(tr("&Edit"));
  QUndoStack* stack = controller_->annotations()->undoStack();
  QAction* undo = stack->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("undoAction");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = stack->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("redoAction");
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  for (QAction* a : {undo, redo}) a->setShortcutContext(Qt::WindowShortcut);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  // Plain keys like the playback's; a text field with focus keeps them.
  addContact_ =
      edit->addAction(tr("&Add Contact"), this, &AnnotationActions::addContactFromSelection);
  addContact_->setObjectName("addContactAction");
  addContact_->setShortcut(QKeySequence(Qt::Key_A));
  addContact_->setStatusTip(
      tr("A contact on the frames selected in the contact track (drag across empty frames)"));
  removeContact_ =
      edit->addAction(tr("&Remove Contact"), this, &AnnotationActions::removeSelectedContact);
  removeContact_->setObjectName("removeContactAction");
  removeContact_->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
  removeContact_->setStatusTip(tr("Remove the contact selected in the contact track"));
  for (QAction* a : {addContact_, removeContact_}) a->setShortcutContext(Qt::WindowShortcut);
  edit->addSeparator();
  excludeTake_ = edit->addAction(tr("&Exclude Take..."), this, [this] {
    if (const std::optional<TakeRef> take = controller_->selectedTake()) excludeTakeDialog(*take);
  });
  excludeTake_->setObjectName("excludeTakeAction");
  includeTake_ = edit->addAction(tr("&Include Take Again"), this, [this] {
    if (const std::optional<TakeRef> take = controller_->selectedTake())
      controller_->includeTake(take->id);
  });
  includeTake_->setObjectName("includeTakeAction");
}

void AnnotationActions::update() {
  if (!addContact_) return;  // during construction
  const bool idle = !controller_->jobRunning();
  const bool take = controller_->haveTakes() && shownTake_();
  ContactTrack* track = playback_->contactTrack();
  track->setEditable(take && idle);
  addContact_->setEnabled(take && idle && track->selectedRange().has_value());
  removeContact_->setEnabled(take && idle && track->selectedContact().has_value());
  const std::optional<TakeRef> selected = controller_->selectedTake();
  const TakeAnnotation* note = selected ? controller_->annotations()->take(selected->id) : nullptr;
  const bool excluded = note && note->excludeReason;
  excludeTake_->setEnabled(selected && idle && !excluded);
  includeTake_->setEnabled(selected && idle && excluded);
  const bool session = controller_->haveTakes();
  save_->setEnabled(session);
  saveAs_->setEnabled(session);
  reload_->setEnabled(session && !controller_->annotations()->path().isEmpty() &&
                      QFileInfo::exists(controller_->annotations()->path()));
}

void AnnotationActions::showStatus() {
  if (!statusLabel_) return;
  const AnnotationsModel* model = controller_->annotations();
  const Annotations& a = model->annotations();
  int excluded = 0, edits = 0;
  for (const auto& kv : a.takes) {
    excluded += kv.second.excludeReason ? 1 : 0;
    edits += static_cast<int>(kv.second.contacts.size());
  }
  const QStringList problems = controller_->annotationProblems();
  QString text;
  if (a.active()) {
    text = tr("annotations: %1 contact edit(s), %2 excluded").arg(edits).arg(excluded);
    if (model->modified()) text += tr(" (unsaved)");
  }
  if (!problems.isEmpty())
    text += tr("%1%2 annotation problem(s)")
                .arg(text.isEmpty() ? QString() : QStringLiteral("; "))
                .arg(problems.size());
  statusLabel_->setText(text);
  statusLabel_->setStyleSheet(problems.isEmpty() ? QString() : QStringLiteral("color: #b00020;"));
  QString tip = model->path().isEmpty() ? tr("No annotations file")
                                        : tr("Annotations file: %1").arg(model->path());
  if (!problems.isEmpty()) tip += QStringLiteral("\n") + problems.join(QLatin1Char('\n'));
  statusLabel_->setToolTip(tip);
  window_->setWindowModified(model->modified());
  update();
}

void AnnotationActions::addContactFromSelection() {
  const std::optional<ContactTrack::Range> range = playback_->contactTrack()->selectedRange();
  const std::optional<TakeRef> take = shownTake_();
  if (!range || !take) return;
  controller_->addContact(*take, range->foot, range->first, range->last);
}

void AnnotationActions::removeSelectedContact() {
  const std::optional<ContactTrack::Selected> selected =
      playback_->contactTrack()->selectedContact();
  const std::optional<TakeRef> take = shownTake_();
  if (!selected || !take) return;
  controller_->removeContact(*take, selected->foot, selected->contact);
}

void AnnotationActions::excludeTakeDialog(const TakeRef& take) {
  bool ok = false;
  const QString reason =
      QInputDialog::getText(window_, tr("Exclude take"),
                            tr("Why is %1 left out of every graph? (the report lists the reason)")
                                .arg(QString::fromStdString(take.id)),
                            QLineEdit::Normal, QString(), &ok);
  if (!ok) return;
  if (reason.trimmed().isEmpty()) {
    status_.error(tr("Take not excluded"), tr("An exclusion needs a reason."));
    return;
  }
  controller_->excludeTake(take.id, reason);
}

bool AnnotationActions::save(bool askPath) {
  QString path = controller_->annotations()->path();
  if (askPath || path.isEmpty()) {
    const QString suggested = path.isEmpty() ? QStringLiteral("annotations.json") : path;
    path = QFileDialog::getSaveFileName(window_, tr("Save annotations"), suggested,
                                        tr("Annotations (*.json)"));
    if (path.isEmpty()) return false;
  }
  QString error;
  if (!controller_->saveAnnotations(path, error)) {
    status_.error(tr("Saving the annotations failed"), error);
    return false;
  }
  status_.show(tr("Wrote %1").arg(path));
  return true;
}

bool AnnotationActions::confirmUnsaved() {
  if (!controller_->annotations()->modified()) return true;
  QMessageBox box(QMessageBox::Warning, tr("Unsaved annotations"),
                  tr("The annotations have edits that are not saved."),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, window_);
  box.setObjectName("unsavedAnnotationsBox");
  box.setInformativeText(tr("Save them to %1?")
                             .arg(controller_->annotations()->path().isEmpty()
                                      ? tr("a file")
                                      : controller_->annotations()->path()));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save(false);
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

}  // namespace stepgraph::studio
