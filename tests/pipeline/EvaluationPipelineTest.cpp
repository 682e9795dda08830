// The evaluation as the pipeline runs it (pipeline/Evaluation.h): annotated takes the dataset
// does not list stop it before anything loads, one analysis feeds the folds and the folds
// without rest anchors, and the report's writer reads nothing but the run (io/EvaluationReport).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "TestData.h"
#include "stepgraph/io/EvaluationReport.h"
#include "stepgraph/pipeline/Evaluation.h"

namespace stepgraph::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(EvaluationPipeline, UnknownAnnotatedTakesStopItBeforeLoading) {
  STEPGRAPH_REQUIRE_MOCAP();
  EvaluationOptions options;
  options.analysis.annotations.source = "constructed";
  options.analysis.annotations.takes["no/such/take.bvh"].excludeReason = "typo";
  const EvaluationRun run = evaluateDataset(test::mocapDir() / "MANIFEST.tsv", options);
  ASSERT_EQ(run.annotationErrors.size(), 1u);
  EXPECT_NE(run.annotationErrors[0].message.find("unknown take"), std::string::npos)
      << run.annotationErrors[0].message;
  EXPECT_TRUE(run.dataset.takes.empty());
  EXPECT_FALSE(run.evaluated);
}

TEST(EvaluationPipeline, OneAnalysisFeedsTheFoldsAndTheFoldsWithoutRestAnchors) {
  STEPGRAPH_REQUIRE_MOCAP();
  EvaluationOptions options;
  options.synthesiseMotion = false;
  options.bootstrap.resamples = 200;
  options.analysis.createdUtc = "2000-01-01T00:00:00Z";
  const EvaluationRun run = evaluateDataset(test::mocapDir() / "MANIFEST.tsv", options);
  ASSERT_TRUE(run.evaluated);
  EXPECT_TRUE(run.annotationErrors.empty());
  EXPECT_EQ(run.dataset.takes.size(), test::manifestTakes().size());
  EXPECT_EQ(run.result.analysedTakes, static_cast<int>(run.analysis.takes.size()));
  ASSERT_GT(run.countedFolds(), 0);
  // The same folds without the rest extension: no anchor anywhere, and some fold had one.
  ASSERT_EQ(run.withoutRestAnchors.folds.size(), run.result.folds.size());
  int anchored = 0;
  for (size_t i = 0; i < run.result.folds.size(); ++i) {
    const FoldResult& with = run.result.folds[i];
    const FoldResult& without = run.withoutRestAnchors.folds[i];
    EXPECT_EQ(with.take, without.take);
    EXPECT_FALSE(without.anchors.restBefore || without.anchors.restAfter) << without.take;
    anchored += with.anchors.restBefore || with.anchors.restAfter;
  }
  EXPECT_GT(anchored, 0);

  // The writer: every section from the run alone, the JSON in its schema, the summary.
  io::EvaluationReportContext context;
  context.command = "stepgraph evaluate (test)";
  context.loadedTakes = static_cast<int>(run.dataset.takes.size());
  const std::string md =
      io::evaluationMarkdown(run.result, options, &run.withoutRestAnchors, run.analysis, context);
  for (const char* section : {"## Headline", "## Per transition", "## Why", "## Robustness",
                              "## Per fold", "## Folds not counted", "## JSON output"}) {
    EXPECT_NE(md.find(section), std::string::npos) << section;
  }
  EXPECT_EQ(md.find("## Motion quality"), std::string::npos) << "no motion was synthesised";
  EXPECT_NE(md.find("rest steps given as end steps"), std::string::npos);
  const nlohmann::json json =
      nlohmann::json::parse(io::evaluationJson(run.result, options, run.analysis));
  EXPECT_EQ(json.at("schema"), io::kEvaluationSchema);
  EXPECT_EQ(json.at("folds").size(), run.result.folds.size());
  EXPECT_TRUE(json.at("annotations").is_null());
  const std::string summary = io::evaluationSummary(run.result, options, 1.0, "x.md");
  EXPECT_EQ(summary.rfind("counted " + std::to_string(run.countedFolds()) + " of ", 0), 0u)
      << summary;
}

TEST(EvaluationPipeline, TheHandWrittenPartSurvivesARewrite) {
  const fs::path dir = test::tempDir();
  const std::string first = io::withHandWrittenPart("# generated\n", (dir / "none.md").string());
  ASSERT_NE(first.find("Hand-written from here on"), std::string::npos);
  const std::string edited = first + "Our reading: the graph wins on walk>run.\n";
  std::ofstream(dir / "report.md") << edited;
  const std::string again =
      io::withHandWrittenPart("# generated again\n", (dir / "report.md").string());
  EXPECT_EQ(again.rfind("# generated again\n", 0), 0u);
  EXPECT_NE(again.find("Our reading: the graph wins on walk>run."), std::string::npos);
  EXPECT_EQ(again.find("# generated\n"), std::string::npos);
}

}  // namespace
}  // namespace stepgraph::pipeline
