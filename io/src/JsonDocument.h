#pragma once
// What the io JSON readers (lookup.json, the config file, the annotations file) do with text
// nlohmann's parser rejects other than by a parse_error: a number a double cannot hold
// ("1e99999") throws json::out_of_range (406), which no reader caught, so such a file
// terminated `stepgraph analyze` (found by fuzz_annotations). It becomes a ParseError naming the
// file and the number's line, like every other file that is not valid JSON.

#include <cstddef>
#include <string>
#include <string_view>

#include "stepgraph/io/ParseError.h"

namespace stepgraph::io::detail {

/// The 1-based line of a byte offset of `text`.
inline int lineAtByte(std::string_view text, size_t byte) {
  int line = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

/// Throws the ParseError for a JSON exception other than parse_error (`what`: its what()).
[[noreturn]] inline void throwJsonValueError(std::string_view text, const std::string& file,
                                             const std::string& what) {
  // "[json.exception.out_of_range.406] number overflow parsing '1e99999'": the line of that
  // number (the exception has no offset), and the message without the library's tag.
  int line = 0;
  std::string message = what;
  if (const size_t tag = message.find("] ");
      message.rfind("[json.exception.", 0) == 0 && tag != std::string::npos)
    message = message.substr(tag + 2);
  const std::string quoted = "parsing '";
  if (const size_t q = what.find(quoted); q != std::string::npos) {
    const size_t start = q + quoted.size();
    const size_t end = what.find('\'', start);
    if (end != std::string::npos && end > start) {
      const size_t at = text.find(what.substr(start, end - start));
      if (at != std::string_view::npos) line = lineAtByte(text, at);
    }
  }
  throw ParseError(file, line,
                   "not valid JSON (" + message + "; expected a number a double can hold)");
}

}  // namespace stepgraph::io::detail
