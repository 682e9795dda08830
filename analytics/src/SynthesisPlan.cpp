#include "stepgraph/analytics/SynthesisPlan.h"

#include "stepgraph/analytics/TableI.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace stepgraph {

namespace {

Foot otherFoot(Foot foot) {
  return foot == Foot::Left ? Foot::Right : Foot::Left;
}

std::string majorityAction(const LookupTable& table, const std::string& origin,
                           const std::string& target, int alignedStep) {
  std::map<std::string, int> votes;
  for (const StepClip& clip : table.clips) {
    if (clip.origin == origin && clip.target == target && clip.alignedStep == alignedStep &&
        !clip.action.empty()) {
      ++votes[clip.action];
    }
  }
  std::string best;
  int bestVotes = 0;
  for (const auto& [action, n] : votes) {
    if (n > bestVotes) {
      best = action;
      bestVotes = n;
    }
  }
  return best;
}

RestKind majorityRest(const LookupTable& table, const std::string& origin,
                      const std::string& target, int alignedStep, bool reversed) {
  int votes[3] = {0, 0, 0};
  for (const StepClip& clip : table.clips) {
    if (clip.origin == origin && clip.target == target && clip.alignedStep == alignedStep)
      ++votes[static_cast<int>(restKindOf(clip))];
  }
  if (votes[1] == 0 && votes[2] == 0) return RestKind::None;
  RestKind kind = votes[1] >= votes[2] ? RestKind::From : RestKind::To;
  if (votes[0] > votes[static_cast<int>(kind)]) return RestKind::None;
  // Played backwards, leaving rest is coming to rest.
  if (reversed) kind = kind == RestKind::From ? RestKind::To : RestKind::From;
  return kind;
}

// Usable clips per (action, foot, rest kind), indexed once per plan.
using PoolKey = std::tuple<std::string, Foot, RestKind>;
using ClipPools = std::map<PoolKey, std::vector<int>>;

ClipPools clipPools(const LookupTable& table) {
  ClipPools pools;
  for (size_t c = 0; c < table.clips.size(); ++c) {
    const StepClip& clip = table.clips[c];
    if (usableClip(clip))
      pools[{clip.action, clip.foot, restKindOf(clip)}].push_back(static_cast<int>(c));
  }
  return pools;
}

const std::vector<int>& poolOf(const ClipPools& pools, const std::string& action, Foot foot,
                               RestKind rest) {
  static const std::vector<int> kEmpty;
  const auto it = pools.find({action, foot, rest});
  return it == pools.end() ? kEmpty : it->second;
}

bool hasClips(const LookupTable& table, const ClipPools& pools, const std::string& action,
              Foot foot, RestKind rest, const ClipFilter& accept) {
  for (int c : poolOf(pools, action, foot, rest)) {
    if (!accept || accept(table.clips[static_cast<size_t>(c)])) return true;
  }
  return false;
}

// The clips a rest step may take: rest is rest, whether the label says stand or stop, so the
// pool spans both; best the transition's own rest steps, next those of a transition between
// rest and the same gait (a derived run > stand comes to rest like the captured run > stop),
// last any. Leaving rest into a walk is not leaving it at the top of a stair or before a jump.
std::vector<int> restClipPool(const LookupTable& table, const TransitionGraph& graph, Foot foot,
                              RestKind rest, const ClipFilter& accept) {
  std::string origin = graph.origin, target = graph.target;
  if (graph.derived) {
    const size_t at = graph.derivedFrom.find('>');
    if (at != std::string::npos) {
      origin = graph.derivedFrom.substr(0, at);
      target = graph.derivedFrom.substr(at + 1);
    }
  }
  const std::string gait = isRestAction(graph.origin) ? graph.target : graph.origin;
  std::vector<int> own, sameGait, any;
  for (size_t c = 0; c < table.clips.size(); ++c) {
    const StepClip& clip = table.clips[c];
    if (clip.foot != foot || restKindOf(clip) != rest || !usableClip(clip) ||
        !isRestAction(clip.action) || (accept && !accept(clip)))
      continue;
    const int i = static_cast<int>(c);
    if (clip.origin == origin && clip.target == target) {
      own.push_back(i);
    } else if ((clip.origin == gait && isRestAction(clip.target)) ||
               (clip.target == gait && isRestAction(clip.origin))) {
      sameGait.push_back(i);
    } else {
      any.push_back(i);
    }
  }
  return !own.empty() ? own : !sameGait.empty() ? sameGait : any;
}

}  // namespace

PlanIndex planIndex(const LookupTable& table) {
  PlanIndex index;
  index.pools = clipPools(table);
  index.neighbours = clipNeighbours(table.clips);
  return index;
}

const char* restKindName(RestKind kind) {
  return kind == RestKind::From ? "from" : kind == RestKind::To ? "to" : "";
}

RestKind restKindOf(const StepClip& clip) {
  return clip.fromRest ? RestKind::From : clip.toRest ? RestKind::To : RestKind::None;
}

namespace {

// The measured graph's step a derived graph's step comes from. A derived graph's aligned steps
// are the measured graph's negated, then shifted by the re-keying: the points, which keep their
// order reversed, say which.
struct MeasuredStep {
  std::string origin, target;
  int alignedStep = 0;
};
std::optional<MeasuredStep> measuredStepOf(const LookupTable& table, const TransitionGraph& graph,
                                           int alignedStep) {
  const size_t at = graph.derivedFrom.find('>');
  if (!graph.derived || at == std::string::npos) return std::nullopt;
  MeasuredStep out{graph.derivedFrom.substr(0, at), graph.derivedFrom.substr(at + 1), 0};
  const TransitionGraph* measured = table.findGraph(out.origin, out.target);
  if (!measured || measured->points.size() != graph.points.size()) return std::nullopt;
  for (size_t i = 0; i < graph.points.size(); ++i) {
    if (graph.points[i].alignedStep != alignedStep) continue;
    out.alignedStep = measured->points[measured->points.size() - 1 - i].alignedStep;
    return out;
  }
  return std::nullopt;
}

}  // namespace

RestKind stepRest(const LookupTable& table, const TransitionGraph& graph, int alignedStep) {
  if (!graph.derived) return majorityRest(table, graph.origin, graph.target, alignedStep, false);
  const auto m = measuredStepOf(table, graph, alignedStep);
  return m ? majorityRest(table, m->origin, m->target, m->alignedStep, true) : RestKind::None;
}

std::string stepAction(const LookupTable& table, const TransitionGraph& graph, int alignedStep) {
  std::string action = majorityAction(table, graph.origin, graph.target, alignedStep);
  if (action.empty()) {
    if (const auto m = measuredStepOf(table, graph, alignedStep))
      action = majorityAction(table, m->origin, m->target, m->alignedStep);
  }
  if (!action.empty()) return action;
  return alignedStep < 0 ? graph.origin : graph.target;
}

namespace {

// The graph's steps inside the chosen window: their aligned indices and mean velocities.
struct WindowSteps {
  std::vector<double> meansMps;
  std::vector<int> aligned;
};

// Step 1: how many steps, and which: the window a recorded take of the transition spans at the
// target speed (chooseStepWindow), the graph's points inside it.
WindowSteps chooseSteps(const LookupTable& table, const TransitionGraph& graph,
                        SynthesisPlan& plan) {
  plan.window = chooseStepWindow(table, graph, plan.request.vToMps);
  if (!plan.window.fromTakes) {
    plan.warnings.push_back("no recorded take of " + graph.origin + ">" + graph.target +
                            " decides the step count; using the whole graph window");
  }
  WindowSteps steps;
  for (const GraphPoint& point : graph.points) {
    if (point.alignedStep < plan.window.firstAligned || point.alignedStep > plan.window.lastAligned)
      continue;
    steps.meansMps.push_back(point.meanMps);
    steps.aligned.push_back(point.alignedStep);
  }
  if (steps.meansMps.empty()) {
    throw SynthesisError(
        SynthesisError::Kind::UnknownPair,
        "the graph " + graph.origin + ">" + graph.target + " has no steps inside its window");
  }
  return steps;
}

// Step 2: the wanted speed of every step: the graph's mean velocities scaled onto the requested
// endpoints by the profile (the paper's lambda), and the linear profile beside it for the
// report. From or to rest, the rest actions' velocities are those of the rest around the
// transition, not of its first or last step (ProfileAnchors).
void scaleGraphToRequest(const LookupTable& table, const TransitionGraph& graph,
                         const WindowSteps& window, SynthesisPlan& plan) {
  ProfileAnchors anchors;
  anchors.restBefore = isRestAction(graph.origin) &&
                       stepRest(table, graph, window.aligned.front()) == RestKind::From;
  anchors.restAfter =
      isRestAction(graph.target) && stepRest(table, graph, window.aligned.back()) == RestKind::To;
  plan.anchors = anchors;
  plan.profile = computeVelocityProfile(window.meansMps, plan.request.vFromMps, plan.request.vToMps,
                                        plan.request.profile, anchors);
  for (const auto& w : plan.profile.warnings) plan.warnings.push_back(w);
  const VelocityProfile linear = computeVelocityProfile(
      window.meansMps, plan.request.vFromMps, plan.request.vToMps, ProfileKind::Linear, anchors);

  plan.steps.resize(window.meansMps.size());
  for (size_t s = 0; s < window.meansMps.size(); ++s) {
    PlannedStep& step = plan.steps[s];
    step.step = static_cast<int>(s);
    step.alignedStep = window.aligned[s];
    step.action = stepAction(table, graph, window.aligned[s]);
    step.rest = stepRest(table, graph, window.aligned[s]);
    step.graphMeanMps = window.meansMps[s];
    step.wantedMps = plan.profile.speedsMps[s];
    step.linearMps = linear.speedsMps[s];
  }
}

// The first foot: the foot of the clip nearest the first velocity, so the first step is the
// best available one; feet alternate from there (gait).
Foot chooseFirstFoot(const LookupTable& table, const PlannedStep& first,
                     const PlanOptions& options) {
  if (options.firstFoot) return *options.firstFoot;
  // Nearest first, so the filter (which may load takes) is asked as little as possible.
  std::vector<const StepClip*> candidates;
  for (const StepClip& clip : table.clips) {
    if (clip.action == first.action && restKindOf(clip) == first.rest && usableClip(clip))
      candidates.push_back(&clip);
  }
  const double v0 = first.wantedMps;
  std::stable_sort(candidates.begin(), candidates.end(),
                   [v0](const StepClip* a, const StepClip* b) {
                     return std::abs(a->speedMps - v0) < std::abs(b->speedMps - v0);
                   });
  for (const StepClip* clip : candidates) {
    if (!options.accept || options.accept(*clip)) return clip->foot;
  }
  return Foot::Left;
}

// The clips one step may choose from, and the action and rest kind they are of: where the table
// has none of the step's own, the nearest it has (any clip of the action instead of a rest one,
// the transition's other phase), each fallback named in a warning.
struct StepPool {
  std::string action;
  RestKind rest = RestKind::None;
  std::vector<int> clips;
};

StepPool clipPoolOfStep(const LookupTable& table, const TransitionGraph& graph,
                        const ClipPools& pools, const PlannedStep& step, Foot foot,
                        const ClipFilter& accept, std::vector<std::string>& warnings) {
  StepPool out{step.action, step.rest, {}};
  if (out.rest != RestKind::None && !hasClips(table, pools, out.action, foot, out.rest, accept)) {
    warnings.push_back("step " + std::to_string(step.step) + ": no " + out.action +
                       " clip of the " + footName(foot) + " foot " +
                       (out.rest == RestKind::From ? "leaving" : "coming to") +
                       " rest; using other " + out.action + " clips");
    out.rest = RestKind::None;
  }
  if (!hasClips(table, pools, out.action, foot, out.rest, accept)) {
    // Fall back to the neighbouring phase of the transition before giving up.
    const std::string alternative = step.alignedStep < 0 ? graph.origin : graph.target;
    const std::string second = alternative == graph.origin ? graph.target : graph.origin;
    for (const std::string& a : {alternative, second}) {
      if (a != out.action && hasClips(table, pools, a, foot, out.rest, accept)) {
        warnings.push_back("step " + std::to_string(step.step) + ": no " + out.action +
                           " clips of the " + footName(foot) + " foot; using " + a + " clips");
        out.action = a;
        break;
      }
    }
  }
  if (out.rest != RestKind::None) out.clips = restClipPool(table, graph, foot, out.rest, accept);
  if (out.clips.empty()) {
    out.clips = poolOf(pools, out.action, foot, out.rest);
    // Run and jog are one gait: a run step may be a jog clip near its speed (and back).
    for (const char* related : {"run", "jog"}) {
      if (related != out.action && relatedActions(out.action, related)) {
        const std::vector<int>& more = poolOf(pools, related, foot, out.rest);
        out.clips.insert(out.clips.end(), more.begin(), more.end());
      }
    }
  }
  return out;
}

// What the previous step ended with, which the ranking continues from (its clips, its stance,
// where its feet were).
struct PreviousStep {
  std::vector<int> clips;
  std::optional<bool> stanceDown;
  std::optional<std::array<std::array<double, 2>, 2>> feet;
};

// What the ranking is asked for one step: its action, foot and speed, the change of speed
// around it (central where it has neighbours), the measured transition behind the graph for the
// same-transition bonus (a derived graph plays its captures backwards: their steps are not what
// its steps are) and the step before it.
RankingStep rankingStepOf(const TransitionGraph& graph, const SynthesisPlan& plan,
                          const PlannedStep& step, const StepPool& pool, Foot foot,
                          const PreviousStep& previous) {
  RankingStep want;
  want.action = pool.action;
  want.foot = foot;
  want.wantedMps = step.wantedMps;
  const size_t s = static_cast<size_t>(step.step);
  const auto& v = plan.profile.speedsMps;
  if (v.size() >= 2) {
    want.wantedChangeMps = s == 0              ? v[1] - v[0]
                           : s + 1 == v.size() ? v[s] - v[s - 1]
                                               : 0.5 * (v[s + 1] - v[s - 1]);
  }
  if (!graph.derived) {
    want.transitionOrigin = graph.origin;
    want.transitionTarget = graph.target;
    want.measuredAlignedStep = step.alignedStep;
  }
  want.previousClips = previous.clips;
  want.previousStanceDownAtEnd = previous.stanceDown;
  want.previousFeetAtEnd = previous.feet;
  return want;
}

// Step 3: the clips of every step, feet alternating: each step's pool ranked (rankClips) and
// its best primary and secondary clip and blend weight kept.
void pickClipsPerStep(const LookupTable& table, const PlanOptions& options, SynthesisPlan& plan) {
  const TransitionGraph& graph = *plan.graph;
  const ClipFilter& accept = options.accept;
  std::optional<PlanIndex> built;
  if (!options.index) built = planIndex(table);
  const PlanIndex& index = options.index ? *options.index : *built;
  static const ClipTraits kDefaultTraits;
  const TraitsOf traitsOf = [&](int c) -> const ClipTraits& {
    return options.traits ? options.traits(table.clips[static_cast<size_t>(c)]) : kDefaultTraits;
  };
  const std::function<double(int)> factor =
      options.speedFactor ? std::function<double(int)>([&](int c) {
        return options.speedFactor(table.clips[static_cast<size_t>(c)]);
      })
                          : std::function<double(int)>();
  Foot foot = chooseFirstFoot(table, plan.steps[0], options);
  PreviousStep previous;
  for (PlannedStep& step : plan.steps) {
    step.foot = foot;
    const StepPool pool =
        clipPoolOfStep(table, graph, index.pools, step, foot, accept, plan.warnings);
    const RankingStep want = rankingStepOf(graph, plan, step, pool, foot, previous);
    const auto ranked = rankClips(table.clips, index.neighbours, pool.clips, want, traitsOf, accept,
                                  options.ranking, factor);
    if (!ranked) {
      throw SynthesisError(SynthesisError::Kind::NoClips,
                           "step " + std::to_string(step.step) + " (aligned " +
                               std::to_string(step.alignedStep) + "): the table has no usable '" +
                               step.action + "' step clip of the " + footName(foot) + " foot" +
                               (accept ? " on a compatible skeleton" : ""));
    }
    step.action = pool.action;
    step.rest = pool.rest;
    step.clips = ranked->choice;
    step.ranking = ranked->ranking;
    if (step.ranking.rulesRelaxed) {
      plan.warnings.push_back("step " + std::to_string(step.step) + ": every candidate clip " +
                              "turns or travels off its facing (" + step.ranking.best.front().rule +
                              "); using the least bad");
    }
    previous.clips = {step.clips.primary, step.clips.secondary};
    if (options.traits) {
      const ClipTraits& t = traitsOf(step.clips.primary);
      previous.stanceDown = t.stanceDownAtEnd;
      previous.feet = std::array<std::array<double, 2>, 2>{
          {{t.feet[1][0][0], t.feet[1][0][1]}, {t.feet[1][1][0], t.feet[1][1][1]}}};
    }
    foot = otherFoot(foot);
  }
}

}  // namespace

SynthesisPlan planSynthesis(const LookupTable& table, const SynthesisRequest& request,
                            const PlanOptions& options) {
  ValidatedRequest validated = validateRequest(table, request);
  SynthesisPlan plan;
  plan.request = validated.request;
  plan.graph = validated.graph;
  plan.warnings = std::move(validated.warnings);
  const TransitionGraph& graph = *plan.graph;

  const WindowSteps window = chooseSteps(table, graph, plan);
  scaleGraphToRequest(table, graph, window, plan);
  if (!options.selectClips) {
    // The speeds alone (PlanOptions::selectClips): feet alternate from the asked one, no clip
    // is ranked.
    Foot foot = options.firstFoot.value_or(Foot::Left);
    for (PlannedStep& step : plan.steps) {
      step.foot = foot;
      foot = otherFoot(foot);
    }
    return plan;
  }
  pickClipsPerStep(table, options, plan);
  return plan;
}

}  // namespace stepgraph
