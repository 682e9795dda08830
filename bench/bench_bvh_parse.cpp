// BVH parsing speed: every CMU BVH take of ../shared/mocap/cmu_bvh, loaded into memory first,
// parsed by readBvhText (the full reader: numbers, Euler -> quaternions, units, anomaly
// detection) and optionally followed by forward kinematics of every frame. Reports bytes of BVH
// text per second. Targets: parse >= 0.6 of BM_FastFloatCeiling (fast_float over the same
// numbers), parse + FK >= 300 MB/s with the default allocator; `inspect` of the same files as a
// process >= 20x faster than node + three.js (BM_InspectProcess, BM_ThreeJsBvhLoaderProcess).
//
//   build-dir/bench/bench_bvh_parse [--benchmark_repetitions=5]
// Data: $STEPGRAPH_DATA (default: the configure-time ../shared/mocap).
//
// Note on parse + FK: each iteration allocates and frees two large buffers per file (the
// motion and the positions); glibc's adaptive mmap/trim thresholds then return the memory to
// the kernel every time and the next iteration pays page faults for it (about half of that
// benchmark's time). A long-running process that keeps its memory does not; to measure that
// steady state run with
//   GLIBC_TUNABLES=glibc.malloc.mmap_threshold=1073741824:glibc.malloc.trim_threshold=4294967296

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#ifdef STEPGRAPH_HAVE_FAST_FLOAT
#include <fast_float/fast_float.h>
#endif

#include "ProcessRun.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace {

struct Corpus {
  std::vector<std::string> names;
  std::vector<std::string> texts;
  int64_t bytes = 0;
  std::string folder;
};

std::filesystem::path dataRoot(const char* envName, const char* fallback) {
  const char* env = std::getenv(envName);
  return (env && *env) ? env : fallback;
}

// Every file with `extension` below `folder`, sorted, read into memory.
Corpus loadCorpus(const std::filesystem::path& folder, const std::string& extension) {
  Corpus corpus;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return corpus;
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder, ec)) {
    if (entry.path().extension() == extension) paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    corpus.names.push_back(p.string());
    corpus.texts.push_back(stepgraph::io::readFileText(p));
    corpus.bytes += static_cast<int64_t>(corpus.texts.back().size());
  }
  corpus.folder = folder.string();
  return corpus;
}

const Corpus& bvhCorpus() {
  static const Corpus corpus = [] {
    Corpus c =
        loadCorpus(dataRoot("STEPGRAPH_DATA", STEPGRAPH_DEFAULT_MOCAP_DIR) / "cmu_bvh", ".bvh");
    return c;
  }();
  return corpus;
}

void describe(benchmark::State& state, const Corpus& corpus) {
  state.SetLabel(std::to_string(corpus.texts.size()) + " files, " +
                 std::to_string(corpus.bytes / 1024) + " KiB from " + corpus.folder);
}

void BM_ParseBvh(benchmark::State& state) {
  const Corpus& corpus = bvhCorpus();
  if (corpus.texts.empty()) {
    state.SkipWithError("no BVH files found (set STEPGRAPH_DATA)");
    return;
  }
  int64_t frames = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < corpus.texts.size(); ++i) {
      const stepgraph::Motion m = stepgraph::io::readBvhText(corpus.texts[i], corpus.names[i]);
      frames += m.frameCount();
      benchmark::DoNotOptimize(m.localRotation(m.frameCount() - 1, m.jointCount() - 1));
    }
  }
  state.SetBytesProcessed(state.iterations() * corpus.bytes);
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  describe(state, corpus);
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);

void BM_ParseBvhAndForwardKinematics(benchmark::State& state) {
  const Corpus& corpus = bvhCorpus();
  if (corpus.texts.empty()) {
    state.SkipWithError("no BVH files found (set STEPGRAPH_DATA)");
    return;
  }
  int64_t frames = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < corpus.texts.size(); ++i) {
      const stepgraph::Motion m = stepgraph::io::readBvhText(corpus.texts[i], corpus.names[i]);
      const auto positions = stepgraph::computeAllPositions(m);
      frames += m.frameCount();
      benchmark::DoNotOptimize(positions.back());
    }
  }
  state.SetBytesProcessed(state.iterations() * corpus.bytes);
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  describe(state, corpus);
}
BENCHMARK(BM_ParseBvhAndForwardKinematics)->Unit(benchmark::kMillisecond);

#ifdef STEPGRAPH_HAVE_FAST_FLOAT
// The ceiling of the parse: the same files' motion sections (every number after the `Frame
// Time:` line) read by a bare loop of fast_float::from_chars between blanks, summing the values,
// with no channel mapping, rotations, units, checks or storage. Bytes per second are counted over
// the same whole files as BM_ParseBvh, so the two rates divide to the parse's share of the
// ceiling (target: BM_ParseBvh >= 0.6 of this).
void BM_FastFloatCeiling(benchmark::State& state) {
  const Corpus& corpus = bvhCorpus();
  if (corpus.texts.empty()) {
    state.SkipWithError("no BVH files found (set STEPGRAPH_DATA)");
    return;
  }
  std::vector<std::pair<const char*, const char*>> sections;
  for (const std::string& text : corpus.texts) {
    const size_t frameTime = text.find("Frame Time:");
    const size_t body = frameTime == std::string::npos ? text.size() : text.find('\n', frameTime);
    const char* begin = text.data() + (body == std::string::npos ? text.size() : body);
    sections.emplace_back(begin, text.data() + text.size());
  }
  int64_t numbers = 0;
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& [begin, end] : sections) {
      const char* p = begin;
      while (p < end) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
        if (p == end) break;
        double value = 0.0;
        const auto result = fast_float::from_chars(p, end, value);
        if (result.ec != std::errc()) {
          state.SkipWithError("a motion section holds something other than numbers");
          return;
        }
        p = result.ptr;
        sum += value;
        ++numbers;
      }
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * corpus.bytes);
  state.counters["numbers/s"] =
      benchmark::Counter(static_cast<double>(numbers), benchmark::Counter::kIsRate);
  describe(state, corpus);
}
BENCHMARK(BM_FastFloatCeiling)->Unit(benchmark::kMillisecond);
#endif

// Forward kinematics alone on the parsed corpus, to split the combined figure.
void BM_ForwardKinematicsOnly(benchmark::State& state) {
  const Corpus& corpus = bvhCorpus();
  if (corpus.texts.empty()) {
    state.SkipWithError("no BVH files found (set STEPGRAPH_DATA)");
    return;
  }
  std::vector<stepgraph::Motion> motions;
  for (size_t i = 0; i < corpus.texts.size(); ++i) {
    motions.push_back(stepgraph::io::readBvhText(corpus.texts[i], corpus.names[i]));
  }
  int64_t frames = 0;
  for (auto _ : state) {
    for (const auto& m : motions) {
      const auto positions = stepgraph::computeAllPositions(m);
      frames += m.frameCount();
      benchmark::DoNotOptimize(positions.back());
    }
  }
  state.SetBytesProcessed(state.iterations() * corpus.bytes);
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  describe(state, corpus);
}
BENCHMARK(BM_ForwardKinematicsOnly)->Unit(benchmark::kMillisecond);

// `stepgraph inspect --json --frame 0` of every CMU BVH file as one whole process (start-up,
// reading, the report on stdout), against its peer: node running three.js's BVHLoader over the
// same files with the same report (tools/threejs-bvh/inspect.mjs: frames, joints, the root's
// speed, every joint's position at frame 0). Target: inspect at least 20x faster. Run the two
// interleaved (--benchmark_enable_random_interleaving=true) and compare the medians.
void BM_InspectProcess(benchmark::State& state) {
  if (bvhCorpus().texts.empty()) {
    state.SkipWithError("no BVH files found (set STEPGRAPH_DATA)");
    return;
  }
  if (!stepgraph::bench::haveCli(state)) return;
  std::vector<std::string> argv{stepgraph::bench::stepgraphCli(), "inspect", "--json", "--frame",
                                "0"};
  argv.insert(argv.end(), bvhCorpus().names.begin(), bvhCorpus().names.end());
  stepgraph::bench::ProcessBenchmark process(state);
  for (auto _ : state) {
    if (!process.run(argv)) return;
  }
  describe(state, bvhCorpus());
}
BENCHMARK(BM_InspectProcess)->Unit(benchmark::kMillisecond)->UseManualTime();

void BM_ThreeJsBvhLoaderProcess(benchmark::State& state) {
  if (bvhCorpus().texts.empty()) {
    state.SkipWithError("no BVH files found (set STEPGRAPH_DATA)");
    return;
  }
  const std::filesystem::path peer =
      dataRoot("STEPGRAPH_SOURCE_DIR", STEPGRAPH_DEFAULT_SOURCE_DIR) / "tools" / "threejs-bvh";
  std::error_code ec;
  if (!std::filesystem::exists(peer / "node_modules" / "three" / "package.json", ec)) {
    state.SkipWithError("three.js not installed: (cd tools/threejs-bvh && npm ci)");
    return;
  }
  std::vector<std::string> argv{"node", (peer / "inspect.mjs").string()};
  argv.insert(argv.end(), bvhCorpus().names.begin(), bvhCorpus().names.end());
  stepgraph::bench::ProcessBenchmark process(state);
  for (auto _ : state) {
    if (!process.run(argv)) return;
  }
  describe(state, bvhCorpus());
}
BENCHMARK(BM_ThreeJsBvhLoaderProcess)->Unit(benchmark::kMillisecond)->UseManualTime();

// The ASF/AMC reader on the CMU AMC takes (for reference; no target).
void BM_ParseAsfAmc(benchmark::State& state) {
  static const Corpus amc =
      loadCorpus(dataRoot("STEPGRAPH_DATA", STEPGRAPH_DEFAULT_MOCAP_DIR) / "cmu_asfamc", ".amc");
  if (amc.texts.empty()) {
    state.SkipWithError("no AMC files found (set STEPGRAPH_DATA)");
    return;
  }
  std::vector<std::string> skeletons;
  for (const auto& name : amc.names) {
    skeletons.push_back(stepgraph::io::readFileText(stepgraph::io::findAsfForAmc(name)));
  }
  for (auto _ : state) {
    for (size_t i = 0; i < amc.texts.size(); ++i) {
      const stepgraph::Motion m =
          stepgraph::io::readAsfAmcText(skeletons[i], amc.texts[i], amc.names[i]);
      benchmark::DoNotOptimize(m.localRotation(m.frameCount() - 1, m.jointCount() - 1));
    }
  }
  state.SetBytesProcessed(state.iterations() * amc.bytes);
  describe(state, amc);
}
BENCHMARK(BM_ParseAsfAmc)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
