// The strict JSON readers in time linear in the text: 10 MB documents of the shapes that were
// quadratic (100,000 empty objects took 2.9 s through the parse callback, an annotations file of
// 100,000 takes 19 s through ordered_json's linear key search) read through the config, the
// lookup table and the annotations readers. A quadratic reader takes hours on them (the test's
// timeout, ctest's default, catches it); bench_json measures the time (docs/performance.md).
// Also: a key given twice in a large object is still found, with its line, and nesting deeper
// than the depth limit is refused before it builds a tree of hundreds of MB.
#include <gtest/gtest.h>

#include <string>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

constexpr size_t kTenMegabytes = 10u << 20;

// `head` + N copies of `item` joined by commas + `tail`, about `bytes` long.
std::string repeated(const std::string& head, const std::string& item, const std::string& tail,
                     size_t bytes) {
  std::string out = head;
  out.reserve(bytes + 64);
  for (size_t i = 0; out.size() < bytes; ++i) {
    if (i) out += ',';
    out += item;
  }
  return out + tail;
}

// Numbered keys: {"t0": {}, "t1": {}, ...}, about `bytes` long.
std::string manyKeys(const std::string& head, const std::string& value, const std::string& tail,
                     size_t bytes) {
  std::string out = head;
  out.reserve(bytes + 64);
  for (size_t i = 0; out.size() < bytes; ++i) {
    if (i) out += ',';
    out += "\"take/" + std::to_string(i) + ".bvh\": " + value;
  }
  return out + tail;
}

TEST(LargeJson, TenMegabytesOfEmptyObjectsReadThroughEveryReader) {
  // An array of empty objects where a value is expected: each reader parses it whole and then
  // names what is wrong.
  const std::string config = repeated("{\"description\": [", "{}", "]}", kTenMegabytes);
  ASSERT_GE(config.size(), kTenMegabytes);
  try {
    analysisConfigFromJson(config, "big.json");
    ADD_FAILURE() << "accepted an array as the description";
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find("description: expected a string, found array"), std::string::npos)
        << e.what();
  }
  const std::string table =
      repeated("{\"schema\": \"stepgraph.lookup/2\", \"graphs\": [", "{}", "]}", kTenMegabytes);
  EXPECT_THROW(lookupTableFromJson(table, "big-lookup.json"), ParseError);
  const std::string notes = repeated(
      "{\"schema\": \"stepgraph.annotations/1\", \"takes\": {}, "
      "\"x\": [",
      "{}", "]}", kTenMegabytes);
  const AnnotationsRead read = annotationsFromJson(notes, "big-annotations.json");
  ASSERT_EQ(read.errors.size(), 1u);
  EXPECT_EQ(read.errors.front().where, "x");
}

TEST(LargeJson, TenMegabytesOfKeysInOneObjectReadThroughEveryReader) {
  // 400,000 takes in one annotations object: read, every take kept.
  const std::string notes = manyKeys("{\"schema\": \"stepgraph.annotations/1\", \"takes\": {",
                                     "{\"note\": \"n\"}", "}}", kTenMegabytes);
  const AnnotationsRead read = annotationsFromJson(notes, "many-takes.json");
  EXPECT_TRUE(read.ok()) << read.errors.front().message;
  EXPECT_GT(read.annotations.takes.size(), 300000u);
  // The config's per-take overrides, as many: read and validated (every id is checked against a
  // dataset later, by analyze).
  const std::string config =
      manyKeys("{\"takes\": {", "{\"contact.on_speed_mps\": 0.5}", "}}", kTenMegabytes);
  const AnalysisOptions options = analysisConfigFromJson(config, "many-overrides.json");
  EXPECT_GT(options.takeOverrides.size(), 200000u);
  // A lookup table's graphs object with as many keys: parsed, then refused for its schema.
  const std::string table =
      manyKeys("{\"schema\": \"stepgraph.lookup/2\", \"x\": {", "1", "}}", kTenMegabytes);
  EXPECT_THROW(lookupTableFromJson(table, "many-keys.json"), ParseError);
}

TEST(LargeJson, ADuplicateKeyInALargeObjectIsFoundWithItsLine) {
  std::string notes =
      manyKeys("{\"schema\": \"stepgraph.annotations/1\", \"takes\": {\n", "{}", "", 1u << 20);
  notes += ",\n\"take/7.bvh\": {}}}";
  try {
    annotationsFromJson(notes, "dup.json");
    ADD_FAILURE() << "accepted a key given twice";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_NE(e.message().find("duplicate key 'take/7.bvh'"), std::string::npos) << e.what();
  }
}

TEST(LargeJson, NestingBeyondTheDepthLimitIsRefused) {
  // 5 million open arrays (10 MB) built a tree of 360 MB; within the limit nesting is fine.
  const std::string deep =
      "{\"description\": " + std::string(5'000'000, '[') + std::string(5'000'000, ']') + "}";
  try {
    analysisConfigFromJson(deep, "deep.json");
    ADD_FAILURE() << "accepted 5 million levels";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.message().find("JSON nested more than 1000 levels deep (limit depth = 1000 levels; "
                               "raise it with --limit depth=N)"),
              std::string::npos)
        << e.what();
  }
  const std::string fine = "{\"description\": \"" + std::string(3, '[') +
                           "\", \"x\": " + std::string(900, '[') + std::string(900, ']') + "}";
  try {
    analysisConfigFromJson(fine, "fine.json");
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find("unknown section"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stepgraph::io
