#include "stepgraph/io/ParseError.h"

#include "stepgraph/io/SafeText.h"

namespace stepgraph::io {

namespace {
// Messages quote what a file held, and files can hold anything: every message is made
// printable (binary bytes escaped, a 2 MB token cut to a few hundred bytes) once, here.
std::string format(const std::string& file, int line, const std::string& message) {
  const std::string name = printable(file, 4096, 4096);
  if (line > 0) return name + ":" + std::to_string(line) + ": " + message;
  return name + ": " + message;
}
}  // namespace

ParseError::ParseError(std::string file, int line, std::string message)
    : ParseError(std::move(file), line, printable(message), 0) {}

ParseError::ParseError(std::string file, int line, std::string message, int)
    : std::runtime_error(format(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace stepgraph::io
