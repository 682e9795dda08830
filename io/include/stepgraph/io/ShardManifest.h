#pragma once
// shard.json: what an `analyze --shard I/N` folder holds and what it was run on
// (docs/sharding.md). `stepgraph merge` reads it from every folder before anything else and
// refuses folders that are not shards of one run: another shard count, another corpus or
// config (the fingerprint), the same shard twice, a shard missing.
//
//   {"schema": "stepgraph.shard/1", "shard": I, "of": N, "fingerprint": "<sha256>",
//    "software_version": ..., "input": ..., "config_path": ..., "config": {...},
//    "annotations": {"path": ..., "sha256": ...} | null, "up": "auto" | "+y" ...,
//    "planned_takes": T, "takes": [plan indices], "root": ..., "manifest": ...,
//    "plan_failures": [{"file", "line", "message"}], "ignored_rows": K, "seconds": S,
//    "files": {"takes": "takes.bin", "clips": "clips.bin"}}

#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/io/Manifest.h"

namespace stepgraph::io {

inline constexpr const char* kShardSchema = "stepgraph.shard/1";
inline constexpr const char* kShardManifestFileName = "shard.json";

struct ShardManifest {
  int index = 0;  ///< 0-based: 0 <= index < count
  int count = 1;
  /// SHA-256 (hex) of what decides the results: the dataset's plan (each planned take's id,
  /// path, size and modification time; the manifest's bytes), the effective analysis config,
  /// the annotations' SHA-256 and --up. Shards merge only when theirs are equal.
  std::string fingerprint;
  std::string softwareVersion;
  std::string input;                      ///< the dataset argument, as given
  std::string configPath;                 ///< --config as given; empty: none
  std::string configJson;                 ///< the effective analysis config (analysisConfigToJson)
  std::string annotationsPath;            ///< the annotations read; empty: none
  std::string annotationsSha256;          ///< of their bytes
  std::string up = "auto";                ///< --up
  int plannedTakes = 0;                   ///< takes the dataset's plan holds (all shards)
  std::vector<int> takes;                 ///< plan indices of the takes this shard analysed
  std::string root;                       ///< the folder the takes' paths are relative to
  std::string manifest;                   ///< the manifest read; empty in folder mode
  std::vector<LoadFailure> planFailures;  ///< malformed manifest rows (every shard has them)
  int ignoredRows = 0;
  double seconds = 0.0;  ///< the shard's analysis time, load included
};

std::string shardManifestToJson(const ShardManifest& manifest);
/// Throws ParseError naming `file` and what was expected (a strict reader: unknown schema,
/// missing or mistyped keys, duplicate keys).
ShardManifest shardManifestFromJson(std::string_view text, const std::string& file);

}  // namespace stepgraph::io
