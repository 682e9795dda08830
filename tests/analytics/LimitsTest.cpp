// The limits table (Limits.h): parsing --limit, messages that say how to raise a limit, the
// motion-size check, and the resampler refusing before it allocates.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/OptionTable.h"
#include "stepgraph/analytics/Resample.h"

namespace stepgraph {
namespace {

TEST(Limits, AssignmentsParseAndCheckTheirValues) {
  Limits l;
  setLimitAssignment(l, "frames=5000000");
  EXPECT_EQ(l.frames, 5000000);
  setLimitAssignment(l, "file_bytes=2G");
  EXPECT_EQ(l.fileBytes, 2ull << 30);
  setLimitAssignment(l, "line_bytes=64K");
  EXPECT_EQ(l.lineBytes, 64ull << 10);
  setLimitAssignment(l, "min_frame_time_s=1e-5");
  EXPECT_DOUBLE_EQ(l.minFrameTimeS, 1e-5);
  EXPECT_EQ(limitValue(l, "frames"), "5000000");

  for (const char* bad : {"frames", "=5", "frames=", "frames=-1", "frames=1.5", "frames=nan",
                          "frames=inf", "value_magnitude=0", "nosuch=3", "joints=2X",
                          "max_frame_time_s=1e-6" /* below min_frame_time_s */}) {
    Limits copy = l;
    EXPECT_THROW(setLimitAssignment(copy, bad), std::invalid_argument) << bad;
    EXPECT_EQ(copy.frames, l.frames) << bad << ": a refused assignment changes nothing";
  }
  try {
    setLimitAssignment(l, "nosuch=3");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frames"), std::string::npos) << "lists the known keys";
  }
}

TEST(Limits, HintsNameTheLimitItsValueAndTheFlag) {
  const Limits defaults;
  const ScopedLimits scoped(defaults);
  EXPECT_EQ(limitHint("frames"), "(limit frames = 4000000 frames; raise it with --limit frames=N)");
  EXPECT_EQ(limitHint("file_bytes"),
            "(limit file_bytes = 8 GiB; raise it with --limit file_bytes=N)");
  const LimitError e("joints", "too many");
  EXPECT_EQ(e.key(), "joints");
  EXPECT_EQ(std::string(e.what()).rfind("too many (limit joints = 10000 joints", 0), 0u)
      << e.what();
}

TEST(Limits, MotionSizesAreCheckedWithoutOverflow) {
  const ScopedLimits scoped(Limits{});
  EXPECT_TRUE(exceededMotionLimit(2752, 38).empty());  // the largest shared take
  EXPECT_EQ(exceededMotionLimit(4e6 + 1, 1), "frames");
  EXPECT_EQ(exceededMotionLimit(10, 10001), "joints");
  EXPECT_EQ(exceededMotionLimit(1e6, 10000), "motion_bytes");  // 280 GB, no int overflow
  EXPECT_EQ(exceededMotionLimit(1e300, 1e300), "frames");
  Limits raised;
  raised.frames = 9'000'000'000'000LL;
  const ScopedLimits big(raised);
  // Motion counts frames in int: a raised limit still stops at INT_MAX.
  EXPECT_EQ(exceededMotionLimit(3e9, 1), "frames");
}

Motion twoFrames(double frameTimeS, int joints = 2) {
  Skeleton s;
  for (int j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = j - 1;
    s.addJoint(joint);
  }
  return Motion(s, frameTimeS, 2);
}

TEST(Limits, ResamplingRefusesBeforeAllocating) {
  const ScopedLimits scoped(Limits{});
  // The reproducer: 2 frames 100000 s apart to 60 fps would be 6,000,001 frames.
  try {
    (void)resample(twoFrames(100000.0), 1.0 / 60.0);
    FAIL() << "expected a LimitError";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.key(), "frames");
    EXPECT_NE(std::string(e.what()).find("--limit frames="), std::string::npos) << e.what();
  }
  // A tiny target frame time (1e-7 s: ten million frames a second) is refused the same way.
  EXPECT_THROW((void)resample(twoFrames(1.0), 1e-7), LimitError);
  // And a motion of many joints by its memory (600,001 frames of 1,000 joints: 16 GiB).
  try {
    (void)resample(twoFrames(10.0, 1000), 1.0 / 60000.0);
    FAIL() << "expected a LimitError";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.key(), "motion_bytes") << e.what();
  }
  // Within the limits nothing changes.
  EXPECT_EQ(resample(twoFrames(0.01), 0.005).frameCount(), 3);
  Limits raised;
  raised.frames = 10'000'000;
  raised.motionBytes = 4ull << 30;
  const ScopedLimits big(raised);
  EXPECT_EQ(resample(twoFrames(10.0, 1), 1.0 / 60.0).frameCount(), 601);
}

TEST(Limits, TheTableDocumentsEveryLimit) {
  const std::string md = limitsMarkdown();
  for (const LimitSpec& s : limitSpecs()) {
    EXPECT_NE(md.find("| `" + s.key + "` |"), std::string::npos) << s.key;
  }
  EXPECT_EQ(limitSpecs().size(), 10u);
}

// The limits are rows of the option table (group "limits"): the struct's initialisers are the
// rows' defaults, the rows' ranges are enforced, and the docs' tables come from the rows.
TEST(Limits, EveryLimitIsARowOfTheOptionTable) {
  const Limits defaults;
  size_t rows = 0;
  for (const OptionSpec& spec : optionTable()) rows += spec.group == "limits" ? 1 : 0;
  EXPECT_EQ(rows, limitSpecs().size());
  for (const LimitSpec& limit : limitSpecs()) {
    const OptionSpec* row = findOption("limits." + limit.key);
    ASSERT_NE(row, nullptr) << limit.key;
    EXPECT_EQ(row->doc, limit.doc);
    EXPECT_EQ(row->unit, limit.unit);
    ASSERT_TRUE(row->hasDefault) << limit.key;
    EXPECT_EQ(std::strtod(row->defaultText.c_str(), nullptr),
              std::strtod(limitValue(defaults, limit.key).c_str(), nullptr))
        << limit.key << ": Limits' initialiser and the row's default differ";
    EXPECT_TRUE(row->inRange(std::strtod(row->defaultText.c_str(), nullptr))) << limit.key;
  }
  // The row's range: above it is refused as below it is.
  Limits l;
  EXPECT_THROW(setLimit(l, "frames", "1e16"), std::invalid_argument);
  EXPECT_NO_THROW(setLimit(l, "frames", "9000000000000000"));
  EXPECT_NE(optionsReferenceMarkdown().find("| `limits.motion_bytes` | integer | `8589934592` |"),
            std::string::npos);
}

// The defaults admit a 2-hour 240 Hz capture of 100 joints (docs/performance.md, "Long
// captures") and still stop what no capture is.
TEST(Limits, DefaultsAdmitALongCaptureAndStillBoundHostileSizes) {
  const ScopedLimits scoped(Limits{});
  const double frames = 2.0 * 3600.0 * 240.0 + 1.0;
  EXPECT_TRUE(exceededMotionLimit(frames, 100).empty()) << motionSizeText(frames, 100);
  EXPECT_LE(motionBytes(frames, 100), 4.6 * 1073741824.0);            // 4.5 GiB in floats
  EXPECT_TRUE(exceededMotionLimit(20.0 * 60 * 120 + 1, 38).empty());  // issue 25's 20 minutes
  EXPECT_EQ(exceededMotionLimit(1e7, 1), "frames");
  EXPECT_EQ(exceededMotionLimit(3e6, 200), "motion_bytes");  // 16 GiB
  EXPECT_EQ(exceededMotionLimit(10, 10001), "joints");
}

}  // namespace
}  // namespace stepgraph
