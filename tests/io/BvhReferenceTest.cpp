// The BVH reader's fast frame path (8-byte number scanning, batched half-angle sin/cos, the
// quaternion products in channel order) against a reference written the plain way: every
// number by strtod, every channel an Eigen angle-axis rotation multiplied in the listed order,
// translations the rest offset with the position channels put in. On every shared BVH take and
// on constructed files (all six rotation orders, gimbal and huge angles, joints with position
// channels, one- and two-axis joints, number shapes the 8-byte scanner hands on). The motion is
// stored in floats (docs/method.md, "How motion is stored"): rotations must agree to one float
// step of a unit quaternion's component, positions to what that gives over a chain.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

// One float step at 1 (2^-23): a stored quaternion component is within half of it of the exact
// value, so the reader and the reference may differ by at most that plus double rounding.
constexpr double kRotationTolerance = 1.2e-7;
// Positions: a rotation off by a float step, over a chain of up to ten bones of a metre or
// two, moves its end by microns; a wrong channel order or a lost digit moves it by centimetres.
constexpr double kPositionToleranceM = 1e-5;

// The file's motion read the plain way, in file units and axes, in doubles.
struct Reference {
  std::vector<Eigen::Quaterniond> rotations;  // [frame * joints + joint]
  std::vector<Eigen::Vector3d> translations;  // [frame * joints + joint]
  int frames = 0;
};

Reference referenceMotion(const std::string& text, const Skeleton& skeleton) {
  Reference ref;
  const size_t frameTime = text.find("Frame Time:");
  EXPECT_NE(frameTime, std::string::npos);
  const char* p = text.c_str() + text.find('\n', frameTime);
  std::vector<double> values;
  for (;;) {
    char* after = nullptr;
    const double v = std::strtod(p, &after);
    if (after == p) break;
    values.push_back(v);
    p = after;
  }
  size_t channels = 0;
  for (const Joint& joint : skeleton.joints()) channels += joint.channels.size();
  EXPECT_GT(channels, 0u);
  if (channels == 0) return ref;
  ref.frames = static_cast<int>(values.size() / channels);
  size_t at = 0;
  for (int f = 0; f < ref.frames; ++f) {
    for (const Joint& joint : skeleton.joints()) {
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      Eigen::Vector3d t = joint.restOffsetM;
      for (const Channel c : joint.channels) {
        const double v = values[at++];
        const int axis = static_cast<int>(c) % 3;
        if (c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation) {
          q = q *
              Eigen::Quaterniond(Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::Unit(axis)));
        } else {
          t[axis] = v;
        }
      }
      ref.rotations.push_back(q);
      ref.translations.push_back(t);
    }
  }
  return ref;
}

// The reader's motion is in metres and +Y up: the reference is scaled and turned the same way
// through the reader's own (separately tested) unit and up choice.
struct Comparison {
  double rotation = 0.0;     // largest component difference, q and -q alike
  double translation = 0.0;  // relative to the translation's length (at least a metre)
  double position = 0.0;     // metres, after forward kinematics
};

Comparison compare(const std::string& text, const Motion& m) {
  Skeleton fileSkeleton = m.skeleton();
  const double s = m.source().unitScaleM;
  for (int j = 0; j < fileSkeleton.jointCount(); ++j) fileSkeleton.joint(j).restOffsetM /= s;
  const Reference ref = referenceMotion(text, fileSkeleton);
  Comparison out;
  EXPECT_EQ(ref.frames, m.frameCount());
  if (ref.frames != m.frameCount()) return out;
  const UpDirection up = m.source().fileUp;
  EXPECT_TRUE(up == UpDirection{}) << "the reference compares +Y-up files only";
  const int n = m.jointCount();
  const auto positions = computeAllPositions(m);
  std::vector<Eigen::Vector3d> world(static_cast<size_t>(n));
  std::vector<Eigen::Quaterniond> orientation(static_cast<size_t>(n));
  for (int f = 0; f < ref.frames; ++f) {
    for (int j = 0; j < n; ++j) {
      const size_t i = static_cast<size_t>(f) * static_cast<size_t>(n) + static_cast<size_t>(j);
      const Eigen::Quaterniond& r = ref.rotations[i];
      const Eigen::Quaterniond q = m.localRotation(f, j);
      const double same = (q.coeffs() - r.coeffs()).cwiseAbs().maxCoeff();
      const double flipped = (q.coeffs() + r.coeffs()).cwiseAbs().maxCoeff();
      out.rotation = std::max(out.rotation, std::min(same, flipped));
      const Eigen::Vector3d t = ref.translations[i] * s;
      out.translation = std::max(out.translation,
                                 (m.localTranslationM(f, j) - t).norm() / std::max(1.0, t.norm()));
      const int parent = m.skeleton().joint(j).parent;
      const auto uj = static_cast<size_t>(j);
      if (parent < 0) {
        world[uj] = t;
        orientation[uj] = r;
      } else {
        const auto up2 = static_cast<size_t>(parent);
        world[uj] = world[up2] + orientation[up2] * t;
        orientation[uj] = orientation[up2] * r;
      }
      out.position = std::max(out.position, (positions[i] - world[uj]).norm());
    }
  }
  return out;
}

TEST(BvhReference, EverySharedTakeMatchesThePlainReader) {
  STEPGRAPH_REQUIRE_MOCAP();
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::mocapDir())) {
    if (e.path().extension() == ".bvh") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u) << "expected the 30 CMU BVH takes and more";
  Comparison worst;
  for (const auto& path : files) {
    const std::string text = readFileText(path);
    const Motion m = readBvhText(text, path.string());
    const Comparison c = compare(text, m);
    EXPECT_LE(c.rotation, kRotationTolerance) << path;
    EXPECT_LE(c.translation, kRotationTolerance) << path;
    EXPECT_LE(c.position, kPositionToleranceM) << path;
    worst.rotation = std::max(worst.rotation, c.rotation);
    worst.position = std::max(worst.position, c.position);
  }
  std::cout << files.size() << " files: rotations within " << worst.rotation
            << ", positions within " << worst.position << " m of the reference\n";
}

// A constructed file: every rotation order, one- and two-axis joints, a child with position
// channels (before, between and after its rotations), one line per frame of `values`.
std::string constructedBvh(const std::vector<std::vector<std::string>>& frames) {
  std::string s =
      "HIERARCHY\n"
      "ROOT Hips\n{\n OFFSET 0 0 0\n"
      " CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      " JOINT A\n {\n  OFFSET 0 20 0\n  CHANNELS 3 Xrotation Yrotation Zrotation\n"
      "  JOINT B\n  {\n   OFFSET 0 20 0\n   CHANNELS 3 Yrotation Zrotation Xrotation\n"
      "   JOINT C\n   {\n    OFFSET 0 20 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "    JOINT D\n    {\n     OFFSET 5 15 -5\n     CHANNELS 3 Xrotation Zrotation Yrotation\n"
      "     JOINT E\n     {\n      OFFSET 0 10 0\n      CHANNELS 3 Yrotation Xrotation Zrotation\n"
      "      End Site\n      {\n       OFFSET 0 10 0\n      }\n     }\n    }\n   }\n  }\n }\n"
      " JOINT F\n {\n  OFFSET 10 -10 0\n"
      "  CHANNELS 6 Yrotation Xposition Zrotation Yposition Xrotation Zposition\n"
      "  JOINT G\n  {\n   OFFSET 0 -40 0\n   CHANNELS 1 Xrotation\n"
      "   JOINT H\n   {\n    OFFSET 0 -40 0\n    CHANNELS 2 Zrotation Yrotation\n"
      "    JOINT I\n    {\n     OFFSET 0 -5 10\n"
      "     CHANNELS 4 Xposition Yrotation Yposition Zposition\n"
      "     End Site\n     {\n      OFFSET 0 0 5\n     }\n    }\n   }\n  }\n }\n"
      "}\nMOTION\nFrames: " +
      std::to_string(frames.size()) + "\nFrame Time: 0.01\n";
  for (const auto& frame : frames) {
    for (size_t i = 0; i < frame.size(); ++i) s += (i ? " " : "") + frame[i];
    s += "\n";
  }
  return s;
}

constexpr int kConstructedChannels = 6 + 3 * 5 + 6 + 1 + 2 + 4;
// The position channels of constructedBvh's frame lines (the rest are rotations).
bool isPositionChannel(int c) {
  for (const int p : {0, 1, 2, 22, 24, 26, 30, 32, 33}) {
    if (c == p) return true;
  }
  return false;
}

TEST(BvhReference, ConstructedOrdersGimbalAndHugeAnglesMatchThePlainReader) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> wide(-1000.0, 1000.0), any(0.0, 1.0);
  // Angles where the fast paths have their edges: gimbal lock of the middle axis, the quadrant
  // boundaries of the half-angle reduction, many turns, angles past the reduction's range
  // (the library's sin/cos then), tiny ones, and number shapes the 8-byte scanner hands on to
  // the general one (8 or more digits in a part, exponents, a '+').
  const std::vector<std::string> special = {
      "90",        "-90",         "90.0000",    "-89.99999",    "180",    "-180",
      "270",       "360",         "-360",       "540",          "720.5",  "-3600.25",
      "12345.678", "99999.9999",  "-123456.5",  "987654.321",   "1e-9",   "-0",
      "0.0000",    "5.",          ".5",         "-.25",         "1e2",    "-2.5E1",
      "+45",       "0.123456789", "12345678.5", "45.000000001", "0.5e-3", "00000090",
      "1.00000000"};
  // Positions stay within a body's reach (a float keeps 7 digits of a kilometre too, but the
  // tolerance of a chain is in metres): short and odd number shapes only.
  const std::vector<std::string> specialPositions = {
      "5.", ".5", "-.25", "1e1", "+45", "-0", "0.123456789", "-2.5E1", "1.00000000"};
  std::uniform_real_distribution<double> reach(-100.0, 100.0);
  std::vector<std::vector<std::string>> frames;
  for (int f = 0; f < 300; ++f) {
    std::vector<std::string> line;
    for (int c = 0; c < kConstructedChannels; ++c) {
      const double pick = any(rng);
      if (isPositionChannel(c)) {
        char text[40];
        std::snprintf(text, sizeof text, "%.4f", reach(rng));
        line.push_back(pick < 0.2
                           ? specialPositions[static_cast<size_t>(f) % specialPositions.size()]
                           : std::string(text));
      } else if (pick < 0.3) {
        line.push_back(special[static_cast<size_t>(any(rng) * special.size()) % special.size()]);
      } else {
        char text[40];
        std::snprintf(text, sizeof text, pick < 0.6 ? "%.4f" : "%.6f", wide(rng));
        line.push_back(text);
      }
    }
    frames.push_back(line);
  }
  LoadOptions options;
  options.unitScaleM = 0.01;
  options.up = UpDirection{};
  const std::string text = constructedBvh(frames);
  const Motion m = readBvhText(text, "constructed.bvh", options);
  ASSERT_EQ(m.frameCount(), 300);
  const Comparison c = compare(text, m);
  EXPECT_LE(c.rotation, kRotationTolerance);
  EXPECT_LE(c.translation, kRotationTolerance);
  EXPECT_LE(c.position, kPositionToleranceM);
  // And the reference itself is not trivially equal: the file turns joints a lot.
  EXPECT_GT((computePose(m, 1).positionsM[6] - computePose(m, 2).positionsM[6]).norm(), 0.01);
}

// The reader's rotations are exactly one channel product away from the reference: swapping
// two channels' values in the file must be seen (so the comparison above can fail).
TEST(BvhReference, TheComparisonSeesASwappedChannel) {
  std::vector<std::vector<std::string>> frames(
      3, std::vector<std::string>(kConstructedChannels, "10"));
  frames[1][6] = "30";  // joint A's X rotation
  frames[1][7] = "-40";
  LoadOptions options;
  options.unitScaleM = 0.01;
  options.up = UpDirection{};
  const std::string text = constructedBvh(frames);
  const Motion m = readBvhText(text, "swapped.bvh", options);
  std::swap(frames[1][6], frames[1][7]);
  const Comparison c = compare(constructedBvh(frames), m);
  EXPECT_GT(c.rotation, 0.1);
  EXPECT_GT(c.position, 0.01);
}

}  // namespace
}  // namespace stepgraph::io
