// Rendering speed of the VTK views, offscreen (run under xvfb-run; Mesa llvmpipe here):
//   - skeleton playback of the shared CMU take 127_04 (../shared/mocap) at 1280x720 with 1 and 10
//   characters,
//     each frame a new setFrame() + Render() + glFinish (target: >= 60 fps for one character);
//   - a velocity band chart re-render after a data change (target: < 100 ms).
// Times are wall-clock (llvmpipe renders on its own threads).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "stepgraph/analytics/Alignment.h"
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/views/Display.h"
#include "stepgraph/views/SkeletonView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace {

using namespace stepgraph;
namespace fs = std::filesystem;

fs::path dataDir() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  return (env && *env) ? fs::path(env) : fs::path(STEPGRAPH_DEFAULT_MOCAP_DIR);
}

struct Take {
  Motion motion;
  FootContacts contacts;
};

const Take& walkRunTake() {
  static const Take take = [] {
    Take t;
    t.motion = io::loadMotion(dataDir() / "cmu_asfamc/127/127_04.amc");
    t.contacts = detectSteps(t.motion, StepConfig{}).contacts;
    return t;
  }();
  return take;
}

bool haveDisplay(benchmark::State& state) {
  std::string why;
  if (views::displayAvailable(&why)) return true;
  state.SkipWithError(why.c_str());
  return false;
}

void BM_SkeletonPlayback(benchmark::State& state) {
  if (!haveDisplay(state)) return;
  const int characters = static_cast<int>(state.range(0));
  const int multiSamples = static_cast<int>(state.range(1));
  const Take& take = walkRunTake();
  views::SkeletonView view;
  views::SkeletonViewOptions options;
  options.laneSpacingM = 1.0;
  view.setOptions(options);
  for (int i = 0; i < characters; ++i) {
    const int c = view.addCharacter(take.motion);
    view.setContacts(c, take.contacts);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(multiSamples);
  window->SetSize(1280, 720);
  view.attach(window);
  view.setFrame(0);
  window->Render();  // shader compilation and first uploads stay out of the timing
  int frame = 0;
  const int frames = view.frameCount();
  for (auto _ : state) {
    view.setFrame(frame);
    window->Render();
    window->WaitForCompletion();
    frame = (frame + 1) % frames;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["characters"] = characters;
  state.counters["msaa"] = multiSamples;
  view.detach();
}
BENCHMARK(BM_SkeletonPlayback)
    ->ArgNames({"characters", "msaa"})
    ->Args({1, 0})
    ->Args({10, 0})
    ->Args({1, 8})
    ->Args({10, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// A transition of 20 takes (40 with mirrors would look the same to the renderer).
TransitionGraph benchGraph() {
  std::vector<TransitionTake> takes;
  for (int t = 0; t < 20; ++t) {
    TransitionTake take;
    take.take = {"take_" + std::to_string(t)};
    for (int i = 0; i < 9 + t % 4; ++i) {
      Step s;
      s.index = i;
      s.speedMps = 1.2 + 0.35 * i + 0.05 * ((t * 7 + i * 3) % 5) - (i > 7 ? 0.6 : 0.0);
      s.durationS = 0.4;
      s.startS = 0.4 * i;
      take.windowSteps.push_back(s);
    }
    takes.push_back(take);
  }
  return alignTransition("walk", "run", KeyExtreme::Max, takes);
}

void BM_BandChartRerender(benchmark::State& state) {
  if (!haveDisplay(state)) return;
  views::VelocityBandView view;
  const TransitionGraph graph = benchGraph();
  view.setGraph(graph);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->SetSize(1100, 620);
  view.attach(window);
  view.render();
  int take = 0;
  for (auto _ : state) {
    // What the studio does when the user selects another take: rebuild the plots, render.
    view.setHighlightedTake(take);
    view.render();
    window->WaitForCompletion();
    take = (take + 1) % static_cast<int>(graph.takes.size());
  }
  state.counters["plots"] = view.plotCount();
  view.detach();
}
BENCHMARK(BM_BandChartRerender)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
