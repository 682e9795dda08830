#include "SessionJob.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QtConcurrent>
#include <algorithm>
#include <exception>

#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/TakeLoad.h"

namespace stepgraph::studio {

namespace fs = std::filesystem;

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

namespace {

void checkpoint(const JobProgress& progress) {
  if (progress.cancelled()) throw JobCancelled{};
}

// A file opened on its own (not a manifest): a C3D one too, so that it is a load failure saying
// it holds markers (loadMotion), not a manifest with a bad header.
bool isMotionFile(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return suffix == QLatin1String("bvh") || suffix == QLatin1String("amc") ||
         suffix == QLatin1String("c3d");
}

/// A single motion file opened on its own: no manifest, so no labels (the analysis labels it
/// from its step classes) and the participant is its folder, as loadDataset does for folders.
/// No skip given: leading anomaly frames (a synthetic T-pose) are skipped as for a manifest
/// row without skip_frames.
TakeInput loadSingleFile(const fs::path& path) {
  TakeSource source;
  source.id = path.filename().string();
  source.path = fs::absolute(path).lexically_normal().string();
  source.participant = path.parent_path().filename().string();
  return io::loadTake(std::move(source));
}

void analyseInto(Session& session, JobProgress& progress) {
  checkpoint(progress);
  progress.setStage(QObject::tr("Analysing %1 takes").arg(session.takes.size()),
                    static_cast<int>(session.takes.size()) * (session.options.mirror ? 2 : 1));
  if (session.takes.empty()) {
    session.analysisError = QObject::tr("No take could be loaded.");
    return;
  }
  try {
    session.result = analyze(session.takes, session.options, [&progress](int done, int total) {
      (void)total;
      progress.advance(1);
      (void)done;
    });
  } catch (const std::exception& e) {
    session.analysisError = QString::fromStdString(e.what());
  }
  checkpoint(progress);
}

}  // namespace

std::shared_ptr<Session> loadAndAnalyse(const QStringList& inputs, const AnalysisOptions& options,
                                        JobProgress& progress) {
  auto session = std::make_shared<Session>();
  session->inputs = inputs;
  session->options = options;
  QStringList files;
  QStringList datasets;
  for (const QString& input : inputs) (isMotionFile(input) ? files : datasets) << input;

  progress.setStage(QObject::tr("Loading"), static_cast<int>(datasets.size() + files.size()));
  for (const QString& input : datasets) {
    checkpoint(progress);
    const fs::path path = input.toStdString();
    try {
      pipeline::DatasetLoad load = pipeline::loadDataset(path);
      session->roots.push_back(load.root);
      for (TakeInput& t : load.takes) session->takes.push_back(std::move(t));
      for (io::LoadFailure& f : load.failures) session->failures.push_back(std::move(f));
      session->ignoredRows += load.ignoredRows;
    } catch (const io::ParseError& e) {
      session->failures.push_back({e.file(), e.message(), e.line()});
    } catch (const std::exception& e) {
      session->failures.push_back({path.string(), e.what(), 0});
    }
    progress.advance();
  }
  for (const QString& input : files) {
    checkpoint(progress);
    const fs::path path = input.toStdString();
    try {
      session->takes.push_back(loadSingleFile(path));
    } catch (const io::ParseError& e) {
      session->failures.push_back({e.file(), e.message(), e.line()});
    } catch (const std::exception& e) {
      session->failures.push_back({path.string(), e.what(), 0});
    }
    progress.advance();
  }
  analyseInto(*session, progress);
  return session;
}

std::shared_ptr<Session> reanalyse(const Session& loaded, const AnalysisOptions& options,
                                   JobProgress& progress) {
  auto session = std::make_shared<Session>();
  session->inputs = loaded.inputs;
  session->takes = loaded.takes;
  session->failures = loaded.failures;
  session->ignoredRows = loaded.ignoredRows;
  session->roots = loaded.roots;
  session->options = options;
  analyseInto(*session, progress);
  return session;
}

std::shared_ptr<Session> reanalyseTakes(const Session& loaded, const AnalysisOptions& options,
                                        const std::vector<std::string>& takeIds,
                                        JobProgress& progress) {
  // Without a usable analysis to build on, the whole analysis.
  if (!loaded.analysisError.isEmpty() || loaded.result.takes.empty())
    return reanalyse(loaded, options, progress);
  auto session = std::make_shared<Session>();
  session->inputs = loaded.inputs;
  session->takes = loaded.takes;
  session->failures = loaded.failures;
  session->ignoredRows = loaded.ignoredRows;
  session->roots = loaded.roots;
  session->options = options;
  progress.setStage(QObject::tr("Re-analysing %1 edited take(s)").arg(takeIds.size()),
                    static_cast<int>(takeIds.size()));
  std::vector<TakeAnalysis> takes = loaded.result.takes;
  for (const std::string& id : takeIds) {
    checkpoint(progress);
    for (size_t i = 0; i < session->takes.size(); ++i) {
      if (session->takes[i].source.id != id) continue;
      std::vector<TakeAnalysis> copies =
          analyzeTakeCopies(session->takes[i], static_cast<int>(i), options);
      // The take and its mirrored copy sit together, in source order.
      const auto first = std::find_if(takes.begin(), takes.end(), [&](const TakeAnalysis& t) {
        return t.sourceIndex == static_cast<int>(i);
      });
      const auto last = std::find_if(first, takes.end(), [&](const TakeAnalysis& t) {
        return t.sourceIndex != static_cast<int>(i);
      });
      const auto at = takes.erase(first, last);
      takes.insert(at, copies.begin(), copies.end());
    }
    progress.advance();
  }
  std::vector<TakeSource> sources;
  sources.reserve(session->takes.size());
  for (const TakeInput& in : session->takes) sources.push_back(in.source);
  try {
    session->result = assembleAnalysis(std::move(takes), sources, options);
  } catch (const std::exception& e) {
    session->analysisError = QString::fromStdString(e.what());
  }
  checkpoint(progress);
  return session;
}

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
  start([inputs, options](JobProgress& progress) {
    return loadAndAnalyse(inputs, options, progress);
  });
}

void SessionJob::startReanalysis(std::shared_ptr<const Session> loaded,
                                 const AnalysisOptions& options) {
  start([loaded, options](JobProgress& progress) { return reanalyse(*loaded, options, progress); });
}

void SessionJob::startTakeReanalysis(std::shared_ptr<const Session> loaded,
                                     const AnalysisOptions& options,
                                     std::vector<std::string> takeIds) {
  start([loaded, options, takeIds](JobProgress& progress) {
    return reanalyseTakes(*loaded, options, takeIds, progress);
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
    } catch (const JobCancelled&) {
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
