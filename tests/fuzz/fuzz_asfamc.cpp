// libFuzzer target: the ASF + AMC reader on arbitrary bytes. The input is split at the first
// line "%%AMC%%" into ASF and AMC text (no marker: the whole input is an ASF, read alone).
// A clean ParseError is the expected outcome; anything else is a bug. Motions that load are
// also written as BVH and re-read.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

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
