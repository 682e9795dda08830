#pragma once
// The synthesised velocity profile the band chart draws over a transition graph. The struct is
// analytics' (analytics/SynthesisOverlay.h); io reads it from a synthesis report
// (io/SynthesisReportReader.h) and the studio's and renderer's glue hand it over: the views read
// no file format.

#include "stepgraph/analytics/SynthesisOverlay.h"

namespace stepgraph::views {

using stepgraph::overlayMatches;
using stepgraph::SpeedProfile;
using stepgraph::SynthesisOverlay;

}  // namespace stepgraph::views
