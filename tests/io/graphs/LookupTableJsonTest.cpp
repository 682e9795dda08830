// Lookup-table JSON: round trip, relative take paths, and rejection of corrupted tables with a
// clear error (file, line or JSON path, what was expected).
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "TestData.h"
#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/Graph.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/TakeLoad.h"

namespace stepgraph::io {
namespace {

LookupTable sampleTable() {
  LookupTable t;
  t.analysisFrameTimeS = 1.0 / 60.0;
  TransitionTake a;
  a.take = {"cmu/127_04.amc"};
  a.participant = "cmu127";
  const double speeds[] = {1.1, 1.3, 2.2, 4.4, 4.1, 3.9};
  for (int i = 0; i < 6; ++i) {
    Step s;
    s.index = i + 2;
    s.foot = i % 2 ? Foot::Right : Foot::Left;
    s.speedMps = speeds[i] + 1e-13 * i;  // digits that must survive the round trip
    s.durationS = 0.4 + 0.01 * i;
    s.startS = 0.1 * i;
    s.startFrame = 10 + 20 * i;
    s.endFrame = 30 + 20 * i;
    a.windowSteps.push_back(s);
  }
  TransitionTake b = a;
  b.take.mirrored = true;
  b.windowSteps.pop_back();
  t.graphs[{"walk", "run"}] = alignTransition("walk", "run", KeyExtreme::Max, {a, b});
  addInverseGraphs(t.graphs, TableI::paperDefault(), InverseMode::Reverse);
  t.bounds["walk"] = {0.9, 1.8, 120};
  t.bounds["run"] = {2.9, 4.6, 80};
  StepClip c;
  c.take = {"cmu/127_04.amc", true};
  c.action = "run";
  c.stepClass = "run";
  c.origin = "walk";
  c.target = "run";
  c.alignedStep = 1;
  c.foot = Foot::Right;
  c.startFrame = 70;
  c.endFrame = 90;
  c.frameTimeS = 1.0 / 60.0;
  c.speedMps = 4.1;
  c.durationS = 0.33;
  t.clips.push_back(c);
  c.origin = c.target = "";
  c.alignedStep = 0;
  c.take.mirrored = false;
  c.action = "walk";
  t.clips.push_back(c);
  t.provenance.softwareVersion = "0.1.0";
  t.provenance.createdUtc = "2024-01-01T00:00:00Z";
  t.provenance.parameters["mirror"] = "true";
  t.provenance.parameters["table_i.walk>run"] = "max";
  TakeSource src;
  src.id = "cmu/127_04.amc";
  src.path = "/data/cmu/127_04.amc";
  src.participant = "cmu127";
  src.actions = {"stand", "walk", "run"};
  src.frameTimeS = 1.0 / 120.0;
  src.skipFrames = 1;
  src.firstFrame = 5;
  src.lastFrame = 400;
  src.repetition = "2";
  t.provenance.takes.push_back(src);
  return t;
}

TEST(LookupTableJson, RoundTripIsExact) {
  const LookupTable t = sampleTable();
  const std::string text = lookupTableToJson(t);
  const LookupTable back = lookupTableFromJson(text, "mem.json");
  EXPECT_EQ(lookupTableToJson(back), text);

  ASSERT_EQ(back.graphs.size(), 2u);
  const TransitionGraph* g = back.findGraph("walk", "run");
  ASSERT_NE(g, nullptr);
  const TransitionGraph& orig = t.graphs.at({"walk", "run"});
  EXPECT_EQ(g->stepsBefore, orig.stepsBefore);
  EXPECT_EQ(g->stepsAfter, orig.stepsAfter);
  ASSERT_EQ(g->points.size(), orig.points.size());
  for (size_t i = 0; i < g->points.size(); ++i) {
    EXPECT_EQ(g->points[i].meanMps, orig.points[i].meanMps);  // bit-exact
    EXPECT_EQ(g->points[i].stdMps, orig.points[i].stdMps);
    EXPECT_EQ(g->points[i].count, orig.points[i].count);
  }
  ASSERT_EQ(g->takes.size(), 2u);
  EXPECT_TRUE(g->takes[1].take.mirrored);
  EXPECT_EQ(g->takes[0].steps[3].alignedIndex, 0);
  EXPECT_EQ(g->takes[0].steps[5].foot, Foot::Right);
  const TransitionGraph* d = back.findGraph("run", "walk");
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(d->derived);
  EXPECT_EQ(d->derivedFrom, "walk>run");
  EXPECT_EQ(back.bounds.at("run").stepCount, 80);
  ASSERT_EQ(back.clips.size(), 2u);
  EXPECT_EQ(back.clips[0].origin, "walk");
  EXPECT_EQ(back.clips[0].foot, Foot::Right);
  EXPECT_TRUE(back.clips[0].take.mirrored);
  EXPECT_EQ(back.clips[1].origin, "");
  EXPECT_EQ(back.provenance.takes[0].actions.size(), 3u);
  EXPECT_EQ(back.provenance.takes[0].repetition, "2");
  EXPECT_EQ(back.provenance.parameters.at("table_i.walk>run"), "max");
}

TEST(LookupTableJson, WriteMakesTakePathsRelativeToTheTable) {
  const auto dir = test::tempDir();
  LookupTable t = sampleTable();
  t.provenance.takes[0].path = (dir / "data" / "127_04.amc").string();
  const auto path = dir / "out" / "lookup.json";
  writeLookupTable(t, path);
  const LookupTable back = readLookupTable(path);
  EXPECT_EQ(back.provenance.takes[0].path, "../data/127_04.amc");
  EXPECT_EQ(resolveTakePath(path, back.provenance.takes[0]), dir / "data" / "127_04.amc");
}

// Applies `edit` to the JSON of the sample table and expects a rejection mentioning `needle`.
void expectRejected(const std::function<void(nlohmann::json&)>& edit, const std::string& needle,
                    const LookupTable& table = sampleTable()) {
  nlohmann::json doc = nlohmann::json::parse(lookupTableToJson(table));
  edit(doc);
  try {
    lookupTableFromJson(doc.dump(1), "bad.json");
    ADD_FAILURE() << "accepted a corrupted table; expected an error about: " << needle;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.json", 0), 0u) << e.what();
  }
}

// Graphs are stored in (origin, target) order: run>walk (derived) comes before walk>run.
constexpr int kMeasured = 1;

TEST(LookupTableJson, RejectsCorruptedTablesWithAClearError) {
  using nlohmann::json;
  ASSERT_EQ(nlohmann::json::parse(lookupTableToJson(sampleTable()))["graphs"][kMeasured]["origin"],
            "walk");
  expectRejected([](json& d) { d["schema"] = "stepgraph.lookup/7"; }, "unsupported version");
  expectRejected([](json& d) { d["schema"] = "something.else/1"; }, "not a stepgraph lookup table");
  expectRejected([](json& d) { d.erase("schema"); }, "schema: missing");
  expectRejected([](json& d) { d["graphs"][kMeasured]["points"][0]["mean_mps"] = "fast"; },
                 "graphs[1].points[0].mean_mps: expected a number, found string");
  expectRejected([](json& d) { d["graphs"][kMeasured]["points"][1]["min_mps"] = 99.0; },
                 "expected min_mps <= mean_mps <= max_mps");
  expectRejected([](json& d) { d["graphs"][kMeasured]["extreme"] = "biggest"; },
                 "graphs[1].extreme: expected \"max\" or \"min\"");
  expectRejected(
      [](json& d) { d["graphs"][kMeasured]["takes"][0]["steps"][2]["aligned_index"] = 5; },
      "aligned_index: expected step_index - key_step_index");
  expectRejected([](json& d) { d["graphs"][kMeasured]["points"][0]["aligned_step"] = -40; },
                 "expected a step in -steps_before..steps_after");
  expectRejected(
      [](json& d) {
        d["graphs"][kMeasured]["points"].erase(0);
        d["graphs"][kMeasured]["points"].push_back(d["graphs"][kMeasured]["points"][0]);
      },
      "increasing aligned_step order");
  expectRejected([](json& d) { d["graphs"][0] = d["graphs"][kMeasured]; },
                 "duplicate graph walk>run");
  expectRejected([](json& d) { d["clips"][0]["take"] = "ghost.bvh"; },
                 "clips[0].take: \"ghost.bvh\" is not among provenance.takes");
  expectRejected([](json& d) { d["clips"][1]["foot"] = "middle"; }, "clips[1].foot");
  expectRejected([](json& d) { d["clips"][1]["end_frame"] = 3; },
                 "expected end_frame > start_frame");
  expectRejected([](json& d) { d["bounds"]["walk"]["min_mps"] = 5.0; }, "bounds.walk");
  expectRejected([](json& d) { d["graphs"][kMeasured].erase("points"); },
                 "graphs[1]: missing member \"points\"");
  expectRejected([](json& d) { d["provenance"]["takes"][0]["skip_frames"] = -3; },
                 "provenance.takes[0].skip_frames: expected an integer >= 0");
  expectRejected(
      [](json& d) {
        for (auto& g : d["graphs"]) {
          if (g["derived"] == true) g["derived_from"] = "jump>stairs_up";
        }
      },
      "not a graph of this table");
}

// A table whose run>stop serves run>stand (RestEquivalence.h), with the reversed start stand>run
// derived from it marked as a reversed stop.
LookupTable tableWithARestAlias() {
  LookupTable t = sampleTable();
  TransitionGraph stop = t.graphs.at({"walk", "run"});
  stop.origin = "run";
  stop.target = "stop";
  t.graphs[{"run", "stop"}] = stop;
  t.restAliases = restEquivalents(t.graphs);
  addInverseGraphs(t.graphs, TableI::paperDefault(), InverseMode::Reverse, t.restAliases);
  return t;
}

TEST(LookupTableJson, RestAliasesAndReversedStopsRoundTripAndAreChecked) {
  using nlohmann::json;
  const LookupTable t = tableWithARestAlias();
  ASSERT_EQ(t.restAliases.size(), 1u);
  const std::string text = lookupTableToJson(t);
  const LookupTable back = lookupTableFromJson(text, "mem.json");
  EXPECT_EQ(lookupTableToJson(back), text);
  EXPECT_EQ(back.restAliases, t.restAliases);
  EXPECT_EQ(back.findGraph("run", "stand"), &back.graphs.at({"run", "stop"}));
  EXPECT_EQ(back.graphs.count({"run", "stand"}), 0u);  // not derived from a start
  ASSERT_TRUE(back.graphs.count({"stop", "run"}));
  EXPECT_EQ(derivedFromRest(back.graphs.at({"stop", "run"})), "stop");

  const json doc = json::parse(text);
  EXPECT_EQ(doc["rest_aliases"][0]["same_as"], "run>stop");
  auto rejected = [&t](const std::function<void(json&)>& corrupt, const std::string& expected) {
    expectRejected(corrupt, expected, t);
  };
  rejected([](json& d) { d["rest_aliases"][0]["same_as"] = "walk>run"; },
           "rest_aliases[0].same_as: \"walk>run\" is not run>stand with the other rest label");
  rejected([](json& d) { d["rest_aliases"][0]["target"] = "walk"; }, "is not run>walk");
  rejected(
      [](json& d) {
        d["rest_aliases"][0]["origin"] = "stand";
        d["rest_aliases"][0]["target"] = "run";
        d["rest_aliases"][0]["same_as"] = "stop>run";
      },
      "\"stop>run\" is not a measured graph of this table");
  rejected([](json& d) { d["rest_aliases"].push_back(d["rest_aliases"][0]); },
           "duplicate rest alias run>stand");
  rejected(
      [](json& d) {
        for (auto& g : d["graphs"]) {
          if (g["derived"] == true) g["derived_from_rest"] = "start";
        }
      },
      "derived_from_rest: expected");
  // Older tables have neither: read as before.
  json old = doc;
  old.erase("rest_aliases");
  for (auto& g : old["graphs"]) g.erase("derived_from_rest");
  EXPECT_TRUE(lookupTableFromJson(old.dump(), "old.json").restAliases.empty());
}

TEST(LookupTableJson, SyntaxErrorsNameTheLine) {
  std::string text = lookupTableToJson(sampleTable());
  const size_t cut = text.find("\"bounds\"");
  ASSERT_NE(cut, std::string::npos);
  int expectedLine = 1;
  for (size_t i = 0; i < cut; ++i) expectedLine += text[i] == '\n';
  text.insert(cut, "}}oops");
  try {
    lookupTableFromJson(text, "broken.json");
    FAIL() << "accepted broken JSON";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), expectedLine) << e.what();
    EXPECT_NE(e.message().find("not valid JSON"), std::string::npos) << e.what();
  }
  // Truncation (a crash while writing, were the file not written atomically).
  const std::string full = lookupTableToJson(sampleTable());
  EXPECT_THROW(lookupTableFromJson(full.substr(0, full.size() / 2), "half.json"), ParseError);
  EXPECT_THROW(lookupTableFromJson("", "empty.json"), ParseError);
  EXPECT_THROW(lookupTableFromJson("[1, 2]", "array.json"), ParseError);
  // A number no double holds (nlohmann's out_of_range, not a parse_error): a ParseError with
  // its line, not a crash.
  std::string huge = lookupTableToJson(sampleTable());
  const size_t bounds = huge.find("\"bounds\"");
  int hugeLine = 1;
  for (size_t i = 0; i < bounds; ++i) hugeLine += huge[i] == '\n';
  huge.insert(bounds, "\"too_big\": 1e99999, ");
  try {
    lookupTableFromJson(huge, "huge.json");
    ADD_FAILURE() << "accepted 1e99999";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "huge.json");
    EXPECT_EQ(e.line(), hugeLine) << e.what();
    EXPECT_NE(e.message().find("expected numbers within +-1.8e308"), std::string::npos) << e.what();
  }
}

TEST(LookupTableJson, TablesTheFastParserDeclinesReadTheSame) {
  // Escapes and a byte-order mark are left to nlohmann's parser (io/src/JsonTree.h): the table
  // reads the same either way, and so does a table with its members in another order.
  LookupTable t = sampleTable();
  t.provenance.takes[0].participant = "a \"quoted\" \\ name\t";
  t.provenance.parameters["note"] = "Jos\xC3\xA9";
  const std::string text = lookupTableToJson(t);
  ASSERT_NE(text.find("\\\""), std::string::npos);
  const LookupTable back = lookupTableFromJson(text, "escaped.json");
  EXPECT_EQ(back.provenance.takes[0].participant, t.provenance.takes[0].participant);
  EXPECT_EQ(lookupTableToJson(back), text);
  EXPECT_EQ(lookupTableToJson(lookupTableFromJson("\xEF\xBB\xBF" + text, "bom.json")), text);
  // Members in reverse order: the fast parser keeps the document's order, the table is the same.
  const nlohmann::json doc = nlohmann::json::parse(lookupTableToJson(sampleTable()));
  std::string reversed = "{";
  for (auto it = doc.rbegin(); it != doc.rend(); ++it) {
    if (reversed.size() > 1) reversed += ",";
    reversed += nlohmann::json(it.key()).dump() + ":" + it.value().dump();
  }
  reversed += "}";
  EXPECT_EQ(lookupTableToJson(lookupTableFromJson(reversed, "reversed.json")),
            lookupTableToJson(sampleTable()));
}

TEST(LookupTableJson, ADocumentNestedAsDeepAsARaisedLimitIsRefusedWithoutACrash) {
  // 300,000 levels within a raised depth limit: the fast parser reads it, the checks refuse
  // it, and the slow reader's tree (JsonTree::fromJson) stops descending long before the
  // stack would run out.
  Limits raised = limits();
  raised.depth = 1'000'000;
  const ScopedLimits scoped(raised);
  const std::string deep = "{\"schema\": \"stepgraph.lookup/2\", \"analysis_frame_time_s\": " +
                           std::string(300'000, '[') + std::string(300'000, ']') + "}";
  try {
    lookupTableFromJson(deep, "deep.json");
    ADD_FAILURE() << "accepted an array as the frame time";
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find("analysis_frame_time_s: expected a number, found array"),
              std::string::npos)
        << e.what();
  }
}

TEST(LookupTableJson, ReadingAMissingFileIsAParseError) {
  const auto dir = test::tempDir();
  EXPECT_THROW(readLookupTable(dir / "nope.json"), ParseError);
}

}  // namespace
}  // namespace stepgraph::io
