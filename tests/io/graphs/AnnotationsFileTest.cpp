// The annotations file (io/AnnotationsFile.h): the fixed schema, strict reading with JSON paths,
// the writer round trip, and the SHA-256 the provenance records.
#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/Sha256.h"

namespace stepgraph::io {
namespace {

// The issue's example, verbatim.
constexpr const char* kExample = R"({
  "schema": "stepgraph.annotations/1",
  "takes": {
    "cmu_asfamc/127/127_05.amc": {
      "exclude": "reason text",
      "contacts": [
        {"foot": "left", "on_frame": 120, "off_frame": 160},
        {"foot": "right", "remove_at_frame": 95}
      ],
      "labels": "run>stop",
      "note": "free text"
    }
  }
})";

AnnotationsRead parse(const std::string& text) {
  return annotationsFromJson(text, "a.json");
}

// The errors' paths, for compact expectations.
std::vector<std::string> paths(const AnnotationsRead& r) {
  std::vector<std::string> out;
  for (const AnnotationError& e : r.errors) out.push_back(e.where);
  return out;
}

std::string wrapTake(const std::string& takeBody) {
  return R"({"schema": "stepgraph.annotations/1", "takes": {"t.bvh": )" + takeBody + "}}";
}

TEST(Sha256, KnownVectors) {
  // FIPS 180-2 examples.
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(AnnotationsFile, ReadsTheIssueExample) {
  const AnnotationsRead r = parse(kExample);
  ASSERT_TRUE(r.ok()) << r.errors.front().where << ": " << r.errors.front().message;
  const Annotations& a = r.annotations;
  EXPECT_EQ(a.source, "a.json");
  EXPECT_EQ(a.sha256, sha256Hex(kExample));
  ASSERT_EQ(a.takes.size(), 1u);
  const TakeAnnotation* t = a.find("cmu_asfamc/127/127_05.amc");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->excludeReason.value_or(""), "reason text");
  ASSERT_EQ(t->contacts.size(), 2u);
  EXPECT_EQ(t->contacts[0].kind, ContactEdit::Kind::Set);
  EXPECT_EQ(t->contacts[0].foot, Foot::Left);
  EXPECT_EQ(t->contacts[0].onFrame, 120);
  EXPECT_EQ(t->contacts[0].offFrame, 160);
  EXPECT_EQ(t->contacts[0].where, R"(takes["cmu_asfamc/127/127_05.amc"].contacts[0])");
  EXPECT_EQ(t->contacts[1].kind, ContactEdit::Kind::Remove);
  EXPECT_EQ(t->contacts[1].foot, Foot::Right);
  EXPECT_EQ(t->contacts[1].atFrame, 95);
  ASSERT_TRUE(t->labels.has_value());
  EXPECT_EQ(*t->labels, (std::vector<std::string>{"run", "stop"}));
  EXPECT_EQ(t->note, "free text");
}

TEST(AnnotationsFile, WriterRoundTripsAndIsStable) {
  const Annotations a = parse(kExample).annotations;
  const std::string text = annotationsToJson(a);
  const AnnotationsRead back = parse(text);
  ASSERT_TRUE(back.ok()) << text;
  EXPECT_EQ(annotationsToJson(back.annotations), text);
  const TakeAnnotation& t = back.annotations.takes.at("cmu_asfamc/127/127_05.amc");
  EXPECT_EQ(t.excludeReason.value_or(""), "reason text");
  ASSERT_EQ(t.contacts.size(), 2u);
  EXPECT_EQ(t.contacts[1].atFrame, 95);
  EXPECT_EQ(t.note, "free text");
  // One contact edit per line, as people write them.
  EXPECT_NE(text.find(R"({"foot": "left", "on_frame": 120, "off_frame": 160})"), std::string::npos)
      << text;
  // An empty set of annotations is a valid file too.
  EXPECT_TRUE(parse(annotationsToJson(Annotations{})).ok());
}

TEST(AnnotationsFile, WritesAtomicallyAndReadsWithTheFilesHash) {
  const auto dir = test::tempDir();
  const Annotations a = parse(kExample).annotations;
  writeAnnotations(a, dir / "annotations.json");
  const AnnotationsRead r = readAnnotations(dir / "annotations.json");
  ASSERT_TRUE(r.ok());
  std::ifstream in(dir / "annotations.json", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(r.annotations.sha256, sha256Hex(bytes));
  EXPECT_EQ(r.annotations.source, (dir / "annotations.json").string());
}

TEST(AnnotationsFile, UnknownKeysAreErrorsWithTheirPath) {
  const AnnotationsRead r =
      parse(R"({"schema": "stepgraph.annotations/1", "comment": "x", "takes": {"t.bvh": {
        "exclud": "typo", "contacts": [{"foot": "left", "remove_at_frame": 3, "frame": 4}]}}})");
  EXPECT_EQ(paths(r), (std::vector<std::string>{"comment", R"(takes["t.bvh"].exclud)",
                                                R"(takes["t.bvh"].contacts[0].frame)"}));
  EXPECT_NE(r.errors[1].message.find("unknown key"), std::string::npos);
  EXPECT_NE(r.errors[1].message.find("exclude"), std::string::npos) << "lists the known keys";
}

TEST(AnnotationsFile, SchemaAndTakesAreRequired) {
  EXPECT_EQ(paths(parse(R"({"takes": {}})")), std::vector<std::string>{"schema"});
  const AnnotationsRead wrong = parse(R"({"schema": "stepgraph.annotations/2", "takes": {}})");
  ASSERT_EQ(paths(wrong), std::vector<std::string>{"schema"});
  EXPECT_NE(wrong.errors[0].message.find("stepgraph.annotations/1"), std::string::npos);
  EXPECT_EQ(paths(parse(R"({"schema": "stepgraph.annotations/1"})")),
            std::vector<std::string>{"takes"});
  EXPECT_EQ(paths(parse(R"({"schema": "stepgraph.annotations/1", "takes": []})")),
            std::vector<std::string>{"takes"});
  EXPECT_FALSE(parse("[]").ok());
}

TEST(AnnotationsFile, NotJsonIsAParseErrorWithTheLine) {
  try {
    parse("{\n  \"schema\": \"stepgraph.annotations/1\",\n  \"takes\": {,}\n}");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "a.json");
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(AnnotationsFile, ANumberNoDoubleHoldsIsAParseErrorWithItsLine) {
  // nlohmann throws out_of_range (not parse_error) for it: once uncaught, it ended
  // `stepgraph analyze` with std::terminate (found by fuzz_annotations).
  for (const char* number : {"1e99999", "-4444E4444"}) {
    try {
      parse(std::string("{\n  \"schema\": \"stepgraph.annotations/1\",\n  \"takes\": {\"x.amc\": "
                        "{\"contacts\": [\n    {\"foot\": \"left\", \"on_frame\": ") +
            number + ", \"off_frame\": 3}]}}\n}");
      ADD_FAILURE() << "accepted " << number;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "a.json");
      EXPECT_EQ(e.line(), 4) << e.what();
      EXPECT_NE(e.message().find("not valid JSON"), std::string::npos) << e.what();
      EXPECT_NE(e.message().find(std::string(number).substr(1)), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("expected numbers within +-1.8e308"), std::string::npos)
          << e.what();
    }
  }
}

TEST(AnnotationsFile, ContactEditsAreCheckedFieldByField) {
  struct Case {
    const char* contact;
    const char* path;  // of the error, after takes["t.bvh"].contacts[0]
    const char* says;
  };
  const Case cases[] = {
      {R"({"on_frame": 1, "off_frame": 5})", "", "foot"},
      {R"({"foot": "both", "remove_at_frame": 5})", ".foot", "\"left\" or \"right\""},
      {R"({"foot": "left"})", "", "on_frame and off_frame"},
      {R"({"foot": "left", "on_frame": 5})", "", "off_frame"},
      {R"({"foot": "left", "on_frame": 5, "off_frame": 3})", ".off_frame", "before on_frame"},
      {R"({"foot": "left", "on_frame": 5.5, "off_frame": 9})", ".on_frame", "whole number"},
      {R"({"foot": "left", "remove_at_frame": -1})", ".remove_at_frame", ">= 0"},
      {R"({"foot": "left", "remove_at_frame": "12"})", ".remove_at_frame", "whole number"},
      {R"({"foot": "left", "remove_at_frame": 3, "on_frame": 1, "off_frame": 4})", "", "not both"},
      {R"("left 3")", "", "expected an object"},
  };
  for (const Case& c : cases) {
    const AnnotationsRead r = parse(wrapTake(std::string(R"({"contacts": [)") + c.contact + "]}"));
    ASSERT_EQ(r.errors.size(), 1u) << c.contact;
    EXPECT_EQ(r.errors[0].where, std::string(R"(takes["t.bvh"].contacts[0])") + c.path)
        << c.contact;
    EXPECT_NE(r.errors[0].message.find(c.says), std::string::npos)
        << c.contact << ": " << r.errors[0].message;
    EXPECT_TRUE(r.annotations.takes.at("t.bvh").contacts.empty()) << "a bad edit is not kept";
  }
}

TEST(AnnotationsFile, ContradictoryEditsOfOneFootAreErrors) {
  const AnnotationsRead r = parse(wrapTake(R"({"contacts": [
      {"foot": "left", "on_frame": 10, "off_frame": 40},
      {"foot": "left", "on_frame": 30, "off_frame": 60},
      {"foot": "left", "remove_at_frame": 20},
      {"foot": "right", "on_frame": 30, "off_frame": 60},
      {"foot": "left", "remove_at_frame": 80}]})"));
  EXPECT_EQ(paths(r), (std::vector<std::string>{R"(takes["t.bvh"].contacts[1])",
                                                R"(takes["t.bvh"].contacts[2])"}));
  EXPECT_NE(r.errors[0].message.find(R"(contradicts takes["t.bvh"].contacts[0])"),
            std::string::npos)
      << r.errors[0].message;
  EXPECT_EQ(r.annotations.takes.at("t.bvh").contacts.size(), 3u);  // 0, 3 and 4 are fine
}

TEST(AnnotationsFile, LabelsExcludeAndNoteAreValidated) {
  const AnnotationsRead r = parse(R"({"schema": "stepgraph.annotations/1", "takes": {
      "a.bvh": {"labels": "walk>>run"},
      "b.bvh": {"labels": ["walk", "run"]},
      "c.bvh": {"exclude": "  "},
      "d.bvh": {"exclude": true},
      "e.bvh": {"note": 3},
      "f.bvh": "exclude",
      "": {}}})");
  EXPECT_EQ(paths(r), (std::vector<std::string>{
                          R"(takes["a.bvh"].labels)", R"(takes["b.bvh"].labels)",
                          R"(takes["c.bvh"].exclude)", R"(takes["d.bvh"].exclude)",
                          R"(takes["e.bvh"].note)", R"(takes["f.bvh"])", R"(takes[""])"}));
  EXPECT_NE(r.errors[0].message.find("empty phase"), std::string::npos) << r.errors[0].message;
  EXPECT_NE(r.errors[2].message.find("reason"), std::string::npos);
}

TEST(AnnotationsFile, ErrorTextNamesTheFileThePathAndWhatWasExpected) {
  const AnnotationsRead r = parse(wrapTake(R"({"contacts": [{"foot": "up"}]})"));
  ASSERT_FALSE(r.ok());
  const std::string text = annotationErrorText(r.annotations, r.errors.front());
  EXPECT_EQ(text.rfind(R"(a.json: takes["t.bvh"].contacts[0])", 0), 0u) << text;
  EXPECT_NE(text.find("expected"), std::string::npos) << text;
}

}  // namespace
}  // namespace stepgraph::io
