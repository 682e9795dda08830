// BVH reader on constructed input: layouts, rotation orders, whitespace and line endings,
// names, units, and every malformed-input error with its line.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "IoTestUtil.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

using test::expectParseError;

Eigen::Matrix3d rot(int axis, double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// A small, valid file: root with 6 channels, one joint, one end site; 2 frames; in metres
// (height 1.5 units -> guessed "m").
std::string smallBvh(const std::string& eol = "\n") {
  std::string s =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Yrotation Xrotation\n  JOINT Chest\n  {\n    OFFSET 0 0.5 0\n    CHANNELS 3 "
      "Zrotation Yrotation Xrotation\n    End Site\n    {\n      OFFSET 0 1.0 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.01\n"
      "0.1 1.0 0.2 0 0 0 0 0 0\n"
      "0.2 1.0 0.3 90 0 0 0 0 90\n";
  if (eol != "\n") {
    std::string out;
    for (char c : s) {
      if (c == '\n') {
        out += eol;
      } else {
        out += c;
      }
    }
    return out;
  }
  return s;
}

// Replaces the first occurrence of `from` by `to` (test inputs are built by editing smallBvh).
std::string edit(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(BvhReader, ReadsSkeletonChannelsAndFrames) {
  const Motion m = readBvhText(smallBvh(), "small.bvh");
  ASSERT_EQ(m.jointCount(), 3);
  EXPECT_EQ(m.frameCount(), 2);
  EXPECT_DOUBLE_EQ(m.frameTimeS(), 0.01);
  EXPECT_EQ(m.skeleton().joint(0).name, "Hips");
  EXPECT_EQ(m.skeleton().joint(1).name, "Chest");
  EXPECT_EQ(m.skeleton().joint(2).name, "Chest_End");
  EXPECT_TRUE(m.skeleton().joint(2).isEndSite);
  EXPECT_TRUE(m.skeleton().joint(2).channels.empty());
  EXPECT_EQ(m.skeleton().joint(2).parent, 1);
  EXPECT_EQ(m.skeleton().joint(0).channels.size(), 6u);
  EXPECT_EQ(m.skeleton().joint(1).channels[0], Channel::Zrotation);
  EXPECT_EQ(m.source().format, "bvh");
  EXPECT_EQ(m.source().unitsGuess, "m");
  EXPECT_DOUBLE_EQ(m.source().unitScaleM, 1.0);
  EXPECT_EQ(m.source().fileFrameCount, 2);
  // Frame 1: root at (0.2, 1, 0.3), turned 90 deg about Z; the chest turns 90 deg about X.
  const Pose p = computePose(m, 1);
  EXPECT_TRUE(p.positionsM[0].isApprox(Eigen::Vector3d(0.2, 1.0, 0.3), 1e-12));
  EXPECT_TRUE(p.positionsM[1].isApprox(Eigen::Vector3d(0.2 - 0.5, 1.0, 0.3), 1e-6));
  // Chest end: Rz(90) * Rx(90) * (0, 1, 0) = Rz(90) * (0, 0, 1) = (0, 0, 1).
  EXPECT_TRUE(p.positionsM[2].isApprox(Eigen::Vector3d(0.2 - 0.5, 1.0, 1.3), 1e-6));
}

TEST(BvhReader, MixedRotationOrdersAndChannelLayoutsMatchClosedForm) {
  const auto path = stepgraph::test::sourceDir() / "tests/data/bvh/mixed_orders.bvh";
  const Motion m = readBvh(path);
  ASSERT_EQ(m.frameCount(), 3);
  EXPECT_EQ(m.source().unitsGuess, "cm");
  const double s = 0.01;
  // Expected world positions for every frame, computed from the listed channels by hand:
  // BVH channels "A B C" mean R = RA * RB * RC; position channels replace the offset.
  for (int f = 0; f < 3; ++f) {
    const double d = f;
    // Hips: Xposition Zrotation Yposition Xrotation Zposition Yrotation
    const Eigen::Vector3d hipsT(1.5 + d, 90 + d, 3 + d);
    const Eigen::Matrix3d hipsR = rot(2, 10 + d) * rot(0, -20 - d) * rot(1, 30 + d);
    // Left Up Leg: XYZ
    const Eigen::Matrix3d legR = rot(0, 5 + d) * rot(1, -10 - d) * rot(2, 15 + d);
    // mixamorig:LeftFoot: Yrotation Zposition Zrotation Xposition Xrotation Yposition
    // values 20 5 25 -30 2 -3 (+-d)
    const Eigen::Vector3d footT(-30 - d, -3 - d, 5 + d);
    const Eigen::Matrix3d footR = rot(1, 20 + d) * rot(2, 25 + d) * rot(0, 2 + d);
    // Spine: YXZ; Head: ZXY
    const Eigen::Matrix3d spineR = rot(1, 40 + d) * rot(0, d) * rot(2, d);
    const Eigen::Matrix3d headR = rot(2, -5 - d) * rot(0, 10 + d) * rot(1, 15 + d);

    const Eigen::Vector3d hips = hipsT;
    const Eigen::Vector3d leg = hips + hipsR * Eigen::Vector3d(10, -5, 0);
    const Eigen::Vector3d foot = leg + hipsR * legR * footT;
    const Eigen::Vector3d footEnd = foot + hipsR * legR * footR * Eigen::Vector3d(0, -5, 15);
    const Eigen::Vector3d spine = hips + hipsR * Eigen::Vector3d(0, 20, 0);
    const Eigen::Vector3d head = spine + hipsR * spineR * Eigen::Vector3d(0, 60, 0);
    const Eigen::Vector3d headEnd = head + hipsR * spineR * headR * Eigen::Vector3d(0, 15, 0);

    const Pose p = computePose(m, f);
    const auto& sk = m.skeleton();
    auto at = [&](const char* name) {
      const int j = sk.find(name);
      EXPECT_GE(j, 0) << name;
      return j >= 0 ? p.positionsM[static_cast<size_t>(j)] : Eigen::Vector3d::Zero().eval();
    };
    EXPECT_LT((at("Hips") - hips * s).norm(), 1e-12) << "frame " << f;
    EXPECT_LT((at("Left Up Leg") - leg * s).norm(), 1e-6) << "frame " << f;
    EXPECT_LT((at("mixamorig:LeftFoot") - foot * s).norm(), 1e-6) << "frame " << f;
    EXPECT_LT((at("mixamorig:LeftFoot_End") - footEnd * s).norm(), 1e-6) << "frame " << f;
    EXPECT_LT((at("Spine") - spine * s).norm(), 1e-6) << "frame " << f;
    EXPECT_LT((at("Head") - head * s).norm(), 1e-6) << "frame " << f;
    EXPECT_LT((at("Head_End") - headEnd * s).norm(), 1e-6) << "frame " << f;
  }
}

TEST(BvhReader, JointsWithoutPositionChannelsKeepTheirRestOffset) {
  const Motion m = readBvhText(smallBvh(), "small.bvh");
  for (int f = 0; f < m.frameCount(); ++f) {
    EXPECT_EQ(m.localTranslationM(f, 1), Eigen::Vector3d(0, 0.5, 0));
    EXPECT_EQ(m.localTranslationM(f, 2), Eigen::Vector3d(0, 1.0, 0));
  }
}

TEST(BvhReader, LineEndingsTabsAndMissingFinalNewlineGiveTheSameMotion) {
  const Motion reference = readBvhText(smallBvh(), "lf.bvh");
  std::string tabs = smallBvh();
  for (char& c : tabs) {
    if (c == ' ') c = '\t';
  }
  std::string runs;
  for (char c : smallBvh()) runs += c == ' ' ? std::string(" \t  ") : std::string(1, c);
  std::string noFinalNewline = smallBvh();
  noFinalNewline.pop_back();
  const std::string variants[] = {smallBvh("\r\n"),
                                  smallBvh("\r"),
                                  tabs,
                                  runs,
                                  noFinalNewline,
                                  smallBvh("\r\n").substr(0, smallBvh("\r\n").size() - 2),
                                  "\xEF\xBB\xBF" + smallBvh() + "\n\n  \n"};
  for (const std::string& text : variants) {
    const Motion m = readBvhText(text, "variant.bvh");
    ASSERT_EQ(m.frameCount(), reference.frameCount());
    EXPECT_LT(test::maxJointDistanceM(reference, m), 1e-15);
  }
}

TEST(BvhReader, ErrorLinesAreCountedForEveryLineEnding) {
  // The same bad value (line 20) must be reported on line 20 whatever ends the lines.
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    const std::string text = edit(smallBvh(eol), "90 0 0 0 0 90", "90 0 0 0 0 x9");
    expectParseError([&] { readBvhText(text, "eol.bvh"); }, "eol.bvh", 20, "found 'x9'");
  }
}

TEST(BvhReader, JointNamesWithSpacesAndColons) {
  const std::string text = edit(edit(smallBvh(), "ROOT Hips", "ROOT mixamorig:Hips"), "JOINT Chest",
                                "JOINT Upper Chest 2");
  const Motion m = readBvhText(text, "names.bvh");
  EXPECT_EQ(m.skeleton().joint(0).name, "mixamorig:Hips");
  EXPECT_EQ(m.skeleton().joint(1).name, "Upper Chest 2");
  EXPECT_EQ(m.skeleton().joint(2).name, "Upper Chest 2_End");
}

TEST(BvhReader, BraceOnTheJointLineAndCompactNumbers) {
  std::string text = edit(smallBvh(), "JOINT Chest\n  {", "JOINT Chest {");
  text = edit(text, "Frames: 2", "Frames:2");
  text = edit(text, "0.1 1.0 0.2", "+0.1 1e0 .2");
  const Motion m = readBvhText(text, "compact.bvh");
  EXPECT_EQ(m.skeleton().joint(1).name, "Chest");
  EXPECT_DOUBLE_EQ(m.rootTranslationM(0).x(), 0.1);
  EXPECT_DOUBLE_EQ(m.rootTranslationM(0).z(), 0.2);
}

TEST(BvhReader, UnitOverrideAndFrameTimeOverride) {
  LoadOptions options;
  options.unitScaleM = 0.01;
  options.frameTimeS = 0.02;
  const Motion m = readBvhText(smallBvh(), "small.bvh", options);
  EXPECT_EQ(m.source().unitsGuess, "override");
  EXPECT_DOUBLE_EQ(m.source().unitScaleM, 0.01);
  EXPECT_DOUBLE_EQ(m.frameTimeS(), 0.02);
  EXPECT_DOUBLE_EQ(m.rootTranslationM(1).x(), 0.002);
  EXPECT_DOUBLE_EQ(m.skeleton().joint(1).restOffsetM.y(), 0.005);
}

TEST(BvhReader, CentimetreFileIsScaledToMetres) {
  // Same skeleton in centimetres: a 170 cm tall chain.
  const std::string text =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Yrotation Xrotation\nJOINT Leg\n{\nOFFSET 0 -90 0\nCHANNELS 3 Zrotation Yrotation "
      "Xrotation\nEnd Site\n{\nOFFSET 0 0 0\n}\n}\nJOINT Head\n{\nOFFSET 0 80 0\nCHANNELS 3 "
      "Zrotation Yrotation Xrotation\nEnd Site\n{\nOFFSET 0 0 0\n}\n}\n}\nMOTION\nFrames: 1\n"
      "Frame Time: 0.0333333\n100 90 -50 0 0 0 0 0 0 0 0 0\n";
  const Motion m = readBvhText(text, "cm.bvh");
  EXPECT_EQ(m.source().unitsGuess, "cm");
  EXPECT_TRUE(m.rootTranslationM(0).isApprox(Eigen::Vector3d(1.0, 0.9, -0.5), 1e-12));
  EXPECT_NEAR(restHeightM(m), 1.7, 1e-12);
}

TEST(BvhReader, DuplicateEndSiteNamesAreMadeUnique) {
  // A joint literally called "Chest_End" collides with the generated end-site name.
  const std::string text = edit(smallBvh(), "    End Site\n    {\n      OFFSET 0 1.0 0\n    }\n",
                                "    JOINT Chest_End\n    {\n      OFFSET 0 1 0\n      CHANNELS 0\n"
                                "      End Site\n      {\n        OFFSET 0 0.1 0\n      }\n    }\n"
                                "    End Site\n    {\n      OFFSET 0 1.0 0\n    }\n");
  const Motion m = readBvhText(text, "dup.bvh");
  EXPECT_EQ(m.jointCount(), 5);
  for (int a = 0; a < m.jointCount(); ++a) {
    for (int b = a + 1; b < m.jointCount(); ++b) {
      EXPECT_NE(m.skeleton().joint(a).name, m.skeleton().joint(b).name);
    }
  }
}

// ---- malformed input: each error names the file, the line and what was expected ----------

TEST(BvhReaderErrors, FramesCountLargerThanDataLines) {
  const std::string text = edit(smallBvh(), "Frames: 2", "Frames: 3");
  expectParseError([&] { readBvhText(text, "f.bvh"); }, "f.bvh", 20,
                   "the file ends after 2 frame lines, expected 3 ('Frames: 3' at line 17)");
}

TEST(BvhReader, FramesCountSmallerThanDataLinesReadsTheDeclaredFrames) {
  // Not an error (other readers accept it): the declared frames, and a warning that counts the
  // rest (FileShapesTest has the producers' shapes).
  const std::string text = edit(smallBvh(), "Frames: 2", "Frames: 1");
  const Motion m = readBvhText(text, "f.bvh");
  EXPECT_EQ(m.frameCount(), 1);
  ASSERT_FALSE(m.source().warnings.empty());
  EXPECT_NE(m.source().warnings.front().find("'Frames: 1' (line 17) declares 1 frames, and the "
                                             "MOTION block has 1 line more (line 20, 9 values"),
            std::string::npos)
      << m.source().warnings.front();
}

TEST(BvhReaderErrors, HugeFramesCountIsReportedNotAllocated) {
  const std::string text = edit(smallBvh(), "Frames: 2", "Frames: 1000000000");
  // Beyond the frames limit (Limits.h), at the Frames: line.
  expectParseError([&] { readBvhText(text, "f.bvh"); }, "f.bvh", 17, "--limit frames=");
  // Within a raised limit, still nothing is allocated for frames the text cannot hold.
  Limits raised;
  raised.frames = 2'000'000'000;
  const ScopedLimits scoped(raised);
  expectParseError([&] { readBvhText(text, "f.bvh"); }, "f.bvh", 20,
                   "the file ends after 2 frame lines, expected 1000000000");
}

TEST(BvhReaderErrors, ZeroFrameTime) {
  const std::string text = edit(smallBvh(), "Frame Time: 0.01", "Frame Time: 0");
  expectParseError([&] { readBvhText(text, "t.bvh"); }, "t.bvh", 18,
                   "Frame Time must be a positive number of seconds");
  // An explicit override makes such a file usable.
  LoadOptions options;
  options.frameTimeS = 0.01;
  EXPECT_DOUBLE_EQ(readBvhText(text, "t.bvh", options).frameTimeS(), 0.01);
}

TEST(BvhReaderErrors, MissingFrameTime) {
  const std::string text = edit(smallBvh(), "Frame Time: 0.01\n", "");
  expectParseError([&] { readBvhText(text, "t.bvh"); }, "t.bvh", 18,
                   "missing Frame Time: expected 'Frame Time: <seconds>' after 'Frames:'");
  const std::string noValue = edit(smallBvh(), "Frame Time: 0.01", "Frame Time:");
  expectParseError([&] { readBvhText(noValue, "t.bvh"); }, "t.bvh", 18,
                   "expected a number of seconds after 'Frame Time:'");
}

TEST(BvhReaderErrors, TooFewValuesOnALine) {
  const std::string text = edit(smallBvh(), "90 0 0 0 0 90", "90 0 0 0 0");
  expectParseError([&] { readBvhText(text, "v.bvh"); }, "v.bvh", 20,
                   "expected 9 values in frame line 1 (one per channel), found 8");
}

TEST(BvhReaderErrors, TooManyValuesOnALine) {
  const std::string text =
      edit(smallBvh(), "0.1 1.0 0.2 0 0 0 0 0 0", "0.1 1.0 0.2 0 0 0 0 0 0 7 8");
  expectParseError([&] { readBvhText(text, "v.bvh"); }, "v.bvh", 19,
                   "expected 9 values in frame line 0 (one per channel), found 11");
}

TEST(BvhReaderErrors, NonNumericValue) {
  const std::string text = edit(smallBvh(), "0.1 1.0 0.2 0 0", "0.1 1.0 0.2 0 abc");
  expectParseError([&] { readBvhText(text, "n.bvh"); }, "n.bvh", 19,
                   "expected a number for value 5 of 9 in frame line 0, found 'abc'");
  const std::string glued = edit(smallBvh(), "0.1 1.0 0.2", "0.1 1.0.5 0.2");
  expectParseError([&] { readBvhText(glued, "n.bvh"); }, "n.bvh", 19,
                   "expected a number for value 2 of 9 in frame line 0, found '1.0.5'");
  const std::string comma = edit(smallBvh(), "0.1 1.0 0.2", "0,1 1.0 0.2");
  expectParseError([&] { readBvhText(comma, "n.bvh"); }, "n.bvh", 19, "found '0,1'");
  const std::string offset = edit(smallBvh(), "OFFSET 0 0.5 0", "OFFSET 0 half 0");
  expectParseError([&] { readBvhText(offset, "n.bvh"); }, "n.bvh", 8,
                   "expected the OFFSET's y value, found 'half'");
}

TEST(BvhReaderErrors, NanAndInfinity) {
  for (const std::string bad : {"nan", "NaN", "inf", "-inf", "Infinity", "1e999"}) {
    const std::string text = edit(smallBvh(), "90 0 0 0 0 90", "90 0 " + bad + " 0 0 90");
    expectParseError(
        [&] { readBvhText(text, "nan.bvh"); }, "nan.bvh", 20,
        "expected a finite number for value 6 of 9 in frame line 1, found '" + bad + "'");
  }
  const std::string offset = edit(smallBvh(), "OFFSET 0 0.5 0", "OFFSET 0 nan 0");
  expectParseError([&] { readBvhText(offset, "nan.bvh"); }, "nan.bvh", 8,
                   "NaN and infinity are not allowed");
}

TEST(BvhReaderErrors, TruncatedFiles) {
  const std::string full = smallBvh();
  // Cut inside the hierarchy.
  const std::string inHierarchy = full.substr(0, full.find("    End Site"));
  expectParseError([&] { readBvhText(inHierarchy, "cut.bvh"); }, "cut.bvh", 9,
                   "unexpected end of file inside joint 'Chest' (opened at line 6): expected '}'");
  // Cut after MOTION.
  const std::string afterMotion = full.substr(0, full.find("Frames:"));
  expectParseError([&] { readBvhText(afterMotion, "cut.bvh"); }, "cut.bvh", 16,
                   "expected 'Frames: <count>'");
  // Cut in the middle of the last frame line.
  const std::string midFrame = full.substr(0, full.size() - 8);
  expectParseError([&] { readBvhText(midFrame, "cut.bvh"); }, "cut.bvh", 20,
                   "found 6 (the file ends mid-frame: truncated?)");
  // Empty file.
  expectParseError([&] { readBvhText("", "empty.bvh"); }, "empty.bvh", 0, "empty file");
  expectParseError([&] { readBvhText("HIERARCHY\n", "cut.bvh"); }, "cut.bvh", 1,
                   "unexpected end of file, expected ROOT <name>");
}

TEST(BvhReaderErrors, SeveralRoots) {
  const std::string second =
      "ROOT Prop\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION";
  const std::string text = edit(smallBvh(), "MOTION", second);
  expectParseError([&] { readBvhText(text, "roots.bvh"); }, "roots.bvh", 16,
                   "several ROOTs: a second skeleton starts here (first ROOT at line 2)");
}

TEST(BvhReaderErrors, StructuralMistakes) {
  expectParseError([&] { readBvhText(edit(smallBvh(), "HIERARCHY", "HIERARCHIE"), "s.bvh"); },
                   "s.bvh", 1, "expected HIERARCHY at the start of a BVH file");
  expectParseError(
      [&] {
        readBvhText(edit(smallBvh(), "Zrotation Yrotation Xrotation\n    End",
                         "Zrotation Yrot Xrotation\n    End"),
                    "s.bvh");
      },
      "s.bvh", 9, "expected 3 channel names");
  expectParseError([&] { readBvhText(edit(smallBvh(), "OFFSET 0 0.5 0\n", ""), "s.bvh"); }, "s.bvh",
                   13, "joint 'Chest' (opened at line 6) has no OFFSET");
  expectParseError([&] { readBvhText(edit(smallBvh(), "JOINT Chest", "JOINT"), "s.bvh"); }, "s.bvh",
                   6, "expected a joint name after JOINT");
  expectParseError(
      [&] {
        readBvhText(edit(smallBvh(), "CHANNELS 3 Zrotation", "CHANNELS 3 Xrotation"), "s.bvh");
      },
      "s.bvh", 9, "channel Xrotation listed twice");
  expectParseError(
      [&] { readBvhText(edit(smallBvh(), "  }\n}\n", "  }\n"), "s.bvh"); }, "s.bvh", 15,
      "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'Hips', found 'MOTION'");
}

TEST(BvhReaderErrors, MissingFileIsAParseErrorWithoutLine) {
  const auto path = stepgraph::test::tempDir() / "absent.bvh";
  expectParseError([&] { readBvh(path); }, path.string(), 0, "cannot open");
}

TEST(BvhReader, SkipFramesDropsLeadingFramesAfterAnomalyDetection) {
  LoadOptions options;
  options.skipFrames = 1;
  const Motion m = readBvhText(smallBvh(), "small.bvh", options);
  EXPECT_EQ(m.frameCount(), 1);
  EXPECT_EQ(m.source().fileFrameOffset, 1);
  EXPECT_EQ(m.source().fileFrameCount, 2);
  EXPECT_DOUBLE_EQ(m.rootTranslationM(0).x(), 0.2);
  options.skipFrames = 2;
  expectParseError([&] { readBvhText(smallBvh(), "small.bvh", options); }, "small.bvh", 0,
                   "cannot skip 2 frames of a 2-frame file");
}

}  // namespace
}  // namespace stepgraph::io
