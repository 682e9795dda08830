// libFuzzer target: the annotations file reader (stepgraph.annotations/1, docs/annotations.md)
// on arbitrary bytes. Text that is not JSON is a ParseError; JSON that breaks the schema gives
// AnnotationErrors with their JSON path. A crash, a sanitizer report, a leak, an out-of-memory
// or another exception type is a bug, and so is a valid file that does not read back to itself
// after annotationsToJson (the studio saves with it). Seeds: tests/data/annotations.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/ParseError.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const stepgraph::io::AnnotationsRead read =
        stepgraph::io::annotationsFromJson(text, "fuzz.json");
    for (const stepgraph::AnnotationError& e : read.errors) {
      // Every error says where and what.
      if (e.message.empty()) std::abort();
    }
    if (!read.ok()) return 0;
    const std::string saved = stepgraph::io::annotationsToJson(read.annotations);
    const stepgraph::io::AnnotationsRead back =
        stepgraph::io::annotationsFromJson(saved, "fuzz.json");
    if (!back.ok() || stepgraph::io::annotationsToJson(back.annotations) != saved) std::abort();
  } catch (const stepgraph::io::ParseError&) {
  }
  return 0;
}
