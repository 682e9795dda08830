#pragma once
// Euler angles in any of the six Tait-Bryan orders, to and from quaternions.
// Convention (BVH's): channels listed "Z Y X" mean R = Rz * Ry * Rx applied to column vectors,
// i.e. intrinsic rotations in the listed order.

#include <Eigen/Geometry>
#include <array>
#include <string_view>

namespace stepgraph {

/// Axis indices (0 = X, 1 = Y, 2 = Z) in application order, e.g. {2, 1, 0} for ZYX.
using AxisOrder = std::array<int, 3>;

/// Quaternion for angles (radians) about axes[0], axes[1], axes[2], composed left to right.
Eigen::Quaterniond eulerToQuaternion(const AxisOrder& axes, const Eigen::Vector3d& anglesRad);

/// Inverse of eulerToQuaternion for a Tait-Bryan order (all three axes distinct).
/// Robust at gimbal lock: the returned angles reproduce the rotation exactly.
Eigen::Vector3d quaternionToEuler(const Eigen::Quaterniond& q, const AxisOrder& axes);

/// Rotation about one principal axis (0, 1, 2) by angleRad.
Eigen::Quaterniond axisRotation(int axis, double angleRad);

/// Slerp from a (t = 0) to b (t = 1), the short way round. Below 3.6 degrees between the two
/// rotations it normalises the linear blend instead (nlerp): the difference from a true slerp
/// is then under 2e-6 rad (0.0001 degrees), and it saves the acos and two sines that dominate
/// synthesis time (adjacent 60 fps frames almost always fall below it).
Eigen::Quaterniond interpolateRotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                       double t);

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kRadToDeg = 57.29577951308232;

/// "XYZ" -> {0,1,2}; returns false for anything but a permutation of X, Y, Z.
bool parseAxisOrder(std::string_view text, AxisOrder& out);

}  // namespace stepgraph
