// Hostile input through the motion readers and the writer: every limit of Limits.h enforced with
// a message that names the file, the line, the limit and the flag that raises it; messages that
// stay small and printable whatever the file held; output linear in the input.
#include <gtest/gtest.h>

#include <string>

#include "IoTestUtil.h"
#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::io {
namespace {

using test::expectParseError;

const char* const kHierarchy =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Yrotation Xrotation\n  JOINT Chest\n  {\n    OFFSET 0 0.5 0\n    CHANNELS 3 "
    "Zrotation Yrotation Xrotation\n    End Site\n    {\n      OFFSET 0 1.0 0\n    }\n  }\n}\n";

std::string bvh(const std::string& frameTime = "0.01",
                const std::string& frame0 = "0 1 0 0 0 0 0 0 0",
                const std::string& hierarchy = kHierarchy) {
  return hierarchy + "MOTION\nFrames: 2\nFrame Time: " + frameTime + "\n" + frame0 +
         "\n0.1 1 0 0 0 0 0 0 0\n";
}

// A chain of `n` joints, each the child of the one before.
std::string chain(int n) {
  std::string s = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n";
  for (int i = 1; i < n; ++i) s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 1; i < n; ++i) s += "}\n";
  return s + "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
}

TEST(SafeText, Utf8ChecksAndReplacement) {
  EXPECT_TRUE(isValidUtf8("plain"));
  EXPECT_TRUE(
      isValidUtf8("H\xC3\xBC"
                  "fte \xE2\x82\xAC \xF0\x9F\x98\x80"));
  for (const char* bad : {"\xFF",
                          "H\xFC"
                          "fte",
                          "\xC0\xAF" /* overlong */, "\xED\xA0\x80" /* surrogate */,
                          "\xF4\x90\x80\x80" /* > U+10FFFF */, "\xE2\x82" /* truncated */}) {
    EXPECT_FALSE(isValidUtf8(bad)) << bad;
    EXPECT_TRUE(isValidUtf8(validUtf8(bad))) << bad;
  }
  EXPECT_EQ(validUtf8("H\xFC"
                      "fte"),
            "H\xEF\xBF\xBD"
            "fte");
  EXPECT_EQ(printable("a\xFF"
                      "b\x01"),
            "a\\xffb\\x01");
  EXPECT_EQ(printable("keep\ttabs and\nlines"), "keep\ttabs and\nlines");
}

TEST(SafeText, AHugeTokenIsCutWithAnEllipsis) {
  const std::string token(2'000'000, 'A');
  const std::string shown = printable("found '" + token + "' here");
  EXPECT_LT(shown.size(), 300u);
  EXPECT_NE(shown.find("..."), std::string::npos);
  EXPECT_NE(shown.find("here"), std::string::npos) << "the words after it survive";
  EXPECT_LE(printable(std::string(100000, 'x') + std::string(100000, ' ')).size(), 4200u);
  EXPECT_EQ(quoteToken("short"), "'short'");
  EXPECT_EQ(quoteToken(std::string(100, 'y')).size(), 2 + 40 + 3u);
}

TEST(HostileBvh, InvalidUtf8IsEscapedInMessages) {
  const std::string what =
      expectParseError([] { readBvhText("\xFF\n", "g.bvh"); }, "g.bvh", 1, "expected HIERARCHY");
  EXPECT_TRUE(isValidUtf8(what)) << what;
  EXPECT_NE(what.find("\\xff"), std::string::npos) << what;
}

TEST(HostileBvh, AHugeTokenIsNotEchoed) {
  const std::string junk(900'000, '\x80');  // within the line limit, no blank in it
  const std::string what = expectParseError(
      [&] { readBvhText("HIERARCHY\n" + junk + "\n", "t.bvh"); }, "t.bvh", 2, "expected ROOT");
  EXPECT_LT(what.size(), 1000u);
  EXPECT_TRUE(isValidUtf8(what));
}

TEST(HostileBvh, FrameTimeOutsideTheLimits) {
  const std::string what =
      expectParseError([] { readBvhText(bvh("50000"), "f.bvh"); }, "f.bvh", 18, "at most 10 s");
  EXPECT_NE(what.find("--limit max_frame_time_s="), std::string::npos) << what;
  expectParseError([] { readBvhText(bvh("1e-300"), "f.bvh"); }, "f.bvh", 18, "at least");
  // An override must fit as well, and be a number at all.
  LoadOptions options;
  options.frameTimeS = 1e-7;
  expectParseError([&] { readBvhText(bvh(), "f.bvh", options); }, "f.bvh", 0,
                   "--limit min_frame_time_s=");
  options.frameTimeS = std::nan("");
  expectParseError([&] { readBvhText(bvh(), "f.bvh", options); }, "f.bvh", 0,
                   "frame time override");
  options = {};
  options.unitScaleM = std::numeric_limits<double>::infinity();
  expectParseError([&] { readBvhText(bvh(), "f.bvh", options); }, "f.bvh", 0, "unit scale");
  // Raised, the file reads.
  Limits raised;
  raised.maxFrameTimeS = 100000.0;
  const ScopedLimits scoped(raised);
  EXPECT_EQ(readBvhText(bvh("50000"), "f.bvh").frameCount(), 2);
}

TEST(HostileBvh, ValuesBeyondAnyPlausibleMotion) {
  expectParseError([] { readBvhText(bvh("0.01", "1e308 1 0 0 0 0 0 0 0"), "v.bvh"); }, "v.bvh", 19,
                   "--limit value_magnitude=");
  std::string offset = kHierarchy;
  offset.replace(offset.find("OFFSET 0 0.5 0"), 14, "OFFSET 0 1e308 0");
  expectParseError([&] { readBvhText(bvh("0.01", "0 1 0 0 0 0 0 0 0", offset), "v.bvh"); }, "v.bvh",
                   8, "value_magnitude");
  expectParseError([] { readBvhText(bvh("0.01", "nan 1 0 0 0 0 0 0 0"), "v.bvh"); }, "v.bvh", 19,
                   "NaN and infinity");
}

TEST(HostileBvh, FramesJointsDepthAndLinesAreLimited) {
  std::string frames = bvh();
  frames.replace(frames.find("Frames: 2"), 9, "Frames: 2000000000");
  expectParseError([&] { readBvhText(frames, "n.bvh"); }, "n.bvh", 17, "--limit frames=");
  Limits small;
  small.joints = 50;
  small.depth = 20;
  small.lineBytes = 100;
  const ScopedLimits scoped(small);
  // Joint j20 (line 6 + 3 * 19) is the 21st level.
  expectParseError([] { readBvhText(chain(30), "d.bvh"); }, "d.bvh", 6 + 3 * 19, "--limit depth=");
  Limits wide = small;
  wide.depth = 1000;
  const ScopedLimits scopedWide(wide);
  expectParseError([] { readBvhText(chain(60), "j.bvh"); }, "j.bvh", 6 + 3 * 49, "--limit joints=");
  expectParseError(
      [] { readBvhText(bvh("0.01", "0 1 0 0 0 0 0 0 0" + std::string(100, ' ')), "l.bvh"); },
      "l.bvh", 19, "line of 117 bytes");
}

TEST(HostileBvh, DeepHierarchiesWriteInLinearSpace) {
  // Within raised limits, 5,000 nested joints read and write back: the writer's indentation
  // stops growing, so the text stays linear in the joints (it was quadratic: 2.5 GB for 100,000).
  Limits raised;
  raised.joints = 100000;
  raised.depth = 100000;
  const ScopedLimits scoped(raised);
  const Motion m = readBvhText(chain(5000), "deep.bvh");
  const std::string written = bvhToString(m);
  EXPECT_LT(written.size(), 5000u * 400u) << "about 240 bytes per joint, whatever the depth";
  EXPECT_EQ(readBvhText(written, "back.bvh").jointCount(), m.jointCount());
}

TEST(HostileBvh, TinyFrameTimesWriteExactly) {
  // The writer rounded values below 1e-12 to 0, the frame time included: 1e-300 s came back
  // as 0, which does not read. Written exactly, the reader now names the limit instead.
  Motion m = readBvhText(bvh(), "small.bvh");
  m.setFrameTimeS(1e-300);
  const std::string written = bvhToString(m);
  EXPECT_NE(written.find("Frame Time: 1e-300"), std::string::npos);
  expectParseError([&] { readBvhText(written, "w.bvh"); }, "w.bvh", 18, "min_frame_time_s");
}

std::string fixture(const std::string& name) {
  return readFileText(stepgraph::test::sourceDir() / "tests" / "data" / "asfamc" / name);
}

TEST(HostileAsfAmc, LimitsAndValues) {
  const std::string asf = fixture("tiny.asf");
  const std::string amc = fixture("tiny_01.amc");
  std::string huge = amc;
  huge.replace(huge.find("ltibia 45"), 9, "ltibia 1e308");
  expectParseError([&] { readAsfAmcText(asf, huge, "t.amc"); }, "t.amc", 7, "value_magnitude");
  std::string length = asf;
  length.replace(length.find("length 7.5"), 10, "length 1e308");
  expectParseError([&] { readAsfAmcText(length, amc, "t.amc", {}, "t.asf"); }, "t.asf", 20,
                   "value_magnitude");
  std::string manyFrames;  // not fully specified: bones without a line keep their values
  for (int f = 1; f <= 40; ++f) manyFrames += std::to_string(f) + "\nroot 0 0 0 0 0 0\n";
  Limits small;
  small.frames = 30;
  const ScopedLimits scoped(small);
  // Frame 31 starts at line 61.
  expectParseError([&] { readAsfAmcText(asf, manyFrames, "m.amc"); }, "m.amc", 61,
                   "--limit frames=");
  LoadOptions options;
  options.frameTimeS = 50000.0;
  expectParseError([&] { readAsfAmcText(asf, amc, "t.amc", options); }, "t.amc", 0,
                   "max_frame_time_s");
}

TEST(HostileAsfAmc, ABoneGivesEachKeyOnce) {
  // Found by fuzz_asfamc: a bone whose `dof` line came twice (`dof rx`, then `dof rz rx`) got
  // the channels rx rz rx, and the BVH written from it did not re-read. Any key that would
  // override or extend an earlier one of the same bone is an error with both lines.
  const std::string asf = fixture("tiny.asf");
  const size_t dofLine = asf.find("    dof rz rx\n");
  ASSERT_NE(dofLine, std::string::npos);
  for (const char* again : {"    dof rx\n", "     name other\n", "     length 3\n"}) {
    std::string twice = asf;
    twice.insert(dofLine + std::string("    dof rz rx\n").size(), again);
    expectParseError([&] { readAsfText(twice, "t.asf"); }, "t.asf", 43,
                     "expected it once per bone");
  }
  EXPECT_NO_THROW(readAsfText(asf, "t.asf"));
}

TEST(HostileAsfAmc, ManyBonesAreLimited) {
  std::string asf = ":root\n  order TX TY TZ RX RY RZ\n:bonedata\n";
  for (int b = 0; b < 40; ++b) {
    asf += "begin\n name b" + std::to_string(b) + "\n direction 0 1 0\n length 1\nend\n";
  }
  asf += ":hierarchy\nbegin\n root b0\nend\n";
  Limits small;
  small.joints = 20;
  const ScopedLimits scoped(small);
  expectParseError([&] { readAsfText(asf, "b.asf"); }, "b.asf", 4 + 5 * 19, "--limit joints=");
}

TEST(HostileLimits, TheDocumentedTableIsTheCodes) {
  const std::string doc = readFileText(stepgraph::test::sourceDir() / "docs" / "reliability.md");
  EXPECT_NE(doc.find(limitsMarkdown()), std::string::npos)
      << "regenerate the limits table of docs/reliability.md: stepgraph --list-limits";
}

}  // namespace
}  // namespace stepgraph::io
