#include "SynthesisRunner.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QtConcurrent>
#include <exception>

#include "stepgraph/analytics/SynthesisSteps.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/SynthesisReport.h"
#include "stepgraph/io/SynthesisReportReader.h"
#include "stepgraph/pipeline/WrittenQuality.h"

namespace stepgraph::studio {

std::shared_ptr<SynthesisOutcome> runSynthesis(std::shared_ptr<const Session> session,
                                               const SynthesisRequest& request) {
  auto outcome = std::make_shared<SynthesisOutcome>();
  outcome->session = session;
  outcome->request = request;
  QElapsedTimer clock;
  clock.start();
  try {
    outcome->result = synthesize(session->table(), request, session->clipProvider());
    outcome->reportJson = io::synthesisReportToJson(*outcome->result);
    // The band overlay comes from the report, exactly as `stepgraph render bands --overlay`
    // reads it, so the studio and the command line draw the same profile.
    outcome->overlay = io::synthesisOverlayFromJson(outcome->reportJson, "synthesis preview");
  } catch (const std::exception& e) {
    outcome->error = QString::fromStdString(e.what());
  }
  if (outcome->result) {
    // Measured on the BVH text an export would write, read back: not on the plan (a few ms,
    // so a live preview shows it too).
    try {
      outcome->expectations = synthesisExpectations(*outcome->result);
      QualityOptions options;
      options.steps = pipeline::tableStepConfig(session->table());
      outcome->quality =
          pipeline::measureWrittenBvh(io::bvhToString(outcome->result->motion), "synthesis preview",
                                      outcome->expectations, options);
    } catch (const std::exception& e) {
      outcome->qualityError = QString::fromStdString(e.what());
    }
  }
  outcome->elapsedMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  return outcome;
}

SynthesisRunner::SynthesisRunner(QObject* parent) : QObject(parent) {}

SynthesisRunner::~SynthesisRunner() = default;

void SynthesisRunner::request(std::shared_ptr<const Session> session,
                              const SynthesisRequest& request, bool final) {
  Pending pending{std::move(session), request, final};
  if (running_) {
    pending_ = std::move(pending);  // replaces any older waiting request
    return;
  }
  launch(std::move(pending));
}

void SynthesisRunner::launch(Pending pending) {
  running_ = true;
  emit started();
  auto* watcher = new QFutureWatcher<std::shared_ptr<SynthesisOutcome>>(this);
  connect(watcher, &QFutureWatcher<std::shared_ptr<SynthesisOutcome>>::finished, this,
          [this, watcher, final = pending.final] {
            watcher->deleteLater();
            std::shared_ptr<SynthesisOutcome> outcome = watcher->result();
            outcome->final = final;
            running_ = false;
            // A newer request supersedes this result only when it is already waiting: show
            // this one anyway (a live preview must move), then run the newer one.
            emit finished(outcome);
            if (pending_) {
              Pending next = std::move(*pending_);
              pending_.reset();
              launch(std::move(next));
            }
          });
  watcher->setFuture(QtConcurrent::run([session = pending.session, request = pending.request] {
    return runSynthesis(session, request);
  }));
}

bool SynthesisRunner::waitForIdle(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while ((running_ || pending_) && clock.elapsed() < timeoutMs)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  QCoreApplication::processEvents();
  return !running_ && !pending_;
}

}  // namespace stepgraph::studio
