// Hostile manifests, configs and lookup tables: each is refused with a ParseError naming the
// file and, where it has one, the line (numbers beyond double, duplicate keys, invalid UTF-8,
// absurd frame values), never with another exception type and never accepted silently.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/Manifest.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

namespace fs = std::filesystem;

// The ParseError `fn` throws (a test failure when it throws anything else or nothing).
template <typename Fn>
ParseError parseErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const ParseError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ParseError, got " << e.what();
    return ParseError("", 0, "");
  }
  ADD_FAILURE() << "expected a ParseError, nothing was thrown";
  return ParseError("", 0, "");
}

TEST(HostileConfig, NumberOverflowNamesTheFileAndLine) {
  const ParseError e = parseErrorOf([] {
    analysisConfigFromJson("{\n  \"analysis\": {\n    \"target_frame_time_s\": 1e400\n  }\n}\n",
                           "c.json");
  });
  EXPECT_EQ(e.file(), "c.json");
  EXPECT_EQ(e.line(), 3) << e.what();
  EXPECT_NE(e.message().find("1e400"), std::string::npos) << e.what();
}

TEST(HostileConfig, DuplicateKeysAreErrorsWithTheirLine) {
  const ParseError e = parseErrorOf([] {
    analysisConfigFromJson("{\"analysis\": {\n\"mirror\": false,\n\"mirror\": true}}", "c.json");
  });
  EXPECT_EQ(e.line(), 3) << e.what();
  EXPECT_NE(e.message().find("duplicate key 'mirror'"), std::string::npos) << e.what();
  // The same key in two different objects is fine.
  EXPECT_NO_THROW(analysisConfigFromJson(
      "{\"takes\": {\"a.bvh\": {\"min_flight_s\": 0.1}, \"b.bvh\": {\"min_flight_s\": 0.1}}}",
      "c.json"));
  const ParseError sections = parseErrorOf(
      [] { analysisConfigFromJson("{\"analysis\": {}, \"analysis\": {}}", "c.json"); });
  EXPECT_NE(sections.message().find("duplicate key 'analysis'"), std::string::npos);
}

TEST(HostileConfig, InvalidUtf8AndOtherTypesAreRefused) {
  const ParseError utf8 =
      parseErrorOf([] { analysisConfigFromJson("{\n\"description\": \"caf\xE9\"}", "c.json"); });
  EXPECT_EQ(utf8.line(), 2) << utf8.what();
  const ParseError nested =
      parseErrorOf([] { analysisConfigFromJson("{\"description\": [[[[]]]]}", "c.json"); });
  EXPECT_NE(nested.message().find("description: expected a string"), std::string::npos)
      << nested.what();
  const ParseError huge = parseErrorOf([] {
    analysisConfigFromJson("{\"analysis\": {\"threads\": 99999999999999999999999}}", "c.json");
  });
  EXPECT_EQ(huge.file(), "c.json");
}

TEST(HostileManifest, TextCellsMustBeUtf8AndFrameTimesWithinTheLimits) {
  const Manifest m = parseManifest(
      "file\tactions\tparticipant\tframe_time_s\n"
      "caf\xE9.bvh\twalk>run\tp1\t\n"
      "a.bvh\twalk>run\tJos\xE9\t\n"
      "b.bvh\twalk>run\tp1\t50000\n"
      "c.bvh\twalk>run\tp1\t1e400\n"
      "d.bvh\twalk>run\tp1\t0.0083333\n",
      "m.tsv");
  ASSERT_EQ(m.rows.size(), 1u);
  EXPECT_EQ(m.rows[0].file, "d.bvh") << "one bad row never loses the rest";
  ASSERT_EQ(m.errors.size(), 4u);
  EXPECT_EQ(m.errors[0].line, 2);
  EXPECT_NE(m.errors[0].message.find("not valid UTF-8"), std::string::npos);
  EXPECT_NE(m.errors[0].message.find("\\xe9"), std::string::npos) << m.errors[0].message;
  EXPECT_EQ(m.errors[1].line, 3);
  EXPECT_NE(m.errors[2].message.find("--limit max_frame_time_s="), std::string::npos)
      << m.errors[2].message;
  EXPECT_NE(m.errors[3].message.find("not a number"), std::string::npos);
}

TEST(HostileManifest, AHugeCellIsNotEchoed) {
  const std::string junk(500'000, 'z');
  const Manifest m =
      parseManifest("file\tactions\tskip_frames\na.bvh\twalk>run\t" + junk + "\n", "m.tsv");
  ASSERT_EQ(m.errors.size(), 1u);
  EXPECT_LT(m.errors[0].message.size(), 300u) << m.errors[0].message.substr(0, 300);
}

// A valid table, from the hostile corpus' own (tests/data/hostile/tables/valid.json).
nlohmann::json validTable() {
  return nlohmann::json::parse(
      readFileText(test::sourceDir() / "tests" / "data" / "hostile" / "tables" / "valid.json"));
}

TEST(HostileLookupTable, AbsurdFrameAndStepValuesAreRefused) {
  EXPECT_NO_THROW(lookupTableFromJson(validTable().dump(), "t.json"));
  auto refused = [](const nlohmann::json& doc, const std::string& path) {
    const ParseError e = parseErrorOf([&] { lookupTableFromJson(doc.dump(1), "t.json"); });
    EXPECT_EQ(e.file(), "t.json");
    EXPECT_NE(e.message().find(path), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("--limit frames="), std::string::npos) << e.what();
  };
  nlohmann::json t = validTable();
  t["clips"][0]["end_frame"] = 2147483647;  // endFrame + 2 overflowed in synthesis
  refused(t, "clips[0].end_frame");
  t = validTable();
  t["graphs"][0]["steps_before"] = 2000000000;  // the chart's ticks overflowed
  refused(t, "graphs[0].steps_before");
  t = validTable();
  t["graphs"][0]["takes"][0]["steps"][0]["start_frame"] = 5000000;  // beyond the frames limit
  refused(t, "steps[0].start_frame");
}

TEST(HostileLookupTable, OverflowDuplicatesAndFrameTimes) {
  std::string text = validTable().dump(1);
  const size_t at = text.find("\"mean_steps_before\": 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 22, "\"mean_steps_before\": 1e400");
  const ParseError overflow = parseErrorOf([&] { lookupTableFromJson(text, "t.json"); });
  EXPECT_GT(overflow.line(), 1) << overflow.what();
  EXPECT_EQ(overflow.file(), "t.json");
  const ParseError duplicate = parseErrorOf(
      [&] { lookupTableFromJson("{\"schema\": \"a\",\n \"schema\": \"b\"}", "t.json"); });
  EXPECT_EQ(duplicate.line(), 2) << duplicate.what();
  nlohmann::json t = validTable();
  t["clips"][0]["frame_time_s"] = 1e-9;
  const ParseError ft = parseErrorOf([&] { lookupTableFromJson(t.dump(), "t.json"); });
  EXPECT_NE(ft.message().find("min_frame_time_s"), std::string::npos) << ft.what();
}

TEST(HostileLookupTable, ATableThatIsNotItsSetsIsRefused) {
  const fs::path dir = test::tempDir();
  const std::string table = validTable().dump(1);
  writeFileSet(dir, {OutputFile::bytes("lookup.json", table)});
  EXPECT_NO_THROW(readLookupTable(dir / "lookup.json"));
  // Another run's lookup.json in the set's place (sets switch at once now: an edit, or a copy
  // from elsewhere).
  nlohmann::json other = validTable();
  other["provenance"]["created_utc"] = "2025-01-01T00:00:00Z";
  {
    AtomicFile replace(dir / "lookup.json");  // not writeFileAtomic: that would end the set
    replace.write(other.dump(1));
    replace.commit();
  }
  const ParseError e = parseErrorOf([&] { readLookupTable(dir / "lookup.json"); });
  EXPECT_NE(e.message().find("edited since its set was written"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("stepgraph analyze"), std::string::npos) << e.what();
  // The advice keeps the set's report true: no "delete outputs.json" (which let synth run
  // against a stale report.md), but the edited file under another name.
  EXPECT_EQ(e.message().find("delete"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("under another name"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace stepgraph::io
