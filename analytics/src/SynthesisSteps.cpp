#include "stepgraph/analytics/SynthesisSteps.h"

#include <algorithm>

namespace stepgraph {

std::optional<FootContacts> synthesisContacts(const SynthesisResult& result,
                                              const FootJointNames& names) {
  const size_t frames = static_cast<size_t>(result.motion.frameCount());
  if (frames == 0 || result.leftContact.size() != frames || result.rightContact.size() != frames)
    return std::nullopt;
  FootJoints feet;
  try {
    feet = findFootJoints(result.motion.skeleton(), names);
  } catch (const FootJointError&) {
    return std::nullopt;  // no recognisable feet
  }
  FootContacts contacts;
  contacts.left = result.leftContact;
  contacts.right = result.rightContact;
  contacts.leftAnkle = feet.leftAnkle, contacts.leftToe = feet.leftToe;
  contacts.rightAnkle = feet.rightAnkle, contacts.rightToe = feet.rightToe;
  if (result.supportLevelM.size() == frames) {
    contacts.supportHeightM = result.supportLevelM;
    // The lowest level the feet stood on is the floor (a stair take never returns to it).
    contacts.floorHeightM =
        *std::min_element(result.supportLevelM.begin(), result.supportLevelM.end());
  }
  return contacts;
}

std::vector<Step> synthesisSteps(const SynthesisResult& result) {
  std::vector<Step> steps;
  steps.reserve(result.steps.size());
  for (size_t i = 0; i < result.steps.size(); ++i) {
    const SynthesizedStep& s = result.steps[i];
    Step step;
    step.index = static_cast<int>(i);
    step.foot = s.plan.foot;
    step.startFrame = s.startFrame;
    step.endFrame = s.endFrame;
    step.speedMps = s.achievedMps;
    steps.push_back(step);
  }
  return steps;
}

std::vector<std::string> synthesisStepActions(const SynthesisResult& result) {
  std::vector<std::string> actions;
  actions.reserve(result.steps.size());
  for (const SynthesizedStep& s : result.steps) actions.push_back(s.plan.action);
  return actions;
}

QualityExpectations synthesisExpectations(const SynthesisResult& result) {
  QualityExpectations e;
  e.seamFrames = result.seamFrames;
  if (!result.steps.empty()) {
    if (result.leadHoldFrames > 0) e.seamFrames.push_back(result.steps.front().startFrame);
    if (result.tailHoldFrames > 0) e.seamFrames.push_back(result.steps.back().endFrame);
    e.restAtStart = result.restAtStart;
    e.restAtEnd = result.restAtEnd;
  }
  std::sort(e.seamFrames.begin(), e.seamFrames.end());
  for (const SynthesizedStep& s : result.steps)
    e.steps.push_back({s.startFrame, s.endFrame, s.plan.wantedMps});
  for (const PlantSpan& s : plantSpans(result.leftContact, Foot::Left)) e.plantedSpans.push_back(s);
  for (const PlantSpan& s : plantSpans(result.rightContact, Foot::Right))
    e.plantedSpans.push_back(s);
  e.vFromMps = result.request.vFromMps;
  e.vToMps = result.request.vToMps;
  return e;
}

}  // namespace stepgraph
