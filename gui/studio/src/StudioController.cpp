#include "StudioController.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalBlocker>
#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "AnnotationEditing.h"
#include "SessionJob.h"
#include "TakeStepsGraph.h"
#include "stepgraph/analytics/SynthesisSteps.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ProtectedInputs.h"
#include "stepgraph/io/SynthesisReport.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/DatasetAnnotations.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph::studio {

namespace {

QString stdToQ(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

StudioController::StudioController(StudioSettings& settings, QObject* parent)
    : QObject(parent), settings_(settings) {
  job_ = new SessionJob(this);
  synthRunner_ = new SynthesisRunner(this);
  connect(job_, &SessionJob::finished, this, &StudioController::onSessionLoaded);
  connect(job_, &SessionJob::failed, this, [this](const QString& message) {
    lastError_ = message;
    emit jobFailed(message);
  });
  connect(job_, &SessionJob::progressChanged, this, &StudioController::jobProgress);
  connect(job_, &SessionJob::cancelled, this, &StudioController::jobCancelled);
  connect(synthRunner_, &SynthesisRunner::finished, this, &StudioController::onSynthesisFinished);
  connect(synthRunner_, &SynthesisRunner::started, this, &StudioController::synthesisStarted);
  annotations_ = new AnnotationsModel(this);
  connect(annotations_, &AnnotationsModel::changed, this, &StudioController::onAnnotationsChanged);

  // The user's analysis options: the whole config (every option of the core's table, Table I
  // and per-take overrides), as `stepgraph analyze --print-config` would write it.
  if (settings_.enabled()) {
    const QString saved = settings_.value("analysis/config").toString();
    if (!saved.isEmpty()) {
      try {
        options_ = io::analysisConfigFromJson(saved.toStdString(), "saved settings");
      } catch (const std::exception&) {
        // Saved by another version and no longer valid: the defaults stand.
      }
    }
  }
}

StudioController::~StudioController() {
  job_->cancel();
}

// ---------------------------------------------------------------------------------------------
// Session

void StudioController::startJob(const QString& what) {
  lastError_.clear();
  emit jobStarted(what);
}

void StudioController::openInputs(const QStringList& inputs) {
  if (inputs.isEmpty()) return;
  QStringList absolute;
  for (const QString& input : inputs) absolute << QFileInfo(input).absoluteFilePath();
  settings_.addRecentSession(absolute);
  loadAnnotationsFor(absolute);
  startJob(
      tr("Loading %1...")
          .arg(absolute.size() == 1 ? absolute.front() : tr("%1 inputs").arg(absolute.size())));
  job_->startLoad(absolute, options_);
}

void StudioController::reanalyse(const AnalysisOptions& options) {
  options_ = options;
  // The annotations are the session's, whatever the options came from (a dialog, a file).
  options_.annotations = annotations_->annotations();
  pendingTakes_.clear();
  if (!session_) return;
  startJob(tr("Re-running the analysis..."));
  job_->startReanalysis(session_, options_);
}

void StudioController::setEditedOptions(const AnalysisOptions& options) {
  configPath_.clear();  // the options are no longer the file's
  reanalyse(options);
}

bool StudioController::loadAnalysisConfig(const QString& path, QString& error) {
  AnalysisOptions loaded;
  try {
    loaded = io::readAnalysisConfig(path.toStdString(), options_);
    // Checked here, not by the re-run: a rejected file must leave the current analysis as is.
    validateAnalysisOptions(loaded);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
  reanalyse(loaded);
  configPath_ = QFileInfo(path).absoluteFilePath();
  return true;
}

void StudioController::cancelJob() {
  job_->cancel();
}

bool StudioController::jobRunning() const {
  return job_->running();
}

bool StudioController::busy() const {
  return job_->running() || synthRunner_->busy();
}

bool StudioController::waitForIdle(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (busy() && clock.elapsed() < timeoutMs) {
    if (job_->running()) job_->waitForFinished(static_cast<int>(timeoutMs - clock.elapsed()));
    if (synthRunner_->busy())
      synthRunner_->waitForIdle(static_cast<int>(timeoutMs - clock.elapsed()));
  }
  QApplication::processEvents();
  return !busy();
}

void StudioController::onSessionLoaded(std::shared_ptr<Session> loaded) {
  const bool sameInputs = session_ && session_->inputs == loaded->inputs;
  sessionRerun_ = sameInputs;
  pendingTakes_.clear();
  session_ = std::move(loaded);
  synthesis_.reset();
  options_ = session_->options;
  if (settings_.enabled()) {
    settings_.setValue("analysis/config", stdToQ(io::analysisConfigToJson(options_)));
  }
  if (!session_->analysisError.empty()) lastError_ = stdToQ(session_->analysisError);
  emit annotationProblemsChanged();

  // Keep the selection across a re-run; otherwise start on the first measured transition.
  const std::optional<TakeRef> take = sameInputs ? take_ : std::nullopt;
  const QString origin = sameInputs ? origin_ : QString();
  const QString target = sameInputs ? target_ : QString();
  origin_.clear(), target_.clear(), take_.reset();
  emit sessionChanged();

  // The transition first: a take the re-run left in no graph (excluded, dropped) keeps the
  // transition it was shown under, rather than blanking the charts.
  if (!origin.isEmpty() && session_->table().findGraph(origin.toStdString(), target.toStdString()))
    origin_ = origin, target_ = target;
  if (take) selectTake(*take, origin, target);
  if (origin_.isEmpty() || !selectedGraph()) {
    for (const auto& [pair, graph] : session_->table().graphs) {
      if (!graph.derived && selectTransition(stdToQ(pair.first), stdToQ(pair.second))) break;
    }
  } else if (!take || !take_) {
    emit selectionChanged();
  }
  // No transition to start on (a lab session of steady walks, takes in no graph): the first
  // take plays, so that the 3D view, the contact track and the gait table start on a take, as
  // they do once a transition's take is clicked.
  if (!take_ && !selectedGraph()) {
    if (const std::optional<TakeRef> first = firstShownTake(*session_)) selectTake(*first);
  }
  emit sessionReady();
}

// ---------------------------------------------------------------------------------------------
// Selection

bool StudioController::selectTransition(const QString& origin, const QString& target) {
  if (!session_ || !session_->table().findGraph(origin.toStdString(), target.toStdString()))
    return false;
  origin_ = origin;
  target_ = target;
  emit selectionChanged();
  return true;
}

bool StudioController::selectTake(const TakeRef& take, const QString& origin,
                                  const QString& target) {
  if (!session_ || !session_->analysis(take)) return false;
  take_ = take;
  const auto transitions = session_->transitionsOf(take);
  auto contains = [&](const QString& a, const QString& b) {
    return std::any_of(transitions.begin(), transitions.end(), [&](const auto& p) {
      return stdToQ(p.first) == a && stdToQ(p.second) == b;
    });
  };
  // The given transition, else the current one, else the take's first. A take in no
  // transition leaves the current transition selected (the charts then highlight nothing).
  if (!origin.isEmpty() && contains(origin, target)) {
    origin_ = origin, target_ = target;
  } else if (!contains(origin_, target_) && !transitions.empty()) {
    origin_ = stdToQ(transitions.front().first), target_ = stdToQ(transitions.front().second);
  }
  emit selectionChanged();
  return true;
}

const TransitionGraph* StudioController::selectedGraph() const {
  if (!session_ || origin_.isEmpty()) return nullptr;
  return session_->table().findGraph(origin_.toStdString(), target_.toStdString());
}

std::optional<TakeRef> StudioController::highlightedTake() const {
  const TransitionGraph* graph = selectedGraph();
  if (!graph || !take_ || findTake(*graph, *take_) < 0) return std::nullopt;
  return take_;
}

std::optional<PlaybackContent> StudioController::takePlayback(const TakeRef& take) const {
  if (!session_) return std::nullopt;
  const TakeAnalysis* analysis = session_->analysis(take);
  std::shared_ptr<const Motion> motion = session_->prepared(take);
  if (!analysis || !motion) return std::nullopt;
  PlaybackContent content;
  content.motion = std::move(motion);
  content.label =
      stdToQ(take.name()) + (analysis->participant.empty()
                                 ? QString()
                                 : QStringLiteral("  (%1)").arg(stdToQ(analysis->participant)));
  const MotionSource& source = content.motion->source();
  if (source.markers && source.markers->take) {
    // A lab capture: its markers at the frames of the motion shown (mirrored with the copy).
    const std::optional<Axis> mirrored =
        take.mirrored ? std::optional<Axis>(session_->options.mirrorLateralAxis) : std::nullopt;
    content.markers = std::make_shared<const MarkerCloud>(
        markerCloud(*source.markers, analysis->sourceFrames, source.fileUp, mirrored));
  }
  if (!analysis->failed) {
    content.track = contactTrackContent(*analysis, source.markers.get());
    content.contacts = analysis->steps.contacts;
    content.steps = analysis->steps.steps;
    for (const Step& s : content.steps) content.stepActions.push_back(analysis->phaseOf(s.index));
  }
  return content;
}

// ---------------------------------------------------------------------------------------------
// Synthesis

void StudioController::requestSynthesis(const SynthesisRequest& request, bool final) {
  if (session_) synthRunner_->request(session_, request, final);
}

bool StudioController::synthesisRunning() const {
  return synthRunner_->busy();
}

void StudioController::onSynthesisFinished(std::shared_ptr<const SynthesisOutcome> outcome) {
  emit synthesisEnded();
  if (!session_ || outcome->session != session_) return;  // from a replaced session
  if (!outcome->result) {
    emit synthesisFailed(outcome->error, outcome->final);
    return;
  }
  synthesis_ = outcome;
  lastBvhPath_.clear();
  const QString o = stdToQ(outcome->request.origin), t = stdToQ(outcome->request.target);
  if (o != origin_ || t != target_) selectTransition(o, t);
  emit synthesisChanged();
}

std::optional<PlaybackContent> StudioController::synthesisPlayback() const {
  if (!haveSynthesis()) return std::nullopt;
  const SynthesisResult& result = *synthesis_->result;
  PlaybackContent content;
  content.motion = std::make_shared<const Motion>(result.motion);
  content.label = tr("synthesis %1 %2 m/s > %3 %4 m/s (%5)")
                      .arg(stdToQ(result.request.origin))
                      .arg(result.request.vFromMps, 0, 'f', 2)
                      .arg(stdToQ(result.request.target))
                      .arg(result.request.vToMps, 0, 'f', 2)
                      .arg(QString::fromLatin1(profileKindName(result.request.profile)));
  content.contacts = synthesisContacts(result, options_.steps.feet);
  content.steps = synthesisSteps(result);
  content.stepActions = synthesisStepActions(result);
  return content;
}

std::optional<NearestTakeClip> StudioController::nearestTake() const {
  if (!haveSynthesis() || !synthesis_->result->window.nearestTake) return std::nullopt;
  const TakeRef& take = *synthesis_->result->window.nearestTake;
  return nearestTakeClip(session_->table(), *synthesis_->result, session_->analysis(take),
                         session_->prepared(take));
}

// ---------------------------------------------------------------------------------------------
// Exports

pipeline::ProtectedInputs StudioController::protectedInputs() const {
  pipeline::ProtectedInputs inputs;
  if (session_) inputs.session(*session_);
  inputs.file(configPath_.toStdString()).file(annotations_->path().toStdString());
  return inputs;
}

void StudioController::refuseOverwritingInputs(const QString& path) const {
  protectedInputs().refuse({{"the export", path.toStdString()}});
}

void StudioController::exportLookupTable(const QString& path) const {
  if (!session_) throw std::runtime_error("no session loaded");
  refuseOverwritingInputs(path);
  io::writeLookupTable(session_->table(), path.toStdString());
}

void StudioController::exportSynthesisBvh(const QString& path) {
  if (!haveSynthesis()) throw std::runtime_error("no synthesis to export");
  refuseOverwritingInputs(path);
  io::writeBvh(synthesis_->result->motion, path.toStdString());
  lastBvhPath_ = path;
}

void StudioController::exportSynthesisReport(const QString& path) const {
  if (!haveSynthesis()) throw std::runtime_error("no synthesis to export");
  refuseOverwritingInputs(path);
  io::SynthesisReportContext context;
  context.motionPath = lastBvhPath_.toStdString();
  io::writeSynthesisReport(*synthesis_->result, path.toStdString(), context);
}

void StudioController::exportAnalysisOutputs(const QString& dir) const {
  if (!session_) throw std::runtime_error("no session loaded");
  // `stepgraph analyze` writes nothing when the analysis itself fails, or when annotations
  // could not all be applied (the outputs would pass for corrected ones).
  if (!session_->analysisError.empty())
    throw std::runtime_error("the analysis failed: " + session_->analysisError);
  const QStringList problems = annotationProblems();
  if (!problems.isEmpty()) {
    throw std::runtime_error(QStringLiteral("%1 annotation problem(s), nothing written: %2")
                                 .arg(problems.size())
                                 .arg(problems.join(QStringLiteral("; ")))
                                 .toStdString());
  }
  io::ReportContext context;
  for (const std::filesystem::path& input : session_->inputs)
    context.input += (context.input.empty() ? "" : ", ") + input.string();
  context.failures = session_->failures;
  context.ignoredRows = session_->ignoredRows;
  context.configPath = configPath_.toStdString();
  // What `stepgraph analyze` writes, as one set, the clip database included (baked from the
  // takes here); no file of it may replace what the session was read from, the annotations
  // file included.
  AnalysisResult result = session_->result;
  pipeline::writeAnalysisOutputs(dir.toStdString(), result,
                                 pipeline::bakeClips(session_->takes, result, session_->options),
                                 context, protectedInputs().list());
}

// ---------------------------------------------------------------------------------------------
// Annotations

void StudioController::setAnnotationsSource(const QString& path, bool none) {
  annotationsOverride_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  noAnnotations_ = none;
}

void StudioController::loadAnnotationsFor(const QStringList& inputs) {
  // As `stepgraph analyze`: annotations.json beside a manifest (or in a folder) opened alone.
  QString path = annotationsOverride_;
  if (path.isEmpty() && inputs.size() == 1 && !io::isTakeFile(inputs.front().toStdString()))
    path = stdToQ(pipeline::annotationsBeside(inputs.front().toStdString()).string());
  if (noAnnotations_) path.clear();
  annotationFileProblems_.clear();
  {
    // A new session's analysis starts with them: no re-run of the old one.
    const QSignalBlocker block(annotations_);
    QStringList errors;
    if (path.isEmpty() || !QFileInfo::exists(path) || !annotations_->load(path, errors)) {
      for (const QString& e : errors)
        annotationFileProblems_ << tr("%1 (the file is not applied)").arg(e);
      annotations_->reset({}, noAnnotations_ ? QString() : path);
    }
  }
  options_.annotations = annotations_->annotations();
  emit annotationProblemsChanged();
}

void StudioController::onAnnotationsChanged(const QStringList& takeIds, bool all) {
  options_.annotations = annotations_->annotations();
  emit annotationProblemsChanged();
  if (!session_) return;
  if (all) {
    reanalyse(options_);
    return;
  }
  // Only the takes whose annotation changed are detected again (while an earlier update runs,
  // its takes are redone too: the job it replaces started from the same session).
  for (const QString& id : takeIds) {
    if (!pendingTakes_.contains(id)) pendingTakes_ << id;
  }
  std::vector<std::string> ids;
  for (const QString& id : pendingTakes_) ids.push_back(id.toStdString());
  startJob(tr("Re-running the analysis of %1...").arg(pendingTakes_.join(QStringLiteral(", "))));
  job_->startTakeReanalysis(session_, options_, std::move(ids));
}

QStringList StudioController::annotationProblems() const {
  QStringList out = annotationFileProblems_;
  if (!session_) return out;
  const Annotations& applied = session_->options.annotations;
  std::vector<std::string> ids;
  for (const TakeInput& t : session_->takes) ids.push_back(t.source.id);
  for (const AnnotationError& e : unknownAnnotatedTakes(applied, ids, "the session"))
    out << stdToQ(annotationErrorText(applied, e));
  for (const AnnotationError& e : session_->result.annotationErrors)
    out << stdToQ(annotationErrorText(applied, e));
  return out;
}

const TakeAnalysis* StudioController::editableAnalysis(const TakeRef& take) const {
  if (!session_ || job_->running()) return nullptr;
  const TakeAnalysis* analysis = session_->analysis(take);
  return analysis && !analysis->failed ? analysis : nullptr;
}

bool StudioController::editTake(const std::string& id, std::optional<TakeAnnotation> annotation,
                                const QString& text) {
  annotations_->setTake(id, std::move(annotation), text);
  return true;
}

namespace {

TakeAnnotation current(const AnnotationsModel& model, const std::string& id) {
  const TakeAnnotation* a = model.take(id);
  return a ? *a : TakeAnnotation{};
}

QString footText(const TakeAnalysis& t, Foot foot) {
  return QString::fromLatin1(footName(annotatedFoot(t, foot)));
}

}  // namespace

bool StudioController::addContact(const TakeRef& take, Foot foot, int first, int last) {
  const TakeAnalysis* t = editableAnalysis(take);
  if (!t || first < 0 || last >= t->frameCount) return false;
  return editTake(take.id, withContactAdded(current(*annotations_, take.id), *t, foot, first, last),
                  tr("Add %1 contact").arg(footText(*t, foot)));
}

bool StudioController::resizeContact(const TakeRef& take, Foot foot, const ContactInterval& before,
                                     int first, int last) {
  const TakeAnalysis* t = editableAnalysis(take);
  if (!t || first < 0 || last >= t->frameCount) return false;
  return editTake(
      take.id, withContactResized(current(*annotations_, take.id), *t, foot, before, first, last),
      tr("Move %1 contact").arg(footText(*t, foot)));
}

bool StudioController::removeContact(const TakeRef& take, Foot foot,
                                     const ContactInterval& contact) {
  const TakeAnalysis* t = editableAnalysis(take);
  if (!t) return false;
  return editTake(take.id, withContactRemoved(current(*annotations_, take.id), *t, foot, contact),
                  tr("Remove %1 contact").arg(footText(*t, foot)));
}

bool StudioController::excludeTake(const std::string& id, const QString& reason) {
  if (!session_ || !session_->input(id) || reason.trimmed().isEmpty() || job_->running())
    return false;
  TakeAnnotation a = current(*annotations_, id);
  a.excludeReason = reason.trimmed().toStdString();
  return editTake(id, a, tr("Exclude %1").arg(stdToQ(id)));
}

bool StudioController::includeTake(const std::string& id) {
  if (!session_ || job_->running()) return false;
  TakeAnnotation a = current(*annotations_, id);
  if (!a.excludeReason) return false;
  a.excludeReason.reset();
  return editTake(id, a, tr("Include %1").arg(stdToQ(id)));
}

bool StudioController::saveAnnotations(const QString& path, QString& error) {
  const QString target = path.isEmpty() ? annotations_->path() : path;
  if (target.isEmpty()) {
    error = tr("no file to save the annotations to");
    return false;
  }
  const Annotations before = annotations_->annotations();
  if (!annotations_->save(target, error)) return false;
  options_.annotations = annotations_->annotations();
  annotationFileProblems_.clear();
  emit annotationProblemsChanged();
  // The analysis recorded them under their old name (the provenance, the report): assemble it
  // again under the file's (no take changes, so nothing is detected again).
  if (session_ && (before.source != options_.annotations.source ||
                   before.sha256 != options_.annotations.sha256)) {
    startJob(tr("Recording the saved annotations..."));
    job_->startTakeReanalysis(session_, options_, {});
  }
  return true;
}

bool StudioController::reloadAnnotations(QStringList& errors) {
  const QString path = annotations_->path();
  if (path.isEmpty() || !QFileInfo::exists(path)) {
    errors << tr("no annotations file to reload");
    return false;
  }
  if (!annotations_->load(path, errors)) return false;  // changed(): the whole analysis again
  annotationFileProblems_.clear();
  emit annotationProblemsChanged();
  return true;
}

}  // namespace stepgraph::studio
