// libFuzzer target: the BVH reader on arbitrary bytes. A clean ParseError is the expected
// outcome for most inputs; anything else (crash, sanitizer report, leak, hang, another
// exception type) is a bug. Inputs that parse are also written back and re-read: the writer
// must produce a file the reader accepts, with the same frames and joints.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "stepgraph/io/MotionIO.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  stepgraph::Motion motion;
  try {
    motion = stepgraph::io::readBvhText(text, "fuzz.bvh");
  } catch (const stepgraph::io::ParseError&) {
    return 0;
  }
  const std::string written = stepgraph::io::bvhToString(motion);
  try {
    stepgraph::io::LoadOptions same;
    same.unitScaleM = motion.source().unitScaleM;
    const stepgraph::Motion back = stepgraph::io::readBvhText(written, "fuzz-written.bvh", same);
    if (back.frameCount() != motion.frameCount() || back.jointCount() != motion.jointCount()) {
      std::fprintf(stderr, "round trip changed the motion: %d/%d frames, %d/%d joints\n",
                   back.frameCount(), motion.frameCount(), back.jointCount(), motion.jointCount());
      std::abort();
    }
  } catch (const stepgraph::io::ParseError& e) {
    std::fprintf(stderr, "the writer's output does not re-read: %s\n", e.what());
    std::abort();
  }
  return 0;
}
