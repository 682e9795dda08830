// The small measures MotionQuality is built from: the flight parabola, knee flexion, the hip-line
// heading.
#include <Eigen/Dense>
#include <cmath>

#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/SynthesisFrames.h"

namespace stepgraph {

std::optional<double> fitFlightGravityMps2(const std::vector<double>& heightsM, double frameTimeS,
                                           double* rmsM) {
  const int n = static_cast<int>(heightsM.size());
  if (n < 3 || !(frameTimeS > 0.0)) return std::nullopt;
  // Least squares in centred time (better conditioned than seconds from the first sample).
  const double mid = 0.5 * (n - 1);
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) {
    const double t = (i - mid) * frameTimeS;
    a(i, 0) = 1.0;
    a(i, 1) = t;
    a(i, 2) = t * t;
    h(i) = heightsM[static_cast<size_t>(i)];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(h);
  if (rmsM) *rmsM = std::sqrt((a * c - h).squaredNorm() / n);
  return -2.0 * c(2);
}

double kneeFlexionDeg(const Eigen::Vector3d& hipM, const Eigen::Vector3d& kneeM,
                      const Eigen::Vector3d& ankleM) {
  const Eigen::Vector3d thigh = kneeM - hipM, shank = ankleM - kneeM;
  if (thigh.norm() < 1e-9 || shank.norm() < 1e-9) return 0.0;
  const double c = std::clamp(thigh.normalized().dot(shank.normalized()), -1.0, 1.0);
  return std::acos(c) * kRadToDeg;
}

double hipLineHeadingRad(const Eigen::Vector3d& leftHipM, const Eigen::Vector3d& rightHipM,
                         Axis upAxis) {
  const GroundAxes axes(upAxis);
  // Left to the right of forward: forward = left x up (for +Y up and +Z forward, left is +X).
  const Eigen::Vector3d forward = (leftHipM - rightHipM).cross(Eigen::Vector3d::Unit(axes.up));
  return std::atan2(forward[axes.lateral], forward[axes.forward]);
}

}  // namespace stepgraph
