#include "stepgraph/analytics/Alignment.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "stepgraph/analytics/Graph.h"

namespace stepgraph {

int findKeyStep(const std::vector<Step>& steps, KeyExtreme extreme) {
  // Rest steps take part like any other: the step out of standing is the key of a start
  // (stand > walk keys on the min), the step into it the key of a stop. Rest steps that are
  // not part of a transition (a stair climb starting from standing) are outside its phases,
  // and so outside its window (Phases.h).
  int best = -1;
  for (size_t i = 0; i < steps.size(); ++i) {
    const double v = steps[i].speedMps;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const double b = steps[static_cast<size_t>(best)].speedMps;
    // Strict comparison: on a tie the earlier step stays the key (deterministic, and the
    // earliest extreme is where the transition first reaches it).
    if (extreme == KeyExtreme::Max ? v > b : v < b) best = static_cast<int>(i);
  }
  return best;
}

EdgeKey edgeKeyOf(const std::vector<Step>& takeSteps, int keyStep) {
  EdgeKey out;
  const int n = static_cast<int>(takeSteps.size());
  if (keyStep < 0 || keyStep >= n || n < 2) return out;
  const Step& key = takeSteps[static_cast<size_t>(keyStep)];
  if (key.fromRest || key.toRest) return out;
  const bool first = keyStep == 0, last = keyStep == n - 1;
  if (!first && !last) return out;
  out.atEdge = true;
  const Step& neighbour = takeSteps[static_cast<size_t>(last ? keyStep - 1 : keyStep + 1)];
  out.changeMps = key.speedMps - neighbour.speedMps;
  out.levelled = std::abs(out.changeMps) <= kEdgeKeyLevelMps;
  return out;
}

TakeAlignment alignTake(const TransitionTake& take, KeyExtreme extreme) {
  const int key = findKeyStep(take.windowSteps, extreme);
  if (key < 0) throw std::invalid_argument("alignTake: take " + take.take.name() + " has no step");
  TakeAlignment out;
  out.take = take.take;
  out.participant = take.participant;
  const Step& keyStep = take.windowSteps[static_cast<size_t>(key)];
  out.keyStepIndex = keyStep.index;
  out.keySpeedMps = keyStep.speedMps;
  out.windowFirstStep = take.windowSteps.front().index;
  out.windowLastStep = take.windowSteps.back().index;
  out.steps.reserve(take.windowSteps.size());
  for (const Step& s : take.windowSteps) {
    AlignedStep a;
    a.stepIndex = s.index;
    a.alignedIndex = s.index - keyStep.index;
    a.kept = true;
    a.speedMps = s.speedMps;
    a.durationS = s.durationS;
    a.startS = s.startS;
    a.startFrame = s.startFrame;
    a.endFrame = s.endFrame;
    a.foot = s.foot;
    a.fromRest = s.fromRest;
    a.toRest = s.toRest;
    a.edited = s.edited;
    out.steps.push_back(a);
  }
  return out;
}

int roundHalfAwayFromZero(double value) {
  return static_cast<int>(std::round(value));
}

TrimWindow meanTrimWindow(const std::vector<TakeAlignment>& takes) {
  TrimWindow w;
  if (takes.empty()) return w;
  // Per capture: the mean of its takes' counts (a mirrored copy usually aligns like its
  // original; when it does not, the capture still weighs once).
  struct Counts {
    double before = 0.0, after = 0.0;
    int takes = 0;
  };
  std::map<std::string, Counts> captures;
  for (const TakeAlignment& t : takes) {
    // Counted in aligned indices, so a window with a gap in step indices still counts the
    // steps it actually has on each side.
    Counts& c = captures[t.take.id];
    for (const AlignedStep& s : t.steps) {
      if (s.alignedIndex < 0) c.before += 1.0;
      if (s.alignedIndex > 0) c.after += 1.0;
    }
    ++c.takes;
  }
  double before = 0.0, after = 0.0;
  for (const auto& kv : captures) {
    before += kv.second.before / kv.second.takes;
    after += kv.second.after / kv.second.takes;
  }
  w.meanBefore = before / static_cast<double>(captures.size());
  w.meanAfter = after / static_cast<double>(captures.size());
  w.stepsBefore = roundHalfAwayFromZero(w.meanBefore);
  w.stepsAfter = roundHalfAwayFromZero(w.meanAfter);
  return w;
}

void applyTrim(std::vector<TakeAlignment>& takes, const TrimWindow& window) {
  for (TakeAlignment& t : takes) {
    for (AlignedStep& s : t.steps) {
      s.kept = s.alignedIndex >= -window.stepsBefore && s.alignedIndex <= window.stepsAfter;
    }
  }
}

TransitionGraph alignTransition(const std::string& origin, const std::string& target,
                                KeyExtreme extreme, const std::vector<TransitionTake>& takes) {
  TransitionGraph g;
  g.origin = origin;
  g.target = target;
  g.extreme = extreme;
  for (const TransitionTake& t : takes) {
    if (t.windowSteps.empty()) continue;
    g.takes.push_back(alignTake(t, extreme));
  }
  if (g.takes.empty()) {
    throw std::invalid_argument("transition " + origin + ">" + target + ": no take has a step");
  }
  const TrimWindow w = meanTrimWindow(g.takes);
  applyTrim(g.takes, w);
  g.stepsBefore = w.stepsBefore;
  g.stepsAfter = w.stepsAfter;
  g.meanStepsBefore = w.meanBefore;
  g.meanStepsAfter = w.meanAfter;
  g.points = computeGraphPoints(g.takes, w.stepsBefore, w.stepsAfter);
  return g;
}

}  // namespace stepgraph
