// docs/annotations.md's worked example is real: its annotations, applied to the shared takes,
// produce exactly the "Annotations applied" section the page shows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestData.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {
namespace {

// The fenced block after `marker` in the page, as a file holding it would read (lines joined,
// with the final newline).
std::string blockAfter(const std::string& page, const std::string& marker) {
  const size_t at = page.find(marker);
  if (at == std::string::npos) return {};
  const size_t open = page.find("```", at);
  const size_t start = page.find('\n', open) + 1;
  const size_t close = page.find("\n```", start);
  return page.substr(start, close - start) + "\n";
}

TEST(AnnotationsDoc, TheExampleProducesTheReportSectionShown) {
  STEPGRAPH_REQUIRE_MOCAP();
  std::ifstream in(test::sourceDir() / "docs" / "annotations.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string page = ss.str();
  const std::string file = blockAfter(page, "<!-- example annotations");
  const std::string shown = blockAfter(page, "<!-- example report -->");
  ASSERT_FALSE(file.empty());
  ASSERT_FALSE(shown.empty());
  const io::AnnotationsRead read = io::annotationsFromJson(file, "annotations.json");
  ASSERT_TRUE(read.ok()) << read.errors.front().where << ": " << read.errors.front().message;
  AnalysisOptions options;
  options.annotations = read.annotations;
  const DatasetAnalysis run = analyzeDataset(test::mocapDir() / "MANIFEST.tsv", options);
  ASSERT_TRUE(run.result.annotationErrors.empty());
  const std::string report = io::reportMarkdown(run.result, gaitOverview(run.result), {});
  const size_t begin = report.find("## Annotations applied");
  const size_t end = report.find("## Takes to check");
  ASSERT_NE(begin, std::string::npos);
  // The page's block ends at the last table row; the report continues with a blank line.
  EXPECT_EQ(report.substr(begin, end - begin - 1), shown)
      << "docs/annotations.md's example report is out of date; the report now reads:\n"
      << report.substr(begin, end - begin);
}

TEST(AnnotationsDoc, TheShippedExampleFileIsThePagesExample) {
  // docs/examples/annotations.json is what the user guide's studio screenshot loads (its
  // documented command is re-run by docs.studio-screenshots-match-their-commands): the page's
  // example, byte for byte, so the SHA-256 the page shows is the file's.
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string page = read(test::sourceDir() / "docs" / "annotations.md");
  const std::string example = blockAfter(page, "<!-- example annotations");
  ASSERT_FALSE(example.empty());
  EXPECT_EQ(read(test::sourceDir() / "docs" / "examples" / "annotations.json"), example);
}

}  // namespace
}  // namespace stepgraph::pipeline
