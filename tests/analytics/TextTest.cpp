// The shared text helpers: case folding, trimming, affixes and the three number spellings the
// outputs use (shortest round trip for provenance, fixed for reports, general for messages).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {
namespace {

TEST(Text, CaseTrimAndAffixes) {
  EXPECT_EQ(toLower("LeftFoot_L.BVH"), "leftfoot_l.bvh");
  EXPECT_EQ(trimmed("  walk>run\t\r\n"), "walk>run");
  EXPECT_EQ(trimmed(" \t "), "");
  EXPECT_TRUE(startsWith("cmu_asfamc/16", "cmu_"));
  EXPECT_FALSE(startsWith("cm", "cmu_"));
  EXPECT_TRUE(endsWith("16_15.amc#mirror", "#mirror"));
  EXPECT_FALSE(endsWith("mirror", "#mirror"));
}

TEST(Text, NumbersRoundTripOrFollowPrintf) {
  for (double v : {0.1, 1.0 / 60.0, 3.0, 1e-7, -2.5e300, 0.6}) {
    EXPECT_EQ(std::stod(shortestText(v)), v) << shortestText(v);
  }
  EXPECT_EQ(shortestText(0.1), "0.1");
  EXPECT_EQ(shortestText(3.0), "3");
  EXPECT_EQ(fixedText(1.005, 2), "1.00");  // printf's rounding of the binary value
  EXPECT_EQ(fixedText(2.5, 0), "2");
  EXPECT_EQ(fixedText(-0.125, 3), "-0.125");
  EXPECT_EQ(fixedText(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(fixedText(1e300, 1).size(), 303u);  // no truncation
  EXPECT_EQ(generalText(1.0 / 60.0), "0.0166667");
  EXPECT_EQ(generalText(1e6), "1e+06");
  EXPECT_EQ(generalText(2.5, 2), "2.5");
}

}  // namespace
}  // namespace stepgraph
