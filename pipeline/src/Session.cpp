// Sessions: inputs loaded once, analysed, kept, and re-analysed in part (Session.h).
#include "stepgraph/pipeline/Session.h"

#include <algorithm>
#include <exception>

#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

const TakeInput* Session::input(const std::string& id) const {
  for (const TakeInput& t : takes) {
    if (t.source.id == id) return &t;
  }
  return nullptr;
}

const TakeAnalysis* Session::analysis(const TakeRef& take) const {
  for (const TakeAnalysis& t : result.takes) {
    if (t.take == take) return &t;
  }
  return nullptr;
}

std::shared_ptr<const Motion> Session::prepared(const TakeRef& take) const {
  {
    const std::lock_guard<std::mutex> lock(cacheMutex_);
    if (const auto it = prepared_.find(take); it != prepared_.end()) return it->second;
  }
  const TakeInput* in = input(take.id);
  if (!in || in->motion.frameCount() == 0) return nullptr;
  auto motion = std::make_shared<const Motion>(prepareMotion(in->motion, take.mirrored, options));
  const std::lock_guard<std::mutex> lock(cacheMutex_);
  return prepared_.emplace(take, std::move(motion)).first->second;
}

std::vector<std::pair<std::string, std::string>> Session::transitionsOf(const TakeRef& take) const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [pair, graph] : result.table.graphs) {
    for (const TakeAlignment& a : graph.takes) {
      if (a.take == take) {
        out.push_back(pair);
        break;
      }
    }
  }
  return out;
}

ClipProvider& Session::clipProvider() const {
  const std::lock_guard<std::mutex> lock(cacheMutex_);
  if (!clips_) clips_ = memoryClipProvider(takes, result, options);
  return *clips_;
}

namespace {

void checkpoint(const SessionProgress& progress) {
  if (progress.cancelled && progress.cancelled()) throw SessionCancelled{};
}

void stage(const SessionProgress& progress, SessionStage s, int count, int total) {
  if (progress.stage) progress.stage(s, count, total);
}

void advance(const SessionProgress& progress) {
  if (progress.advance) progress.advance();
}

io::LoadFailure failureOf(const fs::path& input, const std::exception& e) {
  if (const auto* pe = dynamic_cast<const io::ParseError*>(&e))
    return {pe->file(), pe->message(), pe->line()};
  return {input.string(), e.what(), 0};
}

/// A motion file opened on its own: no manifest, so no labels (the analysis labels it from
/// its step classes) and the participant is its folder, as loadDataset does for folders. No
/// skip given: leading anomaly frames (a synthetic T-pose) are skipped as for a manifest row
/// without skip_frames.
TakeInput loadSingleFile(const fs::path& path, const MarkerSetNames& markers) {
  TakeSource source;
  source.id = path.filename().string();
  source.path = fs::absolute(path).lexically_normal().string();
  source.participant = path.parent_path().filename().string();
  return io::loadTake(std::move(source), {}, markers);
}

/// A new session over the takes `loaded` holds, with other options (nothing analysed yet).
std::shared_ptr<Session> sameTakes(const Session& loaded, const AnalysisOptions& options) {
  auto session = std::make_shared<Session>();
  session->inputs = loaded.inputs;
  session->takes = loaded.takes;
  session->failures = loaded.failures;
  session->ignoredRows = loaded.ignoredRows;
  session->roots = loaded.roots;
  session->manifests = loaded.manifests;
  session->options = options;
  return session;
}

void analyseInto(Session& session, const SessionProgress& progress) {
  checkpoint(progress);
  const int takes = static_cast<int>(session.takes.size());
  stage(progress, SessionStage::Analysing, takes, takes * (session.options.mirror ? 2 : 1));
  if (session.takes.empty()) {
    session.analysisError = "No take could be loaded.";
    return;
  }
  try {
    session.result = analyze(session.takes, session.options,
                             [&progress](int /*done*/, int /*total*/) { advance(progress); });
  } catch (const std::exception& e) {
    session.analysisError = e.what();
  }
  checkpoint(progress);
}

}  // namespace

std::shared_ptr<Session> openSession(const std::vector<fs::path>& inputs,
                                     const AnalysisOptions& options,
                                     const SessionProgress& progress) {
  auto session = std::make_shared<Session>();
  session->inputs = inputs;
  session->options = options;
  std::vector<fs::path> files, datasets;
  for (const fs::path& input : inputs) (io::isTakeFile(input) ? files : datasets).push_back(input);

  stage(progress, SessionStage::Loading, static_cast<int>(inputs.size()),
        static_cast<int>(inputs.size()));
  for (const fs::path& path : datasets) {
    checkpoint(progress);
    try {
      DatasetOptions datasetOptions;
      datasetOptions.markers = options.steps.markers;
      DatasetLoad load = loadDataset(path, datasetOptions);
      session->roots.push_back(load.root);
      if (!load.manifest.empty()) session->manifests.push_back(load.manifest);
      for (TakeInput& t : load.takes) session->takes.push_back(std::move(t));
      for (io::LoadFailure& f : load.failures) session->failures.push_back(std::move(f));
      session->ignoredRows += load.ignoredRows;
    } catch (const std::exception& e) {
      session->failures.push_back(failureOf(path, e));
    }
    advance(progress);
  }
  for (const fs::path& path : files) {
    checkpoint(progress);
    try {
      session->takes.push_back(loadSingleFile(path, options.steps.markers));
    } catch (const std::exception& e) {
      session->failures.push_back(failureOf(path, e));
    }
    advance(progress);
  }
  analyseInto(*session, progress);
  return session;
}

std::shared_ptr<Session> reanalyseSession(const Session& loaded, const AnalysisOptions& options,
                                          const SessionProgress& progress) {
  std::shared_ptr<Session> session = sameTakes(loaded, options);
  analyseInto(*session, progress);
  return session;
}

std::shared_ptr<Session> reanalyseSessionTakes(const Session& loaded,
                                               const AnalysisOptions& options,
                                               const std::vector<std::string>& takeIds,
                                               const SessionProgress& progress) {
  if (!loaded.analysisError.empty() || loaded.result.takes.empty())
    return reanalyseSession(loaded, options, progress);
  std::shared_ptr<Session> session = sameTakes(loaded, options);
  stage(progress, SessionStage::ReanalysingTakes, static_cast<int>(takeIds.size()),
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
    advance(progress);
  }
  std::vector<TakeSource> sources;
  sources.reserve(session->takes.size());
  for (const TakeInput& in : session->takes) sources.push_back(in.source);
  try {
    session->result = assembleAnalysis(std::move(takes), sources, options);
  } catch (const std::exception& e) {
    session->analysisError = e.what();
  }
  checkpoint(progress);
  return session;
}

}  // namespace stepgraph::pipeline
