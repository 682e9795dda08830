#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace {
std::string format(const std::string& file, int line, const std::string& message) {
  if (line > 0) return file + ":" + std::to_string(line) + ": " + message;
  return file + ": " + message;
}
}  // namespace

ParseError::ParseError(std::string file, int line, std::string message)
    : std::runtime_error(format(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace stepgraph::io
