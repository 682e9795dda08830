#pragma once
// The studio's state and work, without a widget: the analysis options, the session (loaded
// and analysed off the UI thread), the selection (a transition, a take), the synthesis and the
// exports that need no view. MainWindow lays out the panels and connects them to this; tests
// and the command line drive it the same way.

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "AnnotationsModel.h"
#include "ContactTrackContent.h"
#include "Session.h"
#include "StudioSettings.h"
#include "SynthesisRunner.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/MarkerCloud.h"
#include "stepgraph/analytics/NearestTake.h"
#include "stepgraph/analytics/TakeRef.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph::studio {

class SessionJob;

/// A motion to play with what the 3D view marks on it (contacts, the steps' read-out).
struct PlaybackContent {
  std::shared_ptr<const Motion> motion;
  std::optional<FootContacts> contacts;
  std::vector<Step> steps;
  std::vector<std::string> stepActions;  ///< per step: the phase it belongs to (may be empty)
  QString label;
  std::optional<ContactTrackContent> track;  ///< a take's contacts for the contact track
  /// A marker take's markers at the motion's frames (MarkerCloud.h); null for a skeleton.
  std::shared_ptr<const MarkerCloud> markers;
};

class StudioController : public QObject {
  Q_OBJECT
 public:
  /// `settings` must outlive the controller (analysis options and recent sessions persist
  /// there when it is enabled).
  explicit StudioController(StudioSettings& settings, QObject* parent = nullptr);
  ~StudioController() override;

  // Session ------------------------------------------------------------------------------
  /// Starts loading (and analysing) a manifest, a folder, or motion files, replacing the
  /// session when done. Returns at once.
  void openInputs(const QStringList& inputs);
  /// Re-runs the analysis of the loaded takes with new options (keeps them without a session).
  void reanalyse(const AnalysisOptions& options);
  /// Sets the options a user edited by hand (they no longer come from a config file).
  void setEditedOptions(const AnalysisOptions& options);
  /// Reads an analysis config file (the reader `stepgraph analyze --config` uses) on top of
  /// the current options and re-runs. False, with the io error ("file:line: ... (expected
  /// ...)") in `error` and nothing changed, when the file is bad.
  bool loadAnalysisConfig(const QString& path, QString& error);
  QString analysisConfigPath() const { return configPath_; }
  void cancelJob();
  bool jobRunning() const;
  bool busy() const;
  /// Processes events until loading, analysis and synthesis are idle (tests, --screenshot).
  bool waitForIdle(int timeoutMs);
  std::shared_ptr<const Session> session() const { return session_; }
  bool haveTakes() const { return session_ && !session_->takes.empty(); }
  const AnalysisOptions& analysisOptions() const { return options_; }
  /// The last error of a load or analysis that produced no session.
  QString lastError() const { return lastError_; }
  /// Whether the session last shown is a re-run of the same inputs (edits, new parameters):
  /// the views keep what they showed.
  bool sessionRerun() const { return sessionRerun_; }

  // Annotations (docs/annotations.md) -----------------------------------------------------
  /// The session's annotations and their undo stack. openInputs reads annotations.json beside
  /// a manifest (or folder) opened alone; every change re-runs the analysis of the takes it
  /// touches in the background.
  AnnotationsModel* annotations() const { return annotations_; }
  /// For the next openInputs: read `path` instead of the file beside the manifest, or (`none`)
  /// no annotations at all (`--annotations FILE`, `--no-annotations`).
  void setAnnotationsSource(const QString& path, bool none);
  /// Everything wrong with the annotations as "file: json.path: message": the file's own
  /// problems (then it was not applied), takes the session does not have, edits that match
  /// nothing. Exports refuse while there are any.
  QStringList annotationProblems() const;
  /// Edits of a take as shown (a take or its mirrored copy; analysis frames of that copy).
  /// False when the take is not analysed or an analysis is running (the contacts shown may be
  /// about to change).
  bool addContact(const TakeRef& take, Foot foot, int first, int last);
  bool resizeContact(const TakeRef& take, Foot foot, const ContactInterval& before, int first,
                     int last);
  bool removeContact(const TakeRef& take, Foot foot, const ContactInterval& contact);
  bool excludeTake(const std::string& id, const QString& reason);
  bool includeTake(const std::string& id);
  /// Saves the annotations (empty `path`: where they came from); false with `error`.
  bool saveAnnotations(const QString& path, QString& error);
  /// Reads the annotations file again, dropping unsaved edits; false with the problems.
  bool reloadAnnotations(QStringList& errors);

  // Selection ----------------------------------------------------------------------------
  bool selectTransition(const QString& origin, const QString& target);
  /// Selects a take; keeps the current transition when the take is in it, else the given
  /// one, else the take's first.
  bool selectTake(const TakeRef& take, const QString& origin = {}, const QString& target = {});
  QString selectedOrigin() const { return origin_; }
  QString selectedTarget() const { return target_; }
  std::optional<TakeRef> selectedTake() const { return take_; }
  /// The selected transition's graph (nullptr when none).
  const TransitionGraph* selectedGraph() const;
  /// The selected take when it is in the selected graph (what the charts highlight).
  std::optional<TakeRef> highlightedTake() const;
  /// What the 3D view plays for a take: its prepared motion, contacts, steps and phases.
  std::optional<PlaybackContent> takePlayback(const TakeRef& take) const;

  // Synthesis ----------------------------------------------------------------------------
  /// Runs a synthesis on the session (coalesced while one runs; returns at once).
  void requestSynthesis(const SynthesisRequest& request, bool final);
  std::shared_ptr<const SynthesisOutcome> synthesis() const { return synthesis_; }
  bool haveSynthesis() const { return synthesis_ && synthesis_->result; }
  bool synthesisRunning() const;
  /// The synthesis as the 3D view plays it, and beside it its nearest real take cut to the
  /// steps it follows (when asked and found).
  std::optional<PlaybackContent> synthesisPlayback() const;
  std::optional<NearestTakeClip> nearestTake() const;

  // Exports that need no view --------------------------------------------------------------
  /// What the session was read from (the opened inputs, manifests, takes, the config and the
  /// annotations file): what no export may replace.
  pipeline::ProtectedInputs protectedInputs() const;
  /// Throws io::OutputError when `path` is one of protectedInputs(); every export calls it.
  void refuseOverwritingInputs(const QString& path) const;
  void exportLookupTable(const QString& path) const;
  void exportSynthesisBvh(const QString& path);
  void exportSynthesisReport(const QString& path) const;
  /// What `stepgraph analyze --out DIR` writes: lookup.json, steps.csv, graphs.csv, report.md.
  void exportAnalysisOutputs(const QString& dir) const;

 signals:
  /// A new session (or a re-run of the same inputs, whose selection was kept).
  void sessionChanged();
  /// After sessionChanged, once the new session's first selection is made (the kept one of a
  /// re-run, or the first measured transition): what applies a selection of its own (--select,
  /// --take) waits for this, or the default would replace it.
  void sessionReady();
  void selectionChanged();
  void synthesisChanged();
  void synthesisStarted();
  /// A synthesis ended (whatever came of it): synthesisRunning() may have changed.
  void synthesisEnded();
  /// A synthesis that produced no motion (the message says why).
  void synthesisFailed(const QString& message, bool final);
  void jobStarted(const QString& what);
  void jobProgress(const QString& stage, int done, int total);
  void jobFailed(const QString& message);
  void jobCancelled();
  /// annotationProblems() changed.
  void annotationProblemsChanged();

 private:
  void startJob(const QString& what);
  void onSessionLoaded(std::shared_ptr<Session> session);
  void onSynthesisFinished(std::shared_ptr<const SynthesisOutcome> outcome);
  void loadAnnotationsFor(const QStringList& inputs);
  void onAnnotationsChanged(const QStringList& takeIds, bool all);
  bool editTake(const std::string& id, std::optional<TakeAnnotation> annotation,
                const QString& text);
  /// The analysis of a take that edits may change (nullptr while a job runs or when absent).
  const TakeAnalysis* editableAnalysis(const TakeRef& take) const;

  StudioSettings& settings_;
  AnalysisOptions options_;
  std::shared_ptr<const Session> session_;
  std::shared_ptr<const SynthesisOutcome> synthesis_;
  QString origin_, target_;
  std::optional<TakeRef> take_;
  QString lastError_;
  QString configPath_;   ///< the config file the options came from (named in report.md)
  QString lastBvhPath_;  ///< the synthesis BVH last exported (named in the report)
  SessionJob* job_ = nullptr;
  SynthesisRunner* synthRunner_ = nullptr;
  bool sessionRerun_ = false;

  AnnotationsModel* annotations_ = nullptr;
  QString annotationsOverride_;  ///< --annotations FILE
  bool noAnnotations_ = false;   ///< --no-annotations
  QStringList annotationFileProblems_;
  QStringList pendingTakes_;  ///< takes whose annotation changed since the session was analysed
};

}  // namespace stepgraph::studio
