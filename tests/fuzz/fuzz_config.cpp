// libFuzzer target: the analysis config reader on arbitrary bytes. A clean ParseError is the
// expected outcome for most inputs; anything else (crash, sanitizer report, leak, hang, another
// exception type, e.g. nlohmann's out_of_range for 1e400) is a bug. A config that reads is
// written back (analysisConfigToJson) and must read again to the same text.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/ParseError.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  stepgraph::AnalysisOptions options;
  try {
    options = stepgraph::io::analysisConfigFromJson(text, "fuzz.json");
  } catch (const stepgraph::io::ParseError&) {
    return 0;
  }
  const std::string written = stepgraph::io::analysisConfigToJson(options);
  try {
    const stepgraph::AnalysisOptions back =
        stepgraph::io::analysisConfigFromJson(written, "fuzz-written.json");
    if (stepgraph::io::analysisConfigToJson(back) != written) {
      std::fprintf(stderr, "config round trip changed the options:\n%s\n", written.c_str());
      std::abort();
    }
  } catch (const stepgraph::io::ParseError& e) {
    std::fprintf(stderr, "the written config does not re-read: %s\n%s\n", e.what(),
                 written.c_str());
    std::abort();
  }
  return 0;
}
