#pragma once
// Loading and analysing a session off the UI thread. A job runs on Qt's global thread pool;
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

/// Thrown inside the worker at a checkpoint after cancel().
struct JobCancelled {};

/// What a worker hands back: a session, or the reason there is none.
struct JobResult {
  std::shared_ptr<Session> session;
  QString error;
  bool cancelled = false;
};

/// Runs: load every input (a manifest, a folder or motion files), then analyse. Pure function
/// of its inputs, so it is also what the tests call directly.
std::shared_ptr<Session> loadAndAnalyse(const QStringList& inputs, const AnalysisOptions& options,
                                        JobProgress& progress);
/// Re-runs only the analysis on already loaded takes (new parameters).
std::shared_ptr<Session> reanalyse(const Session& loaded, const AnalysisOptions& options,
                                   JobProgress& progress);
/// Re-runs the analysis of the takes `takeIds` only (their annotations changed; `options`
/// differs from the session's in its annotations alone) and assembles the graphs anew: the
/// same result as reanalyse(), in a fraction of the time (one take is detected again, not 88).
std::shared_ptr<Session> reanalyseTakes(const Session& loaded, const AnalysisOptions& options,
                                        const std::vector<std::string>& takeIds,
                                        JobProgress& progress);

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
