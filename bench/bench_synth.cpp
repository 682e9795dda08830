// Synthesis speed: one transition synthesis (plan with every step's clips ranked in every
// skeleton family, per-step blending, inertialized stitching, foot-lock IK, in-memory metrics)
// from a lookup table read from disk, with its clip sources loaded (a GUI preview keeps them
// cached while a velocity slider is dragged). Target: each of issue 18's standard requests, and
// a synthesis of up to 12 steps, under 5 ms median. BM_MeasureWritten times what `synth
// --report` adds: the BVH written to text, read back and measured (MotionQuality).
//
//   build-dir/bench/bench_synth [--benchmark_repetitions=5]
// Data: the table is analysed from $STEPGRAPH_DATA (default: the configure-time
// ../shared/mocap), written with its clip database (lookup.json + clips.bin) to a temporary
// folder and read back (io::readLookupTable + pipeline::openClipDatabase), every clip take
// decoded before timing.

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "ProcessRun.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisSteps.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/OutputSet.h"
#include "stepgraph/pipeline/WrittenQuality.h"

namespace {

namespace fs = std::filesystem;
using namespace stepgraph;

fs::path dataRoot(const char* envName, const char* fallback) {
  const char* env = std::getenv(envName);
  return (env && *env) ? env : fallback;
}

struct Loaded {
  std::string source;
  fs::path tablePath;
  LookupTable table;
  std::unique_ptr<ClipProvider> clips;
};

Loaded& loaded() {
  static Loaded l = [] {
    Loaded out;
    fs::path manifest = dataRoot("STEPGRAPH_DATA", STEPGRAPH_DEFAULT_MOCAP_DIR) / "MANIFEST.tsv";
    out.source = manifest.string();
    // Named, not a braced temporary: GCC 12 took the temporary's std::string members for
    // maybe-uninitialized (GCC bug 105562).
    const AnalysisOptions options;
    pipeline::DatasetAnalysis run = pipeline::analyzeDataset(manifest, options);
    const fs::path dir =
        fs::temp_directory_path() / ("stepgraph-bench-synth-" + std::to_string(::getpid()));
    pipeline::writeAnalysisOutputs(dir, run, {});
    out.tablePath = dir / "lookup.json";
    out.table = io::readLookupTable(out.tablePath);
    out.clips = pipeline::openClipDatabase(out.tablePath, out.table);
    // A 12-step variant of walk>run: the measured graph resampled onto 12 aligned steps, so the
    // upper end of the target (12 steps) is timed on real clips.
    if (const TransitionGraph* g = out.table.findGraph("walk", "run")) {
      TransitionGraph long12 = *g;
      long12.origin = "walk";
      long12.target = "run12";
      long12.takes.clear();
      long12.points.clear();
      const auto& pts = g->points;
      for (int s = 0; s < 12; ++s) {
        const double x = (pts.size() - 1) * s / 11.0;
        const size_t i = std::min(static_cast<size_t>(x), pts.size() - 2);
        GraphPoint p = pts[i];
        p.alignedStep = s - 9;
        p.meanMps = pts[i].meanMps + (x - i) * (pts[i + 1].meanMps - pts[i].meanMps);
        long12.points.push_back(p);
      }
      out.table.graphs[{"walk", "run12"}] = long12;
      out.table.bounds["run12"] = out.table.bounds["run"];
      for (StepClip c : std::vector<StepClip>(out.table.clips)) {
        if (c.action == "run") {
          c.action = "run12";
          out.table.clips.push_back(c);
        }
      }
    }
    for (const StepClip& c : out.table.clips) out.clips->source(c.take);
    return out;
  }();
  return l;
}

void runSynthesis(benchmark::State& state, const std::string& origin, const std::string& target,
                  double from, double to, ProfileKind profile) {
  Loaded& l = loaded();
  if (!l.table.findGraph(origin, target)) {
    state.SkipWithError(
        ("no " + origin + ">" + target + " graph in the table from " + l.source).c_str());
    return;
  }
  SynthesisRequest request;
  request.origin = origin;
  request.target = target;
  request.vFromMps = from;
  request.vToMps = to;
  request.profile = profile;
  request.clamp = true;
  size_t steps = 0;
  int frames = 0;
  for (auto _ : state) {
    const SynthesisResult result = synthesize(l.table, request, *l.clips);
    steps = result.steps.size();
    frames = result.motion.frameCount();
    benchmark::DoNotOptimize(result.motion.frameCount());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["frames"] = frames;
  state.SetLabel(origin + ">" + target);
}

void BM_SynthWalkRun(benchmark::State& state) {
  runSynthesis(state, "walk", "run", 1.3, 3.8, ProfileKind::Endpoint);
}
void BM_SynthWalkRun12Steps(benchmark::State& state) {
  runSynthesis(state, "walk", "run12", 1.3, 3.8, ProfileKind::Endpoint);
}
void BM_SynthStandWalk(benchmark::State& state) {
  runSynthesis(state, "stand", "walk", 0.3, 1.2, ProfileKind::Endpoint);
}
void BM_SynthStairs(benchmark::State& state) {
  runSynthesis(state, "stairs_up", "stairs_down", 0.3, 0.4, ProfileKind::Endpoint);
}

// Issue 18's standard requests.
void BM_StandardRequest(benchmark::State& state, const char* origin, const char* target,
                        double from, double to) {
  runSynthesis(state, origin, target, from, to, ProfileKind::Endpoint);
}
BENCHMARK_CAPTURE(BM_StandardRequest, walk_run, "walk", "run", 1.3, 3.8)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardRequest, run_walk, "run", "walk", 3.8, 1.3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardRequest, stand_walk, "stand", "walk", 0.0, 1.3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardRequest, walk_stop, "walk", "stop", 1.2, 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardRequest, stand_run, "stand", "run", 0.0, 3.5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardRequest, run_stop, "run", "stop", 4.0, 0.0)
    ->Unit(benchmark::kMillisecond);

// What --report adds to a synthesis: write, read back, re-detect, measure.
void BM_MeasureWritten(benchmark::State& state) {
  Loaded& l = loaded();
  SynthesisRequest request;
  request.origin = "walk";
  request.target = "run";
  request.vFromMps = 1.3;
  request.vToMps = 3.8;
  const SynthesisResult result = synthesize(l.table, request, *l.clips);
  const QualityExpectations expect = synthesisExpectations(result);
  for (auto _ : state) {
    const MotionQuality q =
        pipeline::measureWrittenBvh(io::bvhToString(result.motion), "bench", expect);
    benchmark::DoNotOptimize(q.maxSeamAccelerationRatio);
  }
  state.SetLabel("walk>run");
}
BENCHMARK(BM_MeasureWritten)->Unit(benchmark::kMillisecond);

// What `stepgraph synth --table DIR/lookup.json --from walk --to run --v-from 1.2 --v-to 3.5
// --out F.bvh --quiet` does, in process: the table read from disk, its clip database opened (the
// clips the plan needs decoded from clips.bin), the synthesis, the BVH written and measured as
// written (the file read back, contacts re-detected). Nothing cached between iterations.
const std::vector<std::string> kSynthFlags{"--from",   "walk", "--to",   "run",
                                           "--v-from", "1.2",  "--v-to", "3.5"};

void BM_SynthCommandInProcess(benchmark::State& state) {
  Loaded& l = loaded();
  const fs::path out = l.tablePath.parent_path() / "in-process.bvh";
  SynthesisRequest request;
  request.origin = "walk";
  request.target = "run";
  request.vFromMps = 1.2;
  request.vToMps = 3.5;
  for (auto _ : state) {
    fs::path setFolder;
    const LookupTable table = io::readLookupTable(l.tablePath, &setFolder);
    const std::unique_ptr<ClipProvider> clips =
        pipeline::openClipDatabase(l.tablePath, table, setFolder);
    const SynthesisResult result = synthesize(table, request, *clips);
    io::writeBvh(result.motion, out.string());
    QualityOptions quality;
    quality.steps = pipeline::tableStepConfig(table);
    const auto q =
        pipeline::measureWrittenFile(out.string(), synthesisExpectations(result), quality);
    benchmark::DoNotOptimize(q);
  }
  state.SetLabel("walk>run 1.2->3.5");
}
BENCHMARK(BM_SynthCommandInProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same command as a whole process (bench/ProcessRun.h). Target: under 30 ms.
void BM_SynthProcess(benchmark::State& state) {
  if (!bench::haveCli(state)) return;
  Loaded& l = loaded();
  std::vector<std::string> argv{bench::stepgraphCli(), "synth", "--table", l.tablePath.string()};
  argv.insert(argv.end(), kSynthFlags.begin(), kSynthFlags.end());
  argv.insert(argv.end(),
              {"--out", (l.tablePath.parent_path() / "process.bvh").string(), "--quiet"});
  bench::ProcessBenchmark process(state);
  for (auto _ : state) {
    if (!process.run(argv)) return;
  }
  state.SetLabel("walk>run 1.2->3.5");
}
BENCHMARK(BM_SynthProcess)->Unit(benchmark::kMillisecond)->UseManualTime();

// `stepgraph --version`: the start-up and exit every process above pays.
void BM_CliStartProcess(benchmark::State& state) {
  if (!bench::haveCli(state)) return;
  bench::ProcessBenchmark process(state);
  for (auto _ : state) {
    if (!process.run({bench::stepgraphCli(), "--version"})) return;
  }
}
BENCHMARK(BM_CliStartProcess)->Unit(benchmark::kMillisecond)->UseManualTime();

BENCHMARK(BM_SynthWalkRun)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SynthWalkRun12Steps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SynthStandWalk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SynthStairs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
