#pragma once
// The gait input of a skeleton take (BVH, ASF/AMC, through forward kinematics): the contacts
// and steps the step detector found, each foot's contact point (the ankle-toe midpoint, the
// point Step::lengthM measures between), the locomotion root, and the leg length of the
// skeleton's leg chains. Marker takes will get their own adapter to the same GaitInput.

#include <Eigen/Core>
#include <vector>

#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/Gait.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SourceFrames.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph {

/// Leg length of a skeleton, metres: per leg (findLegChains) the thigh and shank rest lengths
/// plus the ankle's height above the foot's lowest point (toes, end sites) in the rest pose,
/// i.e. the hip joint centre's height above the sole of a straight leg; the mean of both legs.
/// 0 when the legs are not found.
double skeletonLegLengthM(const Skeleton& skeleton, Axis upAxis);

/// The analysed frames that anomalies inside the loaded frames touch (a T-pose frame, the two
/// frames of a root teleport), widened by one file frame either side: the contacts found there
/// are not to be trusted. Anomalies in skipped or cropped frames are handled and give none.
std::vector<GaitFrameRange> anomalyGaps(const std::vector<Anomaly>& anomalies,
                                        const SourceFrames& frames);

/// The gait input of `motion` (positions = computeAllPositions(motion)) from its detected
/// steps. Throws std::invalid_argument when `steps` was not detected on this motion.
GaitInput skeletonGaitInput(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                            const TakeSteps& steps, std::vector<GaitFrameRange> gaps = {});

/// computeGait(skeletonGaitInput(...)).
TakeGait skeletonTakeGait(const Motion& motion, const std::vector<Eigen::Vector3d>& positions,
                          const TakeSteps& steps, std::vector<GaitFrameRange> gaps = {});

}  // namespace stepgraph
