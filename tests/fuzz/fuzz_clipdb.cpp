// libFuzzer target: the clip database reader (clips.bin) on arbitrary bytes. Opening checks the
// header and the index; every take it lists is then decoded. A clean ParseError is the expected
// outcome for damaged input; a crash, a sanitizer report, a leak, an out-of-memory or another
// exception type is a bug. Seeds: a clips.bin written by `stepgraph analyze` (run-fuzzers.sh).

#include <cstddef>
#include <cstdint>
#include <string>

#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/ParseError.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const stepgraph::io::ClipDatabaseFile file = stepgraph::io::ClipDatabaseFile::fromBytes(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.bin");
    for (const std::string& id : file.takeIds()) {
      try {
        const stepgraph::BakedTake take = file.read(id);
        (void)take;
      } catch (const stepgraph::io::ParseError&) {
        // one damaged block: the others must still read
      }
    }
    (void)file.preferences();
  } catch (const stepgraph::io::ParseError&) {
  }
  return 0;
}
