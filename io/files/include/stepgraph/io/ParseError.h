#pragma once
// The one exception type for bad input files. what() is "file:line: message" (or
// "file: message" when the line is unknown) so that every front end can print it as is and
// editors can jump to the spot.

#include <stdexcept>
#include <string>

namespace stepgraph::io {

class ParseError : public std::runtime_error {
 public:
  /// `line` is 1-based; 0 means "no particular line" (missing file, empty input, ...).
  /// The message is made printable (SafeText.h): bytes quoted from a hostile file cannot make
  /// it unreadable, huge or invalid UTF-8.
  ParseError(std::string file, int line, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The message without the "file:line: " prefix.
  const std::string& message() const { return message_; }

 private:
  ParseError(std::string file, int line, std::string message, int /*sanitised*/);
  std::string file_;
  int line_ = 0;
  std::string message_;
};

}  // namespace stepgraph::io
