#pragma once
// Internal: the one way the JSON readers (config, lookup table) parse text. Every problem the
// parser can meet in a hostile file becomes a ParseError naming the file and, where it can be
// found, the line: syntax errors, invalid UTF-8, numbers beyond double (1e400, which nlohmann
// reports without a position) and duplicate keys (which nlohmann would silently resolve to the
// last one, so a typo'd copy of a key could override the intended one unseen).

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <vector>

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

struct DuplicateKey {
  std::string key;
  int occurrence = 0;
};

/// Parses `text` as JSON (Json = nlohmann::json or ordered_json). Throws ParseError(file, line,
/// "not valid JSON (...)") or ParseError(file, line, "duplicate key ...").
template <typename Json>
Json parseJsonStrict(std::string_view text, const std::string& file, bool allowComments) {
  std::vector<std::set<std::string>> objects;  // keys seen in each open object
  std::map<std::string, int> keyCount;         // occurrences of each key string so far
  const typename Json::parser_callback_t callback =
      [&](int /*depth*/, typename Json::parse_event_t event, Json& parsed) {
        using Event = typename Json::parse_event_t;
        if (event == Event::object_start) {
          objects.emplace_back();
        } else if (event == Event::object_end) {
          if (!objects.empty()) objects.pop_back();
        } else if (event == Event::key && !objects.empty()) {
          const std::string key = parsed.template get<std::string>();
          const int occurrence = keyCount[key]++;
          if (!objects.back().insert(key).second) throw DuplicateKey{key, occurrence};
        }
        return true;
      };
  try {
    return Json::parse(text.begin(), text.end(), callback, true, allowComments);
  } catch (const DuplicateKey& d) {
    const std::string encoded = Json(d.key).dump(-1, ' ', false, Json::error_handler_t::replace);
    throw ParseError(file, lineOfKey(text, encoded, d.occurrence),
                     "duplicate key " + quoteToken(d.key, 80) +
                         " in one object (expected each key once: JSON readers disagree on "
                         "which copy wins)");
  } catch (const typename Json::parse_error& e) {
    // Byte offset -> line, so editors can jump to the spot.
    std::string what = e.what();
    const size_t at = what.find("parse error");
    if (at != std::string::npos) what = what.substr(at);
    throw ParseError(file, lineAtByte(text, e.byte > 0 ? e.byte - 1 : 0),
                     "not valid JSON (" + what + ")");
  } catch (const typename Json::exception& e) {
    // Number overflow ("number overflow parsing '1e400'") carries no position: find the token.
    std::string what = e.what();
    int line = 0;
    const size_t open = what.find('\'');
    const size_t close = open == std::string::npos ? open : what.find('\'', open + 1);
    if (close != std::string::npos) {
      const std::string token = what.substr(open + 1, close - open - 1);
      const size_t found = token.empty() ? std::string_view::npos : text.find(token);
      if (found != std::string_view::npos) line = lineAtByte(text, found);
    }
    throw ParseError(file, line,
                     "not valid JSON (" + what + "; expected numbers within +-1.8e308)");
  }
}

}  // namespace stepgraph::io::detail
