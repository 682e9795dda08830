#include "stepgraph/analytics/SynthesisClipRanking.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace stepgraph {

namespace {

// A clip's speed change over its take's neighbouring steps (m/s per step): what the step was
// doing in its take (accelerating, steady, braking). 0 when it has no neighbours.
double clipChangeMps(const std::vector<StepClip>& clips, const ClipNeighbours& n, int c) {
  const int prev = n.previous[static_cast<size_t>(c)], next = n.next[static_cast<size_t>(c)];
  const double v = clips[static_cast<size_t>(c)].speedMps;
  if (prev >= 0 && next >= 0)
    return 0.5 *
           (clips[static_cast<size_t>(next)].speedMps - clips[static_cast<size_t>(prev)].speedMps);
  if (next >= 0) return clips[static_cast<size_t>(next)].speedMps - v;
  if (prev >= 0) return v - clips[static_cast<size_t>(prev)].speedMps;
  return 0.0;
}

std::string formatRule(const char* what, double deg) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %.0f deg", what, deg);
  return buf;
}

struct Candidate {
  RankedClip rank;
  double baseMps = 0.0;  // everything but the speed and the reach
  double speedMps = 0.0;
  bool flies = false;
  double flightShare = 0.0;
};

}  // namespace

bool relatedActions(const std::string& a, const std::string& b) {
  const auto gait = [](const std::string& s) { return s == "run" || s == "jog"; };
  return a == b || (gait(a) && gait(b));
}

ClipNeighbours clipNeighbours(const std::vector<StepClip>& clips) {
  ClipNeighbours n;
  n.previous.assign(clips.size(), -1);
  n.next.assign(clips.size(), -1);
  // Clips of a take's copy ordered by their start: the clip that ends where another starts
  // precedes it. A middle step shared by two transitions is indexed twice; the first one
  // stands for both.
  std::vector<int> order(clips.size());
  for (size_t c = 0; c < clips.size(); ++c) order[c] = static_cast<int>(c);
  const auto key = [&](int c) {
    const StepClip& k = clips[static_cast<size_t>(c)];
    return std::tie(k.take.id, k.take.mirrored, k.startFrame);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  for (size_t c = 0; c < clips.size(); ++c) {
    const StepClip& k = clips[c];
    const auto it = std::lower_bound(order.begin(), order.end(), 0, [&](int o, int) {
      const StepClip& x = clips[static_cast<size_t>(o)];
      return std::tie(x.take.id, x.take.mirrored, x.startFrame) <
             std::tie(k.take.id, k.take.mirrored, k.endFrame);
    });
    if (it == order.end()) continue;
    const StepClip& x = clips[static_cast<size_t>(*it)];
    if (x.take != k.take || x.startFrame != k.endFrame) continue;
    n.next[c] = *it;
    if (n.previous[static_cast<size_t>(*it)] < 0)
      n.previous[static_cast<size_t>(*it)] = static_cast<int>(c);
  }
  return n;
}

std::optional<RankedChoice> rankClips(const std::vector<StepClip>& clips,
                                      const ClipNeighbours& neighbours,
                                      const std::vector<int>& pool, const RankingStep& step,
                                      const TraitsOf& traits, const ClipFilter& accept,
                                      const RankingOptions& o,
                                      const std::function<double(int)>& speedFactor) {
  std::vector<Candidate> all;
  for (int c : pool) {
    const StepClip& clip = clips[static_cast<size_t>(c)];
    if (!usableClip(clip) || (accept && !accept(clip))) continue;
    const ClipTraits& t = traits(c);
    Candidate k;
    k.rank.clip = c;
    k.rank.take = clip.take;
    k.rank.startFrame = clip.startFrame;
    k.rank.endFrame = clip.endFrame;
    k.rank.action = clip.action;
    // The speed the clip has on the output skeleton (retargeting scales its stride).
    const double speedMps = clip.speedMps * (speedFactor ? speedFactor(c) : 1.0);
    k.rank.speedMps = speedMps;
    k.speedMps = speedMps;
    k.flies = t.flightFrames > 0;
    k.flightShare = std::clamp(
        static_cast<double>(t.flightFrames) / std::max(1, clip.endFrame - clip.startFrame), 0.0,
        1.0);
    if (std::abs(t.travelVsFacingDeg) > o.maxTravelVsFacingDeg) {
      k.rank.rule = formatRule("travels off its facing by", t.travelVsFacingDeg);
    } else if (std::abs(t.turnDeg) > o.maxTurnDeg) {
      k.rank.rule = formatRule("turns", t.turnDeg);
    }
    k.rank.actionCost = clip.action == step.action ? 0.0 : o.relatedActionCost;
    k.rank.phaseCost =
        o.phaseWeight * std::abs(clipChangeMps(clips, neighbours, c) - step.wantedChangeMps);
    k.rank.gaitCost = t.preferred() ? 0.0 : o.notGaitStepCost;
    if (std::isfinite(t.flightGravityMps2) && (t.flightGravityMps2 < o.flightGravityMinMps2 ||
                                               t.flightGravityMps2 > o.flightGravityMaxMps2))
      k.rank.flightCost = o.flightCost;
    if (!step.transitionOrigin.empty() && clip.origin == step.transitionOrigin &&
        clip.target == step.transitionTarget && clip.alignedStep == step.measuredAlignedStep)
      k.rank.bonus += o.sameTransitionBonus;
    for (int p : step.previousClips) {
      if (p >= 0 && neighbours.next[static_cast<size_t>(p)] == c) {
        k.rank.bonus += o.continuityBonus;
        break;
      }
    }
    if (step.previousStanceDownAtEnd && *step.previousStanceDownAtEnd != t.trailingDownAtStart)
      k.rank.seamCost = o.seamContactCost;
    if (step.previousFeetAtEnd) {
      double apart = 0.0;
      for (int side = 0; side < 2; ++side)
        apart += std::hypot((*step.previousFeetAtEnd)[side][0] - t.feet[0][side][0],
                            (*step.previousFeetAtEnd)[side][1] - t.feet[0][side][1]);
      k.rank.seamCost += o.seamPoseWeight * apart;
    }
    k.baseMps = k.rank.actionCost + k.rank.phaseCost + k.rank.gaitCost + k.rank.flightCost +
                k.rank.seamCost - k.rank.bonus;
    k.rank.speedCost = std::abs(speedMps - step.wantedMps);
    all.push_back(k);
  }
  if (all.empty()) return std::nullopt;

  RankedChoice out;
  StepRanking& r = out.ranking;
  r.candidates = static_cast<int>(all.size());
  for (const Candidate& k : all) r.brokeRules += k.rank.rule.empty() ? 0 : 1;
  r.rulesRelaxed = r.brokeRules == r.candidates;
  constexpr double kRuleCost = 2.0;  // only ever paid when every candidate breaks a rule
  // A single clip: its speed mismatch, and what the bounded scales cannot close. Time scales
  // the contact only, so a clip that flies for a share of its step reaches less by cadence.
  const auto reachOf = [&](const Candidate& k) {
    const double f = 1.0 - k.flightShare;
    const double slow = o.strideScaleMin / (f / o.timeScaleMin + (1.0 - f));
    const double fast = o.strideScaleMax / (f / o.timeScaleMax + (1.0 - f));
    return std::clamp(step.wantedMps, k.speedMps * slow, k.speedMps * fast);
  };
  for (Candidate& k : all) {
    double cost = k.baseMps + k.rank.speedCost + (k.rank.rule.empty() ? 0.0 : kRuleCost);
    const double reach = reachOf(k);
    if (std::abs(reach - step.wantedMps) > 1e-6)
      cost += o.unreachableCost + std::abs(reach - step.wantedMps);
    k.rank.costMps = cost;
  }
  std::vector<const Candidate*> eligible;
  for (const Candidate& k : all)
    if (r.rulesRelaxed || k.rank.rule.empty()) eligible.push_back(&k);

  // Best single clip.
  const Candidate* single = nullptr;
  for (const Candidate* k : eligible)
    if (!single || k->rank.costMps < single->rank.costMps - 1e-12) single = k;
  double bestCost = single->rank.costMps;
  out.choice.primary = single->rank.clip;
  out.choice.weight = 1.0;
  r.reachMps = reachOf(*single);
  r.reaches = std::abs(r.reachMps - step.wantedMps) <= 1e-6;
  r.chosen = "single clip";

  // Best enclosing pair among the best few on either side (a pair meets the speed exactly).
  std::vector<const Candidate*> below, above;
  for (const Candidate* k : eligible) (k->speedMps <= step.wantedMps ? below : above).push_back(k);
  const auto byBase = [](const Candidate* a, const Candidate* b) {
    return a->baseMps + a->rank.speedCost < b->baseMps + b->rank.speedCost;
  };
  std::stable_sort(below.begin(), below.end(), byBase);
  std::stable_sort(above.begin(), above.end(), byBase);
  constexpr size_t kSide = 8;
  below.resize(std::min(below.size(), kSide));
  above.resize(std::min(above.size(), kSide));
  for (const Candidate* lo : below) {
    for (const Candidate* hi : above) {
      const bool hiNearer = hi->speedMps - step.wantedMps < step.wantedMps - lo->speedMps;
      const Candidate* i = hiNearer ? hi : lo;
      const Candidate* j = hiNearer ? lo : hi;
      const double w = blendWeight(step.wantedMps, i->speedMps, j->speedMps);
      const double rules = r.rulesRelaxed ? kRuleCost : 0.0;
      const double cost = w * i->baseMps + (1.0 - w) * j->baseMps + rules +
                          o.spreadWeight * std::abs(i->speedMps - j->speedMps) +
                          (i->flies != j->flies ? o.flightMismatchCost : 0.0);
      if (cost < bestCost - 1e-12) {
        bestCost = cost;
        out.choice.primary = i->rank.clip;
        out.choice.secondary = j->rank.clip;
        out.choice.weight = w;
        out.choice.enclosed = true;
        r.reachMps = step.wantedMps;
        r.reaches = true;
        char buf[64];
        std::snprintf(buf, sizeof buf, "blend of 2 (w %.2f)", w);
        r.chosen = buf;
      }
    }
  }
  r.choiceCostMps = bestCost;

  std::vector<const Candidate*> order;
  for (const Candidate& k : all) order.push_back(&k);
  std::stable_sort(order.begin(), order.end(), [](const Candidate* a, const Candidate* b) {
    return a->rank.costMps < b->rank.costMps;
  });
  for (size_t i = 0; i < order.size() && static_cast<int>(i) < o.listed; ++i)
    r.best.push_back(order[i]->rank);
  return out;
}

}  // namespace stepgraph
