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

constexpr const char* kAllPredictors[] = {"endpoint",    "literal",   "linear",
                                          "linear_time", "ramp_hold", "nearest_take"};

// Every held-out capture's participant, from the folds.
std::map<std::string, std::string> participants(const json& doc) {
  std::map<std::string, std::string> out;
  for (const json& fold : doc["folds"]) out[fold["take"]] = fold["participant"];
  return out;
}

// Checks one fold against the design; adds its interior squared errors per predictor. A
// participant fold has no capture of the held-out participant in its graph.
void checkFold(const json& fold, const std::map<std::string, std::string>& participantOf,
               std::map<std::string, double>& sums, int& steps) {
  const std::string take = fold["take"];
  SCOPED_TRACE(take + " " + fold["origin"].get<std::string>() + ">" +
               fold["target"].get<std::string>());
  EXPECT_EQ(fold["held_out"], fold["participant"]);
  EXPECT_EQ(fold["unit"], fold["participant"]);
  for (const json& capture : fold["graph_captures"]) {
    EXPECT_NE(capture, take);
    const auto it = participantOf.find(capture.get<std::string>());
    if (it != participantOf.end()) {
      EXPECT_NE(it->second, fold["participant"]) << capture;
    }
  }
  const std::string nearest = fold["training"]["nearest_take"];
  if (!nearest.empty()) {
    const std::string id = nearest.substr(0, nearest.find('#'));
    EXPECT_NE(id, take);
    const auto it = participantOf.find(id);
    if (it != participantOf.end()) {
      EXPECT_NE(it->second, fold["participant"]) << nearest;
    }
  }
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
  // A take whose key is a suspect edge (the speed still changing at the take's last step) is a
  // take to check, never counted.
  const bool leftOut = fold["key_left_out"].get<bool>();
  if (leftOut) {
    EXPECT_TRUE(fold["key_at_edge"].get<bool>());
    EXPECT_GT(std::abs(fold["key_edge_change_mps"].get<double>()), 0.1);
  }
  EXPECT_EQ(fold["counted"].get<bool>(), interior > 0 && !leftOut);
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
  for (const char* name : {"endpoint", "linear", "linear_time", "ramp_hold", "nearest_take"}) {
    const auto p = predictor(fold, name)["predicted_mps"].get<std::vector<double>>();
    ASSERT_EQ(p.size(), aligned.size());
    if (!restBefore) {
      EXPECT_NEAR(p.front(), fold["request_from"]["mps"].get<double>(), 1e-9) << name;
    } else {
      EXPECT_GE(p.front(), 0.0) << name << ": the step out of rest";
    }
    if (p.size() > 1 && !restAfter) {
      EXPECT_NEAR(p.back(), fold["request_to"]["mps"].get<double>(), 1e-9) << name;
    }
  }
  if (interior == 0 || leftOut) return;
  steps += interior;
  for (const char* name : kAllPredictors) {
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
  EXPECT_NE(r.out.find("between gaits (headline): endpoint"), std::string::npos) << r.out;

  const json doc = readJson(json1);
  ASSERT_EQ(doc["schema"], "stepgraph.evaluation/3");
  EXPECT_EQ(doc["design"]["folds"], "participant");
  EXPECT_EQ(doc["design"]["bootstrap"]["unit"], "participant");
  EXPECT_EQ(doc["design"]["bootstrap"]["resamples"], 10000);

  std::map<std::string, double> sums;
  int steps = 0, counted = 0, onlyCapture = 0, runStop = 0;
  const std::map<std::string, std::string> participantOf = participants(doc);
  for (const json& fold : doc["folds"]) {
    checkFold(fold, participantOf, sums, steps);
    EXPECT_TRUE(fold["motion"].empty()) << "--no-motion synthesises nothing";
    if (fold["counted"].get<bool>()) ++counted;
    if (fold["counted"].get<bool>() && fold["origin"] == "run" && fold["target"] == "stop")
      ++runStop;
    // A fold without a graph says why (a transition captured once cannot be left out).
    if (!fold["graph_available"].get<bool>()) {
      ++onlyCapture;
      EXPECT_FALSE(fold["note"].get<std::string>().empty());
    }
    // run>jump is performed by one participant (CMU 49): without them the fold's graph is the
    // inverse of jump>run, which the fold must say.
    if (fold["origin"] == "run" && fold["target"] == "jump" &&
        fold["graph_available"].get<bool>()) {
      EXPECT_TRUE(fold["derived_graph"].get<bool>()) << fold.dump();
    }
    // All three walk>run takes peak on their last step, still accelerating (issue 22).
    if (fold["origin"] == "walk" && fold["target"] == "run") {
      EXPECT_TRUE(fold["key_left_out"].get<bool>()) << fold["take"];
    }
  }
  EXPECT_GE(counted, 15);
  EXPECT_GE(runStop, 5) << "run>stop is performed by CMU 16, 104, 127 and both ACCAD performers";

  // The headline is the folds' interior errors pooled, and its ratio is the two RMSEs'.
  ASSERT_GT(steps, 0);
  for (const char* name : kAllPredictors) {
    const json& h = doc["headline"][name];
    EXPECT_EQ(h["steps"], steps) << name;
    EXPECT_EQ(h["folds"], counted) << name;
    EXPECT_NEAR(h["rmse_mps"].get<double>(), std::sqrt(sums[name] / steps), 1e-9) << name;
  }
  double strongest = INFINITY;
  for (const char* baseline : {"linear", "linear_time", "ramp_hold", "nearest_take"}) {
    const json& q = ratio(doc, "endpoint", baseline);
    const double point = q["ratio"];
    EXPECT_NEAR(point, std::sqrt(sums["endpoint"] / sums[baseline]), 1e-9) << baseline;
    EXPECT_LE(q["low"].get<double>(), point) << baseline;
    EXPECT_GE(q["high"].get<double>(), point) << baseline;
    EXPECT_LT(q["low"].get<double>(), q["high"].get<double>()) << baseline;
    strongest = std::min(strongest, sums[baseline]);
  }
  // The strongest baseline is the one with the lowest error.
  EXPECT_DOUBLE_EQ(sums[doc["strongest_baseline"].get<std::string>()], strongest);
  // The headline (between gaits) sentence states what its interval says, with its numbers.
  {
    const json& gaits = doc["between_gaits"];
    const std::string base = gaits["strongest_baseline"];
    const json& q = ratio(gaits, "endpoint", base);
    const std::string text = readText(report);
    const std::string lead = "- **between gaits (the headline)** (";
    const size_t at = text.find(lead);
    ASSERT_NE(at, std::string::npos);
    const std::string line = text.substr(at, text.find('\n', at) - at);
    EXPECT_NE(line.find("the strongest baseline is `" + base + "`"), std::string::npos) << line;
    const std::string expected = q["high"].get<double>() < 1.0  ? "the interval says so"
                                 : q["low"].get<double>() > 1.0 ? "it buys nothing over it"
                                                                : "no measurable gain";
    EXPECT_NE(line.find(expected), std::string::npos) << line;
    EXPECT_NE(line.find("ratio " + three(q["ratio"].get<double>())), std::string::npos) << line;
    // Between gaits: the counted folds with no rest action at either end.
    int gaitSteps = 0;
    for (const json& fold : doc["folds"]) {
      const auto rest = [](const json& a) { return a == "stand" || a == "stop"; };
      if (fold["counted"].get<bool>() && !rest(fold["origin"]) && !rest(fold["target"]))
        gaitSteps += fold["interior_steps"].get<int>();
    }
    EXPECT_GT(gaitSteps, 0);
    EXPECT_EQ(gaits["headline"]["endpoint"]["steps"], gaitSteps);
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

TEST(EvaluateCommand, CaptureFoldsKeepTheParticipantsOtherTakesInTraining) {
  const fs::path dir = test::tempDir() / "evaluate-capture";
  fs::create_directories(dir);
  STEPGRAPH_REQUIRE_MOCAP();
  const std::string manifest = (test::mocapDir() / "MANIFEST.tsv").string();
  const test::CliResult r =
      test::runCli({"evaluate", manifest, "--folds", "capture", "--out", (dir / "r.md").string(),
                    "--json", (dir / "r.json").string(), "--no-motion"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = readJson(dir / "r.json");
  EXPECT_EQ(doc["design"]["folds"], "capture");
  EXPECT_EQ(doc["design"]["bootstrap"]["unit"], "capture");
  const std::map<std::string, std::string> participantOf = participants(doc);
  int sameParticipant = 0;
  for (const json& fold : doc["folds"]) {
    EXPECT_EQ(fold["held_out"], fold["take"]);
    for (const json& c : fold["graph_captures"]) {
      EXPECT_NE(c, fold["take"]);
      const auto it = participantOf.find(c.get<std::string>());
      sameParticipant += it != participantOf.end() && it->second == fold["participant"];
    }
  }
  EXPECT_GT(sameParticipant, 0) << "a capture fold trains on the performer's other takes";
  fs::remove_all(dir);
}

// The shared manifest's rows with absolute file paths, split by `test` (header kept in both).
std::pair<std::string, std::string> splitManifest(bool (*test)(const std::string& row)) {
  std::ifstream in(test::mocapDir() / "MANIFEST.tsv");
  std::string line, header, train, held;
  std::getline(in, header);
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::string row = (test::mocapDir() / "").string() + line;
    (test(line) ? held : train) += row + "\n";
  }
  return {header + "\n" + train, header + "\n" + held};
}

TEST(EvaluateCommand, TrainAndTestFitOnOneAndScoreTheOtherAndRefuseCapturesInBoth) {
  const fs::path dir = test::tempDir() / "evaluate-train-test";
  fs::create_directories(dir);
  STEPGRAPH_REQUIRE_MOCAP();
  // ACCAD's two performers are the test set.
  const auto [train, held] =
      splitManifest([](const std::string& row) { return row.rfind("accad", 0) == 0; });
  std::ofstream(dir / "train.tsv") << train;
  std::ofstream(dir / "test.tsv") << held;
  const test::CliResult r = test::runCli(
      {"evaluate", "--train", (dir / "train.tsv").string(), "--test", (dir / "test.tsv").string(),
       "--out", (dir / "r.md").string(), "--json", (dir / "r.json").string(), "--no-motion",
       // The split manifests sit outside the corpus and name its takes by absolute path.
       "--allow-outside-manifest"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = readJson(dir / "r.json");
  EXPECT_EQ(doc["design"]["folds"], "test_set");
  ASSERT_FALSE(doc["folds"].empty());
  int counted = 0;
  for (const json& fold : doc["folds"]) {
    // Ids are the manifests' file values, here absolute paths.
    EXPECT_NE(fold["take"].get<std::string>().find("/accad_"), std::string::npos) << fold["take"];
    EXPECT_EQ(fold["held_out"], "test set");
    for (const json& c : fold["graph_captures"]) {
      EXPECT_EQ(c.get<std::string>().find("/accad_"), std::string::npos)
          << "trained on a test take: " << c;
    }
    counted += fold["counted"].get<bool>();
  }
  EXPECT_GT(counted, 3);
  EXPECT_NE(readText(dir / "r.md").find("--train " + (dir / "train.tsv").string() + " --test "),
            std::string::npos)
      << "the reproduce command";

  // One training row in the test set too: refused, both files named, nothing written.
  const size_t amc = train.find(".amc\t");
  const size_t rowStart = train.rfind('\n', amc) + 1;
  const std::string trainRow = train.substr(rowStart, train.find('\n', amc) + 1 - rowStart);
  std::ofstream(dir / "overlap.tsv") << held << trainRow;
  const test::CliResult both =
      test::runCli({"evaluate", "--train", (dir / "train.tsv").string(), "--test",
                    (dir / "overlap.tsv").string(), "--out", (dir / "o.md").string(), "--no-motion",
                    "--allow-outside-manifest"});
  EXPECT_EQ(both.exitCode, 1) << both.err;
  EXPECT_NE(both.err.find("in both the training and the test set"), std::string::npos) << both.err;
  EXPECT_NE(both.err.find("overlap.tsv"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(dir / "o.md"));
  // A dataset and --train at once, or --train alone: a usage error.
  EXPECT_EQ(test::runCli({"evaluate", "--train", (dir / "train.tsv").string(), "--out",
                          (dir / "u.md").string()})
                .exitCode,
            2);
  fs::remove_all(dir);
}

// docs/evaluation.md is what the command it states writes on ../shared/mocap: run from a copy
// of the repository's layout (docs/ beside a ../shared/mocap that is the test data), with the
// committed report as the previous one (its hand-written part is kept), and compare the bytes.
TEST(EvaluationDoc, TheCommittedReportIsWhatItsCommandWrites) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path committed = test::sourceDir() / "docs" / "evaluation.md";
  const std::string doc = readText(committed);
  const std::string command =
      "./build/cli/stepgraph evaluate ../shared/mocap/MANIFEST.tsv --out docs/evaluation.md "
      "--reproducible";
  ASSERT_NE(doc.find("```\n" + command + "\n```"), std::string::npos)
      << "the report states its command";
  const fs::path root = test::tempDir() / "evaluation-doc";
  fs::remove_all(root);
  fs::create_directories(root / "repo" / "docs");
  fs::create_directories(root / "shared");
  fs::create_directory_symlink(fs::absolute(test::mocapDir()), root / "shared" / "mocap");
  fs::copy_file(committed, root / "repo" / "docs" / "evaluation.md");
  const test::CliResult r = test::runProgram(
      test::cliPath(),
      {"evaluate", "../shared/mocap/MANIFEST.tsv", "--out", "docs/evaluation.md", "--reproducible"},
      root / "repo");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string written = readText(root / "repo" / "docs" / "evaluation.md");
  if (written != doc) {
    size_t at = 0;
    while (at < written.size() && at < doc.size() && written[at] == doc[at]) ++at;
    const size_t from = doc.rfind('\n', at) == std::string::npos ? 0 : doc.rfind('\n', at) + 1;
    ADD_FAILURE() << "docs/evaluation.md differs from what its command writes, from:\n"
                  << doc.substr(from, 400) << "\n--- written:\n"
                  << written.substr(from, 400) << "\nRegenerate it: " << command;
  }
  fs::remove_all(root);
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
