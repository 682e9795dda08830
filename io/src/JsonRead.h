#pragma once
// Internal: the one way the JSON readers (config, lookup table, annotations) parse text, in
// time linear in its length. Every problem the parser can meet in a hostile file becomes a
// ParseError naming the file and the line: syntax errors, invalid UTF-8, numbers beyond double
// (1e400) and duplicate keys (which nlohmann would silently resolve to the last one, so a
// typo'd copy of a key could override the intended one unseen).

#include <algorithm>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/Memory.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::io::detail {

/// 1-based line of byte `offset` in `text`.
inline int lineAtByte(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  for (size_t i = 0; i < offset; ++i) line += text[i] == '\n';
  return line;
}

/// Line of the `occurrence`-th (0-based) appearance of `needle` as a JSON object key (followed
/// by optional blanks and ':'), or 0 when it cannot be found (the key was written with other
/// escapes than nlohmann's).
inline int lineOfKey(std::string_view text, const std::string& encodedKey, int occurrence) {
  size_t at = 0;
  int seen = 0;
  while ((at = text.find(encodedKey, at)) != std::string_view::npos) {
    size_t after = at + encodedKey.size();
    while (after < text.size() && (text[after] == ' ' || text[after] == '\t' ||
                                   text[after] == '\n' || text[after] == '\r')) {
      ++after;
    }
    const bool escaped = at > 0 && text[at - 1] == '\\';
    if (!escaped && after < text.size() && text[after] == ':' && seen++ == occurrence) {
      return lineAtByte(text, at);
    }
    at += encodedKey.size();
  }
  return 0;
}

/// Builds the document from nlohmann's SAX events, in time linear in the text: the library's
/// own parse with a callback (the way duplicate keys used to be caught) rescans the parent
/// array at every object's end (100,000 empty objects took 2.9 s, 1 MB over a minute), and an
/// ordered_json object inserts each key by a linear search (an annotations file of 100,000
/// takes took 19 s). Here each object's keys go to a hash set (a key given twice is an error),
/// and an ordered object appends them to its storage.
template <typename Json>
class StrictDomBuilder {
 public:
  using string_t = typename Json::string_t;
  explicit StrictDomBuilder(Json& root) : root_(root) {}

  bool null() { return add(nullptr); }
  bool boolean(bool v) { return add(v); }
  bool number_integer(typename Json::number_integer_t v) { return add(v); }
  bool number_unsigned(typename Json::number_unsigned_t v) { return add(v); }
  bool number_float(typename Json::number_float_t v, const string_t&) { return add(v); }
  bool string(string_t& v) { return add(std::move(v)); }
  bool binary(typename Json::binary_t& v) { return add(std::move(v)); }
  bool start_object(std::size_t) {
    if (tooDeep()) return false;
    stack_.push_back(place(Json(Json::value_t::object)));
    keys_.emplace_back();
    return true;
  }
  bool key(string_t& k) {
    const int occurrence = keyCount_[k]++;
    if (!keys_.back().insert(k).second) {
      duplicate_ = k;
      duplicateOccurrence_ = occurrence;
      return false;
    }
    auto* object = stack_.back()->template get_ptr<typename Json::object_t*>();
    if constexpr (std::is_base_of_v<std::vector<typename Json::object_t::value_type>,
                                    typename Json::object_t>) {
      // ordered_map: its operator[] searches linearly; the key is known to be new.
      auto& storage = static_cast<std::vector<typename Json::object_t::value_type>&>(*object);
      storage.emplace_back(std::move(k), Json());
      element_ = &storage.back().second;
    } else {
      element_ = &(*object)[std::move(k)];
    }
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    keys_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    if (tooDeep()) return false;
    stack_.push_back(place(Json(Json::value_t::array)));
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    errorPosition_ = position;
    error_ = e.what();
    errorIsSyntax_ = e.id >= 100 && e.id < 200;  // parse_error ids; 406 is out_of_range
    return false;
  }

  const std::optional<std::string>& duplicate() const { return duplicate_; }
  /// Set when the document nests deeper than limits().depth.
  bool deep() const { return deep_; }
  int duplicateOccurrence() const { return duplicateOccurrence_; }
  const std::string& error() const { return error_; }
  std::size_t errorPosition() const { return errorPosition_; }
  bool errorIsSyntax() const { return errorIsSyntax_; }

 private:
  // No real document nests more than a few levels; 5 million open arrays (10 MB of '[') took
  // 360 MB of tree. The nesting is bounded like a skeleton's.
  bool tooDeep() {
    if (stack_.size() < static_cast<size_t>(limits().depth)) return false;
    deep_ = true;
    return true;
  }
  template <typename Value>
  bool add(Value&& v) {
    place(Json(std::forward<Value>(v)));
    return true;
  }
  // A document takes about 20 times its text in memory (100 bytes per empty object): the run's
  // memory is checked as it grows (Memory.h), every 65,536 values.
  void counted() {
    if ((++values_ & 0xFFFF) == 0) checkMemory(0, "reading a JSON document");
  }
  // Where a new value goes: the root, the end of the open array, or the key just read.
  Json* place(Json&& v) {
    counted();
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json* top = stack_.back();
    if (top->is_array()) {
      auto* array = top->template get_ptr<typename Json::array_t*>();
      array->push_back(std::move(v));
      return &array->back();
    }
    *element_ = std::move(v);
    return element_;
  }

  Json& root_;
  std::vector<Json*> stack_;
  Json* element_ = nullptr;
  std::vector<std::unordered_set<std::string>> keys_;  // per open object
  std::unordered_map<std::string, int> keyCount_;      // occurrences of each key so far
  std::optional<std::string> duplicate_;
  int duplicateOccurrence_ = 0;
  std::string error_;
  std::size_t errorPosition_ = 0;
  bool errorIsSyntax_ = false;
  bool deep_ = false;
  std::uint64_t values_ = 0;
};

/// Parses `text` as JSON (Json = nlohmann::json or ordered_json), in linear time. Throws
/// ParseError(file, line, "not valid JSON (...)") or ParseError(file, line, "duplicate key ...").
template <typename Json>
Json parseJsonStrict(std::string_view text, const std::string& file, bool allowComments) {
  Json doc;
  StrictDomBuilder<Json> builder(doc);
  bool ok = false;
  try {
    ok = Json::sax_parse(text.begin(), text.end(), &builder, nlohmann::detail::input_format_t::json,
                         /*strict=*/true,
                         /*ignore_comments=*/allowComments);
  } catch (const LimitError& e) {
    throw ParseError(file, 0, e.what());
  }
  if (ok) return doc;
  if (builder.deep()) {
    // The line where the nesting passes the limit (outside strings).
    size_t at = 0;
    int depth = 0;
    for (bool inString = false, escaped = false; at < text.size(); ++at) {
      const char c = text[at];
      if (inString) {
        if (escaped) {
          escaped = false;
        } else if (c == '\\') {
          escaped = true;
        } else if (c == '"') {
          inString = false;
        }
      } else if (c == '"') {
        inString = true;
      } else if ((c == '[' || c == '{') && ++depth > limits().depth) {
        break;
      } else if (c == ']' || c == '}') {
        --depth;
      }
    }
    throw ParseError(file, lineAtByte(text, at),
                     "JSON nested more than " + std::to_string(limits().depth) + " levels deep " +
                         limitHint("depth"));
  }
  if (const auto& key = builder.duplicate()) {
    const std::string encoded = Json(*key).dump(-1, ' ', false, Json::error_handler_t::replace);
    throw ParseError(file, lineOfKey(text, encoded, builder.duplicateOccurrence()),
                     "duplicate key " + quoteToken(*key, 80) +
                         " in one object (expected each key once: JSON readers disagree on "
                         "which copy wins)");
  }
  // Byte offset -> line, so editors can jump to the spot.
  std::string what = builder.error();
  const int line = lineAtByte(text, builder.errorPosition() > 0 ? builder.errorPosition() - 1 : 0);
  if (builder.errorIsSyntax()) {
    const size_t at = what.find("parse error");
    if (at != std::string::npos) what = what.substr(at);
    throw ParseError(file, line, "not valid JSON (" + printable(what) + ")");
  }
  // Number overflow ("number overflow parsing '1e400'"), at the number's position.
  if (const size_t tag = what.find("] ");
      what.rfind("[json.exception.", 0) == 0 && tag != std::string::npos)
    what = what.substr(tag + 2);
  throw ParseError(file, line,
                   "not valid JSON (" + printable(what) + "; expected numbers within +-1.8e308)");
}

}  // namespace stepgraph::io::detail
