#pragma once
// Shared by the fuzz targets: a motion a reader accepted must survive the BVH writer. Its
// output has to re-read, with the same frames and joints; anything else aborts, which
// libFuzzer reports as a crash with the input that caused it.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "stepgraph/io/MotionIO.h"

namespace stepgraph::fuzz {

inline void checkBvhRoundTrip(const Motion& motion) {
  const std::string written = io::bvhToString(motion);
  try {
    io::LoadOptions same;
    same.unitScaleM = motion.source().unitScaleM;
    const Motion back = io::readBvhText(written, "fuzz-written.bvh", same);
    if (back.frameCount() != motion.frameCount() || back.jointCount() != motion.jointCount()) {
      std::fprintf(stderr, "round trip changed the motion: %d/%d frames, %d/%d joints\n",
                   back.frameCount(), motion.frameCount(), back.jointCount(), motion.jointCount());
      std::abort();
    }
  } catch (const io::ParseError& e) {
    std::fprintf(stderr, "the writer's output does not re-read: %s\n", e.what());
    std::abort();
  }
}

}  // namespace stepgraph::fuzz
