#pragma once
// Internal: a compact read-only JSON tree for the validating readers, and a fast strict parser
// that fills it. The tool reads its own outputs back far more often than anything else
// (`synth` reads lookup.json at every run): building nlohmann's DOM for them (one allocation
// per value and per key, a std::map per object, a hash set per object for duplicate keys)
// and its lexer's character-by-character scan cost three quarters of the read.
//
// The fast parser reads only documents it can read exactly as nlohmann would: on anything else
// (a syntax error, an escape in a string, invalid UTF-8, an integer beyond 64 bits, a number
// beyond double, a duplicate key, nesting deeper than limits().depth) it returns false and the
// caller reads the text the slow way (parseJsonStrict), whose messages name the file, the line
// and what was expected. So every error, and every document the fast parser declines, goes
// through one reader and one set of messages; the fast path only changes the cost.
//
// The tree: nodes of one container are contiguous, containers after their children; an
// object's members keep the document's order (fromJson: nlohmann's sorted order), strings
// and keys are views into the parsed text (or the converted DOM), which must outlive the tree.

#include <fast_float/fast_float.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/Memory.h"

namespace stepgraph::io::detail {

class JsonTree {
 public:
  enum class Type : std::uint8_t { Null, Boolean, Integer, Unsigned, Float, String, Array, Object };

  // 32 bytes: the tree of a table is about twice its text (the DOM took 20 times).
  struct Node {
    const char* keyData = nullptr;  // the member's name in an object
    union {
      bool b;
      std::int64_t i;
      std::uint64_t u;
      double d;
      std::uint32_t first;  // a container's first child in nodes_
      const char* text;     // a string's value
    } v{};
    std::uint32_t keySize = 0;
    std::uint32_t count = 0;  // a container's children, a string's bytes
    Type type = Type::Null;

    std::string_view key() const { return {keyData, keySize}; }
    void setKey(std::string_view k) {
      keyData = k.data();
      keySize = static_cast<std::uint32_t>(k.size());
    }
    std::string_view text() const { return {v.text, count}; }
    void setText(std::string_view t) {
      v.text = t.data();
      count = static_cast<std::uint32_t>(t.size());
    }
  };

  static_assert(sizeof(Node) == 32, "a node is meant to stay small");

  /// A value of the tree, with the subset of nlohmann::json's interface the readers use (the
  /// same names, the same conversions: get<double>() of an integer, get<long long>() of an
  /// unsigned).
  class Value {
   public:
    Value(const JsonTree* tree, const Node* node) : tree_(tree), node_(node) {}

    bool is_null() const { return type() == Type::Null; }
    bool is_boolean() const { return type() == Type::Boolean; }
    bool is_number() const { return is_number_integer() || type() == Type::Float; }
    bool is_number_integer() const { return type() == Type::Integer || type() == Type::Unsigned; }
    bool is_number_unsigned() const { return type() == Type::Unsigned; }
    bool is_string() const { return type() == Type::String; }
    bool is_array() const { return type() == Type::Array; }
    bool is_object() const { return type() == Type::Object; }
    /// nlohmann's names, for messages.
    const char* type_name() const {
      switch (type()) {
        case Type::Null:
          return "null";
        case Type::Boolean:
          return "boolean";
        case Type::String:
          return "string";
        case Type::Array:
          return "array";
        case Type::Object:
          return "object";
        default:
          return "number";
      }
    }
    /// Children of a container; 0 for null, 1 for another value (as nlohmann counts).
    size_t size() const {
      if (is_array() || is_object()) return node_->count;
      return is_null() ? 0 : 1;
    }
    bool empty() const { return size() == 0; }
    /// The i-th child of a container (i < size()).
    Value operator[](size_t i) const { return {tree_, &tree_->nodes_[node_->v.first + i]}; }
    /// An object's member's name.
    std::string_view key() const { return node_->key(); }
    /// The member `key` of an object, if it has one.
    std::optional<Value> find(std::string_view key) const {
      if (!is_object()) return std::nullopt;
      for (std::uint32_t i = 0; i < node_->count; ++i) {
        const Node& child = tree_->nodes_[node_->v.first + i];
        if (child.key() == key) return Value(tree_, &child);
      }
      return std::nullopt;
    }
    bool contains(std::string_view key) const { return find(key).has_value(); }

    std::string string() const { return std::string(node_->text()); }
    std::string_view stringView() const { return node_->text(); }
    bool boolean() const { return node_->v.b; }
    double number() const {
      switch (type()) {
        case Type::Integer:
          return static_cast<double>(node_->v.i);
        case Type::Unsigned:
          return static_cast<double>(node_->v.u);
        default:
          return node_->v.d;
      }
    }
    long long integer() const {
      return type() == Type::Unsigned ? static_cast<long long>(node_->v.u) : node_->v.i;
    }
    std::uint64_t unsignedInteger() const { return node_->v.u; }

   private:
    Type type() const { return node_->type; }
    const JsonTree* tree_;
    const Node* node_;
  };

  Value root() const { return {this, &nodes_.back()}; }

  /// `value` as nlohmann's DOM (the tests and the lookup fuzzer compare the two parsers).
  static nlohmann::json toJson(Value value) {
    if (value.is_object()) {
      nlohmann::json out = nlohmann::json::object();
      for (size_t i = 0; i < value.size(); ++i) out[std::string(value[i].key())] = toJson(value[i]);
      return out;
    }
    if (value.is_array()) {
      nlohmann::json out = nlohmann::json::array();
      for (size_t i = 0; i < value.size(); ++i) out.push_back(toJson(value[i]));
      return out;
    }
    if (value.is_string()) return value.string();
    if (value.is_boolean()) return value.boolean();
    if (value.is_number_unsigned()) return value.unsignedInteger();
    if (value.is_number_integer()) return static_cast<std::int64_t>(value.integer());
    if (value.is_number()) return value.number();
    return nullptr;
  }

  /// Parses `text` (no comments), or returns false when the text is not a document the fast
  /// parser reads exactly as nlohmann does (see above). `text` must outlive the tree.
  bool parse(std::string_view text) {
    nodes_.clear();
    pending_.clear();
    frames_.clear();
    // One allocation for the tree of a table (about 25 bytes of text a value): no copies as
    // it grows. Capped, so that a hostile text reserves no more than 2^20 nodes (32 MiB)
    // before the memory checks see the tree grow.
    if (text.size() > UINT32_MAX) return false;
    nodes_.reserve(std::min<size_t>(text.size() / 16 + 16, size_t{1} << 20));
    Scan s{text.data(), text.data() + text.size()};
    std::string_view key;
    std::uint64_t values = 0;
    const size_t maxDepth = static_cast<size_t>(limits().depth);
  value:
    skipBlanks(s);
    if (s.p == s.end) return false;
    {
      Node node;
      node.setKey(key);
      key = {};
      // The run's memory is checked as the tree grows, as the DOM builder does.
      if ((++values & 0xFFFF) == 0 && !memoryAvailable()) return false;
      const char c = *s.p;
      if (c == '{' || c == '[') {
        if (frames_.size() >= maxDepth) return false;
        frames_.push_back({c == '{', pending_.size(), node.key()});
        ++s.p;
        skipBlanks(s);
        if (s.p < s.end && *s.p == (c == '{' ? '}' : ']')) {
          ++s.p;
          if (!close()) return false;
          goto next;
        }
        if (c == '[') goto value;
        goto member;
      }
      if (c == '"') {
        std::string_view value;
        if (!scanString(s, value) || value.size() > UINT32_MAX) return false;
        node.type = Type::String;
        node.setText(value);
      } else if (c == 't' || c == 'f' || c == 'n') {
        const std::string_view word = c == 't' ? "true" : c == 'f' ? "false" : "null";
        if (static_cast<size_t>(s.end - s.p) < word.size() ||
            std::memcmp(s.p, word.data(), word.size()) != 0)
          return false;
        s.p += word.size();
        node.type = c == 'n' ? Type::Null : Type::Boolean;
        node.v.b = c == 't';
      } else if (!scanNumber(s, node)) {
        return false;
      }
      pending_.push_back(node);
    }
  next:
    skipBlanks(s);
    if (frames_.empty()) {
      if (s.p != s.end || pending_.size() != 1) return false;
      nodes_.push_back(pending_.back());
      return true;
    }
    if (s.p == s.end) return false;
    if (*s.p == ',') {
      ++s.p;
      if (!frames_.back().object) goto value;
      goto member;
    }
    if (*s.p != (frames_.back().object ? '}' : ']')) return false;
    ++s.p;
    if (!close()) return false;
    goto next;
  member:
    skipBlanks(s);
    if (s.p == s.end || *s.p != '"' || !scanString(s, key)) return false;
    skipBlanks(s);
    if (s.p == s.end || *s.p != ':') return false;
    ++s.p;
    goto value;
  }

  /// The tree of a document nlohmann parsed (members in its sorted order), down to `depth`
  /// levels: deeper containers are kept empty, so that a document nested as deep as a raised
  /// `depth` limit allows converts without recursing as deep (the readers look a few levels
  /// down, never past `depth`). `doc` must outlive the tree.
  void fromJson(const nlohmann::json& doc, int depth = 64) {
    nodes_.clear();
    pending_.clear();
    pending_.push_back(nodeOf(doc, {}, depth));
    nodes_.push_back(pending_.back());
  }

 private:
  struct Frame {
    bool object;
    size_t base;  // its first child in pending_
    std::string_view key;
  };
  struct Scan {
    const char* p;
    const char* end;
  };

  static bool memoryAvailable() {
    try {
      checkMemory(0, "reading a JSON document");
    } catch (const std::exception&) {
      return false;  // the slow reader meets the limit too and reports it
    }
    return true;
  }

  static void skipBlanks(Scan& s) {
    while (s.p < s.end && (*s.p == ' ' || *s.p == '\n' || *s.p == '\t' || *s.p == '\r')) ++s.p;
  }

  // A string without escapes, in valid UTF-8 (RFC 3629, as nlohmann checks it); s.p at '"'.
  static bool scanString(Scan& s, std::string_view& out) {
    const char* start = ++s.p;
    while (s.p < s.end) {
      const auto c = static_cast<unsigned char>(*s.p);
      if (c == '"') {
        out = std::string_view(start, static_cast<size_t>(s.p - start));
        ++s.p;
        return true;
      }
      if (c == '\\' || c < 0x20) return false;
      if (c < 0x80) {
        ++s.p;
      } else if (!scanUtf8(s)) {
        return false;
      }
    }
    return false;
  }

  static bool scanUtf8(Scan& s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.p);
    const auto* end = reinterpret_cast<const unsigned char*>(s.end);
    const unsigned c = p[0];
    int more = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the second byte's range
    if (c >= 0xC2 && c <= 0xDF) {
      more = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      more = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      more = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;  // up to U+10FFFF
    } else {
      return false;
    }
    if (end - p <= more) return false;
    if (p[1] < lo || p[1] > hi) return false;
    for (int k = 2; k <= more; ++k) {
      if (p[k] < 0x80 || p[k] > 0xBF) return false;
    }
    s.p += more + 1;
    return true;
  }

  static bool digit(const char* p, const char* end) { return p < end && *p >= '0' && *p <= '9'; }

  // JSON's number grammar; integers as nlohmann types them (negative: int64, else uint64),
  // others through fast_float (correctly rounded, as strtod). Declines what nlohmann would
  // read another way (an integer beyond 64 bits becomes a double there) or refuse (beyond
  // double).
  static bool scanNumber(Scan& s, Node& node) {
    const char* start = s.p;
    const char* p = s.p;
    const bool negative = *p == '-';
    if (negative) ++p;
    if (!digit(p, s.end)) return false;
    if (*p == '0') {
      ++p;
    } else {
      while (digit(p, s.end)) ++p;
    }
    bool integer = true;
    if (p < s.end && *p == '.') {
      ++p;
      if (!digit(p, s.end)) return false;
      while (digit(p, s.end)) ++p;
      integer = false;
    }
    if (p < s.end && (*p == 'e' || *p == 'E')) {
      ++p;
      if (p < s.end && (*p == '+' || *p == '-')) ++p;
      if (!digit(p, s.end)) return false;
      while (digit(p, s.end)) ++p;
      integer = false;
    }
    s.p = p;
    if (integer) {
      const char* digits = start + (negative ? 1 : 0);
      if (p - digits > 19) return false;  // may not fit: nlohmann's own reading decides
      std::uint64_t u = 0;
      for (const char* q = digits; q < p; ++q) u = u * 10 + static_cast<unsigned>(*q - '0');
      if (negative) {
        if (u > static_cast<std::uint64_t>(INT64_MAX)) return false;
        node.type = Type::Integer;
        node.v.i = -static_cast<std::int64_t>(u);
      } else {
        node.type = Type::Unsigned;
        node.v.u = u;
      }
      return true;
    }
    double d = 0.0;
    const auto result = fast_float::from_chars(start, p, d);
    if (result.ec != std::errc() || result.ptr != p || !std::isfinite(d)) return false;
    node.type = Type::Float;
    node.v.d = d;
    return true;
  }

  // Ends the innermost container: its children move to nodes_, contiguous; an object with a
  // key given twice is declined (the slow reader names it and its line).
  bool close() {
    const Frame frame = frames_.back();
    frames_.pop_back();
    Node node;
    node.setKey(frame.key);
    node.type = frame.object ? Type::Object : Type::Array;
    node.count = static_cast<std::uint32_t>(pending_.size() - frame.base);
    node.v.first = static_cast<std::uint32_t>(nodes_.size());
    if (pending_.size() - frame.base > UINT32_MAX || nodes_.size() > UINT32_MAX) return false;
    nodes_.insert(nodes_.end(), pending_.begin() + static_cast<std::ptrdiff_t>(frame.base),
                  pending_.end());
    pending_.resize(frame.base);
    if (frame.object && hasDuplicateKey(node)) return false;
    pending_.push_back(node);
    return true;
  }

  bool hasDuplicateKey(const Node& object) {
    const Node* members = nodes_.data() + object.v.first;
    if (object.count <= 16) {
      for (std::uint32_t i = 1; i < object.count; ++i) {
        for (std::uint32_t k = 0; k < i; ++k) {
          if (members[i].key() == members[k].key()) return true;
        }
      }
      return false;
    }
    keys_.clear();
    for (std::uint32_t i = 0; i < object.count; ++i) keys_.push_back(members[i].key());
    std::sort(keys_.begin(), keys_.end());
    return std::adjacent_find(keys_.begin(), keys_.end()) != keys_.end();
  }

  // Children first, so that they lie contiguous in nodes_ before their container.
  Node nodeOf(const nlohmann::json& j, std::string_view key, int depth) {
    Node node;
    node.setKey(key);
    switch (j.type()) {
      case nlohmann::json::value_t::boolean:
        node.type = Type::Boolean;
        node.v.b = j.get<bool>();
        break;
      case nlohmann::json::value_t::number_integer:
        node.type = Type::Integer;
        node.v.i = j.get<std::int64_t>();
        break;
      case nlohmann::json::value_t::number_unsigned:
        node.type = Type::Unsigned;
        node.v.u = j.get<std::uint64_t>();
        break;
      case nlohmann::json::value_t::number_float:
        node.type = Type::Float;
        node.v.d = j.get<double>();
        break;
      case nlohmann::json::value_t::string:
        node.type = Type::String;
        node.setText(*j.get_ptr<const std::string*>());
        break;
      case nlohmann::json::value_t::array:
      case nlohmann::json::value_t::object: {
        const size_t base = pending_.size();
        if (depth > 0 && j.is_object()) {
          for (auto it = j.begin(); it != j.end(); ++it)
            pending_.push_back(nodeOf(*it, it.key(), depth - 1));
        } else if (depth > 0) {
          for (const auto& child : j) pending_.push_back(nodeOf(child, {}, depth - 1));
        }
        node.type = j.is_object() ? Type::Object : Type::Array;
        node.count = static_cast<std::uint32_t>(pending_.size() - base);
        node.v.first = static_cast<std::uint32_t>(nodes_.size());
        nodes_.insert(nodes_.end(), pending_.begin() + static_cast<std::ptrdiff_t>(base),
                      pending_.end());
        pending_.resize(base);
        break;
      }
      default:  // null, and binary (which JSON text never holds)
        break;
    }
    return node;
  }

  std::vector<Node> nodes_;
  std::vector<Node> pending_;  // values of the open containers
  std::vector<Frame> frames_;
  std::vector<std::string_view> keys_;
};

}  // namespace stepgraph::io::detail
