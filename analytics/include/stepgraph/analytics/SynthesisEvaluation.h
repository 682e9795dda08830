#pragma once
// Held-out evaluation of the synthesis' velocity profiles against real transitions: does the
// measured graph predict an unseen transition better than the baselines a reviewer would ask
// for? (docs/evaluation.md). The held-out group is a participant (the default: every capture
// of one performer leaves together), a single capture, or a whole test set (--train/--test).
// One fold per (held-out capture, transition window of it):
//  1. The analysis is re-assembled without the group (every take of it and its mirrored
//     copies): graphs, their trim windows, the velocity bounds, the step clips and the
//     baselines' training statistics come from the other captures only.
//  2. The held-out take's window is aligned on its own key step (the fold graph's extreme) and
//     trimmed to the fold graph's window; its kept steps that the graph covers are the
//     compared steps, matched to the graph by aligned index (key step = 0), never by position.
//  3. Every predictor gives a velocity for each compared step from the take's first and last
//     compared velocities, each clamped into the bounds of the action its own step is
//     classified as (the synthesis' guard, applied to the right action).
//  4. Errors count on the interior steps only, those neither endpoint fixes; a fold counts
//     when it has at least one.
// The summaries pool squared errors over interior steps and bootstrap the ratio of two
// predictors' RMSEs over the resampling unit (participants by default: neither a mirror nor a
// second take of the same performer is independent evidence), with a fixed seed.

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Synthesis.h"

namespace stepgraph {

/// What predicts a held-out take's per-step velocities.
enum class Predictor : unsigned char {
  Endpoint,    ///< the graph's shape through both endpoints (the synthesis' default profile)
  Literal,     ///< the paper's equation (1) as written
  Linear,      ///< the straight ramp over step index (the baseline the paper rejects)
  LinearTime,  ///< the straight ramp over elapsed time, from the graph's mean step durations
  /// Hold v1, ramp to vn, hold: the ramp's start and length are the training takes' mean
  /// transition onset and duration (their 10 % and 90 % crossings, in aligned steps), never
  /// read from the graph being tested.
  RampHold,
  /// The nearest training take's own speeds (the one whose end velocities are closest to the
  /// request), rescaled affinely through v1 and vn: the best single real take as a profile.
  NearestTake,
};
constexpr Predictor kPredictors[] = {Predictor::Endpoint, Predictor::Literal,
                                     Predictor::Linear,   Predictor::LinearTime,
                                     Predictor::RampHold, Predictor::NearestTake};
/// The baselines the graph is compared with (built from the training folds only).
constexpr Predictor kBaselines[] = {Predictor::Linear, Predictor::LinearTime, Predictor::RampHold,
                                    Predictor::NearestTake};
/// "endpoint", "literal", "linear", "linear_time", "ramp_hold", "nearest_take".
const char* predictorName(Predictor predictor);
/// The synthesis profile behind a predictor (nullopt for LinearTime, which only the
/// evaluation computes).
std::optional<ProfileKind> predictorProfile(Predictor predictor);

/// The ramp linear in elapsed time: step s gets the ramp's value at its midpoint, the steps
/// lasting `durationsS` (velocity is a step's mean speed, and the mean of a linear function
/// over an interval is its value at the midpoint). Meets v1 and vn at the first and last step;
/// with equal durations it is the step ramp. Throws std::invalid_argument on an empty input or
/// a non-finite or negative duration.
std::vector<double> timeLinearProfile(const std::vector<double>& durationsS, double v1Mps,
                                      double vnMps);

/// The ramp-then-hold profile at aligned positions `alignedX` (ascending; rest anchors
/// included as virtual points): 0 up to `onsetAligned`, 1 from `onsetAligned + durationSteps`,
/// linear between, rescaled so that the first position gets v1 and the last vn. Where the ramp
/// lies wholly outside the positions it falls back to the straight ramp over them. Throws
/// std::invalid_argument on an empty input or non-finite numbers.
std::vector<double> rampHoldProfile(const std::vector<double>& alignedX, double onsetAligned,
                                    double durationSteps, double v1Mps, double vnMps);

/// Where a real transition happens along its aligned steps: the positions at which its speed
/// first crosses 10 % and 90 % of its change from the first point to the last (linearly
/// interpolated). nullopt when the change is below 0.05 m/s (nothing to time).
struct TransitionTiming {
  double onsetAligned = NAN;  ///< the 10 % crossing
  double endAligned = NAN;    ///< the 90 % crossing
};
std::optional<TransitionTiming> transitionTiming(const std::vector<double>& alignedX,
                                                 const std::vector<double>& speedsMps);

/// A velocity as the synthesis would be asked for it: clamped into the bounds of its step's
/// own class.
struct ClampedVelocity {
  double speedMps = 0.0;              ///< after clamping
  std::string action;                 ///< the step's class (the bounds used)
  bool clamped = false;               ///< it lay outside them
  bool unchecked = false;             ///< the table has no bounds for the class (left as it is)
  double minMps = NAN, maxMps = NAN;  ///< the bounds (NAN when unchecked)
};
ClampedVelocity clampToStepClass(const LookupTable& table, const std::string& stepClass,
                                 double speedMps);

/// A predictor's prediction on one fold.
struct PredictorScore {
  Predictor predictor = Predictor::Endpoint;
  std::vector<double> predictedMps;           ///< per compared step, from the clamped request
  std::vector<double> predictedUnclampedMps;  ///< from the take's own, unclamped, endpoints
  double interiorRmseMps = NAN;               ///< over the interior steps (NAN when none)
  double interiorUnclampedRmseMps = NAN;
  double rmseMps = NAN;  ///< over every compared step, endpoints included (for reference)
};

/// Motion synthesised for a fold (its quality; the profile comparison does not need it).
struct MotionScore {
  ProfileKind kind = ProfileKind::Endpoint;
  bool synthesised = false;
  std::string error;
  int syntheticSteps = 0;  ///< the synthesis' own (nearest-neighbour) step count
  /// synthesize() validates its request against the origin and target labels' bounds and
  /// clamped the (already class-clamped) velocities again.
  bool labelClamped = false;
  double achievedRmseMps = NAN;       ///< achieved vs real, on the aligned steps both have
  double velocityErrorRmseMps = NAN;  ///< achieved vs wanted, all steps
  double skatingMeanCm = 0.0, skatingMaxCm = 0.0, skatingBeforeIkMeanCm = 0.0;
  double seamJumpRadPs = 0.0, interiorJumpRadPs = 0.0;
  double penetrationMaxCm = 0.0;
  double milliseconds = 0.0;
  std::vector<std::string> warnings;
};

struct FoldResult {
  std::string take;  ///< the held-out capture (TakeSource::id; its mirrored copy is out too)
  std::string participant, origin, target;
  /// The held-out group this fold belongs to (a participant, a capture, or "test set"): every
  /// capture of it is out of the fold's graph, bounds, clips and baselines.
  std::string heldOut;
  /// The bootstrap's resampling unit: the participant (participant folds, test sets) or the
  /// capture (capture folds).
  std::string unit;
  int window = 0;  ///< index into the take's transitions

  // The fold's graph, built without the capture.
  bool graphAvailable = false;
  bool derivedGraph = false;  ///< only an inverted graph remains for the pair
  /// "stand>run" when the measured graph of the same meaning under the other rest label served
  /// the pair (LookupTable::restAliases); empty when the pair's own graph did.
  std::string servedBy;
  std::vector<std::string> graphCaptures;  ///< captures the graph aligns (of the measured one)
  int graphClips = 0;                      ///< their takes, mirrored copies included
  int graphStepsBefore = 0, graphStepsAfter = 0;  ///< its trim window

  // The held-out take on that graph.
  int windowSteps = 0;    ///< steps in the take's transition window
  int keyStepIndex = -1;  ///< its key step (index in the take)
  /// Its key at the take's first or last step (Alignment.h); with the speed still changing
  /// there and AnalysisOptions::checkEdgeKeys, the transition is a take to check: aligned on
  /// no real extreme, it is not counted.
  EdgeKey edgeKey;
  bool keyLeftOut = false;
  int trimmedSteps = 0;           ///< window steps outside the fold graph's trim window
  int uncoveredSteps = 0;         ///< kept steps at an aligned index the fold graph has no point on
  std::vector<int> alignedSteps;  ///< the compared steps, contiguous, in time order
  std::vector<double> realMps;    ///< the take's velocity on them
  std::vector<std::string> stepClasses;
  bool firstFromRest = false, lastToRest = false;        ///< the first (last) compared step's rest
  std::vector<double> graphMeanMps, graphMeanDurationS;  ///< the fold graph on them
  /// Captures behind the fold graph's mean on each compared step: fewer than graphCaptures
  /// where some captures' windows do not reach the step, so neighbouring means average
  /// different captures.
  std::vector<int> graphCaptureCounts;

  /// From rest (to rest): the transition leaves stand on its first compared step (reaches
  /// stop on its last), a step from (to) rest. As in the synthesis (ProfileAnchors), the
  /// origin (target) velocity is then the rest's, 0 m/s, at a point before (after) that step,
  /// and the step itself is predicted, not given.
  ProfileAnchors anchors;
  double vFromMps = NAN, vToMps = NAN;  ///< the requested velocities: the take's first and last
                                        ///< compared step's, or 0 m/s at a rest anchor
  ClampedVelocity from, to;             ///< ... as requested (clamped into their own class)
  bool clamped() const { return from.clamped || to.clamped; }
  /// The compared steps that neither requested velocity fixes: all but the first (unless
  /// anchored at rest before it) and the last (unless anchored after it).
  int firstInterior() const { return anchors.restBefore ? 0 : 1; }
  int interiorSteps() const {
    const int n = static_cast<int>(alignedSteps.size());
    const int lastInterior = anchors.restAfter ? n - 1 : n - 2;
    return std::max(0, lastInterior - firstInterior() + 1);
  }
  /// Whether the fold counts in the headline: a graph, and at least one interior step.
  bool counted() const { return graphAvailable && !keyLeftOut && interiorSteps() > 0; }

  std::vector<PredictorScore> predictors;  ///< in kPredictors order (empty without a graph)

  // The training statistics behind the RampHold and NearestTake baselines (fold graph's
  // measured takes, the held-out group never among them).
  double trainingOnsetAligned = NAN;   ///< mean 10 % crossing of the training captures
  double trainingDurationSteps = NAN;  ///< mean 0-100 % ramp length (10-90 % span x 1.25)
  int trainingTimedCaptures = 0;       ///< training captures with a change to time
  std::optional<TakeRef> nearestTrainingTake;
  std::vector<double> nearestTrainingMps;  ///< its speeds on the compared steps

  /// The synthesis' nearest-neighbour step window for the requested target velocity.
  int nearestFirstAligned = 0, nearestLastAligned = -1;
  std::optional<TakeRef> nearestTake;

  std::vector<MotionScore> motion;  ///< endpoint, literal, linear (when synthesised)
  std::string note;

  const PredictorScore* score(Predictor p) const;
};

/// Per measured transition of the whole data: how far the mean curve bends away from the
/// straight line between its end steps, against how far single captures scatter around it.
struct TransitionShape {
  std::string origin, target;
  int captures = 0;
  int points = 0;                   ///< aligned steps of the graph
  double bendRmsMps = NAN;          ///< interior steps: mean minus the chord of the means
  double spreadRmsMps = NAN;        ///< interior steps: standard deviation across captures
  double meanDurationRangeS = NAN;  ///< longest minus shortest mean step duration
};

struct BootstrapOptions {
  int resamples = 10000;
  std::uint64_t seed = 20240611;  ///< std::mt19937_64 seed: the report is reproducible
  double level = 0.95;            ///< central percentile interval
};

/// What a fold holds out.
enum class FoldUnit : unsigned char {
  Participant,  ///< every capture of one participant (the default)
  Capture,      ///< one capture (a take and its mirrored copy)
};
/// "participant", "capture".
const char* foldUnitName(FoldUnit unit);

/// `options` with the edge keys checked (AnalysisOptions::checkEdgeKeys): the evaluation's
/// default, since a take aligned on the capture volume's edge is no real transition to score.
inline AnalysisOptions withEdgeKeysChecked(AnalysisOptions options) {
  options.checkEdgeKeys = true;
  return options;
}

struct EvaluationOptions {
  AnalysisOptions analysis = withEdgeKeysChecked({});
  FoldUnit foldUnit = FoldUnit::Participant;
  /// From (to) rest, request the rest's 0 m/s before (after) the rest step and predict the
  /// step, as the synthesis does (FoldResult::anchors); false: the rest step is an end step,
  /// given like any other (the comparison without the rest extension).
  bool restAnchors = true;
  bool synthesiseMotion = true;
  SynthesisOptions synthesis;
  BootstrapOptions bootstrap;
  /// Called after each held-out capture (done, total).
  std::function<void(int, int)> progress;
};

struct EvaluationResult {
  std::vector<FoldResult> folds;
  std::vector<TransitionShape> shapes;  ///< of the whole data's measured graphs
  int analysedTakes = 0;                ///< takes and mirrored copies analysed
  /// Captures the annotations exclude (TakeAnalysis::excluded): never held out, and in no
  /// fold's graph, bounds or clips, as in the analysis.
  int excludedCaptures = 0;
  int heldOutCaptures = 0;
  int heldOutGroups = 0;  ///< folds of the design: participants, captures, or 1 (a test set)
  FoldUnit foldUnit = FoldUnit::Participant;
  bool testSet = false;  ///< scored on a separate test set (evaluateTestSet)
  std::vector<std::string> warnings;
};

/// Every fold (above) on takes analysed once: `analysed` as AnalysisResult::takes (a take, then
/// its mirrored copy; sourceIndex into `sources`). `clips` must serve every take when
/// options.synthesiseMotion (pipeline::memoryClipProvider over the same takes:
/// pipeline/Evaluation.h runs it so) and may be null otherwise. Throws std::invalid_argument on
/// a sourceIndex outside `sources`.
EvaluationResult evaluateLeaveOneOut(const std::vector<TakeAnalysis>& analysed,
                                     const std::vector<TakeSource>& sources, ClipProvider* clips,
                                     const EvaluationOptions& options);

/// Fit on one set, score on another: `analysed` holds both; the captures named in
/// `testCaptures` are scored, against one analysis assembled from all the others (no refitting
/// per fold). Resampled over the test set's participants.
EvaluationResult evaluateTestSet(const std::vector<TakeAnalysis>& analysed,
                                 const std::vector<TakeSource>& sources,
                                 const std::vector<std::string>& testCaptures, ClipProvider* clips,
                                 const EvaluationOptions& options);

/// The analysis without one capture: assembleAnalysis() over the other takes' analyses (their
/// sources re-indexed). Per-take step detection does not look at other takes, so this equals
/// analyze() on the other TakeInputs (EvaluationTest checks it on the real takes) without
/// detecting their steps again.
AnalysisResult analysisWithout(const std::vector<TakeAnalysis>& analysed,
                               const std::vector<TakeSource>& sources, const std::string& capture,
                               const AnalysisOptions& options);
/// The same without several captures at once (a participant's, a test set's).
AnalysisResult analysisWithout(const std::vector<TakeAnalysis>& analysed,
                               const std::vector<TakeSource>& sources,
                               const std::vector<std::string>& captures,
                               const AnalysisOptions& options);

/// Which transitions a summary pools, by rest.
enum class RestFilter : unsigned char {
  Any,
  BetweenGaits,  ///< neither end is a rest action (the headline)
  RestOnly,      ///< from or to stand/stop
};

/// Which folds a summary pools.
struct FoldSelection {
  std::string origin, target;  ///< both empty: every transition
  std::string participant;     ///< empty: every participant
  RestFilter rest = RestFilter::Any;
  bool unclamped = false;     ///< score the predictions from the unclamped endpoints
  bool measuredOnly = false;  ///< leave out folds whose graph is only derived
  bool accepts(const FoldResult& fold) const;
};

/// Squared errors pooled over the interior steps of the counted folds.
struct PooledScore {
  double rmseMps = NAN;
  double sumSquaredMps2 = 0.0;
  int steps = 0, folds = 0, captures = 0;
  int units = 0;  ///< resampling units (participants, or captures for capture folds)
};
PooledScore poolInterior(const std::vector<FoldResult>& folds, Predictor predictor,
                         const FoldSelection& selection = {});

/// Per counted fold, a's interior RMSE against b's: lower, higher, or within `toleranceMps`.
struct FoldComparison {
  int better = 0, worse = 0, tied = 0;
};
FoldComparison compareFolds(const std::vector<FoldResult>& folds, Predictor a, Predictor b,
                            const FoldSelection& selection = {}, double toleranceMps = 5e-4);

/// The baseline with the lowest pooled interior RMSE on the selection (kBaselines order on
/// ties): the one the headline compares the graph with.
Predictor strongestBaseline(const std::vector<FoldResult>& folds,
                            const FoldSelection& selection = {});

/// RMSE(numerator) / RMSE(denominator) over the counted folds' interior steps, with a
/// percentile bootstrap interval: resampling units (FoldResult::unit: participants, or captures
/// for capture folds) drawn with replacement (all folds of a drawn unit come along), the ratio
/// recomputed from the pooled squared errors. Where both RMSEs are
/// below 1e-9 m/s the predictors are equal and the ratio is 1.
struct RatioInterval {
  Predictor numerator = Predictor::Endpoint, denominator = Predictor::Linear;
  double ratio = NAN, low = NAN, high = NAN;
  int captures = 0, folds = 0, steps = 0;
  int units = 0;  ///< resampling units drawn from
  int resamples = 0;
  std::uint64_t seed = 0;
  double level = 0.95;
};
RatioInterval bootstrapRmseRatio(const std::vector<FoldResult>& folds, Predictor numerator,
                                 Predictor denominator, const BootstrapOptions& options = {},
                                 const FoldSelection& selection = {});

/// Bend and spread of every measured graph of a table (TransitionShape).
std::vector<TransitionShape> transitionShapes(const LookupTable& table);

}  // namespace stepgraph
