// The window's menus (File, View, Playback, Synthesis, Help; Edit and the annotation and export
// entries come from their action groups), the recent sessions, the opening dialogs and the
// help texts read from the menus themselves.
#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QUrl>
#include <functional>

#include "AnalysisDialog.h"
#include "AnnotationActions.h"
#include "ChartPanels.h"
#include "ExportActions.h"
#include "MainWindow.h"
#include "PlaybackPanel.h"
#include "Timeline.h"

namespace stepgraph::studio {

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
  file->addAction(exports_->saveTable());
  annotations_->addFileActions(file);
  exports_->fillExportMenu(file->addMenu(tr("&Export")));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  annotations_->addEditMenu();
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : {sessionDock_, barsDock_, bandDock_, synthDock_, gaitDock_})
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
  // A marker take's links between its set's markers (pelvis loop, leg chains) in the 3D view.
  QAction* links = viewMenu_->addAction(tr("Marker &Links"));
  links->setObjectName("markerLinksAction");
  links->setCheckable(true);
  links->setChecked(playback_->markerLinks());
  links->setToolTip(tr("Lines between a lab capture's markers: the pelvis, thigh, shank and foot"));
  connect(links, &QAction::toggled, playback_, &PlaybackPanel::setMarkerLinks);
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
  // A lab capture's events (Foot Strike, Foot Off), the ticks on the contact track.
  addPlay(tr("Next Lab Event"), QKeySequence(Qt::ALT | Qt::Key_Right), [this] {
    playback_->seekToEvent(true);
  })->setObjectName("nextEventAction");
  addPlay(tr("Previous Lab Event"), QKeySequence(Qt::ALT | Qt::Key_Left), [this] {
    playback_->seekToEvent(false);
  })->setObjectName("previousEventAction");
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
  synth->addAction(exports_->exportBvh());
  synth->addAction(exports_->exportReport());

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

}  // namespace stepgraph::studio
