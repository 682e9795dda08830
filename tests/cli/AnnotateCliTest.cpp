// Annotations end to end through the real `stepgraph` (docs/annotations.md), on the shared takes:
// `analyze --annotations` excluding 127_04, removing and setting contacts of 16_15 (frames taken
// from `inspect --contacts`, as an analyst would), the errors with their JSON paths and exit 1,
// the file beside the manifest picked up by default and `--no-annotations`, byte-identical
// re-runs, and `annotate check`.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "CliRun.h"
#include "TestData.h"
#include "stepgraph/io/LookupTableJson.h"

namespace stepgraph::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kExcluded = "cmu_asfamc/127/127_04.amc";
constexpr const char* kWalk = "cmu_asfamc/16/16_15.amc";

std::string manifest() {
  return (mocapDir() / "MANIFEST.tsv").string();
}

fs::path writeAnnotations(const fs::path& dir, const std::string& takesJson,
                          const std::string& name = "annotations.json") {
  writeText(dir / name, R"({"schema": "stepgraph.annotations/1", "takes": )" + takesJson + "}\n");
  return dir / name;
}

// The steps.csv rows of one take (not its mirrored copy), each row split at commas.
std::vector<std::vector<std::string>> stepRows(const fs::path& csv, const std::string& take) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readText(csv));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(take + ",", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cs(line);
    std::string c;
    while (std::getline(cs, c, ',')) cells.push_back(c);
    if (line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// steps.csv columns (io::kStepsCsvHeader).
constexpr size_t kStep = 4, kStartFrame = 8, kEdited = 17;

// What `inspect --contacts` says about 16_15, read as an analyst reads it.
Json walkContacts() {
  const CliResult r = runCli(
      {"inspect", (mocapDir() / kWalk).string(), "--contacts", "--manifest", manifest(), "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return Json::parse(r.out)[0]["contacts"];
}

// Outputs with what may differ between runs (the creation time, timings) taken out.
std::string stable(const fs::path& file) {
  std::string text = readText(file);
  text = std::regex_replace(text, std::regex(R"("created_utc": "[^"]*")"), "");
  text = std::regex_replace(text, std::regex(R"(created [0-9TZ:-]+)"), "");
  text = std::regex_replace(text, std::regex(R"(- analysis time.*\n)"), "");
  return text;
}

class AnnotateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (mocapDir().empty()) return;
    dir_ = tempDir();
  }
  fs::path dir_;
};

// Step 2 of the annotation workflow (docs/annotations.md) from inside the manifest's folder: the
// manifest named by its file name alone ("cannot make absolute path" before).
TEST_F(AnnotateCli, InspectContactsWithTheManifestByNameFromItsFolder) {
  STEPGRAPH_REQUIRE_MOCAP();
  const CliResult r =
      runCli({"inspect", kWalk, "--contacts", "--manifest", "MANIFEST.tsv", "--json"}, mocapDir());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json contacts = Json::parse(r.out)[0]["contacts"];
  EXPECT_EQ(contacts["take"], kWalk);
  EXPECT_EQ(contacts["steps"], walkContacts()["steps"]);
}

TEST_F(AnnotateCli, ExcludingATakeDropsItFromEveryGraphAndTheReportListsIt) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path a = writeAnnotations(
      dir_, std::string(R"({")") + kExcluded + R"(": {"exclude": "walk phase of one step"}})");
  const CliResult r = runCli(
      {"analyze", manifest(), "--annotations", a.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("1 take excluded"), std::string::npos) << r.out;
  const LookupTable table = io::readLookupTable(dir_ / "out" / "lookup.json");
  for (const auto& kv : table.graphs) {
    for (const TakeAlignment& t : kv.second.takes)
      EXPECT_NE(t.take.id, kExcluded) << kv.first.first << ">" << kv.first.second;
  }
  for (const StepClip& c : table.clips) EXPECT_NE(c.take.id, kExcluded);
  ASSERT_NE(table.findGraph("walk", "run"), nullptr) << "the ACCAD takes still measure it";
  EXPECT_TRUE(stepRows(dir_ / "out" / "steps.csv", kExcluded).empty());
  const std::string report = readText(dir_ / "out" / "report.md");
  const size_t section = report.find("### Excluded takes");
  ASSERT_NE(section, std::string::npos) << report.substr(0, 3000);
  EXPECT_NE(report.find(std::string("| ") + kExcluded + " | walk phase of one step |", section),
            std::string::npos);
  EXPECT_EQ(table.provenance.parameters.at("annotations.sha256").size(), 64u);

  // The same annotations again: the same outputs, apart from the time stamps.
  const CliResult again = runCli(
      {"analyze", manifest(), "--annotations", a.string(), "--out", (dir_ / "again").string()});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  for (const char* f :
       {"lookup.json", "steps.csv", "graphs.csv", "gait.csv", "report.md", "clips.bin"})
    EXPECT_EQ(stable(dir_ / "out" / f), stable(dir_ / "again" / f)) << f;
}

TEST_F(AnnotateCli, RemovingADetectedContactLowersTheTakesStepCount) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Json left = walkContacts()["left"];
  ASSERT_GE(left.size(), 3u);
  const Json& c = left[left.size() / 2];
  const int inside = (c["on_frame"].get<int>() + c["off_frame"].get<int>()) / 2;
  const fs::path a =
      writeAnnotations(dir_, std::string(R"({")") + kWalk +
                                 R"(": {"contacts": [{"foot": "left", "remove_at_frame": )" +
                                 std::to_string(inside) + "}]}}");
  ASSERT_EQ(runCli({"analyze", manifest(), "--no-annotations", "--out", (dir_ / "plain").string()})
                .exitCode,
            0);
  const CliResult r = runCli(
      {"analyze", manifest(), "--annotations", a.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto before = stepRows(dir_ / "plain" / "steps.csv", kWalk);
  const auto after = stepRows(dir_ / "out" / "steps.csv", kWalk);
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(after.size() + 1, before.size());
  int edited = 0;
  for (const auto& row : after) edited += row.at(kEdited) == "1";
  for (const auto& row : before) EXPECT_EQ(row.at(kEdited), "0");
  EXPECT_EQ(edited, 1);
  const std::string report = readText(dir_ / "out" / "report.md");
  EXPECT_NE(report.find("`contacts[0]` remove at " + std::to_string(inside) + " | left |"),
            std::string::npos)
      << report.substr(report.find("## Annotations applied"), 2000);
  EXPECT_NE(report.find(std::string("- ") + kWalk + ": " + std::to_string(before.size()) +
                        " steps detected, " + std::to_string(after.size()) + " with the edits"),
            std::string::npos);
}

TEST_F(AnnotateCli, SettingAContactIntervalAddsTheStepItImplies) {
  STEPGRAPH_REQUIRE_MOCAP();
  // In the left foot's swing between two detected contacts: a strike detection did not find.
  const Json left = walkContacts()["left"];
  const size_t k = left.size() / 2;
  const int swingFirst = left[k - 1]["off_frame"].get<int>() + 1;
  const int swingLast = left[k]["on_frame"].get<int>() - 1;
  ASSERT_GT(swingLast - swingFirst, 30) << "a walking swing lasts about 0.4 s (48 frames)";
  const int on = swingFirst + (swingLast - swingFirst) / 3;
  const int off = swingFirst + 2 * (swingLast - swingFirst) / 3;
  const fs::path a = writeAnnotations(
      dir_, std::string(R"({")") + kWalk + R"(": {"contacts": [{"foot": "left", "on_frame": )" +
                std::to_string(on) + R"(, "off_frame": )" + std::to_string(off) + "}]}}");
  const CliResult plain =
      runCli({"analyze", manifest(), "--no-annotations", "--out", (dir_ / "plain").string()});
  ASSERT_EQ(plain.exitCode, 0);
  const CliResult r = runCli(
      {"analyze", manifest(), "--annotations", a.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto before = stepRows(dir_ / "plain" / "steps.csv", kWalk);
  const auto after = stepRows(dir_ / "out" / "steps.csv", kWalk);
  EXPECT_EQ(after.size(), before.size() + 1);
  // The implied step starts at the set strike (60 fps: half the 120 Hz file frame), left foot.
  bool found = false;
  for (const auto& row : after) {
    const int start = std::stoi(row.at(kStartFrame));
    if (std::abs(2 * start - on) <= 1) {
      found = true;
      EXPECT_EQ(row.at(7), "left");
      EXPECT_EQ(row.at(kEdited), "1");
    }
  }
  EXPECT_TRUE(found) << "no step starts at file frame " << on;
}

TEST_F(AnnotateCli, WrongAnnotationsExitOneWithTheJsonPathAndWriteNothing) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Json right = walkContacts()["right"];
  // A frame between two right contacts: the right foot is in the air.
  const int air = right[1]["off_frame"].get<int>() + 5;
  const fs::path a = writeAnnotations(
      dir_, std::string(R"({"cmu_asfamc/16/16_99.amc": {"exclude": "x"}, ")") + kWalk +
                R"(": {"contacts": [{"foot": "right", "remove_at_frame": )" + std::to_string(air) +
                "}]}}");
  const CliResult r = runCli(
      {"analyze", manifest(), "--annotations", a.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(a.string() + R"(: takes["cmu_asfamc/16/16_99.amc"]: unknown take)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(a.string() + R"(: takes["cmu_asfamc/16/16_15.amc"].contacts[0]: )" +
                       "remove_at_frame " + std::to_string(air) + " matches nothing"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "lookup.json"));
  // A file that is not valid is stopped before any work, with every problem listed.
  const fs::path bad = writeAnnotations(
      dir_, R"({"x.bvh": {"exclude": "", "contacts": [{"foot": "left", "on_frame": 3}]}})",
      "bad.json");
  const CliResult b = runCli(
      {"analyze", manifest(), "--annotations", bad.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(b.exitCode, 1);
  EXPECT_NE(b.err.find(R"(takes["x.bvh"].exclude: expected a reason)"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find(R"(takes["x.bvh"].contacts[0]: missing "off_frame")"), std::string::npos);
  // annotate check says the same without analysing, and exits 1.
  const CliResult c = runCli({"annotate", "check", a.string(), manifest()});
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_NE(c.err.find(R"(takes["cmu_asfamc/16/16_99.amc"]: unknown take)"), std::string::npos)
      << c.err;
  EXPECT_NE(c.err.find("matches nothing"), std::string::npos) << c.err;
  // JSON the parser rejects with another exception than a syntax error (a number no double
  // holds): exit 1 naming the file and line, for analyze and check alike, never a crash.
  const fs::path huge = writeAnnotations(dir_,
                                         std::string(R"({")") + kWalk +
                                             R"(": {"contacts": [{"foot": "left", "on_frame": )" +
                                             "1e99999, \"off_frame\": 3}]}}",
                                         "huge.json");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"analyze", manifest(), "--annotations", huge.string(), "--out",
                                 (dir_ / "out").string()},
        std::vector<std::string>{"annotate", "check", huge.string(), manifest()}}) {
    const CliResult h = runCli(args);
    EXPECT_EQ(h.exitCode, 1) << args[0] << ": " << h.err;
    EXPECT_NE(h.err.find(huge.string() + ":"), std::string::npos) << h.err;
    EXPECT_NE(h.err.find("expected numbers within +-1.8e308"), std::string::npos) << h.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out" / "lookup.json"));
}

TEST_F(AnnotateCli, TheAnnotationsAreAnInputNoOutputReplaces) {
  // An annotations file that happens to carry an output's name in the output folder: analyze
  // refuses before anything is written, and the analyst's corrections are intact.
  STEPGRAPH_REQUIRE_MOCAP();
  fs::create_directories(dir_ / "out");
  const fs::path a = writeAnnotations(
      dir_ / "out", std::string(R"({")") + kExcluded + R"(": {"exclude": "x"}})", "report.md");
  const std::string before = readText(a);
  const CliResult r = runCli(
      {"analyze", manifest(), "--annotations", a.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  EXPECT_EQ(readText(a), before);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "lookup.json"));
}

TEST_F(AnnotateCli, EveryContactInspectPrintsIsOneTheAnalysisFinds) {
  STEPGRAPH_REQUIRE_MOCAP();
  // remove_at each contact's first frame (left) and last frame (right), as printed by inspect:
  // the frame conversion between inspect and the analysis agrees at both ends.
  const Json contacts = walkContacts();
  std::string edits;
  for (const Json& c : contacts["left"])
    edits += std::string(edits.empty() ? "" : ", ") + R"({"foot": "left", "remove_at_frame": )" +
             std::to_string(c["on_frame"].get<int>()) + "}";
  for (const Json& c : contacts["right"])
    edits += R"(, {"foot": "right", "remove_at_frame": )" +
             std::to_string(c["off_frame"].get<int>()) + "}";
  const fs::path a =
      writeAnnotations(dir_, std::string(R"({")") + kWalk + R"(": {"contacts": [)" + edits + "]}}");
  const CliResult r = runCli({"annotate", "check", a.string(), manifest(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const Json j = Json::parse(r.out);
  EXPECT_TRUE(j["ok"].get<bool>());
  ASSERT_EQ(j["takes"].size(), 1u);
  EXPECT_EQ(j["takes"][0]["steps_with_edits"].get<int>(), 0) << "no contact left, no strike";
  EXPECT_EQ(j["takes"][0]["steps_detected"].get<int>(), static_cast<int>(contacts["steps"].size()));
}

TEST_F(AnnotateCli, TheFileBesideTheManifestIsUsedUnlessToldNot) {
  STEPGRAPH_REQUIRE_MOCAP();
  // A small dataset of two shared takes: the manifest's rows, the takes reached through a link
  // to the shared folder (never copied).
  const fs::path data = dir_ / "data";
  fs::create_directories(data);
  fs::create_directory_symlink(mocapDir() / "cmu_asfamc", data / "cmu_asfamc");
  std::istringstream rows(readText(manifest()));
  std::string line, header, text;
  std::getline(rows, header);
  text = header + "\n";
  while (std::getline(rows, line)) {
    if (line.rfind(std::string(kExcluded) + "\t", 0) == 0 ||
        line.rfind(std::string(kWalk) + "\t", 0) == 0 ||
        line.rfind("cmu_asfamc/127/127_05.amc\t", 0) == 0)
      text += line + "\n";
  }
  writeText(data / "MANIFEST.tsv", text);
  writeAnnotations(data, std::string(R"({")") + kExcluded + R"(": {"exclude": "beside"}})");
  const CliResult r = runCli(
      {"analyze", (data / "MANIFEST.tsv").string(), "--out", (dir_ / "out").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_TRUE(j.contains("annotations")) << r.out;
  EXPECT_EQ(j["annotations"]["excluded_takes"].get<int>(), 1);
  EXPECT_EQ(j["annotations"]["file"].get<std::string>(), (data / "annotations.json").string());
  EXPECT_NE(
      readText(dir_ / "out" / "report.md").find("| " + std::string(kExcluded) + " | beside |"),
      std::string::npos);
  const CliResult off = runCli({"analyze", (data / "MANIFEST.tsv").string(), "--no-annotations",
                                "--out", (dir_ / "off").string(), "--json"});
  ASSERT_EQ(off.exitCode, 0) << off.err;
  EXPECT_FALSE(Json::parse(off.out).contains("annotations"));
  const std::string report = readText(dir_ / "off" / "report.md");
  EXPECT_EQ(report.find("Annotations applied"), std::string::npos);
  EXPECT_FALSE(stepRows(dir_ / "off" / "steps.csv", kExcluded).empty());
  // --annotations and --no-annotations together is a usage error.
  EXPECT_EQ(
      runCli({"analyze", (data / "MANIFEST.tsv").string(), "--no-annotations", "--annotations",
              (data / "annotations.json").string(), "--out", (dir_ / "x").string()})
          .exitCode,
      2);
}

TEST_F(AnnotateCli, CheckReportsWhatTheEditsDoWithoutWritingAnything) {
  STEPGRAPH_REQUIRE_MOCAP();
  const Json left = walkContacts()["left"];
  const Json& c = left[left.size() / 2];
  const fs::path a =
      writeAnnotations(dir_, std::string(R"({")") + kWalk +
                                 R"(": {"contacts": [{"foot": "left", "remove_at_frame": )" +
                                 std::to_string(c["on_frame"].get<int>() + 4) + "}]}}");
  const CliResult r = runCli({"annotate", "check", a.string(), manifest()}, dir_);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("ok: the annotations are valid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("removes the detected contact " + std::to_string(c["on_frame"].get<int>()) +
                       "-" + std::to_string(c["off_frame"].get<int>())),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "lookup.json"));
  // Not JSON: exit 1 with the line.
  writeText(dir_ / "broken.json", "{\n\"schema\": 1,,\n}");
  const CliResult b = runCli({"annotate", "check", (dir_ / "broken.json").string(), manifest()});
  EXPECT_EQ(b.exitCode, 1);
  EXPECT_NE(b.err.find((dir_ / "broken.json").string() + ":2:"), std::string::npos) << b.err;
}

}  // namespace
}  // namespace stepgraph::test
