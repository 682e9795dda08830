#include "stepgraph/analytics/SynthesisPlan.h"

#include <algorithm>
#include <cmath>
#include <map>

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

// Usable clips per (action, foot), indexed once per plan.
using ClipPools = std::map<std::pair<std::string, Foot>, std::vector<int>>;

ClipPools clipPools(const LookupTable& table) {
  ClipPools pools;
  for (size_t c = 0; c < table.clips.size(); ++c) {
    const StepClip& clip = table.clips[c];
    if (usableClip(clip)) pools[{clip.action, clip.foot}].push_back(static_cast<int>(c));
  }
  return pools;
}

const std::vector<int>& poolOf(const ClipPools& pools, const std::string& action, Foot foot) {
  static const std::vector<int> kEmpty;
  const auto it = pools.find({action, foot});
  return it == pools.end() ? kEmpty : it->second;
}

bool hasClips(const LookupTable& table, const ClipPools& pools, const std::string& action,
              Foot foot, const ClipFilter& accept) {
  for (int c : poolOf(pools, action, foot)) {
    if (!accept || accept(table.clips[static_cast<size_t>(c)])) return true;
  }
  return false;
}

}  // namespace

std::string stepAction(const LookupTable& table, const TransitionGraph& graph, int alignedStep) {
  std::string action = majorityAction(table, graph.origin, graph.target, alignedStep);
  if (action.empty() && graph.derived) {
    const size_t at = graph.derivedFrom.find('>');
    if (at != std::string::npos) {
      action = majorityAction(table, graph.derivedFrom.substr(0, at),
                              graph.derivedFrom.substr(at + 1), -alignedStep);
    }
  }
  if (!action.empty()) return action;
  return alignedStep < 0 ? graph.origin : graph.target;
}

SynthesisPlan planSynthesis(const LookupTable& table, const SynthesisRequest& request,
                            const PlanOptions& options) {
  ValidatedRequest validated = validateRequest(table, request);
  SynthesisPlan plan;
  plan.request = validated.request;
  plan.graph = validated.graph;
  plan.warnings = std::move(validated.warnings);
  const TransitionGraph& graph = *plan.graph;

  plan.window = chooseStepWindow(table, graph, plan.request.vToMps);
  if (!plan.window.fromTakes) {
    plan.warnings.push_back("no recorded take of " + graph.origin + ">" + graph.target +
                            " decides the step count; using the whole graph window");
  }
  std::vector<double> means;
  std::vector<int> aligned;
  for (const GraphPoint& point : graph.points) {
    if (point.alignedStep < plan.window.firstAligned || point.alignedStep > plan.window.lastAligned)
      continue;
    means.push_back(point.meanMps);
    aligned.push_back(point.alignedStep);
  }
  if (means.empty()) {
    throw SynthesisError(
        SynthesisError::Kind::UnknownPair,
        "the graph " + graph.origin + ">" + graph.target + " has no steps inside its window");
  }
  plan.profile = computeVelocityProfile(means, plan.request.vFromMps, plan.request.vToMps,
                                        plan.request.profile);
  for (const auto& w : plan.profile.warnings) plan.warnings.push_back(w);
  const VelocityProfile linear = computeVelocityProfile(means, plan.request.vFromMps,
                                                        plan.request.vToMps, ProfileKind::Linear);

  plan.steps.resize(means.size());
  for (size_t s = 0; s < means.size(); ++s) {
    PlannedStep& step = plan.steps[s];
    step.step = static_cast<int>(s);
    step.alignedStep = aligned[s];
    step.action = stepAction(table, graph, aligned[s]);
    step.graphMeanMps = means[s];
    step.wantedMps = plan.profile.speedsMps[s];
    step.linearMps = linear.speedsMps[s];
  }
  if (!options.selectClips) {
    Foot foot = options.firstFoot.value_or(Foot::Left);
    for (PlannedStep& step : plan.steps) {
      step.foot = foot;
      foot = otherFoot(foot);
    }
    return plan;
  }

  const ClipFilter& accept = options.clipSelection.accept;
  const ClipPools pools = clipPools(table);
  // First foot: the foot of the clip nearest the first velocity, so the first step is the best
  // available one; feet alternate from there (gait).
  Foot foot = Foot::Left;
  if (options.firstFoot) {
    foot = *options.firstFoot;
  } else {
    // Nearest first, so the filter (which may load takes) is asked as little as possible.
    std::vector<const StepClip*> candidates;
    for (const StepClip& clip : table.clips) {
      if (clip.action == plan.steps[0].action && usableClip(clip)) candidates.push_back(&clip);
    }
    const double v0 = plan.steps[0].wantedMps;
    std::stable_sort(candidates.begin(), candidates.end(),
                     [v0](const StepClip* a, const StepClip* b) {
                       return std::abs(a->speedMps - v0) < std::abs(b->speedMps - v0);
                     });
    for (const StepClip* clip : candidates) {
      if (!accept || accept(*clip)) {
        foot = clip->foot;
        break;
      }
    }
  }
  for (PlannedStep& step : plan.steps) {
    step.foot = foot;
    std::string action = step.action;
    if (!hasClips(table, pools, action, foot, accept)) {
      // Fall back to the neighbouring phase of the transition before giving up.
      const std::string alternative = step.alignedStep < 0 ? graph.origin : graph.target;
      const std::string second = alternative == graph.origin ? graph.target : graph.origin;
      for (const std::string& a : {alternative, second}) {
        if (a != action && hasClips(table, pools, a, foot, accept)) {
          plan.warnings.push_back("step " + std::to_string(step.step) + ": no " + action +
                                  " clips of the " + footName(foot) + " foot; using " + a +
                                  " clips");
          action = a;
          break;
        }
      }
    }
    const auto choice = selectClipsFromPool(table.clips, poolOf(pools, action, foot),
                                            step.wantedMps, options.clipSelection);
    if (!choice) {
      throw SynthesisError(SynthesisError::Kind::NoClips,
                           "step " + std::to_string(step.step) + " (aligned " +
                               std::to_string(step.alignedStep) + "): the table has no usable '" +
                               step.action + "' step clip of the " + footName(foot) + " foot" +
                               (accept ? " on a compatible skeleton" : ""));
    }
    step.action = action;
    step.clips = *choice;
    foot = otherFoot(foot);
  }
  return plan;
}

}  // namespace stepgraph
