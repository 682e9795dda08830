// libFuzzer target: a shard's per-take records (io/TakeRecords.h, takes.bin) on arbitrary bytes.
// A clean ParseError is the expected outcome for most inputs; anything else (crash, sanitizer
// report, leak, hang, another exception type) is a bug. Records that read must write bytes that
// read back to the same records (the checksum is not verified in fuzz builds, so the fuzzer
// reaches the decoder and the checks behind it).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/TakeRecords.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  constexpr int kPlannedTakes = 64;
  try {
    const std::string written = stepgraph::io::encodeTakeRecords(
        stepgraph::io::decodeTakeRecords(bytes, "fuzz-takes.bin", kPlannedTakes));
    try {
      const std::string again = stepgraph::io::encodeTakeRecords(
          stepgraph::io::decodeTakeRecords(written, "fuzz-written.bin", kPlannedTakes));
      if (again != written) {
        std::fprintf(stderr, "records written again differ (%zu and %zu bytes)\n", again.size(),
                     written.size());
        std::abort();
      }
    } catch (const stepgraph::io::ParseError& e) {
      std::fprintf(stderr, "records that read do not read back once written: %s\n", e.what());
      std::abort();
    }
  } catch (const stepgraph::io::ParseError&) {
  }
  return 0;
}
