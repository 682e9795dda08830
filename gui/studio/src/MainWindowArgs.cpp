// The window driven from the command line (StudioArgs: --select, --take, --frame, --bars,
// --follow, --mirrors, --synthesize, --show, --config, --annotations): at start-up, or
// synchronously for --screenshot and the tests.
#include <QDockWidget>
#include <QTimer>

#include "ChartPanels.h"
#include "MainWindow.h"
#include "PlaybackPanel.h"
#include "SynthesisPanel.h"
#include "Timeline.h"

namespace stepgraph::studio {

namespace {

QString stdToQ(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

bool MainWindow::applySelections(const StudioArgs& args, QString& error) {
  if (!args.barsMode.isEmpty())
    bars_->setPanels(args.barsMode == "before"  ? views::StepPanels::Before
                     : args.barsMode == "after" ? views::StepPanels::After
                                                : views::StepPanels::Both);
  if (!args.follow.isEmpty()) playback_->setFollowRoot(args.follow == "on");
  if (args.mirrors) setMirrorMode(*args.mirrors);
  QString origin, target;
  if (!args.select.isEmpty()) {
    parseTransition(args.select, origin, target);
    if (!controller_->selectTransition(origin, target)) {
      error = tr("--select %1: the session has no such transition").arg(args.select);
      return false;
    }
  }
  if (args.take && !controller_->selectTake(*args.take, origin, target)) {
    error = tr("--take %1: the session has no such take").arg(stdToQ(args.take->name()));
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
  if (args.mirrors) setMirrorMode(*args.mirrors);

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
  // Selections apply once this session has loaded and made its own first selection (a one-shot
  // connection): applied on sessionChanged, the default pick that follows it replaced them in
  // the charts and the synthesis panel while the tree and the 3D view kept the take.
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection =
      connect(controller_, &StudioController::sessionReady, this, [this, args, connection] {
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
  if (!session->analysisError.empty()) {
    error = tr("the analysis failed: %1").arg(stdToQ(session->analysisError));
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

}  // namespace stepgraph::studio
