#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/GaitSkeleton.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Resample.h"

namespace stepgraph {

namespace {

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Steps 1-2 and the phases of one take or copy, on its prepared motion (Motion const& or a
// function producing it, so that a failure to prepare is the take's failure too).
template <typename PrepareFn>
TakeAnalysis analyzePrepared(const TakeInput& in, int index, bool mirrored,
                             const AnalysisOptions& options, PrepareFn&& prepare) {
  TakeAnalysis t;
  t.take = {in.source.id, mirrored};
  t.sourceIndex = index;
  t.participant = in.source.participant;
  t.anomalies = in.motion.source().anomalies;
  t.firstFileFrame = in.motion.source().fileFrameOffset;
  t.notes = in.notes;
  t.warnings = in.motion.source().warnings;
  const TakeAnnotation* note = options.annotations.find(in.source.id);
  if (note && note->excludeReason) {
    t.excluded = true;
    t.excludeReason = *note->excludeReason;
  }
  try {
    StepConfig config = options.steps;
    if (const auto it = options.takeOverrides.find(in.source.id);
        it != options.takeOverrides.end()) {
      for (const auto& kv : it->second) setStepConfigValue(config, kv.first, kv.second);
      t.overrides = it->second;
    }
    const Motion& motion = prepare();
    t.frameTimeS = motion.frameTimeS();
    t.frameCount = motion.frameCount();
    t.sourceFrames = sourceFramesOf(in.motion, motion);
    // Once for detection and the gait (an edited take's detection computes its own).
    const std::vector<Eigen::Vector3d> positions = computeAllPositions(motion);
    if (note && !note->contacts.empty()) {
      EditedSteps edited =
          detectStepsWithEdits(motion, config, note->contacts, t.sourceFrames, mirrored);
      t.steps = std::move(edited.steps);
      t.contactEdits = std::move(edited.edits.applied);
      t.annotationErrors = std::move(edited.edits.errors);
      t.stepsWithoutEdits = edited.edits.detectedStepCount;
    } else {
      t.steps = detectSteps(motion, positions, config);
    }
    try {
      t.gait =
          skeletonTakeGait(motion, positions, t.steps, anomalyGaps(t.anomalies, t.sourceFrames));
    } catch (const std::invalid_argument& e) {
      // The gait is a reading of the steps; it never costs the take its analysis.
      t.warnings.push_back(std::string("gait parameters not measured: ") + e.what());
    }
    for (const std::string& w : t.steps.warnings) t.warnings.push_back(w);
    for (const std::string& w : t.steps.contacts.warnings) t.warnings.push_back(w);
    t.labels = in.source.actions;
    if (note && note->labels) {
      t.labels = *note->labels;
      t.labelsFromAnnotations = true;
    }
    if (t.labels.empty()) {
      t.labels = labelsFromClassification(t.steps.steps);
      t.labelsFromClassification = true;
    }
    if (!t.labels.empty()) {
      PhaseSegmentation seg = segmentPhasesDetailed(t.steps.steps, t.labels, options.phases);
      t.phases = std::move(seg.phases);
      t.disagreements = std::move(seg.disagreements);
      for (const std::string& w : seg.warnings) t.warnings.push_back(w);
    }
    // A rest phase (stand, stop) must hold rest: a step from or to it. Without one, the take
    // never stood still where its labels say it did, and its transitions into and out of that
    // phase are not measured (the report lists the take).
    std::vector<PhaseSpan> measured = t.phases;
    for (size_t p = 0; p < measured.size(); ++p) {
      PhaseSpan& phase = measured[p];
      if (!isRestAction(phase.action) || phase.empty()) continue;
      bool rest = false;
      for (int i = phase.firstStep; i <= phase.lastStep; ++i)
        rest = rest || t.steps.steps[static_cast<size_t>(i)].isRest();
      if (rest) continue;
      t.restlessPhases.push_back(static_cast<int>(p));
      phase.lastStep = phase.firstStep - 1;
    }
    t.transitions = transitionWindows(measured, t.steps.steps);
    for (TransitionWindow& w : t.transitions) {
      for (int p : t.restlessPhases) {
        if (p == w.phase || p == w.phase + 1) {
          w.notMeasured = "the take's '" + t.phases[static_cast<size_t>(p)].action +
                          "' phase holds no rest (no step from or to standing still)";
        }
      }
      if (w.empty()) {
        t.warnings.push_back("transition " + w.origin + ">" + w.target +
                             " is not measured in this take: " + w.notMeasured);
      }
    }
  } catch (const std::exception& e) {
    t.failed = true;
    t.error = e.what();
  }
  return t;
}

}  // namespace

std::vector<TakeAnalysis> analyzeTakeCopies(const TakeInput& in, int index,
                                            const AnalysisOptions& options, Motion* preparedOut) {
  // Resample once; the mirrored copy mirrors the resampled motion (= prepareMotion(.., true)).
  std::vector<TakeAnalysis> out;
  Motion prepared;
  bool ready = false;
  out.push_back(analyzePrepared(in, index, false, options, [&]() -> const Motion& {
    prepared = prepareMotion(in.motion, false, options);
    ready = true;
    return prepared;
  }));
  if (options.mirror) {
    Motion mirrored;
    out.push_back(analyzePrepared(in, index, true, options, [&]() -> const Motion& {
      mirrored = ready ? mirror(prepared, options.mirrorLateralAxis)
                       : prepareMotion(in.motion, true, options);
      return mirrored;
    }));
  }
  if (preparedOut && ready) *preparedOut = std::move(prepared);
  return out;
}

std::string TakeAnalysis::phaseOf(int step) const {
  for (const PhaseSpan& p : phases) {
    if (step >= p.firstStep && step <= p.lastStep) return p.action;
  }
  return {};
}

std::vector<TransitionWindow> transitionWindows(const std::vector<PhaseSpan>& phases,
                                                const std::vector<Step>& steps) {
  std::vector<TransitionWindow> out;
  const int k = static_cast<int>(phases.size());
  // A middle rest phase with a rest in it: [first, last step to rest] | [first step from rest
  // after it, last]. Without one, nullopt (split in half).
  auto restSplit = [&steps](const PhaseSpan& p) -> std::optional<std::pair<int, int>> {
    if (!isRestAction(p.action) || steps.empty()) return std::nullopt;
    for (int i = p.firstStep; i <= p.lastStep; ++i) {
      if (!steps[static_cast<size_t>(i)].toRest) continue;
      for (int j = i + 1; j <= p.lastStep; ++j) {
        if (steps[static_cast<size_t>(j)].fromRest) return std::make_pair(i, j);
      }
    }
    return std::nullopt;
  };
  // Lower and upper parts of a middle phase; an odd middle step belongs to both halves.
  auto lower = [&](const PhaseSpan& p) {
    if (const auto split = restSplit(p)) return std::make_pair(p.firstStep, split->first);
    const int n = p.stepCount();
    return std::make_pair(p.firstStep, p.firstStep + (n + 1) / 2 - 1);
  };
  auto upper = [&](const PhaseSpan& p) {
    if (const auto split = restSplit(p)) return std::make_pair(split->second, p.lastStep);
    const int n = p.stepCount();
    return std::make_pair(p.firstStep + n / 2, p.lastStep);
  };
  for (int i = 0; i + 1 < k; ++i) {
    const PhaseSpan& o = phases[static_cast<size_t>(i)];
    const PhaseSpan& g = phases[static_cast<size_t>(i + 1)];
    TransitionWindow w;
    w.origin = o.action;
    w.target = g.action;
    w.phase = i;
    if (o.empty() || g.empty()) {
      const std::string missing = o.empty() && g.empty()
                                      ? "'" + o.action + "' and '" + g.action + "' phases have"
                                  : o.empty() ? "'" + o.action + "' phase has"
                                              : "'" + g.action + "' phase has";
      w.notMeasured = "the take's " + missing + " no step";
      out.push_back(std::move(w));
      continue;
    }
    const auto originPart = i == 0 ? std::make_pair(o.firstStep, o.lastStep) : upper(o);
    const auto targetPart = i + 1 == k - 1 ? std::make_pair(g.firstStep, g.lastStep) : lower(g);
    w.firstStep = originPart.first;
    w.lastStep = targetPart.second;
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<std::string> labelsFromClassification(const std::vector<Step>& steps) {
  struct Run {
    ActionClass action;
    int length;
  };
  std::vector<Run> runs;
  for (const Step& s : steps) {
    const ActionClass a = s.actionClass;
    if (a == ActionClass::Unknown) continue;
    if (!runs.empty() && runs.back().action == a) {
      ++runs.back().length;
    } else {
      runs.push_back({a, 1});
    }
  }
  // One-step runs between two runs of the same class are classification noise (a walk step
  // read as a jog in a steady walk). A jump is a one-step action: kept.
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t i = 1; i + 1 < runs.size(); ++i) {
      if (runs[i].length == 1 && runs[i].action != ActionClass::Jump &&
          runs[i - 1].action == runs[i + 1].action) {
        runs[i - 1].length += 1 + runs[i + 1].length;
        runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(i),
                   runs.begin() + static_cast<std::ptrdiff_t>(i + 2));
        merged = true;
        break;
      }
    }
  }
  std::vector<std::string> labels;
  for (const Run& r : runs) labels.emplace_back(actionClassName(r.action));
  return labels;
}

Motion prepareMotion(const Motion& loaded, bool mirrored, const AnalysisOptions& options) {
  // Resample first: mirroring then touches half the frames (the two commute).
  const bool needResample =
      options.resample && loaded.frameCount() > 0 &&
      std::abs(loaded.frameTimeS() - options.targetFrameTimeS) > 1e-9 * options.targetFrameTimeS;
  if (!mirrored) return needResample ? resample(loaded, options.targetFrameTimeS) : loaded;
  if (needResample)
    return mirror(resample(loaded, options.targetFrameTimeS), options.mirrorLateralAxis);
  return mirror(loaded, options.mirrorLateralAxis);
}

std::optional<GraphCheck> checkGraphKey(const TransitionGraph& graph) {
  const GraphPoint* key = nullptr;
  for (const GraphPoint& p : graph.points) {
    if (p.alignedStep == 0) key = &p;
  }
  GraphCheck check;
  check.origin = graph.origin;
  check.target = graph.target;
  if (key == nullptr) {
    check.message = "the graph has no key step (aligned step 0)";
    return check;
  }
  const bool max = graph.extreme == KeyExtreme::Max;
  const GraphPoint* worst = nullptr;
  for (const GraphPoint& p : graph.points) {
    const double beyond = max ? p.meanMps - key->meanMps : key->meanMps - p.meanMps;
    if (beyond > 1e-9 &&
        (!worst || beyond > (max ? worst->meanMps - key->meanMps : key->meanMps - worst->meanMps)))
      worst = &p;
  }
  if (!worst) return std::nullopt;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "keyed on its %s, but aligned step %+d has a %s mean (%.2f m/s, %d capture%s) "
                "than the key step (%.2f m/s, %d capture%s)",
                max ? "max" : "min", worst->alignedStep, max ? "higher" : "lower", worst->meanMps,
                worst->count, worst->count == 1 ? "" : "s", key->meanMps, key->count,
                key->count == 1 ? "" : "s");
  check.message = buf;
  return check;
}

void validateAnalysisOptions(const AnalysisOptions& options) {
  // The ranges are the option table's (step-detector ranges within validateStepConfig); what
  // relates two options is checked here.
  validateStepConfig(options.steps);
  checkAnalysisOptionRanges(options);
  if (!(options.bounds.upperPercentile >= options.bounds.lowerPercentile)) {
    throw std::invalid_argument(
        "analysis.bounds_upper_percentile must be >= analysis.bounds_lower_percentile");
  }
  for (const auto& take : options.takeOverrides) {
    StepConfig probe = options.steps;
    for (const auto& kv : take.second) {
      try {
        setStepConfigValue(probe, kv.first, kv.second);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("override for take " + take.first + ": " + e.what());
      }
    }
  }
}

AnalysisResult analyze(const std::vector<TakeInput>& takes, const AnalysisOptions& options,
                       const AnalysisProgress& progress) {
  validateAnalysisOptions(options);
  const int count = static_cast<int>(takes.size());
  // Longest takes first, so the last task to finish is a short one.
  std::vector<int> order(takes.size());
  for (int i = 0; i < count; ++i) order[static_cast<size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return takes[static_cast<size_t>(a)].motion.frameCount() >
           takes[static_cast<size_t>(b)].motion.frameCount();
  });
  std::vector<std::vector<TakeAnalysis>> analysed(takes.size());
  std::mutex progressMutex;
  int done = 0;
  parallelFor(count, options.threads, [&](int k) {
    const int i = order[static_cast<size_t>(k)];
    analysed[static_cast<size_t>(i)] = analyzeTakeCopies(takes[static_cast<size_t>(i)], i, options);
    if (progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      progress(++done, count);
    }
  });
  std::vector<TakeAnalysis> all;
  all.reserve(takes.size() * (options.mirror ? 2 : 1));
  for (auto& copies : analysed) {
    for (TakeAnalysis& t : copies) all.push_back(std::move(t));
  }
  std::vector<TakeSource> sources;
  sources.reserve(takes.size());
  for (const TakeInput& in : takes) sources.push_back(in.source);
  return assembleAnalysis(std::move(all), sources, options);
}

AnalysisResult assembleAnalysis(std::vector<TakeAnalysis> takes,
                                const std::vector<TakeSource>& sources,
                                const AnalysisOptions& options) {
  AnalysisResult result;
  result.takes = std::move(takes);

  // Steps 3-5: group the take transitions by (origin, target) and align each group.
  struct Member {
    size_t take;
    size_t transition;
  };
  std::map<std::pair<std::string, std::string>, std::vector<Member>> groups;
  for (size_t ti = 0; ti < result.takes.size(); ++ti) {
    const TakeAnalysis& t = result.takes[ti];
    if (t.failed || t.excluded) continue;
    for (size_t wi = 0; wi < t.transitions.size(); ++wi) {
      if (!t.transitions[wi].empty()) {
        groups[{t.transitions[wi].origin, t.transitions[wi].target}].push_back({ti, wi});
      }
    }
  }
  LookupTable& table = result.table;
  for (auto& group : groups) {
    const TableIEntry cell = options.tableI.resolve(group.first.first, group.first.second);
    std::vector<TransitionTake> inputs;
    std::vector<Member> aligned;  // the members the graph aligns, in input order
    for (const Member& m : group.second) {
      TakeAnalysis& t = result.takes[m.take];
      TransitionWindow& w = t.transitions[m.transition];
      TransitionTake in;
      in.take = t.take;
      in.participant = t.participant;
      in.windowSteps.assign(t.steps.steps.begin() + w.firstStep,
                            t.steps.steps.begin() + w.lastStep + 1);
      // A key the capture volume may have cut (Alignment.h, EdgeKey) is no extreme to align on.
      const int key = findKeyStep(in.windowSteps, cell.extreme);
      w.edgeKey = edgeKeyOf(t.steps.steps, w.firstStep + key);
      w.leftOut = options.checkEdgeKeys && w.edgeKey.suspect();
      if (w.leftOut) continue;
      inputs.push_back(std::move(in));
      aligned.push_back(m);
    }
    if (inputs.empty()) continue;  // every take to check: no measured graph
    TransitionGraph g =
        alignTransition(group.first.first, group.first.second, cell.extreme, inputs);
    // Write the alignment back into the takes (both indexings, kept flags) for the outputs.
    for (size_t i = 0; i < aligned.size(); ++i) {
      TransitionWindow& w = result.takes[aligned[i].take].transitions[aligned[i].transition];
      const TakeAlignment& a = g.takes[i];
      w.keyStepIndex = a.keyStepIndex;
      w.alignedIndex.clear();
      w.kept.clear();
      for (const AlignedStep& s : a.steps) {
        w.alignedIndex.push_back(s.alignedIndex);
        w.kept.push_back(s.kept ? 1 : 0);
      }
    }
    result.transitionsAnalysed += static_cast<int>(aligned.size());
    table.graphs.emplace(group.first, std::move(g));
  }
  table.restAliases = restEquivalents(table.graphs);
  addInverseGraphs(table.graphs, options.tableI, options.inverseMode, table.restAliases);
  for (const auto& kv : table.graphs) {
    if (auto check = checkGraphKey(kv.second)) result.graphChecks.push_back(std::move(*check));
  }

  // Per-action velocity bounds: each step once (original takes only: a mirrored copy has the
  // same speeds). Class names from the step classes; other labels (stop, hop) from the steps of
  // the phases they label. A rest action's range starts at 0 m/s: standing still is its very
  // definition, although a measured step to or from rest always averages some motion.
  std::map<std::string, std::vector<double>> speeds;
  for (const TakeAnalysis& t : result.takes) {
    if (t.failed || t.excluded || t.take.mirrored) continue;
    for (const Step& s : t.steps.steps) {
      if (s.actionClass != ActionClass::Unknown)
        speeds[actionClassName(s.actionClass)].push_back(s.speedMps);
    }
    for (const PhaseSpan& p : t.phases) {
      if (actionClassFromName(p.action) != ActionClass::Unknown || p.empty()) continue;
      for (int i = p.firstStep; i <= p.lastStep; ++i) {
        speeds[p.action].push_back(t.steps.steps[static_cast<size_t>(i)].speedMps);
      }
    }
  }
  for (const auto& kv : speeds) {
    VelocityBounds b = boundsFromSpeeds(kv.second, options.bounds);
    if (isRestAction(kv.first)) b.minMps = 0.0;
    table.bounds[kv.first] = b;
  }

  // The step-clip index: kept steps of every transition, and every step of single-action
  // takes (steady walks and runs for the synthesis).
  for (const TakeAnalysis& t : result.takes) {
    if (t.failed || t.excluded) continue;
    auto clipOf = [&](const Step& s) {
      StepClip c;
      c.take = t.take;
      // Indexed by the step's own class: its phase label only when the step is of that
      // action (a walking step inside a "run" phase is a walk clip, never a run clip).
      c.stepClass = actionClassName(s.actionClass);
      const std::string phase = t.phaseOf(s.index);
      c.action = !phase.empty() && labelMember(phase, s.actionClass) ? phase : c.stepClass;
      c.fromRest = s.fromRest;
      c.toRest = s.toRest;
      c.foot = s.foot;
      c.startFrame = s.startFrame;
      c.endFrame = s.endFrame;
      c.frameTimeS = t.frameTimeS;
      c.speedMps = s.speedMps;
      c.durationS = s.durationS;
      return c;
    };
    if (t.labels.size() == 1) {
      for (const Step& s : t.steps.steps) table.clips.push_back(clipOf(s));
      continue;
    }
    for (const TransitionWindow& w : t.transitions) {
      if (w.empty() || w.keyStepIndex < 0) continue;
      for (int i = w.firstStep; i <= w.lastStep; ++i) {
        const size_t k = static_cast<size_t>(i - w.firstStep);
        if (!w.kept[k]) continue;
        StepClip c = clipOf(t.steps.steps[static_cast<size_t>(i)]);
        c.origin = w.origin;
        c.target = w.target;
        c.alignedStep = w.alignedIndex[k];
        table.clips.push_back(std::move(c));
      }
    }
  }

  table.analysisFrameTimeS = options.resample ? options.targetFrameTimeS : 0.0;
  if (!options.resample) {
    // One frame time for the whole table only when every take shares it.
    double ft = 0.0;
    bool same = true;
    for (const TakeAnalysis& t : result.takes) {
      if (t.failed || t.excluded) continue;
      if (ft == 0.0) ft = t.frameTimeS;
      same &= std::abs(t.frameTimeS - ft) <= 1e-9;
    }
    if (same) table.analysisFrameTimeS = ft;
  }
  table.provenance.softwareVersion = STEPGRAPH_VERSION;
  table.provenance.createdUtc = options.createdUtc.empty() ? utcNow() : options.createdUtc;
  table.provenance.parameters = optionsToParameters(options);
  table.provenance.takes = sources;

  for (const TakeAnalysis& t : result.takes) {
    if (t.failed) result.warnings.push_back(t.take.name() + ": not analysed: " + t.error);
  }
  result.annotations = options.annotations;
  for (const TakeAnalysis& t : result.takes) {
    for (const AnnotationError& e : t.annotationErrors) {
      const bool known = std::any_of(
          result.annotationErrors.begin(), result.annotationErrors.end(),
          [&](const AnnotationError& k) { return t.take.mirrored && k.where == e.where; });
      if (!known) result.annotationErrors.push_back(e);
    }
  }
  return result;
}

}  // namespace stepgraph
