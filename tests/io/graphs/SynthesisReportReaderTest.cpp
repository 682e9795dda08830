// The synthesis report's overlay reader (io/SynthesisReportReader.h): what the band chart draws
// of a report, read strictly, with the file and the line or key in every error.
#include <gtest/gtest.h>

#include <string>

#include "TestData.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SynthesisReportReader.h"

namespace stepgraph::io {
namespace {

std::string errorOf(const std::string& text) {
  try {
    synthesisOverlayFromJson(text, "r.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SynthesisReportReader, ReadsTheConstructedReport) {
  const SynthesisOverlay o =
      readSynthesisOverlay(test::sourceDir() / "tests" / "data" / "synthesis" / "report.json");
  EXPECT_EQ(o.origin, "walk");
  EXPECT_EQ(o.target, "run");
  ASSERT_EQ(o.requested.alignedStep.size(), 3u);
  EXPECT_EQ(o.requested.alignedStep.front(), -1.0);
  EXPECT_DOUBLE_EQ(o.requested.speedMps.back(), 3.79);
  // The last step's achieved speed is null (not measured): the profile is one shorter.
  ASSERT_EQ(o.achieved.alignedStep.size(), 2u);
  EXPECT_DOUBLE_EQ(o.achieved.speedMps[1], 2.38);
  EXPECT_EQ(o.linear.speedMps.size(), 3u);
  EXPECT_EQ(o.description, "walk 1.30 m/s > run 3.80 m/s, lambda 1.060");
  EXPECT_TRUE(overlayMatches(o, "walk", "run"));
  EXPECT_FALSE(overlayMatches(o, "run", "walk"));
}

TEST(SynthesisReportReader, RefusesWhatIsNoReportNamingTheFileAndWhere) {
  EXPECT_NE(errorOf("{\n\"schema\": \"stepgraph.synthesis/1\",\n \"steps\": [ }").find("r.json:3"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"schema\": \"stepgraph.synthesis/1\",\n\"schema\": \"x\", \"steps\": []}")
                .find("r.json:2: duplicate key"),
            std::string::npos)
      << errorOf("{\"schema\": \"stepgraph.synthesis/1\",\n\"schema\": \"x\", \"steps\": []}");
  EXPECT_NE(errorOf("{\"schema\": \"other/2\", \"steps\": []}").find("schema 'other/2'"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"schema\": \"stepgraph.synthesis/1\", \"steps\": [{\"aligned_step\": 0, "
                    "\"achieved_mps\": \"fast\"}]}")
                .find("steps[0].achieved_mps: expected a speed"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"schema\": \"stepgraph.synthesis/1\", \"steps\": [{\"aligned_step\": "
                    "99999999999, \"wanted_mps\": 1}]}")
                .find("within the frames limit"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"schema\": \"stepgraph.synthesis/1\", \"steps\": [{\"aligned_step\": 0, "
                    "\"wanted_mps\": 1e400}]}")
                .find("r.json"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"schema\": 3, \"steps\": []}").find("schema: expected text"),
            std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
}

}  // namespace
}  // namespace stepgraph::io
