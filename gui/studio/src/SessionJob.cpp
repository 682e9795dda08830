#include "SessionJob.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QtConcurrent>
#include <exception>
#include <filesystem>

namespace stepgraph::studio {

void JobProgress::setStage(const QString& text, int total) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stage_ = text;
  }
  done_ = 0;
  total_ = total;
}

QString JobProgress::stage() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

pipeline::SessionProgress sessionProgress(JobProgress& progress) {
  pipeline::SessionProgress out;
  out.stage = [&progress](pipeline::SessionStage stage, int count, int total) {
    switch (stage) {
      case pipeline::SessionStage::Loading:
        progress.setStage(QObject::tr("Loading"), total);
        break;
      case pipeline::SessionStage::Analysing:
        progress.setStage(QObject::tr("Analysing %1 takes").arg(count), total);
        break;
      case pipeline::SessionStage::ReanalysingTakes:
        progress.setStage(QObject::tr("Re-analysing %1 edited take(s)").arg(count), total);
        break;
    }
  };
  out.advance = [&progress] { progress.advance(); };
  out.cancelled = [&progress] { return progress.cancelled(); };
  return out;
}

namespace {

std::vector<std::filesystem::path> paths(const QStringList& inputs) {
  std::vector<std::filesystem::path> out;
  for (const QString& input : inputs) out.emplace_back(input.toStdString());
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

SessionJob::SessionJob(QObject* parent) : QObject(parent), pollTimer_(new QTimer(this)) {
  pollTimer_->setInterval(100);
  connect(pollTimer_, &QTimer::timeout, this, &SessionJob::poll);
}

SessionJob::~SessionJob() {
  // A worker still running holds its own progress and inputs; it finishes on its own and its
  // result is dropped (the watcher dies with this object).
  if (progress_) progress_->cancel();
}

void SessionJob::startLoad(const QStringList& inputs, const AnalysisOptions& options) {
  start([inputs = paths(inputs), options](JobProgress& progress) {
    return pipeline::openSession(inputs, options, sessionProgress(progress));
  });
}

void SessionJob::startReanalysis(std::shared_ptr<const Session> loaded,
                                 const AnalysisOptions& options) {
  start([loaded, options](JobProgress& progress) {
    return pipeline::reanalyseSession(*loaded, options, sessionProgress(progress));
  });
}

void SessionJob::startTakeReanalysis(std::shared_ptr<const Session> loaded,
                                     const AnalysisOptions& options,
                                     std::vector<std::string> takeIds) {
  start([loaded, options, takeIds](JobProgress& progress) {
    return pipeline::reanalyseSessionTakes(*loaded, options, takeIds, sessionProgress(progress));
  });
}

void SessionJob::start(std::function<std::shared_ptr<Session>(JobProgress&)> work) {
  if (progress_) cancel();
  auto progress = std::make_shared<JobProgress>();
  progress_ = progress;
  auto* watcher = new QFutureWatcher<JobResult>(this);
  connect(watcher, &QFutureWatcher<JobResult>::finished, this, [this, watcher, progress] {
    watcher->deleteLater();
    if (progress != progress_) return;  // a cancelled or superseded job: drop its result
    progress_.reset();
    pollTimer_->stop();
    const JobResult result = watcher->result();
    if (result.cancelled) return;
    if (!result.error.isEmpty() || !result.session)
      emit failed(result.error.isEmpty() ? tr("loading failed") : result.error);
    else
      emit finished(result.session);
  });
  watcher->setFuture(QtConcurrent::run([work, progress]() -> JobResult {
    JobResult result;
    try {
      result.session = work(*progress);
    } catch (const pipeline::SessionCancelled&) {
      result.cancelled = true;
    } catch (const std::exception& e) {
      result.error = QString::fromStdString(e.what());
    } catch (...) {
      result.error = QObject::tr("unexpected error while loading");
    }
    return result;
  }));
  pollTimer_->start();
  poll();
}

void SessionJob::cancel() {
  if (!progress_) return;
  progress_->cancel();
  progress_.reset();
  pollTimer_->stop();
  emit cancelled();
}

void SessionJob::poll() {
  if (!progress_) return;
  emit progressChanged(progress_->stage(), progress_->done(), progress_->total());
}

bool SessionJob::waitForFinished(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (progress_ && clock.elapsed() < timeoutMs)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  // Deliver the finished() signal queued by the watcher.
  QCoreApplication::processEvents();
  return !progress_;
}

}  // namespace stepgraph::studio
