#include "stepgraph/analytics/Rotation.h"

#include <algorithm>
#include <cmath>

namespace stepgraph {

Eigen::Quaterniond interpolateRotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                       double t) {
  double d = a.dot(b);
  const double sign = d < 0.0 ? -1.0 : 1.0;
  d *= sign;
  // cos(half angle) > 0.9995 <=> the rotations differ by less than 3.6 degrees.
  if (d > 0.9995) {
    Eigen::Quaterniond q(a.coeffs() * (1.0 - t) + b.coeffs() * (sign * t));
    q.normalize();
    return q;
  }
  const double theta = std::acos(std::min(d, 1.0));
  const double s = 1.0 / std::sin(theta);
  const double wa = std::sin((1.0 - t) * theta) * s;
  const double wb = std::sin(t * theta) * s * sign;
  return Eigen::Quaterniond(a.coeffs() * wa + b.coeffs() * wb);
}

Eigen::Quaterniond axisRotation(int axis, double angleRad) {
  const double half = 0.5 * angleRad;
  const double s = std::sin(half);
  Eigen::Quaterniond q(std::cos(half), 0.0, 0.0, 0.0);
  q.coeffs()[axis] = s;  // coeffs() is (x, y, z, w)
  return q;
}

Eigen::Quaterniond eulerToQuaternion(const AxisOrder& axes, const Eigen::Vector3d& anglesRad) {
  return axisRotation(axes[0], anglesRad[0]) * axisRotation(axes[1], anglesRad[1]) *
         axisRotation(axes[2], anglesRad[2]);
}

Eigen::Vector3d quaternionToEuler(const Eigen::Quaterniond& q, const AxisOrder& axes) {
  // R = Ri(a) Rj(b) Rk(c). With s = +1 for cyclic (i, j, k) and -1 otherwise:
  //   sin b = s R(i,k),  tan a = -s R(j,k) / R(k,k),  tan c = -s R(i,j) / R(i,i).
  // atan2 with the full cosine keeps b precise near +-90 degrees (asin would not).
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const int i = axes[0], j = axes[1], k = axes[2];
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double cosB = std::hypot(r(i, i), r(i, j));
  const double b = std::atan2(s * r(i, k), cosB);
  double a = 0.0, c = 0.0;
  if (cosB > 1e-12) {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  } else {
    // Gimbal lock: only a + c (or a - c) is defined. Put it all in a, with c = 0, so that
    // R = Ri(a) Rj(b) and R e_j = Ri(a) e_j.
    a = std::atan2(s * r(k, j), r(j, j));
  }
  return {a, b, c};
}

bool parseAxisOrder(std::string_view text, AxisOrder& out) {
  if (text.size() != 3) return false;
  bool seen[3] = {false, false, false};
  for (size_t n = 0; n < 3; ++n) {
    const char ch = static_cast<char>(std::toupper(static_cast<unsigned char>(text[n])));
    if (ch < 'X' || ch > 'Z') return false;
    const int axis = ch - 'X';
    if (seen[axis]) return false;
    seen[axis] = true;
    out[n] = axis;
  }
  return true;
}

}  // namespace stepgraph
