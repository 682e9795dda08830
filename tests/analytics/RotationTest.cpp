#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stepgraph/analytics/Rotation.h"

namespace stepgraph {
namespace {

const AxisOrder kAllOrders[] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

// Closed-form elementary rotation matrices, written out by hand.
Eigen::Matrix3d elementary(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  switch (axis) {
    case 0:
      m << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case 1:
      m << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    default:
      m << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return m;
}

TEST(Rotation, EulerMatchesClosedFormForEveryOrder) {
  const Eigen::Vector3d angles(0.3, -0.7, 1.1);
  for (const AxisOrder& order : kAllOrders) {
    const Eigen::Matrix3d expected = elementary(order[0], angles[0]) *
                                     elementary(order[1], angles[1]) *
                                     elementary(order[2], angles[2]);
    const Eigen::Matrix3d got = eulerToQuaternion(order, angles).toRotationMatrix();
    EXPECT_TRUE(got.isApprox(expected, 1e-12)) << order[0] << order[1] << order[2];
  }
}

TEST(Rotation, QuaternionToEulerRoundTripsIncludingGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  for (const AxisOrder& order : kAllOrders) {
    for (int n = 0; n < 200; ++n) {
      Eigen::Vector3d a(angle(rng), angle(rng) * 0.5, angle(rng));
      if (n % 50 == 0) a[1] = (n % 100 == 0 ? 1 : -1) * M_PI / 2;  // exact gimbal lock
      const Eigen::Quaterniond q = eulerToQuaternion(order, a);
      const Eigen::Quaterniond back = eulerToQuaternion(order, quaternionToEuler(q, order));
      EXPECT_LT(q.angularDistance(back), 1e-9);
    }
  }
}

TEST(Rotation, ParseAxisOrder) {
  AxisOrder order{};
  ASSERT_TRUE(parseAxisOrder("ZXY", order));
  EXPECT_EQ(order, (AxisOrder{2, 0, 1}));
  EXPECT_FALSE(parseAxisOrder("XXY", order));
  EXPECT_FALSE(parseAxisOrder("XY", order));
}

// The synthesis' fast interpolation: the same as slerp within its stated 2e-6 rad, exact at
// the ends, the short way round, and a true slerp above its 3.6 degree switch.
TEST(InterpolateRotation, MatchesSlerpWithinTheStatedBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worstSmallRad = 0.0, worstLargeRad = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Quaterniond a =
        Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
    const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    // Half the trials below the switch (up to 3.5 degrees), half above (5 to 170).
    const double angleRad =
        (trial % 2 == 0 ? 3.5 * std::abs(unit(rng)) : 5.0 + 165.0 * std::abs(unit(rng))) *
        kDegToRad;
    Eigen::Quaterniond b = a * Eigen::Quaterniond(Eigen::AngleAxisd(angleRad, axis));
    if (trial % 3 == 0) b.coeffs() = -b.coeffs();  // same rotation, other hemisphere
    for (double t : {0.0, 0.1, 0.21, 0.5, 0.79, 1.0}) {
      const Eigen::Quaterniond fast = interpolateRotation(a, b, t);
      EXPECT_NEAR(fast.norm(), 1.0, 1e-12);
      const double errorRad = fast.angularDistance(a.slerp(t, b));
      (trial % 2 == 0 ? worstSmallRad : worstLargeRad) =
          std::max(trial % 2 == 0 ? worstSmallRad : worstLargeRad, errorRad);
    }
    EXPECT_LT(interpolateRotation(a, b, 0.0).angularDistance(a), 1e-7);
    EXPECT_LT(interpolateRotation(a, b, 1.0).angularDistance(b), 1e-7);
  }
  EXPECT_LT(worstSmallRad, 2e-6);
  EXPECT_LT(worstLargeRad, 1e-7);
}

}  // namespace
}  // namespace stepgraph
