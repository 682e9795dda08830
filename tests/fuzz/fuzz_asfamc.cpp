// libFuzzer target: the ASF + AMC reader on arbitrary bytes. The input is split at the first
// line "%%AMC%%" into ASF and AMC text (no marker: the whole input is an ASF, read alone).
// A clean ParseError is the expected outcome; anything else is a bug. Motions that load are
// also written as BVH and re-read.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzRoundTrip.h"
#include "stepgraph/io/MotionIO.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kMarker = "%%AMC%%\n";
  const size_t split = input.find(kMarker);
  stepgraph::Motion motion;
  try {
    if (split == std::string_view::npos) {
      motion = stepgraph::io::readAsfText(input, "fuzz.asf");
    } else {
      motion = stepgraph::io::readAsfAmcText(input.substr(0, split),
                                             input.substr(split + kMarker.size()), "fuzz.amc");
    }
  } catch (const stepgraph::io::ParseError&) {
    return 0;
  }
  stepgraph::fuzz::checkBvhRoundTrip(motion);
  return 0;
}
