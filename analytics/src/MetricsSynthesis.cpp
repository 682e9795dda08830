#include "stepgraph/analytics/MetricsSynthesis.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "stepgraph/analytics/BlendStep.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

namespace {

// Angular velocity (rad/s) of a local rotation between two frames, as a rotation vector:
// 2 atan2(|v|, w) v / |v| / dt for d = a^-1 b = (w, v), taken the short way round. Cheaper than
// an AngleAxis (one atan2, no acos), and exact for small angles.
Eigen::Vector3d angularVelocity(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                double dt) {
  Eigen::Quaterniond d = a.conjugate() * b;
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const Eigen::Vector3d v = d.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v / dt;
  return v * (2.0 * std::atan2(s, d.w()) / (s * dt));
}

// Hands, fingers and thumbs are left out of the seam comparison: their captured rotations are
// noisy (CMU thumbs spin by 100+ rad/s^2 inside a clip) and would decide both maxima.
bool isBodyJoint(const Joint& joint) {
  if (joint.isEndSite) return false;
  std::string n = joint.name;
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* part : {"thumb", "finger", "index", "hand"}) {
    if (n.find(part) != std::string::npos) return false;
  }
  return true;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const size_t at = std::min(values.size() - 1, static_cast<size_t>(p * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at), values.end());
  return values[at];
}

}  // namespace

std::vector<ContactSlide> measureContactSlides(const Motion& motion, const LegChains& legs,
                                               const std::vector<unsigned char>& leftContact,
                                               const std::vector<unsigned char>& rightContact) {
  return measureContactSlides(motion, computeAllPositions(motion), legs, leftContact, rightContact);
}

std::vector<ContactSlide> measureContactSlides(const Motion& motion,
                                               const std::vector<Eigen::Vector3d>& positions,
                                               const LegChains& legs,
                                               const std::vector<unsigned char>& leftContact,
                                               const std::vector<unsigned char>& rightContact) {
  std::vector<ContactSlide> slides;
  const int joints = motion.jointCount();
  const int up = static_cast<int>(motion.upAxis());
  auto at = [&](int f, int j) -> const Eigen::Vector3d& {
    return positions[static_cast<size_t>(f) * static_cast<size_t>(joints) + static_cast<size_t>(j)];
  };
  for (Foot foot : {Foot::Left, Foot::Right}) {
    const auto& flags = foot == Foot::Left ? leftContact : rightContact;
    if (static_cast<int>(flags.size()) != motion.frameCount()) continue;
    const LegChain& leg = legs[foot];
    for (const PlantSpan& interval : plantSpans(flags, foot)) {
      const std::vector<int> pivots = contactPivots(positions, joints, leg, interval, up);
      double pathM = 0.0;
      for (int f = interval.firstFrame + 1; f <= interval.lastFrame; ++f) {
        const int p = pivots[static_cast<size_t>(f - interval.firstFrame)];
        Eigen::Vector3d d = at(f, p) - at(f - 1, p);
        d[up] = 0.0;
        pathM += d.norm();
      }
      slides.push_back({foot, interval.firstFrame, interval.lastFrame, 100.0 * pathM});
    }
  }
  std::sort(slides.begin(), slides.end(), [](const ContactSlide& a, const ContactSlide& b) {
    return a.firstFrame < b.firstFrame;
  });
  return slides;
}

QualityMetrics computeQualityMetrics(const MetricsInput& input) {
  QualityMetrics m;
  if (!input.motion || input.motion->frameCount() < 2) return m;
  const Motion& motion = *input.motion;
  const GroundAxes axes(motion.upAxis());
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  const double dt = motion.frameTimeS();

  for (int f = 0; f < frames && m.finite; ++f) {
    for (int j = 0; j < joints; ++j) {
      if (!motion.localTranslationM(f, j).allFinite() ||
          !motion.localRotation(f, j).coeffs().allFinite()) {
        m.finite = false;
        break;
      }
    }
  }
  if (!m.finite) return m;

  // Velocity per step.
  const size_t steps = input.stepStartFrames.size() > 0 ? input.stepStartFrames.size() - 1 : 0;
  double sumSq = 0.0;
  for (size_t s = 0; s < steps; ++s) {
    const double achieved = horizontalSpeedMps(motion, input.pelvis, input.stepStartFrames[s],
                                               input.stepStartFrames[s + 1], axes);
    const double wanted = s < input.wantedMps.size() ? input.wantedMps[s] : achieved;
    m.stepAchievedMps.push_back(achieved);
    m.stepErrorMps.push_back(achieved - wanted);
    sumSq += (achieved - wanted) * (achieved - wanted);
    m.velocityMaxErrorMps = std::max(m.velocityMaxErrorMps, std::abs(achieved - wanted));
  }
  if (steps > 0) m.velocityRmseMps = std::sqrt(sumSq / static_cast<double>(steps));

  // Seams: frames within a seam's window (plus one frame of velocity support) count as seam.
  std::vector<unsigned char> nearSeam(static_cast<size_t>(frames), 0);
  for (size_t s = 0; s < input.seamFrames.size(); ++s) {
    const int h = s < input.seamHalfWindows.size() ? input.seamHalfWindows[s] : 0;
    for (int f = input.seamFrames[s] - h - 1; f <= input.seamFrames[s] + h + 1; ++f) {
      if (f >= 0 && f < frames) nearSeam[static_cast<size_t>(f)] = 1;
    }
  }
  std::vector<Eigen::Vector3d> rootPositions(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    Eigen::Quaterniond q;
    chainPose(motion, f, input.pelvis, rootPositions[static_cast<size_t>(f)], q);
  }
  std::vector<double> interiorJumps;
  std::vector<bool> animated(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j)
    animated[static_cast<size_t>(j)] = isBodyJoint(motion.skeleton().joint(j));
  // Angular velocity of every body joint over every frame interval, computed once.
  std::vector<int> body;
  for (int j = 0; j < joints; ++j) {
    if (animated[static_cast<size_t>(j)]) body.push_back(j);
  }
  const size_t nb = body.size();
  std::vector<Eigen::Vector3d> omega(static_cast<size_t>(frames - 1) * nb);
  for (int f = 0; f + 1 < frames; ++f) {
    for (size_t b = 0; b < nb; ++b) {
      omega[static_cast<size_t>(f) * nb + b] = angularVelocity(
          motion.localRotation(f, body[b]), motion.localRotation(f + 1, body[b]), dt);
    }
  }
  for (int f = 1; f + 1 < frames; ++f) {
    double jump = 0.0;
    for (size_t b = 0; b < nb; ++b) {
      jump = std::max(jump, (omega[static_cast<size_t>(f) * nb + b] -
                             omega[static_cast<size_t>(f - 1) * nb + b])
                                .squaredNorm());
    }
    jump = std::sqrt(jump);
    const Eigen::Vector3d v0 =
        (rootPositions[static_cast<size_t>(f)] - rootPositions[static_cast<size_t>(f - 1)]) / dt;
    const Eigen::Vector3d v1 =
        (rootPositions[static_cast<size_t>(f + 1)] - rootPositions[static_cast<size_t>(f)]) / dt;
    const double rootJump = (v1 - v0).norm();
    if (nearSeam[static_cast<size_t>(f)]) {
      m.seamAngularJumpRadPs = std::max(m.seamAngularJumpRadPs, jump);
      m.seamRootJumpMps = std::max(m.seamRootJumpMps, rootJump);
    } else {
      m.interiorAngularJumpRadPs = std::max(m.interiorAngularJumpRadPs, jump);
      m.interiorRootJumpMps = std::max(m.interiorRootJumpMps, rootJump);
      interiorJumps.push_back(jump);
    }
  }
  m.interiorAngularJumpP95RadPs = percentile(interiorJumps, 0.95);
  for (int f = 1; f < frames; ++f) {
    m.maxRootStepM = std::max(
        m.maxRootStepM,
        (rootPositions[static_cast<size_t>(f)] - rootPositions[static_cast<size_t>(f - 1)]).norm());
  }

  if (input.legs) {
    const std::vector<Eigen::Vector3d> positions = computeAllPositions(motion);
    m.contacts =
        measureContactSlides(motion, positions, *input.legs, input.leftContact, input.rightContact);
    double sum = 0.0;
    for (const ContactSlide& c : m.contacts) {
      sum += c.slideCm;
      m.maxSlideCm = std::max(m.maxSlideCm, c.slideCm);
    }
    if (!m.contacts.empty()) m.meanSlideCm = sum / static_cast<double>(m.contacts.size());

    // Penetration: the lowest foot point of either foot against the support level.
    int below = 0;
    for (int f = 0; f < frames; ++f) {
      const double ground = input.supportLevelM.empty()
                                ? 0.0
                                : input.supportLevelM[static_cast<size_t>(std::min(
                                      f, static_cast<int>(input.supportLevelM.size()) - 1))];
      double lowest = std::numeric_limits<double>::max();
      // Ankle and toe joints: the support level is the planted height of the lowest foot
      // joint (the contact detector's floor), so end sites would read as penetration.
      for (const LegChain* leg : {&input.legs->left, &input.legs->right}) {
        for (int j : {leg->ankle, leg->toe}) {
          if (j < 0) continue;
          lowest = std::min(lowest, positions[static_cast<size_t>(f) * static_cast<size_t>(joints) +
                                              static_cast<size_t>(j)][axes.up]);
        }
      }
      const double depthCm = 100.0 * (ground - lowest);
      m.penetrationMaxCm = std::max(m.penetrationMaxCm, depthCm);
      if (depthCm > 1.0) ++below;
    }
    m.penetrationFrameRatio = static_cast<double>(below) / frames;
  }
  return m;
}

}  // namespace stepgraph
