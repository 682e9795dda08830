#pragma once
// A synthesised motion in the analysis' own terms, so that views and reports show it as they
// show a real take: its foot contacts as FootContacts (the flags synthesis planted, the support
// levels it followed) and its steps as Steps (foot, frames, achieved speed, action).

#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/Steps.h"
#include "stepgraph/analytics/Synthesis.h"

namespace stepgraph {

/// The result's contact flags and support levels with the foot joints found on its skeleton
/// (`names` as in the analysis options). nullopt when the flags do not cover every frame or
/// the skeleton has no recognisable feet (play it without contact marks then).
std::optional<FootContacts> synthesisContacts(const SynthesisResult& result,
                                              const FootJointNames& names = {});

/// One Step per synthesised step: index, foot, output frames and the speed achieved.
std::vector<Step> synthesisSteps(const SynthesisResult& result);
/// The action of each synthesised step (the plan's), parallel to synthesisSteps().
std::vector<std::string> synthesisStepActions(const SynthesisResult& result);

/// Where to look in the synthesised motion and what was asked of it, for measuring its quality
/// (MotionQuality.h): the seams (and the ends of a hold at rest), the steps with their wanted
/// speeds, the frames the foot lock plants, the request's end velocities.
QualityExpectations synthesisExpectations(const SynthesisResult& result);

}  // namespace stepgraph
