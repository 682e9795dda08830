// `stepgraph analyze` speed: the whole ../shared/mocap manifest (97 takes) loaded and analysed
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
//   BM_AnalyzeThreads/T        analyzeDataset on T threads (no outputs written)
//   BM_AnalyzeAndWrite/T       the same and writeAnalysisOutputs: `stepgraph analyze` in process
//   BM_AnalyzeProcess/T        `stepgraph analyze --threads T` as a whole process
// Targets (issue 24): the process within 1.5x of its in-process figure, and 2 threads at least
// 1.6x faster than 1. Measure them in one run, interleaved:
//   bench_analyze --benchmark_filter='Threads|AndWrite|Process' --benchmark_repetitions=10
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// Data: $STEPGRAPH_DATA (default: the configure-time ../shared/mocap); the benchmarks
// report an error when it is absent.

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ProcessRun.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/OutputSet.h"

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

// A scratch folder for outputs, removed at exit.
fs::path scratchDir(const std::string& name) {
  static const fs::path root =
      fs::temp_directory_path() / ("stepgraph-bench-analyze-out-" + std::to_string(::getpid()));
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(root, ec);
    }
  } cleanup;
  fs::create_directories(root);
  return root / name;
}

// What `stepgraph analyze MANIFEST --out DIR --threads N` does, in process: the analysis and the
// output set written (lookup.json, clips.bin copied from the spool, the CSVs, report.md). The
// in-process figure the whole process is compared with.
void BM_AnalyzeAndWrite(benchmark::State& state) {
  if (!haveData(state)) return;
  const fs::path manifest = replicatedManifest(1);
  const stepgraph::AnalysisOptions options;
  stepgraph::pipeline::DatasetOptions load;
  load.threads = static_cast<int>(state.range(0));
  const fs::path out = scratchDir("in-process-" + std::to_string(load.threads));
  for (auto _ : state) {
    stepgraph::pipeline::DatasetAnalysis run =
        stepgraph::pipeline::analyzeDataset(manifest, options, load);
    stepgraph::pipeline::writeAnalysisOutputs(out, run, {});
  }
}
BENCHMARK(BM_AnalyzeAndWrite)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// `stepgraph analyze MANIFEST --out DIR --threads N` as a whole process (bench/ProcessRun.h):
// wall time per iteration, the child's CPU and peak RSS as counters. Targets: within 1.5x of
// BM_AnalyzeAndWrite/N and BM_AnalyzeThreads/N, and /2 at least 1.6x faster than /1 (wall).
void BM_AnalyzeProcess(benchmark::State& state) {
  if (!haveData(state) || !stepgraph::bench::haveCli(state)) return;
  const std::string threads = std::to_string(state.range(0));
  const std::vector<std::string> argv{stepgraph::bench::stepgraphCli(),
                                      "analyze",
                                      replicatedManifest(1).string(),
                                      "--out",
                                      scratchDir("process-" + threads).string(),
                                      "--threads",
                                      threads};
  stepgraph::bench::ProcessBenchmark process(state);
  for (auto _ : state) {
    if (!process.run(argv)) return;
  }
}
BENCHMARK(BM_AnalyzeProcess)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();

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
