// libFuzzer target: the BVH reader on arbitrary bytes. A clean ParseError is the expected
// outcome for most inputs; anything else (crash, sanitizer report, leak, hang, another
// exception type) is a bug. Inputs that parse are also written back and re-read: the writer
// must produce a file the reader accepts, with the same frames and joints.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzRoundTrip.h"
#include "stepgraph/io/MotionIO.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  stepgraph::Motion motion;
  try {
    motion = stepgraph::io::readBvhText(text, "fuzz.bvh");
  } catch (const stepgraph::io::ParseError&) {
    return 0;
  }
  stepgraph::fuzz::checkBvhRoundTrip(motion);
  return 0;
}
