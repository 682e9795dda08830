// libFuzzer target: the C3D reader on arbitrary bytes. A clean ParseError is the expected
// outcome for most inputs; anything else (a crash, a sanitizer report, a leak, a hang, an
// out-of-memory, another exception type) is a bug. A file that reads must also be a take the
// rest of stepgraph can trust: counts that match the arrays, finite positions within the value
// limit wherever a sample is valid, analog samples for every frame, events on finite times.
// Seeds: the hostile C3D battery, and the shared C3D files cut to a few frames (run-fuzzers.sh).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/C3d.h"

namespace {

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "C3D reader accepted an inconsistent take: %s\n", what);
  std::abort();
}

void check(const stepgraph::MarkerTake& take) {
  if (take.frameCount() <= 0 || take.pointCount() <= 0) broken("no frames or no points");
  if (!(take.frameTimeS() > 0.0) || !std::isfinite(take.frameTimeS())) broken("frame time");
  const double magnitude = stepgraph::limits().valueMagnitude;
  for (int f = 0; f < take.frameCount(); ++f) {
    for (int p = 0; p < take.pointCount(); ++p) {
      if (!take.valid(f, p)) continue;
      const Eigen::Vector3d& v = take.position(f, p);
      const double scale = take.point(p).unitScale;
      if (!v.allFinite() || v.cwiseAbs().maxCoeff() > magnitude * scale * (1 + 1e-9) + 1e-9)
        broken("a valid sample beyond the value limit");
    }
  }
  const stepgraph::AnalogSummary& a = take.analog;
  if (a.read) {
    if (a.samples.size() != a.channels.size()) broken("analog channels and samples differ");
    for (const auto& s : a.samples) {
      if (s.size() !=
          static_cast<size_t>(take.frameCount()) * static_cast<size_t>(a.samplesPerFrame))
        broken("analog samples do not cover every frame");
    }
  }
  for (const stepgraph::TakeEvent& e : take.events) {
    if (!std::isfinite(e.timeS)) broken("an event without a finite time");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const bool analog : {true, false}) {
    stepgraph::io::C3dReadOptions options;
    options.readAnalog = analog;
    try {
      check(stepgraph::io::readC3dBytes(bytes, "fuzz.c3d", options).take);
    } catch (const stepgraph::io::ParseError&) {
      return 0;
    }
  }
  return 0;
}
