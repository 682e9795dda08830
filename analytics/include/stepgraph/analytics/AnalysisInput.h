#pragma once
// The input of the analysis: one loaded take and where it came from. Kept apart from
// Analysis.h so that io, which loads a take (io::loadTake), needs no step detector.

#include <string>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

struct TakeInput {
  TakeSource source;
  Motion motion;                   ///< as loaded (metres), cropped, not resampled or mirrored
  int manifestLine = 0;            ///< 0 when the take did not come from a manifest
  std::vector<std::string> notes;  ///< what loading decided (auto-skipped frames, ...)
};

}  // namespace stepgraph
