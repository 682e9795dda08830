// Phase segmentation by dynamic programming over step boundaries (rules in Phases.h).

#include "stepgraph/analytics/Phases.h"
#include "stepgraph/analytics/Text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <sstream>

namespace stepgraph {

namespace {

// Typical speed of a label's phase (m/s), for the tie-break; negative = none (jumps and
// stairs are told apart by their contact pattern and height, not by speed).
double typicalSpeedMps(ActionClass expected) {
  switch (expected) {
    case ActionClass::Stand:
      return 0.0;
    case ActionClass::Walk:
      return 1.4;
    case ActionClass::Jog:
      return 2.6;
    case ActionClass::Run:
      return 3.8;
    default:
      return -1.0;
  }
}

bool isRestLabel(const std::string& label) {
  const std::string l = toLower(label);
  return l == "stand" || l == "stop";
}

}  // namespace

bool labelMember(const std::string& label, ActionClass observed) {
  const ActionClass expected = labelExpectedClass(label);
  if (expected == ActionClass::Unknown) return true;  // nothing to disagree with
  if (observed == expected) return true;
  // The corpus itself labels takes "run/jog": a jog step belongs to a run phase and back.
  const auto runLike = [](ActionClass c) { return c == ActionClass::Run || c == ActionClass::Jog; };
  return runLike(expected) && runLike(observed);
}

ActionClass labelExpectedClass(const std::string& label) {
  const std::string l = toLower(label);
  if (l == "stop") return ActionClass::Stand;
  if (l == "hop") return ActionClass::Jump;
  return actionClassFromName(l);
}

double labelClassCost(const std::string& label, ActionClass observed) {
  const std::string l = toLower(label);
  const ActionClass expected = labelExpectedClass(label);
  if (expected == ActionClass::Unknown || observed == ActionClass::Unknown) return 0.5;
  if (observed == expected) return 0.0;
  using A = ActionClass;
  // Near misses, per label. Speed neighbours (stand-walk-jog-run) are cheap, jog and run
  // nearly interchangeable (the corpus itself labels takes "run/jog"); a stop's decelerating
  // steps are walk-like. Everything not listed is a far miss (1).
  struct Near {
    A cls;
    double cost;
  };
  const auto lookup = [observed](std::initializer_list<Near> table) {
    for (const Near& n : table) {
      if (n.cls == observed) return n.cost;
    }
    return 1.0;
  };
  if (l == "stop") return lookup({{A::Walk, 0.2}, {A::Jog, 0.6}, {A::Run, 0.8}});
  switch (expected) {
    case A::Stand:
      return lookup({{A::Walk, 0.5}});
    case A::Walk:
      return lookup({{A::Stand, 0.4},
                     {A::Jog, 0.5},
                     {A::StairsUp, 0.5},
                     {A::StairsDown, 0.5},
                     {A::Run, 0.9}});
    case A::Jog:
      return lookup({{A::Run, 0.2}, {A::Walk, 0.5}, {A::Jump, 0.7}, {A::Stand, 0.8}});
    case A::Run:
      return lookup({{A::Jog, 0.2}, {A::Walk, 0.6}, {A::Jump, 0.6}, {A::Stand, 0.9}});
    case A::Jump:
      return lookup({{A::Run, 0.6}, {A::Jog, 0.6}, {A::Walk, 0.8}, {A::Stand, 0.8}});
    case A::StairsUp:
    case A::StairsDown:
      return lookup({{A::Walk, 0.5}, {A::Stand, 0.6}});
    default:
      return 1.0;
  }
}

std::vector<std::string> splitPhaseLabels(std::string_view actions) {
  std::vector<std::string> labels;
  size_t start = 0;
  while (start <= actions.size()) {
    const size_t end = std::min(actions.find('>', start), actions.size());
    std::string part(actions.substr(start, end - start));
    const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
    part.erase(part.begin(), std::find_if(part.begin(), part.end(), notSpace));
    part.erase(std::find_if(part.rbegin(), part.rend(), notSpace).base(), part.end());
    if (!part.empty()) labels.push_back(part);
    start = end + 1;
  }
  return labels;
}

PhaseSegmentation segmentPhasesDetailed(const std::vector<Step>& steps,
                                        const std::vector<std::string>& labels,
                                        const PhaseConfig& config) {
  PhaseSegmentation out;
  const int n = static_cast<int>(steps.size());
  const int k = static_cast<int>(labels.size());
  if (k == 0) {
    if (n > 0) out.warnings.push_back("no phase labels: the steps belong to no phase");
    return out;
  }
  for (const std::string& label : labels) {
    if (labelExpectedClass(label) == ActionClass::Unknown) {
      out.warnings.push_back("phase label '" + label +
                             "' is not an action class (stand, walk, jog, run, jump, "
                             "stairs_up, stairs_down, stop, hop): no step can disagree with it");
    }
  }

  // Per phase and step: class cost plus the speed tie-break.
  std::vector<std::vector<double>> cost(static_cast<size_t>(k), std::vector<double>(steps.size()));
  for (int p = 0; p < k; ++p) {
    const std::string& label = labels[static_cast<size_t>(p)];
    const double typical = typicalSpeedMps(labelExpectedClass(label));
    for (int s = 0; s < n; ++s) {
      const Step& step = steps[static_cast<size_t>(s)];
      double c = labelClassCost(label, step.actionClass);
      if (typical >= 0.0 && config.speedTieBreakScaleMps > 0.0) {
        const double ratio =
            std::min(1.0, std::abs(step.speedMps - typical) / config.speedTieBreakScaleMps);
        c += config.speedTieBreak * ratio;
      }
      cost[static_cast<size_t>(p)][static_cast<size_t>(s)] = c;
    }
  }
  std::vector<std::vector<double>> prefix(static_cast<size_t>(k),
                                          std::vector<double>(static_cast<size_t>(n) + 1, 0.0));
  for (int p = 0; p < k; ++p) {
    for (int s = 0; s < n; ++s) {
      prefix[static_cast<size_t>(p)][static_cast<size_t>(s) + 1] =
          prefix[static_cast<size_t>(p)][static_cast<size_t>(s)] +
          cost[static_cast<size_t>(p)][static_cast<size_t>(s)];
    }
  }

  // Rest steps at the take's ends belong to no phase unless a rest label claims them: a stair
  // climb that starts from standing starts its stairs_up phase at the first climbing strike.
  int lo = 0, hi = n;
  const auto standing = [&steps](int i) {
    return steps[static_cast<size_t>(i)].actionClass == ActionClass::Stand;
  };
  if (!isRestLabel(labels.front())) {
    while (lo < hi && steps[static_cast<size_t>(lo)].fromRest && standing(lo)) ++lo;
  }
  if (!isRestLabel(labels.back())) {
    while (hi > lo && steps[static_cast<size_t>(hi - 1)].toRest && standing(hi - 1)) --hi;
  }
  // members[p][i]: steps before i (from lo) that belong to phase p's action.
  std::vector<std::vector<int>> members(static_cast<size_t>(k),
                                        std::vector<int>(static_cast<size_t>(n) + 1, 0));
  for (int p = 0; p < k; ++p) {
    for (int s = 0; s < n; ++s) {
      members[static_cast<size_t>(p)][static_cast<size_t>(s) + 1] =
          members[static_cast<size_t>(p)][static_cast<size_t>(s)] +
          (labelMember(labels[static_cast<size_t>(p)], steps[static_cast<size_t>(s)].actionClass)
               ? 1
               : 0);
    }
  }

  // dp[p][i]: best cost of phases 0..p covering steps [lo, i); from[p][i]: where phase p
  // starts. A phase is either empty or holds at least one step of its own action: a phase the
  // take does not contain stays empty instead of swallowing the neighbours' steps (a stop > run
  // take that ends before running again has no run phase).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto span = [&](int p, int j, int i) {
    return prefix[static_cast<size_t>(p)][static_cast<size_t>(i)] -
           prefix[static_cast<size_t>(p)][static_cast<size_t>(j)];
  };
  auto solve = [&](bool requireMembers, std::vector<std::vector<int>>& from) {
    std::vector<std::vector<double>> dp(static_cast<size_t>(k),
                                        std::vector<double>(static_cast<size_t>(n) + 1, kInf));
    from.assign(static_cast<size_t>(k), std::vector<int>(static_cast<size_t>(n) + 1, lo));
    auto allowed = [&](int p, int j, int i) {
      if (!requireMembers || j == i) return true;
      const auto& m = members[static_cast<size_t>(p)];
      return m[static_cast<size_t>(i)] - m[static_cast<size_t>(j)] > 0;
    };
    for (int i = lo; i <= hi; ++i) {
      if (allowed(0, lo, i)) dp[0][static_cast<size_t>(i)] = span(0, lo, i);
    }
    for (int p = 1; p < k; ++p) {
      const auto up = static_cast<size_t>(p);
      for (int i = lo; i <= hi; ++i) {
        for (int j = lo; j <= i; ++j) {
          const double before = dp[up - 1][static_cast<size_t>(j)];
          if (before == kInf || !allowed(p, j, i)) continue;
          const double total = before + span(p, j, i);
          // Strictly better only: among equal costs the earliest boundary wins (deterministic).
          if (total < dp[up][static_cast<size_t>(i)] - 1e-12) {
            dp[up][static_cast<size_t>(i)] = total;
            from[up][static_cast<size_t>(i)] = j;
          }
        }
      }
    }
    return dp[static_cast<size_t>(k) - 1][static_cast<size_t>(hi)] < kInf;
  };
  std::vector<std::vector<int>> from;
  if (!solve(true, from)) {
    out.warnings.push_back(
        "no step belongs to any labelled action: the phases are placed by cost alone");
    solve(false, from);
  }

  out.phases.resize(static_cast<size_t>(k));
  int end = hi;
  const auto warnEmpty = [&out](const PhaseSpan& phase) {
    if (phase.empty()) {
      out.warnings.push_back("the '" + phase.action +
                             "' phase holds no step of its action: left empty");
    }
  };
  for (int p = k - 1; p >= 0; --p) {
    const int start = p == 0 ? lo : from[static_cast<size_t>(p)][static_cast<size_t>(end)];
    out.phases[static_cast<size_t>(p)] = {labels[static_cast<size_t>(p)], start, end - 1};
    warnEmpty(out.phases[static_cast<size_t>(p)]);
    end = start;
  }

  for (int p = 0; p < k; ++p) {
    const PhaseSpan& phase = out.phases[static_cast<size_t>(p)];
    const ActionClass expected = labelExpectedClass(phase.action);
    for (int s = phase.firstStep; s <= phase.lastStep; ++s) {
      const Step& step = steps[static_cast<size_t>(s)];
      const double c = labelClassCost(phase.action, step.actionClass);
      out.cost += c;
      if (expected == ActionClass::Unknown || step.actionClass == expected) continue;
      PhaseDisagreement d;
      d.step = s;
      d.phase = p;
      d.label = phase.action;
      d.expected = expected;
      d.observed = step.actionClass;
      d.cost = c;
      d.major = c >= config.majorCost;
      std::ostringstream msg;
      msg << std::fixed << std::setprecision(2) << "step " << s << " (" << footName(step.foot)
          << ", " << step.startS << "-" << step.endS << " s, " << step.speedMps
          << " m/s) is classified " << actionClassName(step.actionClass) << " inside the '"
          << phase.action << "' phase" << (d.major ? "" : " (near miss)");
      d.message = msg.str();
      out.disagreements.push_back(std::move(d));
    }
  }
  return out;
}

std::vector<PhaseSpan> segmentPhases(const std::vector<Step>& steps,
                                     const std::vector<std::string>& labels) {
  return segmentPhasesDetailed(steps, labels).phases;
}

}  // namespace stepgraph
