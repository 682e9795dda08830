#pragma once
// Quality metrics of a synthesised motion:
//   velocity    per step, the achieved mean horizontal root speed against the wanted one;
//   skating     per contact, how far the planted foot's pivot (ankle while the heel is down,
//               toe after heel-off; IkFootLock.h) travels on the ground, in cm;
//   seams       the largest frame-to-frame jump in joint angular velocity at the seams against
//               the largest (and 95th percentile) jump inside the clips, in rad/s (body joints:
//               hands, fingers and thumbs are left out, their capture noise would decide both
//               maxima); the same for
//               the root's linear velocity (m/s) and its largest frame-to-frame displacement;
//   penetration how far the lowest foot joint (ankle or toe) goes below the support level (the
//               planted height of the lowest foot joint, as the contact detector defines the
//               floor), in cm.

#include <optional>
#include <vector>

#include "stepgraph/analytics/IkFootLock.h"
#include "stepgraph/analytics/IkLeg.h"
#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

struct ContactSlide {
  Foot foot = Foot::Left;
  int firstFrame = 0, lastFrame = 0;
  double slideCm = 0.0;
};

struct QualityMetrics {
  std::vector<double> stepAchievedMps, stepErrorMps;  ///< error = achieved - wanted
  double velocityRmseMps = 0.0, velocityMaxErrorMps = 0.0;

  std::vector<ContactSlide> contacts;
  double meanSlideCm = 0.0, maxSlideCm = 0.0;

  double seamAngularJumpRadPs = 0.0;      ///< max over joints and seam windows
  double interiorAngularJumpRadPs = 0.0;  ///< max over joints, frames away from seams
  double interiorAngularJumpP95RadPs = 0.0;
  double seamRootJumpMps = 0.0, interiorRootJumpMps = 0.0;  ///< root velocity change per frame
  double maxRootStepM = 0.0;  ///< largest frame-to-frame root displacement anywhere

  double penetrationMaxCm = 0.0;
  double penetrationFrameRatio = 0.0;  ///< frames with the foot more than 1 cm below ground

  bool finite = true;  ///< no NaN or Inf in the motion
};

struct MetricsInput {
  const Motion* motion = nullptr;
  std::vector<int> pelvis{0};
  std::optional<LegChains> legs;
  std::vector<unsigned char> leftContact, rightContact;
  std::vector<int> stepStartFrames;  ///< steps + 1 entries
  std::vector<double> wantedMps;     ///< per step
  std::vector<int> seamFrames;
  std::vector<int> seamHalfWindows;
  std::vector<double> supportLevelM;  ///< per frame ground for penetration; empty = 0
};

QualityMetrics computeQualityMetrics(const MetricsInput& input);

/// Skating only (used for the before/after-IK comparison).
std::vector<ContactSlide> measureContactSlides(const Motion& motion, const LegChains& legs,
                                               const std::vector<unsigned char>& leftContact,
                                               const std::vector<unsigned char>& rightContact);
/// Same, with the motion's FK positions already computed (computeAllPositions).
std::vector<ContactSlide> measureContactSlides(const Motion& motion,
                                               const std::vector<Eigen::Vector3d>& positions,
                                               const LegChains& legs,
                                               const std::vector<unsigned char>& leftContact,
                                               const std::vector<unsigned char>& rightContact);

}  // namespace stepgraph
