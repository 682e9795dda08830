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

}  // namespace
}  // namespace stepgraph
