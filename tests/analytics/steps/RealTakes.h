#pragma once
// Loading the shared real takes for step tests: anomalous leading frames skipped (the CMU BVH
// T-pose, 07_12's teleporting frame), resampled to 60 fps as the paper's analysis does.

#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph::test {

constexpr double kAnalysisFrameTimeS = 1.0 / 60.0;

/// Loads `file` (relative to mocapDir()), drops the frames suggestedSkipFrames() names and
/// resamples to 60 fps. Throws what the reader throws.
Motion loadPreparedTake(const std::string& file);

/// Alternation: the fraction of steps whose end strike is by the other foot.
double alternationRatio(const std::vector<Step>& steps);

/// Cadence (steps/s) estimated independently of the contact detector: twice the inverse of
/// the stride period, the first autocorrelation peak of the ankle's height between 0.4 s
/// and 3 s. 0 when the take holds fewer than two strides.
double autocorrelationCadence(const Motion& motion, int ankleJoint);

/// One line of figures for a take (for diagnosable failures).
std::string takeSummary(const std::string& file, const TakeSteps& steps);

/// Takes of the manifest whose actions are exactly one of `actions`.
std::vector<ManifestTake> takesWithActions(const std::vector<std::string>& actions);

}  // namespace stepgraph::test
