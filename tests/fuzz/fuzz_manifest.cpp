// libFuzzer target: the manifest reader on arbitrary bytes. A clean ParseError (an unusable
// header) is expected for most inputs; rows it cannot take go to Manifest::errors with their
// line. Anything else (crash, sanitizer report, leak, hang, another exception type) is a bug.
// What it accepts must hold up: every row names a file in UTF-8 (lookup.json will store it),
// has actions, and a unique id; every row error has a line.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string_view>

#include "stepgraph/io/Manifest.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SafeText.h"

namespace {

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "manifest invariant broken: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  stepgraph::io::Manifest manifest;
  try {
    manifest = stepgraph::io::parseManifest(text, "fuzz.tsv");
  } catch (const stepgraph::io::ParseError&) {
    return 0;
  }
  std::set<std::string> ids;
  for (const stepgraph::io::ManifestRow& row : manifest.rows) {
    if (row.file.empty() || row.actions.empty() || row.line <= 0) bug("row without file/actions");
    if (!stepgraph::io::isValidUtf8(row.file) || !stepgraph::io::isValidUtf8(row.participant))
      bug("a row's text is not UTF-8");
    if (!ids.insert(row.id).second) bug("two rows with one id");
    if (row.firstFrame && row.lastFrame && *row.firstFrame > *row.lastFrame) bug("frame range");
    (void)row.takeSource("/data");
  }
  for (const stepgraph::io::LoadFailure& e : manifest.errors) {
    if (e.line <= 0) bug("a row error without its line");
    if (e.message.size() > 8192) bug("a row error of more than 8 KiB");
  }
  return 0;
}
