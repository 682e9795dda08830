// libFuzzer target: the synthesis report's overlay reader (io/SynthesisReportReader.h) on
// arbitrary bytes. A clean ParseError is the expected outcome for most inputs; anything else
// (crash, sanitizer report, leak, hang, another exception type) is a bug. An overlay that reads
// holds finite speeds at aligned steps within the frames limit, one speed per step.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SynthesisReportReader.h"

namespace {

void check(const stepgraph::SpeedProfile& p, const char* what) {
  if (p.alignedStep.size() != p.speedMps.size()) {
    std::fprintf(stderr, "%s: %zu steps, %zu speeds\n", what, p.alignedStep.size(),
                 p.speedMps.size());
    std::abort();
  }
  for (size_t i = 0; i < p.speedMps.size(); ++i) {
    if (!std::isfinite(p.speedMps[i]) ||
        std::abs(p.alignedStep[i]) > static_cast<double>(stepgraph::limits().frames)) {
      std::fprintf(stderr, "%s: step %g speed %g\n", what, p.alignedStep[i], p.speedMps[i]);
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const stepgraph::SynthesisOverlay overlay =
        stepgraph::io::synthesisOverlayFromJson(text, "fuzz.json");
    check(overlay.achieved, "achieved");
    check(overlay.requested, "requested");
    check(overlay.linear, "linear");
  } catch (const stepgraph::io::ParseError&) {
  }
  return 0;
}
