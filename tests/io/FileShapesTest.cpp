// BVH files in the shapes other tools write (docs/compatibility.md), constructed by
// tests/support/WildBvh (no third-party file is committed): every up axis, units, rotation
// orders, 6-channel joints, name styles, line ends, padding, keyword case, extra frame rows and
// Second Life's keyframe rows, a T-pose first frame. Each is read, checked against the
// generator's own positions, and written back in the file's own axes.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "IoTestUtil.h"
#include "WildBvh.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

using stepgraph::test::BvhShape;
using stepgraph::test::wildBvh;

const char* const kJoints[] = {"Hips",     "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg",
                               "RightLeg", "RightFoot", "Spine",   "Head"};

// Largest distance (m) between the read motion's joints and where the generator put them.
double worstPositionErrorM(const Motion& m, const BvhShape& shape, const std::string& prefix = "") {
  const auto positions = computeAllPositions(m);
  double worst = 0.0;
  for (const char* name : kJoints) {
    const int j = m.skeleton().find(prefix + name);
    EXPECT_GE(j, 0) << name;
    if (j < 0) continue;
    for (int f = 0; f < m.frameCount(); ++f) {
      const Eigen::Vector3d& p = positions[static_cast<size_t>(f * m.jointCount() + j)];
      worst = std::max(worst, (p - stepgraph::test::wildJointPositionM(shape, name, f)).norm());
    }
  }
  return worst;
}

bool hasWarning(const Motion& m, const std::string& fragment) {
  for (const std::string& w : m.source().warnings) {
    if (w.find(fragment) != std::string::npos) return true;
  }
  return false;
}

std::string allWarnings(const Motion& m) {
  std::string all;
  for (const std::string& w : m.source().warnings) all += w + "\n";
  return all;
}

// The numbers of the first frame line of BVH text.
std::vector<double> firstFrameValues(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.rfind("Frame Time:", 0) != 0) {
  }
  std::getline(in, line);
  std::istringstream values(line);
  std::vector<double> out;
  double v = 0;
  while (values >> v) out.push_back(v);
  return out;
}

TEST(FileShapes, EveryUpAxisIsDetectedAndTheMotionIsTurnedUpright) {
  for (const std::string up : {"+Y", "+Z", "-Y", "+X", "-X", "-Z"}) {
    SCOPED_TRACE(up);
    BvhShape shape;
    shape.up = up;
    const Motion m = readBvhText(wildBvh(shape), "walk.bvh");
    EXPECT_EQ(upDirectionName(m.source().fileUp), up);
    EXPECT_EQ(m.source().upChoice, "detected");
    EXPECT_EQ(m.upAxis(), Axis::Y);
    // The unit comes from the height along the detected axis: 175 units tall, centimetres.
    EXPECT_EQ(m.source().unitsGuess, "cm") << allWarnings(m);
    EXPECT_NEAR(restHeightM(m), stepgraph::test::kWildHeightM, 1e-9);
    // In the model's axes (+Y up) the walker is where the generator put it.
    EXPECT_LT(worstPositionErrorM(m, shape), 1e-6);
    // Turned back, the positions are the file's own numbers.
    const Eigen::Vector3d head =
        computePose(m, 7).positionsM[static_cast<size_t>(m.skeleton().find("Head"))];
    EXPECT_TRUE((toFileAxes(head, m.source().fileUp) / m.source().unitScaleM)
                    .isApprox(stepgraph::test::wildJointPositionFile(shape, "Head", 7), 1e-9));
    // Walking along the ground: the root's height barely changes, its ground speed is the
    // walker's.
    const Eigen::Vector3d a = m.rootTranslationM(0), b = m.rootTranslationM(60);
    EXPECT_NEAR(std::hypot(b.x() - a.x(), b.z() - a.z()), shape.speedMps * 1.0, 1e-6);
    EXPECT_NEAR(a.y(), 0.97, 1e-6);
  }
}

TEST(FileShapes, BvhIsWrittenBackInTheFilesOwnAxes) {
  for (const std::string up : {"+Z", "-Y", "+X"}) {
    SCOPED_TRACE(up);
    BvhShape shape;
    shape.up = up;
    const Motion m = readBvhText(wildBvh(shape), "walk.bvh");
    const std::string written = bvhToString(m);
    // The root's position channels (written first) hold the file's numbers, in its unit.
    const std::vector<double> row = firstFrameValues(written);
    ASSERT_GE(row.size(), 3u);
    const Eigen::Vector3d hips = stepgraph::test::wildJointPositionFile(shape, "Hips", 0);
    EXPECT_NEAR(row[0], hips.x(), 1e-6);
    EXPECT_NEAR(row[1], hips.y(), 1e-6);
    EXPECT_NEAR(row[2], hips.z(), 1e-6);
    // Read again: the same axes are detected and the same world positions result.
    const Motion again = readBvhText(written, "again.bvh");
    EXPECT_EQ(again.source().fileUp, m.source().fileUp);
    EXPECT_LT(test::maxJointDistanceM(m, again), 1e-7);
  }
}

TEST(FileShapes, TheTurnIsExact) {
  BvhShape shape;
  shape.up = "+Z";
  const Motion m = readBvhText(wildBvh(shape), "walk.bvh");
  const Motion back = inFileAxes(m);
  Motion upright = back;
  turnToModelAxes(upright, m.source().fileUp);
  for (int f = 0; f < m.frameCount(); ++f) {
    for (int j = 0; j < m.jointCount(); ++j) {
      EXPECT_EQ(upright.localTranslationM(f, j), m.localTranslationM(f, j));
      EXPECT_EQ(upright.localRotation(f, j).coeffs(), m.localRotation(f, j).coeffs());
    }
  }
}

TEST(FileShapes, UnitsAreGuessedAlongTheDetectedAxis) {
  // A video-to-BVH output: Z-up millimetres (measured along Y it was 44 cm "tall").
  BvhShape mm;
  mm.up = "+Z";
  mm.unitsPerMetre = 1000.0;
  const Motion a = readBvhText(wildBvh(mm), "video.bvh");
  EXPECT_EQ(a.source().unitsGuess, "mm");
  EXPECT_NEAR(restHeightM(a), stepgraph::test::kWildHeightM, 1e-9);
  // MakeHuman: Z-up decimetres, no candidate unit fits 17.5 units: with the unit set, the
  // height is the walker's, measured along Z.
  BvhShape dm;
  dm.up = "+Z";
  dm.unitsPerMetre = 10.0;
  LoadOptions options;
  options.unitScaleM = 0.1;
  const Motion b = readBvhText(wildBvh(dm), "makehuman.bvh", options);
  EXPECT_EQ(b.source().unitsGuess, "override");
  EXPECT_NEAR(restHeightM(b), stepgraph::test::kWildHeightM, 1e-9);
  EXPECT_LT(worstPositionErrorM(b, dm), 1e-6);
}

TEST(FileShapes, AGivenUpAxisWinsAndADisagreeingOneIsReported) {
  BvhShape shape;
  shape.up = "+Z";
  LoadOptions options;
  options.up = UpDirection{Axis::Z, false};
  const Motion given = readBvhText(wildBvh(shape), "walk.bvh", options);
  EXPECT_EQ(given.source().upChoice, "given");
  EXPECT_LT(worstPositionErrorM(given, shape), 1e-6);
  EXPECT_FALSE(hasWarning(given, "as given")) << allWarnings(given);
  options.up = UpDirection{};  // +Y, against the data
  const Motion wrong = readBvhText(wildBvh(shape), "walk.bvh", options);
  EXPECT_EQ(wrong.source().fileUp, UpDirection{});
  EXPECT_TRUE(hasWarning(wrong, "up axis +Y as given, but the data looks +Z up"))
      << allWarnings(wrong);
}

TEST(FileShapes, ExtraFrameRowsAreIgnoredWithAWarning) {
  // An assimp test model that three.js reads: one row more than 'Frames:' declares.
  BvhShape shape;
  shape.extraFrameRows = 1;
  const Motion m = readBvhText(wildBvh(shape), "one-more.bvh");
  EXPECT_EQ(m.frameCount(), shape.frames);
  EXPECT_LT(worstPositionErrorM(m, shape), 1e-6);
  EXPECT_TRUE(hasWarning(m,
                         "'Frames: 120' (line 60) declares 120 frames, and the MOTION block has "
                         "1 line more (line 182, 30 values; a frame has 30): read the 120 "
                         "declared frames, ignored the extra line (if they are frames, correct "
                         "the count: 'Frames: 121')"))
      << allWarnings(m);
}

TEST(FileShapes, SecondLifeKeyframeRowsAreIgnoredWithAWarning) {
  BvhShape shape;
  shape.extraShortRows = {8, 11, 9};
  const Motion m = readBvhText(wildBvh(shape), "secondlife.bvh");
  EXPECT_EQ(m.frameCount(), shape.frames);
  EXPECT_TRUE(hasWarning(m,
                         "the MOTION block has 3 lines more (lines 182-184, 8 to 11 values each; "
                         "a frame has 30): read the 120 declared frames, ignored the extra lines"))
      << allWarnings(m);
  EXPECT_FALSE(hasWarning(m, "correct the count"));
}

TEST(FileShapes, MissingDeclaredFramesAreStillAnError) {
  BvhShape shape;
  std::string text = wildBvh(shape);
  text = text.replace(text.find("Frames: 120"), 11, "Frames: 125");
  test::expectParseError([&] { readBvhText(text, "short.bvh"); }, "short.bvh", 181,
                         "the file ends after 120 frame lines, expected 125");
}

TEST(FileShapes, KeywordsAndChannelNamesInAnyCase) {
  const BvhShape standard;
  const Motion reference = readBvhText(wildBvh(standard), "walk.bvh");
  for (const std::string keywords : {"lower", "upper", "mixed"}) {
    SCOPED_TRACE(keywords);
    BvhShape shape;
    shape.keywordCase = keywords;
    const std::string text = wildBvh(shape);
    if (keywords == "mixed") {
      EXPECT_NE(text.find("End site"), std::string::npos);
      EXPECT_NE(text.find("ZPosition"), std::string::npos);
    }
    const Motion m = readBvhText(text, "case.bvh");
    EXPECT_EQ(m.jointCount(), reference.jointCount());
    EXPECT_EQ(m.skeleton().joint(0).channels, reference.skeleton().joint(0).channels);
    EXPECT_LT(test::maxJointDistanceM(reference, m), 1e-12);
  }
}

TEST(FileShapes, RotationOrdersChannelLayoutsNamesLineEndsAndPadding) {
  const BvhShape standard;
  const Motion reference = readBvhText(wildBvh(standard), "walk.bvh");
  std::vector<BvhShape> shapes;
  for (const std::string order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    BvhShape s;
    s.rotationOrder = order;
    shapes.push_back(s);
  }
  BvhShape rotationFirst;
  rotationFirst.rootRotationFirst = true;
  shapes.push_back(rotationFirst);
  BvhShape six;  // Bandai Namco: every joint 6 channels, positions equal to the offsets
  six.sixChannelJoints = true;
  shapes.push_back(six);
  for (const std::string eol : {"\r\n", "\r"}) {
    BvhShape s;
    s.eol = eol;
    shapes.push_back(s);
  }
  for (const std::string indent : {"  ", "", "\t\t"}) {
    BvhShape s;
    s.indent = indent;
    s.trailingBlanks = true;
    shapes.push_back(s);
  }
  for (const BvhShape& shape : shapes) {
    SCOPED_TRACE(shape.rotationOrder + (shape.sixChannelJoints ? " six" : "") +
                 (shape.eol == "\n" ? "" : " eol") + " indent '" + shape.indent + "'");
    const Motion m = readBvhText(wildBvh(shape), "shape.bvh");
    EXPECT_EQ(m.frameCount(), reference.frameCount());
    EXPECT_EQ(m.source().upChoice, "detected");
    EXPECT_LT(worstPositionErrorM(m, shape), 1e-6);
  }
  // Name styles: Mixamo's namespace, 3ds Max's "Bip01 " prefix. Feet are found, so the axis is.
  for (const std::string prefix : {"mixamorig:", "Bip01 ", "Character1_"}) {
    SCOPED_TRACE(prefix);
    BvhShape s;
    s.namePrefix = prefix;
    s.up = "+Z";
    const Motion m = readBvhText(wildBvh(s), "names.bvh");
    EXPECT_EQ(m.skeleton().joint(0).name, prefix + "Hips");
    EXPECT_EQ(upDirectionName(m.source().fileUp), "+Z");
    EXPECT_LT(worstPositionErrorM(m, s, prefix), 1e-6);
  }
}

TEST(FileShapes, ATPoseFirstFrameIsAnAnomalyToSkip) {
  BvhShape shape;
  shape.tposeFirstFrame = true;
  const Motion m = readBvhText(wildBvh(shape), "tpose.bvh");
  ASSERT_FALSE(m.source().anomalies.empty());
  EXPECT_EQ(m.source().anomalies.front().frame, 1);  // the jump out of it
  EXPECT_EQ(upDirectionName(m.source().fileUp), "+Y");
}

}  // namespace
}  // namespace stepgraph::io
