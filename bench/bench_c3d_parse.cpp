// C3D reading speed, next to the BVH reader on a file of the same size. Every input is loaded
// into memory first; the readers then run on the bytes (readC3dBytes: header, parameters,
// points with residuals, units, events, analog channels converted; readBvhText: numbers,
// Euler -> quaternions, units, anomaly detection). Reports bytes per second.
//
// The comparison of issue 20 ("reading a 2 MB trial must not be slower than reading a BVH of
// the same size"): BM_SameSize_* read CMU 01_01.bvh (2,070,372 bytes, the shared corpus' only
// BVH near 2 MB) and the OMCS overground walk (exampleOverground.c3d, Vicon Nexus, 85 points,
// 36 analog channels at 2400 Hz) cut to exactly those 2,070,372 bytes (the reader reads the
// frames the bytes hold, as it does for any file that declares more).
//
//   build-dir/bench/bench_c3d_parse [--benchmark_repetitions=5]
// Data: $STEPGRAPH_DATA (default: the configure-time ../shared/mocap) and the c3d folder beside
// it ($STEPGRAPH_C3D_DATA overrides).

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/io/MotionIO.h"

namespace {

namespace fs = std::filesystem;

fs::path mocapDir() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  return (env && *env) ? fs::path(env) : fs::path(STEPGRAPH_DEFAULT_MOCAP_DIR);
}

fs::path c3dDir() {
  const char* env = std::getenv("STEPGRAPH_C3D_DATA");
  if (env && *env) return env;
  fs::path mocap = fs::absolute(mocapDir()).lexically_normal();
  if (mocap.filename().empty()) mocap = mocap.parent_path();
  return mocap.parent_path() / "c3d";
}

std::string readOrEmpty(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return {};
  return stepgraph::io::readFileText(path);
}

const std::string& bvh0101() {
  static const std::string text = readOrEmpty(mocapDir() / "cmu_bvh/01/01_01.bvh");
  return text;
}

const std::string& c3dFile(const std::string& name) {
  static std::vector<std::pair<std::string, std::string>> cache;
  for (const auto& [n, bytes] : cache) {
    if (n == name) return bytes;
  }
  cache.emplace_back(name, readOrEmpty(c3dDir() / name));
  return cache.back().second;
}

void readC3d(benchmark::State& state, const std::string& bytes, const std::string& name,
             bool analog) {
  if (bytes.empty()) {
    state.SkipWithError(("missing " + name + " (set STEPGRAPH_DATA / STEPGRAPH_C3D_DATA)").c_str());
    return;
  }
  stepgraph::io::C3dReadOptions options;
  options.readAnalog = analog;
  long long frames = 0;
  for (auto _ : state) {
    const stepgraph::io::C3dFile file = stepgraph::io::readC3dBytes(bytes, name, options);
    frames += file.take.frameCount();
    benchmark::DoNotOptimize(file.take.position(file.take.frameCount() - 1, 0));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes.size()));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.SetLabel(name + ", " + std::to_string(bytes.size()) + " bytes" +
                 (analog ? "" : ", analog skipped"));
}

void BM_SameSize_Bvh(benchmark::State& state) {
  const std::string& text = bvh0101();
  if (text.empty()) {
    state.SkipWithError("missing cmu_bvh/01/01_01.bvh (set STEPGRAPH_DATA)");
    return;
  }
  long long frames = 0;
  for (auto _ : state) {
    const stepgraph::Motion m = stepgraph::io::readBvhText(text, "01_01.bvh");
    frames += m.frameCount();
    benchmark::DoNotOptimize(m.localRotation(m.frameCount() - 1, m.jointCount() - 1));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(text.size()));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.SetLabel("cmu_bvh/01/01_01.bvh, " + std::to_string(text.size()) + " bytes");
}
BENCHMARK(BM_SameSize_Bvh)->Unit(benchmark::kMillisecond);

void BM_SameSize_C3d(benchmark::State& state) {
  const std::string& whole = c3dFile("omcs/exampleOverground.c3d");
  const size_t size = bvh0101().empty() ? 0 : bvh0101().size();
  const std::string cut = size > 0 && whole.size() >= size ? whole.substr(0, size) : std::string();
  readC3d(state, cut, "omcs/exampleOverground.c3d (cut)", state.range(0) != 0);
}
BENCHMARK(BM_SameSize_C3d)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// Whole files: the largest shared trials (Vicon Nexus with analog, BTS, the 330-point DEC int16
// CMU jump) and a small one.
void BM_ReadC3d(benchmark::State& state, const std::string& name) {
  readC3d(state, c3dFile(name), name, true);
}
BENCHMARK_CAPTURE(BM_ReadC3d, omcs, std::string("omcs/exampleOverground.c3d"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadC3d, vicon, std::string("ezc3d/Vicon.c3d"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadC3d, bts, std::string("ezc3d/BTS.c3d"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadC3d, cmu_16_07_dec_int16, std::string("cmu/16/16_07.c3d"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadC3d, cmu_07_01, std::string("cmu/07/07_01.c3d"))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
