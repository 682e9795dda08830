#include "GuiScenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "TestData.h"
#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/SynthesisReportReader.h"

namespace stepgraph::test {

namespace fs = std::filesystem;

namespace {

/// A small deterministic generator (the figures must not change between runs or machines).
struct Lcg {
  unsigned state;
  double next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
  }
  double symmetric() { return 2.0 * next() - 1.0; }
};

}  // namespace

LookupTable sampleTable(const std::vector<TransitionGraph>& graphs) {
  LookupTable table;
  table.provenance.softwareVersion = "test";
  table.provenance.createdUtc = "2024-01-01T00:00:00Z";
  for (const TransitionGraph& graph : graphs) {
    table.graphs[{graph.origin, graph.target}] = graph;
    for (const TakeAlignment& a : graph.takes) {
      const bool known = std::any_of(table.provenance.takes.begin(), table.provenance.takes.end(),
                                     [&a](const TakeSource& t) { return t.id == a.take.id; });
      if (known) continue;
      TakeSource source;
      source.id = a.take.id;
      source.path = a.take.id + ".bvh";
      source.actions = {graph.origin, graph.target};
      table.provenance.takes.push_back(source);
    }
  }
  return table;
}

TransitionGraph sampleWalkRunGraph() {
  // Per take: walk steps before the run begins, then an accelerating run that peaks and
  // settles. The peak (the key step, KeyExtreme::Max) falls at a different index per take.
  const int walkSteps[] = {3, 4, 2, 5, 3, 4, 3, 2};
  const int runSteps[] = {5, 4, 6, 4, 5, 3, 6, 5};
  std::vector<TransitionTake> takes;
  Lcg rng{20240611u};
  for (int t = 0; t < 8; ++t) {
    TransitionTake take;
    char name[32];
    std::snprintf(name, sizeof name, "S%02d_walk_run_%d", 1 + t / 2, 1 + t % 2);
    take.take = {name};
    take.participant = "S" + std::to_string(1 + t / 2);
    double timeS = 0.0;
    const double walkMps = 1.25 + 0.15 * rng.symmetric();
    const double peakMps = 3.9 + 0.35 * rng.symmetric();
    const int n = walkSteps[t] + runSteps[t];
    const int peakAt = walkSteps[t] + 2 + (t % 2);
    for (int i = 0; i < n; ++i) {
      Step step;
      step.index = i;
      step.foot = i % 2 == 0 ? Foot::Left : Foot::Right;
      double v;
      if (i < walkSteps[t]) {
        v = walkMps + 0.05 * rng.symmetric();
      } else if (i <= peakAt) {
        const double u = double(i - walkSteps[t] + 1) / double(peakAt - walkSteps[t] + 1);
        v = walkMps + (peakMps - walkMps) * (0.45 + 0.55 * u);
      } else {
        v = peakMps - 0.25 - 0.1 * (i - peakAt) + 0.05 * rng.symmetric();
      }
      step.speedMps = v;
      step.durationS = i < walkSteps[t] ? 0.55 : 0.34;
      step.startS = timeS;
      step.endS = timeS + step.durationS;
      step.startFrame = static_cast<int>(std::lround(timeS * 60));
      step.endFrame = static_cast<int>(std::lround(step.endS * 60));
      step.lengthM = v * step.durationS;
      step.actionClass = i < walkSteps[t] ? ActionClass::Walk : ActionClass::Run;
      timeS = step.endS;
      take.windowSteps.push_back(step);
    }
    takes.push_back(std::move(take));
  }
  return alignTransition("walk", "run", KeyExtreme::Max, takes);
}

std::string sampleSynthesisReportJson(const TransitionGraph& graph) {
  // The scaled mean (lambda) as the request, an achieved profile close to it, and the straight
  // line between the end velocities as the baseline.
  const double lambda = 1.06;
  const double from = graph.points.front().meanMps * lambda;
  const double to = graph.points.back().meanMps * lambda;
  std::ostringstream json;
  json.precision(17);
  json << "{\n  \"schema\": \"stepgraph.synthesis/1\", \"origin\": \"walk\", \"target\": \"run\",\n"
       << "  \"profile\": \"endpoint\", \"v_from_mps\": " << from << ", \"v_to_mps\": " << to
       << ", \"lambda\": " << lambda << ", \"frame_time_s\": 0.016666666666666666,\n"
       << "  \"steps\": [\n";
  const size_t n = graph.points.size();
  for (size_t i = 0; i < n; ++i) {
    const GraphPoint& p = graph.points[i];
    const double wanted = p.meanMps * lambda;
    const double achieved = wanted + 0.12 * std::sin(1.7 * static_cast<double>(i) + 0.4);
    const double linear = from + (to - from) * static_cast<double>(i) / double(n > 1 ? n - 1 : 1);
    json << "    {\"step\": " << i << ", \"aligned_step\": " << p.alignedStep << ", \"action\": \""
         << (p.alignedStep < 0 ? "walk" : "run") << "\", \"foot\": \"" << (i % 2 ? "right" : "left")
         << "\", \"wanted_mps\": " << wanted << ", \"achieved_mps\": " << achieved
         << ", \"linear_mps\": " << linear << ", \"clips\": [], \"start_frame\": " << 30 * i
         << ", \"end_frame\": " << 30 * (i + 1) << "}" << (i + 1 < n ? "," : "") << "\n";
  }
  json << "  ],\n  \"seams\": [], \"metrics\": {}\n}\n";
  return json.str();
}

views::SynthesisOverlay sampleOverlay(const TransitionGraph& graph) {
  return io::synthesisOverlayFromJson(sampleSynthesisReportJson(graph), "sample_report.json");
}

namespace {

fs::path sharedTake(const std::string& relative) {
  const fs::path shared = mocapDir();
  if (shared.empty()) throw MissingDataError(missingDataMessage());
  return shared / relative;
}

LoadedTake loadTake(const fs::path& path) {
  LoadedTake take;
  take.motion = io::loadMotion(path);
  take.steps = detectSteps(take.motion, StepConfig{});
  return take;
}

}  // namespace

fs::path sharedWalkRunTake() {
  return sharedTake("cmu_asfamc/127/127_04.amc");
}

LoadedTake loadWalkRunTake() {
  return loadTake(sharedWalkRunTake());
}

LoadedTake loadSteadyWalkTake() {
  return loadTake(sharedTake("cmu_asfamc/16/16_15.amc"));
}

}  // namespace stepgraph::test
