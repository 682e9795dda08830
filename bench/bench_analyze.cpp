// `stepgraph analyze` speed: the whole ../shared/mocap manifest (79 takes) loaded and analysed
// with the defaults (mirrored copies, resampling to 60 fps), including load, in wall time.
// Target: under 1 s on the 2-core development machine. The 10x and 100x variants analyse a
// manifest that lists every take 10 and 100 times (through symlinked copies of the data
// folder, so every take id is distinct) to show how the time grows.
//
//   build-dir/bench/bench_analyze [--benchmark_filter=Manifest/1$] [--benchmark_repetitions=5]
// Variants:
//   BM_AnalyzeManifest/N       pipeline::analyzeDataset (what `stepgraph analyze` runs): each take
//   is
//                              loaded and analysed in one task, motions dropped as they go
//   BM_LoadThenAnalyze/N       pipeline::loadDataset then analyze(): all motions held in memory
//   BM_LoadOnly/N              pipeline::loadDataset alone
//   BM_AnalyzeOnly             analyze() on takes already in memory
// Data: $STEPGRAPH_DATA (default: the configure-time ../shared/mocap); the benchmarks
// report an error when it is absent.

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/pipeline/Dataset.h"

namespace {

namespace fs = std::filesystem;

fs::path mocapDir() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  const fs::path dir = (env && *env) ? fs::path(env) : fs::path(STEPGRAPH_DEFAULT_MOCAP_DIR);
  return fs::exists(dir / "MANIFEST.tsv") ? fs::absolute(dir).lexically_normal() : fs::path();
}

// A manifest listing the shared manifest's rows `copies` times: copy k's rows point into
// rep<k>/, a symlink to the shared folder. Built once per copy count, removed at exit.
fs::path replicatedManifest(int copies) {
  const fs::path src = mocapDir();
  if (copies == 1) return src / "MANIFEST.tsv";
  static const fs::path root =
      fs::temp_directory_path() / ("stepgraph-bench-analyze-" + std::to_string(::getpid()));
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(root, ec);
    }
  } cleanup;
  const fs::path dir = root / ("x" + std::to_string(copies));
  const fs::path manifest = dir / "MANIFEST.tsv";
  if (fs::exists(manifest)) return manifest;
  fs::create_directories(dir);
  std::istringstream in(stepgraph::io::readFileText(src / "MANIFEST.tsv"));
  std::string header, line, rows;
  std::getline(in, header);
  std::vector<std::string> lines;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  for (int k = 0; k < copies; ++k) {
    const std::string rep = "rep" + std::to_string(k);
    fs::create_directory_symlink(src, dir / rep);
    for (const std::string& l : lines) rows += rep + "/" + l + "\n";
  }
  stepgraph::io::writeFileAtomic(manifest, header + "\n" + rows);
  return manifest;
}

bool haveData(benchmark::State& state) {
  if (mocapDir().empty()) {
    state.SkipWithError("../shared/mocap not found (set STEPGRAPH_DATA)");
    return false;
  }
  return true;
}

void BM_AnalyzeManifest(benchmark::State& state) {
  if (!haveData(state)) return;
  const fs::path manifest = replicatedManifest(static_cast<int>(state.range(0)));
  const stepgraph::AnalysisOptions options;  // mirror + resample to 60 fps
  int takes = 0, transitions = 0, graphs = 0;
  for (auto _ : state) {
    const stepgraph::pipeline::DatasetAnalysis run =
        stepgraph::pipeline::analyzeDataset(manifest, options);
    takes = run.loadedTakes;
    transitions = run.result.transitionsAnalysed;
    graphs = static_cast<int>(run.result.table.graphs.size());
    benchmark::DoNotOptimize(run.result.table.clips.data());
  }
  state.counters["takes"] = takes;
  state.counters["transitions"] = transitions;
  state.counters["graphs"] = graphs;
  state.counters["takes_per_s"] =
      benchmark::Counter(static_cast<double>(takes), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AnalyzeManifest)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// The whole manifest on 1 and 2 threads (DatasetOptions::threads): the speed-up of the parallel
// per-take task, in the same run (wall time: what the threads buy).
void BM_AnalyzeThreads(benchmark::State& state) {
  if (!haveData(state)) return;
  const fs::path manifest = replicatedManifest(1);
  const stepgraph::AnalysisOptions options;
  stepgraph::pipeline::DatasetOptions load;
  load.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const stepgraph::pipeline::DatasetAnalysis run =
        stepgraph::pipeline::analyzeDataset(manifest, options, load);
    benchmark::DoNotOptimize(run.result.table.clips.data());
  }
}
BENCHMARK(BM_AnalyzeThreads)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_LoadThenAnalyze(benchmark::State& state) {
  if (!haveData(state)) return;
  const fs::path manifest = replicatedManifest(static_cast<int>(state.range(0)));
  const stepgraph::AnalysisOptions options;
  for (auto _ : state) {
    const stepgraph::pipeline::DatasetLoad data = stepgraph::pipeline::loadDataset(manifest);
    const stepgraph::AnalysisResult result = stepgraph::analyze(data.takes, options);
    benchmark::DoNotOptimize(result.table.graphs.size());
  }
}
BENCHMARK(BM_LoadThenAnalyze)
    ->Arg(1)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_LoadOnly(benchmark::State& state) {
  if (!haveData(state)) return;
  const fs::path manifest = replicatedManifest(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const stepgraph::pipeline::DatasetLoad data = stepgraph::pipeline::loadDataset(manifest);
    benchmark::DoNotOptimize(data.takes.size());
  }
}
BENCHMARK(BM_LoadOnly)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_AnalyzeOnly(benchmark::State& state) {
  if (!haveData(state)) return;
  const stepgraph::pipeline::DatasetLoad data =
      stepgraph::pipeline::loadDataset(replicatedManifest(1));
  stepgraph::AnalysisOptions options;
  options.mirror = state.range(0) != 0;
  for (auto _ : state) {
    const stepgraph::AnalysisResult result = stepgraph::analyze(data.takes, options);
    benchmark::DoNotOptimize(result.table.graphs.size());
  }
}
BENCHMARK(BM_AnalyzeOnly)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
