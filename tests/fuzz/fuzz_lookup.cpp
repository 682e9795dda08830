// libFuzzer target: the lookup-table reader on arbitrary bytes. A clean ParseError is the
// expected outcome for most inputs; anything else (crash, sanitizer report, leak, hang, another
// exception type) is a bug. A table that reads is written back and must read again to the same
// text, and no frame or step value it holds may exceed the frames limit (downstream code
// computes with them: end_frame + 2 overflowed at 2147483647). The fast parser the reader tries
// first (io/src/JsonTree.h) must accept only what nlohmann accepts, with the same values.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "JsonTree.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/ParseError.h"

namespace {

void checkFrame(long long v, const char* what) {
  if (v < -stepgraph::limits().frames || v > stepgraph::limits().frames) {
    std::fprintf(stderr, "%s %lld beyond the frames limit\n", what, v);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  {
    stepgraph::io::detail::JsonTree tree;
    if (tree.parse(text)) {
      nlohmann::json slow;
      try {
        slow = nlohmann::json::parse(text);
      } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "the fast parser read what nlohmann refuses: %s\n", e.what());
        std::abort();
      }
      if (stepgraph::io::detail::JsonTree::toJson(tree.root()).dump() != slow.dump()) {
        std::fprintf(stderr, "the fast parser read another document than nlohmann\n");
        std::abort();
      }
    }
  }
  stepgraph::LookupTable table;
  try {
    table = stepgraph::io::lookupTableFromJson(text, "fuzz.json");
  } catch (const stepgraph::io::ParseError&) {
    return 0;
  }
  for (const stepgraph::StepClip& c : table.clips) {
    checkFrame(c.startFrame, "clip start_frame");
    checkFrame(c.endFrame, "clip end_frame");
  }
  for (const auto& [pair, graph] : table.graphs) {
    checkFrame(graph.stepsBefore, "steps_before");
    checkFrame(graph.stepsAfter, "steps_after");
    for (const stepgraph::TakeAlignment& t : graph.takes) {
      for (const stepgraph::AlignedStep& s : t.steps) {
        checkFrame(s.startFrame, "step start_frame");
        checkFrame(s.endFrame, "step end_frame");
        checkFrame(s.stepIndex, "step_index");
      }
    }
  }
  const std::string written = stepgraph::io::lookupTableToJson(table);
  try {
    const stepgraph::LookupTable back =
        stepgraph::io::lookupTableFromJson(written, "fuzz-written.json");
    if (stepgraph::io::lookupTableToJson(back) != written) {
      std::fprintf(stderr, "lookup table round trip changed the table\n");
      std::abort();
    }
  } catch (const stepgraph::io::ParseError& e) {
    std::fprintf(stderr, "the written table does not re-read: %s\n", e.what());
    std::abort();
  }
  return 0;
}
