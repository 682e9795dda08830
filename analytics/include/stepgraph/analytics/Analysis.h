#pragma once
// The paper's measurement pipeline end to end (docs/method.md):
//   prepare every take (resample to 60 fps, add a mirrored copy) -> contacts and steps ->
//   phases from the labels -> one transition per pair of consecutive phases, over its own
//   window of steps -> alignment on the Table I key step, trimming, graph statistics ->
//   inverse graphs for pairs without captures -> per-action velocity bounds -> step-clip index
//   and provenance, all in one LookupTable.
// Takes are processed in parallel (one task per take and copy); a take that fails (feet not
// found, too short) is reported in its TakeAnalysis and skipped.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/AnalysisInput.h"
#include "stepgraph/analytics/Annotations.h"
#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/ContactEdits.h"
#include "stepgraph/analytics/Gait.h"
#include "stepgraph/analytics/Graph.h"
#include "stepgraph/analytics/GraphBounds.h"
#include "stepgraph/analytics/LabEvents.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Mirror.h"
#include "stepgraph/analytics/Phases.h"
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/analytics/TableI.h"

namespace stepgraph {

/// analysis.edge_keys: "auto", "keep", "check" (AnalysisOptions::edgeKeys).
enum class EdgeKeyRule : unsigned char { ByCommand, Keep, Check };

struct AnalysisOptions {
  StepConfig steps;
  bool mirror = true;    ///< add a mirrored copy of every take (the paper does)
  bool resample = true;  ///< resample every take to targetFrameTimeS before analysis
  double targetFrameTimeS = 1.0 / 60.0;
  Axis mirrorLateralAxis = Axis::X;  ///< CMU and Bandai actors face +-Z: mirror across X
  TableI tableI = TableI::paperDefault();
  /// Reverse and re-key on the Table I extreme of the derived pair (the measured graph played
  /// backwards keeps the measured extreme at step 0, which contradicts Table I for every
  /// derived cell; docs/method.md, "Inverse transitions").
  InverseMode inverseMode = InverseMode::ReverseAndRekey;
  /// Takes whose key step is at their first or last step with the speed still changing
  /// (Alignment.h, EdgeKey): left out of their graph and listed to check (Check), or kept (Keep,
  /// the alignment as the paper describes it). ByCommand, the default, keeps them in `analyze`
  /// (its tables keep every take; the edge keys are flagged in the windows) and checks them in
  /// the evaluation (resolvedForEvaluation), so a config that spells the defaults out, as
  /// resources/config/default.json does, changes neither command.
  EdgeKeyRule edgeKeys = EdgeKeyRule::ByCommand;
  BoundsOptions bounds;
  PhaseConfig phases;
  /// Per-take step-config overrides: take id (manifest file value) -> (key, value) pairs as
  /// setStepConfigValue takes them ("contact.on_height_m" = "0.08").
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> takeOverrides;
  int threads = 0;  ///< 0 = hardware concurrency
  /// Recorded in the provenance (empty: the current UTC time).
  std::string createdUtc;
  /// An analyst's corrections (docs/annotations.md): excluded takes, contact edits between
  /// detection and steps, label overrides. Data rather than an option, but like takeOverrides it
  /// changes how takes are analysed, and the provenance records it (its SHA-256 and the edits).
  Annotations annotations;
  /// The input limits the config file's "limits" section asks for (Limits.h): the front ends
  /// put them in force before any take is read, under those given with --limit. Not an analysis
  /// parameter: no output records them.
  Limits limits;
};

/// One transition of a take: phases i and i+1, over the take's steps [firstStep, lastStep].
struct TransitionWindow {
  std::string origin, target;
  int phase = 0;      ///< index of the origin phase
  int firstStep = 0;  ///< inclusive; empty when firstStep > lastStep
  int lastStep = -1;
  int keyStepIndex = -1;  ///< filled by the alignment (-1: not aligned)
  /// Where the Table I extreme of the window lies: at the take's first or last step, and
  /// whether the speed has levelled off there (filled by the alignment).
  EdgeKey edgeKey;
  /// Left out of the graph because its key is a suspect edge (AnalysisOptions::edgeKeys Check):
  /// a take to check, not evidence.
  bool leftOut = false;
  std::vector<int> alignedIndex;  ///< per window step (filled by the alignment)
  std::vector<unsigned char> kept;
  /// Why the take does not measure this transition (its window is then empty): the phase it
  /// lacks, or a rest phase without rest. Empty when the window has steps.
  std::string notMeasured;
  bool empty() const { return firstStep > lastStep; }
};

/// The windows of a take's transitions from its phase spans. A take with k phases has k-1
/// transitions; transition i covers the end of phase i and the start of phase i+1: the
/// first and last phases whole, a middle phase split in half (its middle step, for an odd
/// count, goes to both neighbours, so a one-step jump or stop belongs to both transitions).
/// A middle rest phase (stop) that holds a rest is split at the rest instead (`steps` given):
/// its step to rest ends the transition into it, its step from rest starts the one out of it.
/// A transition is measured only when both its phases have steps; otherwise its window is
/// empty and notMeasured says which phase is missing.
std::vector<TransitionWindow> transitionWindows(const std::vector<PhaseSpan>& phases,
                                                const std::vector<Step>& steps = {});

/// Labels for a take without any: the per-step classes, run-length collapsed, with one-step
/// runs between two runs of the same class (classification noise) merged into them.
std::vector<std::string> labelsFromClassification(const std::vector<Step>& steps);

struct TakeAnalysis {
  TakeRef take;         ///< the take (TakeSource::id), or its mirrored copy
  int sourceIndex = 0;  ///< index into the analysed takes (and provenance.takes)
  std::string participant;
  std::vector<std::string> labels;        ///< the phases analysed
  bool labelsFromClassification = false;  ///< no manifest actions: labels from the classes
  bool labelsFromAnnotations = false;     ///< the annotations override the manifest's actions
  /// Excluded by the annotations: analysed (so that it can be shown and checked) but left out
  /// of every graph, bound and clip. The reason is the analyst's.
  bool excluded = false;
  std::string excludeReason;
  /// The contact edits applied to this copy, and those that failed (they are not applied).
  std::vector<AppliedContactEdit> contactEdits;
  std::vector<AnnotationError> annotationErrors;
  int stepsWithoutEdits = -1;  ///< with contact edits: the steps detection alone found
  SourceFrames sourceFrames;   ///< file frames <-> the analysis frames of `steps`
  double frameTimeS = 0.0;     ///< of the prepared motion
  int frameCount = 0;
  bool failed = false;  ///< the take could not be analysed (error says why); skipped
  std::string error;
  /// A marker take (MarkerMotion.h): analysed and in the graphs like any take, but it gives no
  /// synthesis clips (its skeleton is a pelvis and two feet, nothing to animate).
  bool markerTake = false;
  std::string markerSet;  ///< a marker take's marker set (MarkerSource::preset)
  /// A marker take's lab events against the detected contacts (LabEvents.h; the original copy
  /// only, empty otherwise).
  EventComparison labEvents;
  TakeSteps steps;
  /// The spatiotemporal gait parameters of `steps` (Gait.h; empty when the take failed).
  TakeGait gait;
  std::vector<PhaseSpan> phases;
  /// Rest phases (stand, stop) that hold steps but no rest (indices into phases): their
  /// transitions are not measured.
  std::vector<int> restlessPhases;
  std::vector<PhaseDisagreement> disagreements;
  std::vector<TransitionWindow> transitions;
  std::vector<Anomaly> anomalies;  ///< from loading (file frames)
  int firstFileFrame = 0;          ///< file frame of the loaded motion's frame 0 (skipped frames)
  /// Whether an anomaly lies in the frames dropped before analysis (skipped or cropped).
  bool anomalySkipped(const Anomaly& a) const { return anomalyDropped(a, firstFileFrame); }
  std::vector<std::string> notes;     ///< from loading (skipped frames, ...)
  std::vector<std::string> warnings;  ///< loading, detection and phase warnings
  std::vector<std::pair<std::string, std::string>> overrides;  ///< step config applied

  /// The phase label of a step ("" when it lies in no phase).
  std::string phaseOf(int step) const;
};

/// A graph whose key step is not the extreme of its means in the direction Table I gives:
/// another aligned step's mean is higher (max) or lower (min) than the key's.
struct GraphCheck {
  std::string origin, target;
  std::string message;  ///< which step beats the key, by how much, on how many captures
};

/// The sanity rule, on one graph: nullopt when the mean at aligned step 0 is the extreme of
/// the graph's means in the graph's direction (within 1e-9 m/s).
std::optional<GraphCheck> checkGraphKey(const TransitionGraph& graph);

struct AnalysisResult {
  std::vector<TakeAnalysis> takes;  ///< per input take: the take, then its mirrored copy
  LookupTable table;
  int transitionsAnalysed = 0;          ///< take transitions that contributed to a measured graph
  std::vector<GraphCheck> graphChecks;  ///< graphs that fail the sanity rule (checkGraphKey)
  std::vector<std::string> warnings;
  Annotations annotations;  ///< as applied (options.annotations)
  /// Every annotation that could not be applied (an edit matching nothing, frames outside the
  /// take), once per edit (a mirrored copy repeats only errors its original did not have).
  /// Callers add the dataset-level ones (unknown takes). Outputs must not be written while any
  /// remain: they would not be what the annotations say.
  std::vector<AnnotationError> annotationErrors;
};

/// Called after each take and its copy (done, total); from worker threads, serialised.
using AnalysisProgress = std::function<void(int done, int total)>;

/// The whole pipeline. Throws std::invalid_argument for inconsistent options only; bad takes
/// are reported per take.
AnalysisResult analyze(const std::vector<TakeInput>& takes, const AnalysisOptions& options,
                       const AnalysisProgress& progress = {});

/// The two stages of analyze(), for callers that stream takes (pipeline::analyzeDataset loads
/// and analyses each take in one task and keeps no motion; the studio's sessions re-analyse one
/// take): steps 1-2 and the phases of the take and, when options.mirror, its mirrored copy
/// (resampled once for both). `prepared`, when given, receives the take's prepared
/// (unmirrored) motion, e.g. for the clip database.
std::vector<TakeAnalysis> analyzeTakeCopies(const TakeInput& take, int sourceIndex,
                                            const AnalysisOptions& options,
                                            Motion* prepared = nullptr);
/// ... then steps 3-7 over all of them. `takes[i].sourceIndex` indexes `sources`; a take's
/// mirrored copy follows it. Takes with failed set are reported and skipped.
AnalysisResult assembleAnalysis(std::vector<TakeAnalysis> takes,
                                const std::vector<TakeSource>& sources,
                                const AnalysisOptions& options);
/// The step clip the index gives a step of a take (before a transition adds its origin,
/// target and aligned step): what the clip database's preferences are measured on.
StepClip stepClipOf(const TakeAnalysis& take, const Step& step);
/// Throws std::invalid_argument for inconsistent options (analyze() calls it first).
void validateAnalysisOptions(const AnalysisOptions& options);

/// The motion the analysis measured for a take (and so the one StepClip frames index):
/// resampled when options.resample, then mirrored when `mirrored`. `loaded` is
/// TakeInput::motion (io::loadTakeMotion reproduces it from a TakeSource).
Motion prepareMotion(const Motion& loaded, bool mirrored, const AnalysisOptions& options);

// The provenance parameters of the options: optionsToParameters (AnalysisOptionTable.h).

}  // namespace stepgraph
