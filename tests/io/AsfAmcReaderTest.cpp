// ASF/AMC reader on constructed skeletons: the Acclaim conventions (C * M * C^-1, dof order,
// root order and axis, units), the mapping onto joints, and malformed input.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "IoTestUtil.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Units.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

using test::expectParseError;

Eigen::Matrix3d rot(int axis, double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}
constexpr int X = 0, Y = 1, Z = 2;

std::filesystem::path fixture(const std::string& name) {
  return stepgraph::test::sourceDir() / "tests/data/asfamc" / name;
}

Eigen::Vector3d positionOf(const Motion& m, int frame, const std::string& joint) {
  const int j = m.skeleton().find(joint);
  EXPECT_GE(j, 0) << joint;
  return j >= 0 ? computePose(m, frame).positionsM[static_cast<size_t>(j)]
                : Eigen::Vector3d::Zero().eval();
}

TEST(AsfAmcReader, TinySkeletonMatchesTheAcclaimFormulaByHand) {
  const Motion m = readAsfAmc(fixture("tiny.asf"), fixture("tiny_01.amc"));
  ASSERT_EQ(m.frameCount(), 3);
  EXPECT_EQ(m.source().format, "asf/amc");
  EXPECT_EQ(m.source().unitsGuess, "cmu");
  EXPECT_DOUBLE_EQ(m.source().unitScaleM, kCmuUnitM);
  EXPECT_DOUBLE_EQ(m.frameTimeS(), 1.0 / 120.0);
  // Joints: root, then bones depth first, leaf bones with end sites.
  const char* names[] = {"root", "lfemur", "ltibia", "ltibia_End", "spine", "spine_End"};
  ASSERT_EQ(m.jointCount(), 6);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(m.skeleton().joint(j).name, names[j]);
  EXPECT_TRUE(m.skeleton().joint(3).isEndSite);
  EXPECT_EQ(m.skeleton().joint(2).parent, 1);

  const Eigen::Vector3d femurDir = Eigen::Vector3d(0.34202, -0.939693, 0).normalized();
  // Values per frame f: root (1.5 + 0.1 f, 17 + 0.1 f, -3 + 0.5 f), angles (5 + f, -10 - f,
  // 15 + f); lfemur (-20 - f, 5 + f, 10 + f); ltibia 45 - f; spine rz 12 + f, rx -7 - f.
  for (int f = 0; f < 3; ++f) {
    const double d = f;
    const Eigen::Vector3d rootT(1.5 + 0.1 * d, 17.0 + 0.1 * d, -3.0 + 0.5 * d);
    // :root order TX TY TZ RX RY RZ, axis XYZ, orientation 0: R = Rz * Ry * Rx.
    const Eigen::Matrix3d rootR = rot(Z, 15 + d) * rot(Y, -10 - d) * rot(X, 5 + d);
    // lfemur: axis 0 0 20 XYZ -> C = Rz(20); dof rx ry rz -> M = Rz * Ry * Rx.
    const Eigen::Matrix3d cFemur = rot(Z, 20);
    const Eigen::Matrix3d femurL =
        cFemur * (rot(Z, 10 + d) * rot(Y, 5 + d) * rot(X, -20 - d)) * cFemur.transpose();
    const Eigen::Matrix3d tibiaL = cFemur * rot(X, 45 - d) * cFemur.transpose();
    // spine: axis -90 10 5 XYZ -> C = Rz(5) Ry(10) Rx(-90); dof "rz rx": rz applied first.
    const Eigen::Matrix3d cSpine = rot(Z, 5) * rot(Y, 10) * rot(X, -90);
    const Eigen::Matrix3d spineL = cSpine * (rot(X, -7 - d) * rot(Z, 12 + d)) * cSpine.transpose();

    const Eigen::Vector3d tibia = rootT + rootR * femurL * (femurDir * 7.5);
    const Eigen::Vector3d tibiaEnd = tibia + rootR * femurL * tibiaL * (femurDir * 7.7);
    const Eigen::Vector3d spineEnd = rootT + rootR * spineL * Eigen::Vector3d(0, 14, 0);
    const double s = kCmuUnitM;
    EXPECT_LT((positionOf(m, f, "root") - rootT * s).norm(), 1e-12) << f;
    EXPECT_LT((positionOf(m, f, "lfemur") - rootT * s).norm(), 1e-12) << f;
    EXPECT_LT((positionOf(m, f, "ltibia") - tibia * s).norm(), 1e-6) << f;
    EXPECT_LT((positionOf(m, f, "ltibia_End") - tibiaEnd * s).norm(), 1e-6) << f;
    EXPECT_LT((positionOf(m, f, "spine_End") - spineEnd * s).norm(), 1e-6) << f;
  }
}

TEST(AsfAmcReader, ChannelsRecordTheDofsInBvhOrder) {
  const Motion m = readAsfAmc(fixture("tiny.asf"), fixture("tiny_01.amc"));
  const auto& sk = m.skeleton();
  const std::vector<Channel> root = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                     Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
  EXPECT_EQ(sk.joint(sk.find("root")).channels, root);
  EXPECT_EQ(sk.joint(sk.find("ltibia")).channels, std::vector<Channel>{Channel::Xrotation});
  // dof "rz rx": BVH lists rotations in product order, the reverse of the application order.
  EXPECT_EQ(sk.joint(sk.find("spine")).channels,
            (std::vector<Channel>{Channel::Xrotation, Channel::Zrotation}));
  EXPECT_TRUE(sk.joint(sk.find("spine_End")).channels.empty());
}

TEST(AsfAmcReader, FrameTimeAndUnitOptions) {
  LoadOptions options;
  options.frameTimeS = 1.0 / 60.0;
  options.unitScaleM = 0.01;
  const Motion m = readAsfAmc(fixture("tiny.asf"), fixture("tiny_01.amc"), options);
  EXPECT_DOUBLE_EQ(m.frameTimeS(), 1.0 / 60.0);
  EXPECT_EQ(m.source().unitsGuess, "override");
  EXPECT_TRUE(m.rootTranslationM(0).isApprox(Eigen::Vector3d(0.015, 0.17, -0.03), 1e-12));
}

const char* const kRadAsf =
    ":units\n  length 1\n  angle rad\n:root\n  order RZ TX RX TY RY TZ\n  axis ZYX\n"
    "  position 0 0 0\n  orientation 0.1 0.2 0.3\n:bonedata\n  begin\n    name a\n"
    "    direction 0 -1 0\n    length 30\n    axis 0.5 0 0 ZYX\n    dof tx ry l\n  end\n"
    "  begin\n    name b\n    direction 0 -1 0\n    length 30\n    axis 0 0 0 XYZ\n  end\n"
    ":hierarchy\n  begin\n    root a\n    a b\n  end\n";

TEST(AsfAmcReader, RadiansShuffledRootOrderTranslationAndLengthDofs) {
  // Root values in the :root order RZ TX RX TY RY TZ; bone a: tx ry l.
  const std::string amc = "1\nroot 0.3 1 0.1 2 0.2 3\na 4 0.25 5\n";
  LoadOptions options;
  options.unitScaleM = 1.0;  // keep file units
  const Motion m = readAsfAmcText(kRadAsf, amc, "rad.amc", options);
  EXPECT_EQ(m.source().unitsGuess, "override");
  auto r = [](int axis, double rad) {
    return Eigen::AngleAxisd(rad, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
  };
  // axis ZYX (orientation about x, y, z = 0.1, 0.2, 0.3): Z applied first -> Rx Ry Rz.
  const Eigen::Matrix3d cRoot = r(X, 0.1) * r(Y, 0.2) * r(Z, 0.3);
  // Rotations applied in the order RZ, RX, RY.
  const Eigen::Matrix3d rootR = cRoot * (r(Y, 0.2) * r(X, 0.1) * r(Z, 0.3)) * cRoot.transpose();
  const Eigen::Vector3d rootT(1, 2, 3);
  const Eigen::Matrix3d cA = r(X, 0.5);  // only x is non-zero
  // Bone a at the root, moved by C * (tx, 0, 0); it turns by ry; `l` stretches it by 5.
  const Eigen::Vector3d a = rootT + rootR * (cA * Eigen::Vector3d(4, 0, 0));
  const Eigen::Matrix3d aL = cA * r(Y, 0.25) * cA.transpose();
  const Eigen::Vector3d b = a + rootR * aL * Eigen::Vector3d(0, -35, 0);
  const Eigen::Vector3d bEnd = b + rootR * aL * Eigen::Vector3d(0, -30, 0);
  EXPECT_LT((positionOf(m, 0, "root") - rootT).norm(), 1e-12);
  EXPECT_LT((positionOf(m, 0, "a") - a).norm(), 1e-6);
  EXPECT_LT((positionOf(m, 0, "b") - b).norm(), 1e-6);
  EXPECT_LT((positionOf(m, 0, "b_End") - bEnd).norm(), 1e-6);
}

TEST(AsfAmcReader, AmcDegreesKeywordOverridesAsfRadians) {
  const std::string amc = ":DEGREES\n1\nroot 0 0 0 0 0 0\na 0 90 0\n";
  LoadOptions options;
  options.unitScaleM = 1.0;
  const Motion m = readAsfAmcText(kRadAsf, amc, "deg.amc", options);
  const int a = m.skeleton().find("a");
  // 90 degrees about the bone's y axis.
  EXPECT_NEAR(m.localRotation(0, a).angularDistance(Eigen::Quaterniond::Identity()), M_PI / 2,
              1e-6);
}

TEST(AsfAmcReader, UnitGuessFromHeightWhenUnitsAreAbsent) {
  // 60 units tall without :units length: guessUnit decides (inches -> 1.52 m).
  std::string asf = kRadAsf;
  asf.replace(asf.find("  length 1\n"), 11, "");
  const Motion m = readAsfAmcText(asf, "1\nroot 0 0 0 0 0 0\na 0 0 0\n", "guess.amc");
  EXPECT_EQ(m.source().unitsGuess, "inch");
  EXPECT_NEAR(restHeightM(m), 60 * 0.0254, 1e-12);
}

TEST(AsfAmcReader, MissingBonesWithoutFullySpecifiedKeepPreviousValues) {
  const std::string amc = "1\nroot 0.3 1 0.1 2 0.2 3\na 4 0.25 5\n2\nroot 0.3 1 0.1 2 0.2 3\n";
  LoadOptions options;
  options.unitScaleM = 1.0;
  const Motion m = readAsfAmcText(kRadAsf, amc, "gap.amc", options);
  ASSERT_EQ(m.frameCount(), 2);
  const int a = m.skeleton().find("a");
  EXPECT_TRUE(m.localRotation(1, a).isApprox(m.localRotation(0, a), 1e-15));
  bool warned = false;
  for (const auto& w : m.source().warnings)
    warned = warned || w.find("has no line for bone 'a'") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(AsfAmcReader, AsfAloneGivesTheRestPose) {
  const Motion m = loadMotion(fixture("tiny.asf"));
  EXPECT_EQ(m.frameCount(), 1);
  EXPECT_EQ(m.source().format, "asf");
  EXPECT_NEAR(positionOf(m, 0, "spine_End").y(), 14 * kCmuUnitM, 1e-6);
}

TEST(AsfAmcReader, FindsTheSkeletonNextToTheAmc) {
  const auto dir = stepgraph::test::tempDir();
  const std::string asf = readFileText(fixture("tiny.asf"));
  const std::string amc = readFileText(fixture("tiny_01.amc"));
  writeFileAtomic(dir / "one/tiny.asf", asf);
  writeFileAtomic(dir / "one/take_01.amc", amc);
  EXPECT_EQ(findAsfForAmc(dir / "one/take_01.amc"), dir / "one/tiny.asf");
  EXPECT_EQ(loadMotion(dir / "one/take_01.amc").frameCount(), 3);

  // Several skeletons: the one whose name prefixes the AMC's (the longest prefix).
  writeFileAtomic(dir / "many/12.asf", asf);
  writeFileAtomic(dir / "many/127.asf", asf);
  writeFileAtomic(dir / "many/99.asf", asf);
  writeFileAtomic(dir / "many/127_04.amc", amc);
  writeFileAtomic(dir / "many/55_01.amc", amc);
  EXPECT_EQ(findAsfForAmc(dir / "many/127_04.amc"), dir / "many/127.asf");
  expectParseError([&] { findAsfForAmc(dir / "many/55_01.amc"); },
                   (dir / "many/55_01.amc").string(), 0, "several .asf skeletons");
  // --skeleton overrides the search.
  LoadOptions options;
  options.skeletonPath = dir / "one/tiny.asf";
  EXPECT_EQ(loadMotion(dir / "many/55_01.amc", options).frameCount(), 3);

  writeFileAtomic(dir / "none/x.amc", amc);
  expectParseError([&] { loadMotion(dir / "none/x.amc"); }, (dir / "none/x.amc").string(), 0,
                   "no .asf skeleton in");
}

// ---- malformed input ------------------------------------------------------------------------

const char* const kTinyAmcHeader = ":FULLY-SPECIFIED\n:DEGREES\n";

std::string tinyAsf() {
  return readFileText(fixture("tiny.asf"));
}

TEST(AsfAmcReaderErrors, AmcErrorsNameTheLine) {
  const std::string asf = tinyAsf();
  const std::string h = kTinyAmcHeader;
  const std::string good = "1\nroot 1 2 3 4 5 6\nlfemur 1 2 3\nltibia 4\nspine 5 6\n";
  auto load = [&](const std::string& amc) { readAsfAmcText(asf, amc, "t.amc", {}, "t.asf"); };
  expectParseError([&] { load(h + "1\nroot 1 2 3 4 5 6\nlfemr 1 2 3\n"); }, "t.amc", 5,
                   "unknown bone 'lfemr'");
  expectParseError([&] { load(h + "1\nroot 1 2 3 4 5 6\nlfemur 1 2\n"); }, "t.amc", 5,
                   "expected 3 values for bone 'lfemur' (its dofs), found 2");
  expectParseError([&] { load(h + "1\nroot 1 2 3 4 5 6\nlfemur 1 2 3 4\n"); }, "t.amc", 5,
                   "expected 3 values for bone 'lfemur' (its dofs), found 4");
  expectParseError([&] { load(h + "1\nroot 1 2 3 4 5 6\nlfemur 1 two 3\n"); }, "t.amc", 5,
                   "expected a number for value 2 of bone 'lfemur', found 'two'");
  expectParseError([&] { load(h + "1\nroot 1 2 3 4 nan 6\n"); }, "t.amc", 4,
                   "expected a finite number for value 5 of bone 'root', found 'nan'");
  expectParseError([&] { load(h + "root 1 2 3 4 5 6\n"); }, "t.amc", 3,
                   "expected a frame number line before bone values");
  expectParseError([&] { load(h); }, "t.amc", 2, "no frames");
  expectParseError([&] { load(h + good + "ltibia 5\n"); }, "t.amc", 8,
                   "bone 'ltibia' appears twice in frame 1 (first at line 6)");
  expectParseError([&] { load(h + good + "1\n" + good.substr(2)); }, "t.amc", 8,
                   "frame number 1 after frame 1: expected increasing frame numbers");
  // Truncated: the last frame stops before its last bone.
  expectParseError([&] { load(h + good + "2\nroot 1 2 3 4 5 6\nlfemur 1 2 3\n"); }, "t.amc", 10,
                   "frame 2 (line 8) has no line for bone 'ltibia': expected all 4 bones with "
                   "dofs (:FULLY-SPECIFIED); the file may be truncated");
  // Truncated mid-line.
  expectParseError([&] { load(h + good + "2\nroot 1 2 3"); }, "t.amc", 9,
                   "expected 6 values for bone 'root' (its dofs), found 3 (the file ends "
                   "mid-frame: truncated?)");
}

TEST(AsfAmcReaderErrors, AsfErrorsNameTheLine) {
  const std::string asf = tinyAsf();
  const std::string amc = "1\nroot 1 2 3 4 5 6\n";
  auto load = [&](const std::string& text) { readAsfAmcText(text, amc, "t.amc", {}, "t.asf"); };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = asf;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    return s;
  };
  expectParseError([&] { load(replaced("lfemur ltibia", "lfemur ltibiaa")); }, "t.asf", 47,
                   "unknown bone 'ltibiaa' in :hierarchy");
  expectParseError([&] { load(replaced("dof rx ry rz", "dof rx ry rw")); }, "t.asf", 22,
                   "expected dof names (rx ry rz tx ty tz l), found 'rw'");
  expectParseError([&] { load(replaced("     direction 0 1 0\n", "")); }, "t.asf", 36,
                   "bone 'spine' has no 'direction'");
  expectParseError([&] { load(replaced("length 7.7", "length 7,7")); }, "t.asf", 31,
                   "expected a bone length, found '7,7'");
  expectParseError([&] { load(replaced("axis 0 0 20 XYZ", "axis 0 0 20 XYX")); }, "t.asf", 32,
                   "expected a rotation order such as XYZ");
  expectParseError([&] { load(asf.substr(0, asf.find(":hierarchy"))); }, "t.asf", 43,
                   "no :hierarchy section");
  expectParseError([&] { load(replaced("    lfemur ltibia\n  end\n", "    lfemur ltibia\n")); },
                   "t.asf", 47, "unexpected end of :hierarchy: expected 'end'");
  expectParseError([&] { load(replaced("root lfemur spine", "root lfemur spine ltibia")); },
                   "t.asf", 47, "bone 'ltibia' already has a parent (line 46)");
  expectParseError([&] { load(""); }, "t.asf", 0, "empty file");
}

}  // namespace
}  // namespace stepgraph::io
