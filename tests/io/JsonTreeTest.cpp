// The fast strict JSON parser of the validating readers (io/src/JsonTree.h): it reads a
// document exactly as nlohmann does (same values, same number types, every member), and
// declines, for the slow reader to name, everything nlohmann refuses; what it declines although
// valid (escapes, integers beyond 64 bits, a byte-order mark) nlohmann reads.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "JsonTree.h"
#include "stepgraph/analytics/Limits.h"

namespace stepgraph::io::detail {
namespace {

// The tree of `text` as nlohmann's DOM, or nullopt when the fast parser declines it.
std::optional<nlohmann::json> fastRead(const std::string& text) {
  JsonTree tree;
  if (!tree.parse(text)) return std::nullopt;
  return JsonTree::toJson(tree.root());
}

bool nlohmannReads(const std::string& text) {
  return nlohmann::json::accept(text);
}

TEST(JsonTree, ReadsDocumentsAsNlohmannDoes) {
  const std::vector<std::string> documents = {
      "{}",
      "[]",
      " \t\r\n{ \"a\" : [ 1 , -2 , 3.5 , -0 , -0.0 , 1e3 , 2E-2 , 0.1e+1 ] } \n",
      "{\"n\": null, \"t\": true, \"f\": false, \"s\": \"\", \"e\": {}, \"l\": [[], [{}]]}",
      "{\"big\": 9223372036854775807, \"neg\": -9223372036854775807, \"u\": 1234567890123456789}",
      "{\"tiny\": 1e-400, \"denormal\": 4.9e-324, \"max\": 1.7976931348623157e308}",
      "{\"utf8\": \"Jos\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xED\x9F\xBF \xF4\x8F\xBF\xBF\"}",
      "\"just a string\"",
      "42",
      "[0.30000000000000004, 2.2250738585072014e-308, 123456789012345678e-5]",
  };
  for (const std::string& text : documents) {
    const auto fast = fastRead(text);
    ASSERT_TRUE(fast.has_value()) << text;
    const nlohmann::json slow = nlohmann::json::parse(text);
    EXPECT_EQ(*fast, slow) << text;
    EXPECT_EQ(fast->dump(), slow.dump()) << text;  // number types too (1 is not 1.0)
  }
  // An object of many members (the duplicate check sorts them) keeps them all.
  std::string many = "{";
  for (int i = 0; i < 100; ++i)
    many += (i ? ",\"k" : "\"k") + std::to_string(i) + "\": " + std::to_string(i);
  many += "}";
  const auto fast = fastRead(many);
  ASSERT_TRUE(fast.has_value());
  EXPECT_EQ(*fast, nlohmann::json::parse(many));
}

TEST(JsonTree, KeepsTheDocumentsMemberOrderAndTypes) {
  JsonTree tree;
  ASSERT_TRUE(tree.parse("{\"z\": 1, \"a\": -1, \"m\": 1.0, \"q\": \"x\"}"));
  const JsonTree::Value root = tree.root();
  ASSERT_EQ(root.size(), 4u);
  EXPECT_EQ(root[0].key(), "z");
  EXPECT_TRUE(root[0].is_number_unsigned());
  EXPECT_EQ(root[1].key(), "a");
  EXPECT_TRUE(root[1].is_number_integer());
  EXPECT_FALSE(root[1].is_number_unsigned());
  EXPECT_EQ(root[1].integer(), -1);
  EXPECT_FALSE(root[2].is_number_integer());
  EXPECT_TRUE(root[2].is_number());
  EXPECT_EQ(root.find("q")->string(), "x");
  EXPECT_FALSE(root.find("missing").has_value());
  EXPECT_STREQ(root.find("q")->type_name(), "string");
}

TEST(JsonTree, DeclinesEverythingNlohmannRefuses) {
  const std::vector<std::string> refused = {
      "",
      "   ",
      "{",
      "}",
      "[1,]",
      "[,1]",
      "{\"a\":1,}",
      "{\"a\" 1}",
      "{a: 1}",
      "{\"a\": 1} x",
      "{\"a\": 1}{}",
      "[01]",
      "[1.]",
      "[.5]",
      "[-]",
      "[1e]",
      "[1e+]",
      "[+1]",
      "[0x10]",
      "[tru]",
      "[nul]",
      "[True]",
      "[NaN]",
      "[Infinity]",
      "[1e400]",
      "[-1e400]",
      "[\"unterminated]",
      "[\"tab\tinside\"]",
      "[\"newline\ninside\"]",
      "[\"\xC0\x80\"]",          // overlong
      "[\"\xED\xA0\x80\"]",      // a surrogate
      "[\"\xF4\x90\x80\x80\"]",  // beyond U+10FFFF
      "[\"\x80\"]",              // a lone continuation byte
      "[\"\xC3\"]",              // truncated
      "[\"\xE2\x82\"]",
      "[\"\xFF\"]",
      "// comment\n{}",
      "{} /* trailing */",
  };
  for (const std::string& text : refused) {
    EXPECT_FALSE(fastRead(text).has_value()) << text;
    EXPECT_FALSE(nlohmannReads(text)) << "nlohmann reads " << text;
  }
  // Keys given twice (nlohmann keeps the last; the strict readers refuse them).
  EXPECT_FALSE(fastRead("{\"a\": 1, \"a\": 2}").has_value());
  EXPECT_FALSE(fastRead("{\"x\": {\"b\": [], \"b\": {}}}").has_value());
  // A duplicate in an object of many members.
  std::string many = "{";
  for (int i = 0; i < 40; ++i) many += "\"k" + std::to_string(i) + "\": 0,";
  many += "\"k7\": 1}";
  EXPECT_FALSE(fastRead(many).has_value());
  // Nesting beyond the depth limit.
  const int depth = limits().depth;
  EXPECT_FALSE(fastRead(std::string(depth + 1, '[') + std::string(depth + 1, ']')).has_value());
  EXPECT_TRUE(fastRead(std::string(depth, '[') + std::string(depth, ']')).has_value());
}

TEST(JsonTree, WhatItDeclinesAlthoughValidIsReadTheSlowWay) {
  // Left to nlohmann: escapes, integers it reads beyond 64 bits (as doubles), the lowest
  // int64, a byte-order mark. Declining costs time, never a wrong value.
  for (const std::string text :
       {"[\"a\\\"b\"]", "[\"\\u00e9\"]", "[18446744073709551615]", "[99999999999999999999]",
        "[-9223372036854775808]", "\xEF\xBB\xBF{}"}) {
    EXPECT_FALSE(fastRead(text).has_value()) << text;
    EXPECT_TRUE(nlohmannReads(text)) << text;
  }
}

}  // namespace
}  // namespace stepgraph::io::detail
