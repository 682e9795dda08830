#pragma once
// Loading and analysing a session off the UI thread: the pipeline's session functions
// (pipeline/Session.h) run on Qt's global thread pool;
// the window polls its progress and can cancel it. Cancelling returns control at once: the
// worker stops at its next checkpoint (between files, between stages) and its result is
// discarded, so the window never waits for it.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "Session.h"

namespace stepgraph::studio {

/// Progress shared between the worker and the UI (atomics and a mutex-guarded text).
class JobProgress {
 public:
  void setStage(const QString& text, int total);
  void advance(int by = 1) { done_ += by; }
  void cancel() { cancelled_ = true; }
  bool cancelled() const { return cancelled_; }
  int done() const { return done_; }
  int total() const { return total_; }
  QString stage() const;

 private:
  std::atomic<int> done_{0}, total_{0};
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  QString stage_;
};

/// What a worker hands back: a session, or the reason there is none.
struct JobResult {
  std::shared_ptr<Session> session;
  QString error;
  bool cancelled = false;
};

/// The pipeline's progress reports (pipeline/Session.h) onto `progress`, worded for the window;
/// its cancel() stops the work at the next checkpoint.
pipeline::SessionProgress sessionProgress(JobProgress& progress);

class SessionJob : public QObject {
  Q_OBJECT
 public:
  explicit SessionJob(QObject* parent = nullptr);
  ~SessionJob() override;

  bool running() const { return static_cast<bool>(progress_); }
  void startLoad(const QStringList& inputs, const AnalysisOptions& options);
  void startReanalysis(std::shared_ptr<const Session> loaded, const AnalysisOptions& options);
  void startTakeReanalysis(std::shared_ptr<const Session> loaded, const AnalysisOptions& options,
                           std::vector<std::string> takeIds);
  /// Cancels the running job; emits cancelled() at once.
  void cancel();
  /// Blocks (with the event loop running) until the job finishes; for tests and --screenshot.
  bool waitForFinished(int timeoutMs);

 signals:
  void progressChanged(const QString& stage, int done, int total);
  void finished(std::shared_ptr<Session> session);
  void failed(const QString& message);
  void cancelled();

 private:
  void start(std::function<std::shared_ptr<Session>(JobProgress&)> work);
  void poll();

  std::shared_ptr<JobProgress> progress_;  ///< of the running job; null when idle
  QTimer* pollTimer_ = nullptr;
};

}  // namespace stepgraph::studio
