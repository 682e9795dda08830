// The up-axis detector on point tracks (as a marker reader would hand them over) and the exact
// turn between file and model axes.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/UpAxis.h"

namespace stepgraph {
namespace {

const UpDirection kAll[] = {{Axis::X, false}, {Axis::X, true},  {Axis::Y, false},
                            {Axis::Y, true},  {Axis::Z, false}, {Axis::Z, true}};

Eigen::Vector3d unit(const UpDirection& up) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[static_cast<int>(up.axis)] = up.negative ? -1.0 : 1.0;
  return v;
}

// A walker in any axes: feet near the floor and swinging along `forward`, the pelvis 0.95 m and
// the head 1.6 m above them, leaning `leanDeg` forward, with marker noise.
UpAxisTracks walker(const UpDirection& up, double leanDeg = 5.0, int frames = 240,
                    double noiseM = 0.005, bool withHead = true) {
  const Eigen::Vector3d u = unit(up);
  // Any horizontal axis will do as forward; lateral completes the frame.
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  forward[(static_cast<int>(up.axis) + 1) % 3] = 1.0;
  const Eigen::Vector3d lateral = u.cross(forward);
  const double lean = leanDeg * M_PI / 180.0;
  const Eigen::Vector3d body = std::cos(lean) * u + std::sin(lean) * forward;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noiseM);
  auto jitter = [&] { return Eigen::Vector3d(noise(rng), noise(rng), noise(rng)); };
  UpAxisTracks t;
  for (int f = 0; f < frames; ++f) {
    const double s = f / 60.0, phase = 2.0 * M_PI * s;
    const Eigen::Vector3d base = 1.3 * s * forward;
    const Eigen::Vector3d left = base + 0.1 * lateral + 0.3 * std::sin(phase) * forward +
                                 0.1 * std::max(0.0, std::sin(phase)) * u;
    const Eigen::Vector3d right = base - 0.1 * lateral - 0.3 * std::sin(phase) * forward +
                                  0.1 * std::max(0.0, -std::sin(phase)) * u;
    t.leftFoot.push_back(left + jitter());
    t.rightFoot.push_back(right + jitter());
    t.root.push_back(base + 0.95 * body + jitter());
    if (withHead) t.top.push_back(base + 1.6 * body + jitter());
  }
  return t;
}

TEST(UpAxis, NamesAndParsing) {
  for (const UpDirection& up : kAll) EXPECT_EQ(parseUpDirection(upDirectionName(up)), up);
  EXPECT_EQ(parseUpDirection("z"), (UpDirection{Axis::Z, false}));
  EXPECT_EQ(parseUpDirection("-Y"), (UpDirection{Axis::Y, true}));
  EXPECT_EQ(parseUpDirection("+x"), (UpDirection{Axis::X, false}));
  EXPECT_FALSE(parseUpDirection(""));
  EXPECT_FALSE(parseUpDirection("up"));
  EXPECT_FALSE(parseUpDirection("--z"));
  EXPECT_FALSE(parseUpDirection("w"));
}

TEST(UpAxis, TheTurnTakesEveryUpAxisToPlusYAndBackExactly) {
  const Eigen::Vector3d v(0.125, -2.5, 7.75);
  for (const UpDirection& up : kAll) {
    SCOPED_TRACE(upDirectionName(up));
    EXPECT_TRUE(toModelAxes(unit(up), up).isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_EQ(toFileAxes(toModelAxes(v, up), up), v);
    // A proper rotation: handedness is kept (left stays left).
    const Eigen::Vector3d x = toModelAxes(Eigen::Vector3d::UnitX(), up);
    const Eigen::Vector3d y = toModelAxes(Eigen::Vector3d::UnitY(), up);
    const Eigen::Vector3d z = toModelAxes(Eigen::Vector3d::UnitZ(), up);
    EXPECT_DOUBLE_EQ(x.cross(y).dot(z), 1.0);
  }
}

TEST(UpAxis, TurningAMotionKeepsItsWorldPositionsTurned) {
  Skeleton skeleton;
  skeleton.addJoint({"Hips", -1, {0, 0, 0}, {Channel::Xposition}, false});
  skeleton.addJoint({"Leg", 0, {0.1, -0.4, 0.05}, {Channel::Zrotation}, false});
  skeleton.addJoint({"Foot", 1, {0.02, -0.45, 0.1}, {}, true});
  Motion m(skeleton, 0.01, 2);
  m.setLocalTranslationM(1, 0, Eigen::Vector3d{0.3, 0.9, -0.2});
  m.setLocalRotation(
      1, 0, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
  m.setLocalRotation(
      1, 1, Eigen::Quaterniond(Eigen::AngleAxisd(-0.4, Eigen::Vector3d(3, -1, 2).normalized())));
  const auto before = computeAllPositions(m);
  for (const UpDirection& up : kAll) {
    SCOPED_TRACE(upDirectionName(up));
    Motion turned = m;
    turnToModelAxes(turned, up);
    EXPECT_EQ(turned.source().fileUp, up);
    const auto after = computeAllPositions(turned);
    for (size_t i = 0; i < before.size(); ++i)
      EXPECT_LT((after[i] - toModelAxes(before[i], up)).norm(), 1e-15);
    const Motion back = inFileAxes(turned);
    EXPECT_EQ(back.source().fileUp, UpDirection{});
    for (int j = 0; j < m.jointCount(); ++j) {
      EXPECT_EQ(back.localRotation(1, j).coeffs(), m.localRotation(1, j).coeffs());
      EXPECT_EQ(back.localTranslationM(1, j), m.localTranslationM(1, j));
      EXPECT_EQ(back.skeleton().joint(j).restOffsetM, m.skeleton().joint(j).restOffsetM);
    }
  }
}

TEST(UpAxis, AWalkerIsFoundUprightInEveryAxis) {
  for (const UpDirection& up : kAll) {
    SCOPED_TRACE(upDirectionName(up));
    const UpAxisEstimate e = detectUpAxis(walker(up));
    EXPECT_TRUE(e.sure) << e.reason;
    EXPECT_EQ(e.up, up) << e.reason;
    EXPECT_GT(e.extensionCos, 0.95);
    EXPECT_LT(e.floorSpread, 0.1);
  }
}

TEST(UpAxis, WithoutAHeadThePelvisDoesAndARunnerLeaningForwardIsStillUpright) {
  const UpDirection z{Axis::Z, false};
  EXPECT_EQ(detectUpAxis(walker(z, 5.0, 240, 0.005, /*withHead=*/false)).up, z);
  const UpAxisEstimate run = detectUpAxis(walker(z, 25.0));
  EXPECT_TRUE(run.sure) << run.reason;
  EXPECT_EQ(run.up, z);
  // One frame is enough (a rest pose, an ASF skeleton alone).
  EXPECT_EQ(detectUpAxis(walker(z, 0.0, 1, 0.0)).up, z);
}

TEST(UpAxis, ACrawlingBodyOrOneWithoutFeetIsNotSure) {
  // Crawling along +Z: head ahead of the feet, the body moving along the axis it extends along.
  UpAxisTracks crawl;
  for (int f = 0; f < 240; ++f) {
    const Eigen::Vector3d base(0.0, 0.1, 0.6 * f / 60.0);
    crawl.leftFoot.push_back(base + Eigen::Vector3d(0.1, 0.0, 0.0));
    crawl.rightFoot.push_back(base + Eigen::Vector3d(-0.1, 0.0, 0.0));
    crawl.root.push_back(base + Eigen::Vector3d(0.0, 0.3, 0.9));
    crawl.top.push_back(base + Eigen::Vector3d(0.0, 0.4, 1.5));
  }
  const UpAxisEstimate e = detectUpAxis(crawl);
  EXPECT_FALSE(e.sure) << e.reason;
  EXPECT_EQ(e.up, UpDirection{});
  UpAxisTracks noFeet = walker(UpDirection{Axis::Z, false});
  noFeet.leftFoot.clear();
  noFeet.rightFoot.clear();
  EXPECT_FALSE(detectUpAxis(noFeet).sure);
  EXPECT_FALSE(detectUpAxis(UpAxisTracks{}).sure);
}

}  // namespace
}  // namespace stepgraph
