// The strict JSON readers on large documents (tests/io/graphs/LargeJsonTest.cpp has the shapes):
// an array of empty objects and one object of many keys, 1 MB and 10 MB, through the config,
// the lookup-table and the annotations readers. Linear time: 10 MB takes about ten times 1 MB
// (they were quadratic: 100,000 empty objects, 300 KB, took 2.9 s; 100,000 annotated takes,
// 1.7 MB, 19 s).
//
//   build-dir/bench/bench_json [--benchmark_repetitions=3]

#include <benchmark/benchmark.h>

#include <string>

#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/ParseError.h"

namespace {

using namespace stepgraph;

std::string emptyObjects(const std::string& head, size_t bytes) {
  std::string out = head;
  out.reserve(bytes + 16);
  for (size_t i = 0; out.size() < bytes; ++i) out += i ? ",{}" : "{}";
  return out + "]}";
}

std::string manyTakes(const std::string& head, const std::string& value, size_t bytes) {
  std::string out = head;
  out.reserve(bytes + 16);
  for (size_t i = 0; out.size() < bytes; ++i)
    out += (i ? ",\"take/" : "\"take/") + std::to_string(i) + ".bvh\": " + value;
  return out + "}}";
}

template <typename Read>
void run(benchmark::State& state, const std::string& text, Read read) {
  for (auto _ : state) {
    try {
      read(text);
    } catch (const io::ParseError&) {
      // The shapes with an array where a value belongs: parsed whole, then refused.
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text.size()));
}

void BM_ConfigEmptyObjects(benchmark::State& state) {
  const std::string text =
      emptyObjects("{\"description\": [", static_cast<size_t>(state.range(0)) << 20);
  run(state, text, [](const std::string& t) { io::analysisConfigFromJson(t, "c.json"); });
}

void BM_ConfigTakeOverrides(benchmark::State& state) {
  const std::string text = manyTakes("{\"takes\": {", "{\"contact.on_speed_mps\": 0.5}",
                                     static_cast<size_t>(state.range(0)) << 20);
  run(state, text, [](const std::string& t) { io::analysisConfigFromJson(t, "c.json"); });
}

void BM_LookupEmptyObjects(benchmark::State& state) {
  const std::string text = emptyObjects("{\"schema\": \"stepgraph.lookup/2\", \"graphs\": [",
                                        static_cast<size_t>(state.range(0)) << 20);
  run(state, text, [](const std::string& t) { io::lookupTableFromJson(t, "l.json"); });
}

void BM_AnnotationsTakes(benchmark::State& state) {
  const std::string text =
      manyTakes("{\"schema\": \"stepgraph.annotations/1\", \"takes\": {", "{\"note\": \"n\"}",
                static_cast<size_t>(state.range(0)) << 20);
  run(state, text, [](const std::string& t) { io::annotationsFromJson(t, "a.json"); });
}

BENCHMARK(BM_ConfigEmptyObjects)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConfigTakeOverrides)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LookupEmptyObjects)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnnotationsTakes)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
