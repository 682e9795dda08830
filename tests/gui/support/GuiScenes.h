#pragma once
// Deterministic data for the view tests and the render baselines: a constructed walk > run
// transition (steps made by hand, aligned by the real analytics code), a synthesis report
// for it, and the shared CMU take 127_04 (../shared/mocap) (stand > walk > run) with detected
// contacts.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/analytics/TransitionGraph.h"
#include "stepgraph/views/SynthesisOverlay.h"

namespace stepgraph::test {

/// Eight takes of a walk > run transition (1.3 -> 3.8 m/s) with different step counts before
/// and after the key step, aligned on the step of maximum velocity and trimmed by
/// alignTransition, so some steps are dropped.
TransitionGraph sampleWalkRunGraph();
/// A lookup table holding `graphs` whose provenance names every take they align, so that it
/// reads back as a valid table (io::readLookupTable checks both).
LookupTable sampleTable(const std::vector<TransitionGraph>& graphs);
/// A synthesis report (stepgraph.synthesis/1 JSON text) for sampleWalkRunGraph().
std::string sampleSynthesisReportJson(const TransitionGraph& graph);
views::SynthesisOverlay sampleOverlay(const TransitionGraph& graph);

/// Thrown by the loaders below when the shared real takes are absent (RenderCheck turns it into
/// a skip, or a failure where STEPGRAPH_REQUIRE_DATA is set).
struct MissingDataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// ../shared/mocap/cmu_asfamc/127/127_04.amc (stand > walk > run).
std::filesystem::path sharedWalkRunTake();
struct LoadedTake {
  Motion motion;
  TakeSteps steps;
};
LoadedTake loadWalkRunTake();
/// ../shared/mocap/cmu_asfamc/16/16_15.amc, a steady walk captured elsewhere in the room.
LoadedTake loadSteadyWalkTake();

}  // namespace stepgraph::test
