// `stepgraph evaluate` end to end on the shared real takes: every fold's numbers in the JSON
// follow the design (the held-out capture is never in its fold graph, compared steps are a
// contiguous run of aligned indices inside the fold graph's window, only interior steps are
// scored, end velocities are clamped into their own step class's bounds), the headline and its
// ratio are what the folds give, the bootstrap is reproducible, the report's verdict says what
// the interval says, --no-motion skips the motion, and a rerun keeps the hand-written part.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "CliRun.h"
#include "TestData.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::readText;

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

const json& predictor(const json& fold, const std::string& name) {
  for (const json& p : fold["predictors"]) {
    if (p["name"] == name) return p;
  }
  static const json kNull;
  ADD_FAILURE() << "no predictor " << name << " in " << fold["take"];
  return kNull;
}

const json& ratio(const json& doc, const std::string& numerator, const std::string& denominator) {
  for (const json& r : doc["ratios"]) {
    if (r["numerator"] == numerator && r["denominator"] == denominator) return r;
  }
  static const json kNull;
  ADD_FAILURE() << "no ratio " << numerator << "/" << denominator;
  return kNull;
}

std::string three(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// Checks one fold against the design; adds its interior squared errors per predictor.
void checkFold(const json& fold, std::map<std::string, double>& sums, int& steps) {
  const std::string take = fold["take"];
  SCOPED_TRACE(take + " " + fold["origin"].get<std::string>() + ">" +
               fold["target"].get<std::string>());
  for (const json& capture : fold["graph_captures"]) EXPECT_NE(capture, take);
  if (!fold["graph_available"].get<bool>()) {
    EXPECT_FALSE(fold["counted"].get<bool>());
    return;
  }
  const auto aligned = fold["aligned_steps"].get<std::vector<int>>();
  const auto real = fold["real_mps"].get<std::vector<double>>();
  ASSERT_EQ(aligned.size(), real.size());
  ASSERT_FALSE(aligned.empty());
  for (size_t i = 1; i < aligned.size(); ++i) EXPECT_EQ(aligned[i], aligned[i - 1] + 1);
  EXPECT_GE(aligned.front(), -fold["graph_steps_before"].get<int>());
  EXPECT_LE(aligned.back(), fold["graph_steps_after"].get<int>());
  // From (to) rest the first (last) step is predicted too, from the rest's 0 m/s before it.
  const bool restBefore = fold["rest_before"].get<bool>();
  const bool restAfter = fold["rest_after"].get<bool>();
  if (restBefore) {
    EXPECT_TRUE(fold["origin"] == "stand" || fold["origin"] == "stop");
  }
  if (restAfter) {
    EXPECT_TRUE(fold["target"] == "stand" || fold["target"] == "stop");
  }
  const int first = restBefore ? 0 : 1;
  const int last = static_cast<int>(aligned.size()) - (restAfter ? 1 : 2);
  const int interior = fold["interior_steps"];
  EXPECT_EQ(interior, std::max(0, last - first + 1));
  EXPECT_EQ(fold["counted"].get<bool>(), interior > 0);
  // The request: each end velocity clamped into the bounds of its own step's class, or the
  // rest's 0 m/s in the rest action's bounds.
  for (const auto& [key, real0, cls, rest] :
       {std::tuple{"request_from", restBefore ? 0.0 : real.front(),
                   restBefore ? fold["origin"] : fold["step_classes"].front(), restBefore},
        std::tuple{"request_to", restAfter ? 0.0 : real.back(),
                   restAfter ? fold["target"] : fold["step_classes"].back(), restAfter}}) {
    const json& r = fold[key];
    EXPECT_EQ(r["class"], cls);
    if (rest) {
      EXPECT_DOUBLE_EQ(r["mps"].get<double>(), 0.0) << key;
    }
    if (r["unchecked"].get<bool>()) {
      EXPECT_DOUBLE_EQ(r["mps"].get<double>(), real0);
      continue;
    }
    const double clamped =
        std::clamp(real0, r["min_mps"].get<double>(), r["max_mps"].get<double>());
    EXPECT_DOUBLE_EQ(r["mps"].get<double>(), clamped) << key;
    EXPECT_EQ(r["clamped"].get<bool>(), clamped != real0) << key;
  }
  for (const char* name : {"endpoint", "linear", "linear_time"}) {
    const auto p = predictor(fold, name)["predicted_mps"].get<std::vector<double>>();
    ASSERT_EQ(p.size(), aligned.size());
    if (!restBefore) {
      EXPECT_NEAR(p.front(), fold["request_from"]["mps"].get<double>(), 1e-9) << name;
    } else {
      EXPECT_GT(p.front(), 0.05) << name << ": the step out of rest moves";
    }
    if (p.size() > 1 && !restAfter) {
      EXPECT_NEAR(p.back(), fold["request_to"]["mps"].get<double>(), 1e-9) << name;
    }
  }
  if (interior == 0) return;
  steps += interior;
  for (const char* name : {"endpoint", "literal", "linear", "linear_time"}) {
    const json& p = predictor(fold, name);
    const auto predicted = p["predicted_mps"].get<std::vector<double>>();
    double sum = 0.0;
    for (int i = first; i <= last; ++i) {
      const auto k = static_cast<size_t>(i);
      sum += (predicted[k] - real[k]) * (predicted[k] - real[k]);
    }
    EXPECT_NEAR(p["interior_rmse_mps"].get<double>(), std::sqrt(sum / interior), 1e-9) << name;
    sums[name] += sum;
  }
}

TEST(EvaluateCommand, FoldsFollowTheDesignAndTheReportSaysWhatTheNumbersSay) {
  const fs::path dir = test::tempDir() / "evaluate";
  fs::create_directories(dir);
  const fs::path report = dir / "evaluation.md";
  const fs::path json1 = dir / "evaluation.json";
  const fs::path json2 = dir / "again.json";
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string manifest = (test::mocapDir() / "MANIFEST.tsv").string();
  const test::CliResult r = test::runCli(
      {"evaluate", manifest, "--out", report.string(), "--json", json1.string(), "--no-motion"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("endpoint / linear:"), std::string::npos) << r.out;

  const json doc = readJson(json1);
  ASSERT_EQ(doc["schema"], "stepgraph.evaluation/2");
  EXPECT_EQ(doc["design"]["bootstrap"]["unit"], "capture");
  EXPECT_EQ(doc["design"]["bootstrap"]["resamples"], 10000);

  std::map<std::string, double> sums;
  int steps = 0, counted = 0, onlyCapture = 0, runStop = 0;
  for (const json& fold : doc["folds"]) {
    checkFold(fold, sums, steps);
    EXPECT_TRUE(fold["motion"].empty()) << "--no-motion synthesises nothing";
    if (fold["counted"].get<bool>()) ++counted;
    if (fold["counted"].get<bool>() && fold["origin"] == "run" && fold["target"] == "stop")
      ++runStop;
    // A fold without a graph says why (a transition captured once cannot be left out).
    if (!fold["graph_available"].get<bool>()) {
      ++onlyCapture;
      EXPECT_FALSE(fold["note"].get<std::string>().empty());
    }
    // run>jump is captured once (49_04): without it the fold's graph is the inverse of
    // jump>run, which the fold must say.
    if (fold["origin"] == "run" && fold["target"] == "jump") {
      EXPECT_TRUE(fold["derived_graph"].get<bool>()) << fold.dump();
    }
  }
  EXPECT_GE(counted, 15);
  EXPECT_GE(runStop, 5) << "run>stop is captured by subjects 16, 127 and both ACCAD performers";

  // The headline is the folds' interior errors pooled, and its ratio is the two RMSEs'.
  ASSERT_GT(steps, 0);
  for (const char* name : {"endpoint", "literal", "linear", "linear_time"}) {
    const json& h = doc["headline"][name];
    EXPECT_EQ(h["steps"], steps) << name;
    EXPECT_EQ(h["folds"], counted) << name;
    EXPECT_NEAR(h["rmse_mps"].get<double>(), std::sqrt(sums[name] / steps), 1e-9) << name;
  }
  for (const char* baseline : {"linear", "linear_time"}) {
    const json& q = ratio(doc, "endpoint", baseline);
    const double point = q["ratio"];
    EXPECT_NEAR(point, std::sqrt(sums["endpoint"] / sums[baseline]), 1e-9) << baseline;
    EXPECT_LE(q["low"].get<double>(), point) << baseline;
    EXPECT_GE(q["high"].get<double>(), point) << baseline;
    EXPECT_LT(q["low"].get<double>(), q["high"].get<double>()) << baseline;
    // The report's verdict sentence states what the interval says, with the same numbers.
    const std::string text = readText(report);
    const std::string lead = std::string("- Against **") + baseline + "**: ";
    const size_t at = text.find(lead);
    ASSERT_NE(at, std::string::npos) << baseline;
    const std::string line = text.substr(at, text.find('\n', at) - at);
    const std::string expected = q["high"].get<double>() < 1.0  ? "the graph **wins**"
                                 : q["low"].get<double>() > 1.0 ? "the graph **loses**"
                                                                : "**no clear winner**";
    EXPECT_NE(line.find(expected), std::string::npos) << line;
    EXPECT_NE(line.find("ratio " + three(point)), std::string::npos) << line;
  }

  // A rerun, with motion: the same numbers (fixed seed), the motion measured, the hand-written
  // part below the marker kept and the generated part above it replaced.
  std::string text = readText(report);
  EXPECT_EQ(text.find("## Motion quality"), std::string::npos);
  const std::string marker = "<!-- Hand-written from here on:";
  const size_t at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  std::ofstream(report) << "stale generated text\n" << text.substr(at) << "\nAn analyst's note.\n";
  const test::CliResult again =
      test::runCli({"evaluate", manifest, "--out", report.string(), "--json", json2.string()});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  const json doc2 = readJson(json2);
  EXPECT_EQ(doc2["ratios"], doc["ratios"]) << "the bootstrap is seeded";
  EXPECT_EQ(doc2["headline"], doc["headline"]);
  int synthesised = 0;
  for (const json& fold : doc2["folds"]) {
    for (const json& m : fold["motion"]) synthesised += m["synthesised"].get<bool>() ? 1 : 0;
  }
  EXPECT_GT(synthesised, 2 * counted) << "three profiles per fold with a graph";
  text = readText(report);
  EXPECT_EQ(text.find("stale generated text"), std::string::npos);
  EXPECT_NE(text.find("# Evaluation:"), std::string::npos);
  EXPECT_NE(text.find("## Motion quality"), std::string::npos);
  EXPECT_NE(text.find("An analyst's note."), std::string::npos);
  EXPECT_EQ(text.find(marker), text.rfind(marker)) << "one marker, not one per run";
  fs::remove_all(dir);
}

TEST(EvaluateCommand, ReadsTheAnnotationsAsAnalyzeDoes) {
  // 127_04 is a walk>run capture the annotations exclude (docs/annotations.md): without them it
  // is held out and in other folds' graphs; with them it is in neither, the report and the
  // JSON say so, and a wrong annotation writes nothing.
  constexpr const char* kExcluded = "cmu_asfamc/127/127_04.amc";
  const fs::path dir = test::tempDir() / "evaluate-annotations";
  fs::create_directories(dir);
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string manifest = (test::mocapDir() / "MANIFEST.tsv").string();
  auto mentions = [&](const json& doc) {
    int heldOut = 0, inGraphs = 0;
    for (const json& fold : doc["folds"]) {
      heldOut += fold["take"] == kExcluded;
      for (const json& c : fold["graph_captures"]) inGraphs += c == kExcluded;
    }
    return std::pair{heldOut, inGraphs};
  };
  const test::CliResult plain =
      test::runCli({"evaluate", manifest, "--out", (dir / "plain.md").string(), "--json",
                    (dir / "plain.json").string(), "--no-motion", "--no-annotations"});
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  const json before = readJson(dir / "plain.json");
  EXPECT_TRUE(before["annotations"].is_null());
  const auto [heldOutBefore, inGraphsBefore] = mentions(before);
  ASSERT_GT(heldOutBefore, 0) << "the test needs a take that is held out";
  ASSERT_GT(inGraphsBefore, 0) << "... and that is in other folds' graphs";

  const fs::path annotations = dir / "annotations.json";
  std::ofstream(annotations) << R"({"schema": "stepgraph.annotations/1", "takes": {")" << kExcluded
                             << R"(": {"exclude": "walk phase of one step"}}})";
  const fs::path report = dir / "annotated.md";
  const test::CliResult annotated = test::runCli(
      {"evaluate", manifest, "--out", report.string(), "--json", (dir / "annotated.json").string(),
       "--no-motion", "--annotations", annotations.string()});
  ASSERT_EQ(annotated.exitCode, 0) << annotated.err;
  const json after = readJson(dir / "annotated.json");
  EXPECT_EQ(mentions(after), (std::pair{0, 0}));
  ASSERT_TRUE(after["annotations"].is_object()) << after["annotations"];
  EXPECT_EQ(after["annotations"]["excluded_takes"], 1);
  EXPECT_EQ(after["annotations"]["excluded_captures"], 1);
  EXPECT_EQ(after["annotations"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_LT(after["folds"].size(), before["folds"].size());
  const std::string text = readText(report);
  EXPECT_NE(text.find("Annotations applied (docs/annotations.md): " + annotations.string() +
                      ": 1 take excluded"),
            std::string::npos)
      << text.substr(0, 2000);
  EXPECT_NE(text.find("--annotations " + annotations.string()), std::string::npos)
      << "the reproduce command names the annotations";

  // An edit of a take the dataset does not hold: exit 1, named, and no report written.
  std::ofstream(annotations) << R"({"schema": "stepgraph.annotations/1", "takes": )"
                             << R"({"no/such/take.bvh": {"exclude": "typo"}}})";
  const fs::path wrongReport = dir / "wrong.md";
  const test::CliResult wrong =
      test::runCli({"evaluate", manifest, "--out", wrongReport.string(), "--no-motion",
                    "--annotations", annotations.string()});
  EXPECT_EQ(wrong.exitCode, 1) << wrong.err;
  EXPECT_NE(wrong.err.find("no/such/take.bvh"), std::string::npos) << wrong.err;
  EXPECT_NE(wrong.err.find("nothing written"), std::string::npos) << wrong.err;
  EXPECT_FALSE(fs::exists(wrongReport));
  // The annotations are an input: no report may replace them.
  std::ofstream(annotations, std::ios::trunc)
      << R"({"schema": "stepgraph.annotations/1", "takes": {}})";
  const test::CliResult overAnnotations =
      test::runCli({"evaluate", manifest, "--out", annotations.string(), "--no-motion",
                    "--annotations", annotations.string()});
  EXPECT_EQ(overAnnotations.exitCode, 1) << overAnnotations.err;
  EXPECT_NE(overAnnotations.err.find("is the input"), std::string::npos) << overAnnotations.err;
  EXPECT_EQ(readText(annotations), R"({"schema": "stepgraph.annotations/1", "takes": {}})");
  fs::remove_all(dir);
}

TEST(EvaluateCommand, AMissingDatasetIsAUsageErrorAndAnUnwritableReportAnError) {
  const fs::path dir = test::tempDir() / "evaluate-errors";
  fs::create_directories(dir);
  const test::CliResult missing =
      test::runCli({"evaluate", (dir / "absent.tsv").string(), "--out", (dir / "r.md").string()});
  EXPECT_EQ(missing.exitCode, 2) << missing.err;
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string manifest = (test::mocapDir() / "MANIFEST.tsv").string();
  std::ofstream(dir / "a-file") << "not a folder\n";
  const test::CliResult unwritable = test::runCli(
      {"evaluate", manifest, "--out", (dir / "a-file" / "r.md").string(), "--no-motion"});
  EXPECT_EQ(unwritable.exitCode, 1);
  EXPECT_NE(unwritable.err.find("stepgraph evaluate:"), std::string::npos) << unwritable.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stepgraph
