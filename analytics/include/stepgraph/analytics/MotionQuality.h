#pragma once
// The quality of a motion as a motion expert would judge it, measured on the motion alone (for a
// synthesis: on its BVH as written and read back, contacts re-detected by the project's own
// detector). Nothing here reads the plan that produced the motion; what it is told about the
// motion (QualityExpectations) says only where to look (seams, steps, the frames a foot is
// meant to be planted) and what was asked (the velocities), never what was found.
//
//   flights     every stretch with neither foot in contact (the detector's flight phases), its
//               duration and the gravity of a least-squares parabola through the root height
//               over it (a real flight of the pelvis falls at 8-11 m/s^2);
//   heading     the pelvis's forward direction (perpendicular to the hip line, on the ground),
//               smoothed over a stride: how far it wanders over the motion (drift), how far the
//               direction of travel wanders (path turn), and the largest angle between where the
//               pelvis faces and where it travels;
//   seams       per seam, the largest acceleration of any body joint relative to the root within
//               a few frames of it, over the 99th percentile of the same over the motion's interior
//               frames (1 = as rough as the motion itself); the same for jerk. Hands, fingers
//               and toes are left out: their captured rotations flick and would decide both;
//   knees       flexion (0 = straight) per leg: its range, and its minimum while the foot is
//   planted; foot lock   per frame a foot is meant to be planted, how far its pivot (ankle while
//   the heel
//               is down, toe after heel-off) is from where it was planted: a miss above 1 cm;
//   skating     per re-detected contact, how far the pivot slides (cm);
//   steps       per intended step, the wanted speed against the speed of the re-detected step
//               that overlaps it most (the step detector's own measure);
//   ends        the root's speed over the first and last 0.3 s, and whether both feet are down.

#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/MetricsSynthesis.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph {

/// Where to look and what was asked: read from the synthesis report, never its measurements.
struct QualityExpectations {
  /// Frames where two pieces of motion meet (step seams, the ends of a hold at rest).
  std::vector<int> seamFrames;
  struct IntendedStep {
    int startFrame = 0, endFrame = 0;  ///< [start, end) in the motion's frames
    double wantedMps = 0.0;
  };
  std::vector<IntendedStep> steps;
  /// Frames where a foot is meant to be planted (the foot lock's spans). Empty: the re-detected
  /// contacts are used.
  std::vector<PlantSpan> plantedSpans;
  std::optional<double> vFromMps, vToMps;  ///< the request's end velocities
  bool restAtStart = false, restAtEnd = false;
};

struct QualityOptions {
  StepConfig steps;         ///< the detector the contacts are re-detected with
  double endWindowS = 0.3;  ///< the ends' window
  /// Heading and travel are smoothed over this window: about a stride, so that the pelvis's own
  /// yaw swing (5-10 degrees each way in a walk) averages out.
  double headingWindowS = 1.0;
  /// Travel direction only counts where the root moves at least this fast over the window.
  double travelMinMps = 0.3;
  int seamFrames = 2;  ///< frames either side of a seam that belong to it
  /// Shorter flights get no gravity. The detector's contacts begin and end within a frame or
  /// two of the real ones, and those frames are a large share of a short flight: real CMU
  /// flights of up to 9 frames at 60 fps fit anywhere from 0 to 16 m/s^2 by the root's
  /// parabola, those of 10 frames (0.16 s) or more 8-11 m/s^2 (37 of 37 in cmu_bvh).
  double minFlightFitS = 0.16;
  /// Left out of the fit at either end of a flight (one frame at 60 fps).
  double flightTrimS = 1.0 / 60.0;
  double lockToleranceM = 0.01;  ///< a planted pivot further than this from its plant is a miss
};

struct FlightQuality {
  int firstFrame = 0, lastFrame = 0;  ///< inclusive: frames with neither foot in contact
  double durationS = 0.0;             ///< (last - first + 1) frames
  std::optional<double> gravityMps2;  ///< -2 x the parabola's quadratic term
  double fitRmsM = 0.0;               ///< residual of the parabola
};

struct SeamQuality {
  int frame = 0;
  double accelerationMps2 = 0.0;   ///< largest body-joint acceleration relative to the root
  double accelerationRatio = 0.0;  ///< over the interior's 99th percentile
  double jerkMps3 = 0.0;
  double jerkRatio = 0.0;
  std::string joint;  ///< the joint of the largest acceleration
};

struct KneeQuality {
  double minFlexionDeg = 0.0, maxFlexionDeg = 0.0;
  double minPlantedFlexionDeg = 0.0;  ///< while the foot is planted (NaN-free: 180 when never)
};

struct LockMiss {
  Foot foot = Foot::Left;
  int frame = 0;
  double deviationCm = 0.0;
};

struct LockQuality {
  bool fromRedetectedContacts = false;  ///< no planted spans were given
  int plantedFrames = 0;
  int missedFrames = 0;
  double maxDeviationCm = 0.0;
  std::vector<LockMiss> misses;
};

struct StepSpeedQuality {
  int index = 0;
  int startFrame = 0, endFrame = 0;  ///< the intended step
  double wantedMps = 0.0;
  double achievedMps = 0.0;
  /// The achieved speed is the re-detected step's (overlapping at least half the intended
  /// step); false: no such step, the root's speed over the intended frames instead.
  bool redetected = false;
  int redetectedStart = -1, redetectedEnd = -1;
};

struct EndQuality {
  double windowS = 0.0;
  double meanSpeedMps = 0.0;  ///< horizontal root path length / window time
  double maxSpeedMps = 0.0;   ///< fastest frame-to-frame horizontal root speed in the window
  bool bothFeetDown = false;  ///< every frame of the window has both feet in contact
};

struct MotionQuality {
  int frames = 0;
  double frameTimeS = 0.0;
  int rootJoint = 0;
  std::vector<FlightQuality> flights;
  double headingDriftDeg = 0.0;       ///< range of the smoothed pelvis heading
  double pathTurnDeg = 0.0;           ///< range of the smoothed travel direction
  double maxFacingVsTravelDeg = 0.0;  ///< largest angle between facing and travel
  double interiorAccelerationP99Mps2 = 0.0, interiorJerkP99Mps3 = 0.0;
  std::vector<SeamQuality> seams;
  double maxSeamAccelerationRatio = 0.0, maxSeamJerkRatio = 0.0;
  KneeQuality leftKnee, rightKnee;
  LockQuality lock;
  std::vector<ContactSlide> skating;  ///< per re-detected contact
  double meanSkatingCm = 0.0, maxSkatingCm = 0.0;
  std::vector<StepSpeedQuality> steps;
  int redetectedSteps = 0;
  EndQuality start, end;
  std::vector<std::string> warnings;

  double minKneeFlexionDeg() const;
  double minPlantedKneeFlexionDeg() const;
  std::optional<double> minFlightGravityMps2() const;
  std::optional<double> maxFlightGravityMps2() const;
};

/// Throws std::invalid_argument for a motion without frames or feet the detector can find.
MotionQuality measureMotionQuality(const Motion& motion, const QualityExpectations& expectations,
                                   const QualityOptions& options = {});

/// The gravity of the parabola h(t) = a + b t + c t^2 fitted to `heightsM` sampled every
/// `frameTimeS` (-2c), with the fit's RMS residual; nullopt for fewer than 3 samples.
std::optional<double> fitFlightGravityMps2(const std::vector<double>& heightsM, double frameTimeS,
                                           double* rmsM = nullptr);

/// Knee flexion in degrees (0 = straight): the angle between the thigh (hip to knee) and the
/// shank (knee to ankle).
double kneeFlexionDeg(const Eigen::Vector3d& hipM, const Eigen::Vector3d& kneeM,
                      const Eigen::Vector3d& ankleM);

/// The pelvis's facing direction on the ground (radians, GroundAxes' yaw): perpendicular to the
/// line from the right to the left hip joint.
double hipLineHeadingRad(const Eigen::Vector3d& leftHipM, const Eigen::Vector3d& rightHipM,
                         Axis upAxis);

}  // namespace stepgraph
