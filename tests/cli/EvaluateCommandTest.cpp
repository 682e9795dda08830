// `stepgraph evaluate` end to end on the shared real takes (subject 127 holds several run>stop
// takes, so leave-one-out has folds to evaluate): the JSON's RMSEs are what its own wanted and
// real velocities give, a transition captured once is reported as not evaluable, and a rerun
// keeps the hand-written part of the report.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "CliRunner.h"
#include "TestData.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(EvaluateCommand, ReportsLeaveOneOutFoldsAndKeepsTheHandWrittenPart) {
  const fs::path dir = test::tempDir() / "evaluate";
  fs::create_directories(dir);
  const fs::path report = dir / "evaluation.md";
  const fs::path json = dir / "evaluation.json";
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string manifest = (test::mocapDir() / "MANIFEST.tsv").string();
  const test::CliResult r = test::runCli(
      {"evaluate", manifest, "--out", report.string(), "--json", json.string(), "--no-motion"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;

  std::ifstream in(json);
  const auto doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc["schema"], "stepgraph.evaluation/1");
  int evaluated = 0, notEvaluable = 0;
  for (const auto& fold : doc["folds"]) {
    if (!fold["graph_available"].get<bool>()) {
      ++notEvaluable;
      EXPECT_NE(fold["note"].get<std::string>().find("only capture"), std::string::npos);
      continue;
    }
    const auto& real = fold["real_mps"];
    for (const auto& score : fold["scores"]) {
      if (!score["planned"].get<bool>()) continue;
      ++evaluated;
      // The RMSE is over the steps both sides have.
      double sum = 0.0;
      int n = 0;
      for (size_t i = 0; i < real.size(); ++i) {
        if (score["wanted_mps"][i].is_null()) continue;
        const double d = score["wanted_mps"][i].get<double>() - real[i].get<double>();
        sum += d * d;
        ++n;
      }
      ASSERT_GT(n, 0);
      EXPECT_NEAR(score["rmse_mps"].get<double>(), std::sqrt(sum / n), 1e-9)
          << fold["take"] << " " << score["profile"];
    }
  }
  EXPECT_GT(evaluated, 0);
  EXPECT_GT(notEvaluable, 0) << "walk>run is captured once (127_04) in the samples";

  // The hand-written part below the marker survives a rerun; the generated part is replaced.
  std::string text = readText(report);
  const std::string marker = "<!-- Hand-written from here on:";
  const size_t at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  std::ofstream(report) << "stale generated text\n" << text.substr(at) << "\nAn analyst's note.\n";
  const test::CliResult again =
      test::runCli({"evaluate", manifest, "--out", report.string(), "--no-motion"});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  text = readText(report);
  EXPECT_EQ(text.find("stale generated text"), std::string::npos);
  EXPECT_NE(text.find("# Evaluation:"), std::string::npos);
  EXPECT_NE(text.find("An analyst's note."), std::string::npos);
  EXPECT_EQ(text.find(marker), text.rfind(marker)) << "one marker, not one per run";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stepgraph
