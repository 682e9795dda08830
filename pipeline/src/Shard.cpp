// Sharded analysis (Shard.h): a shard's folder written as one set, and the merge of N of them.
#include "stepgraph/pipeline/Shard.h"

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <map>
#include <memory>
#include <set>

#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/Sha256.h"
#include "stepgraph/io/TakeRecords.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

namespace {

std::string shardName(int index, int count) {
  return std::to_string(index) + "/" + std::to_string(count);
}

// Whether a take's task put it in the clip spool (Dataset.cpp: a copy analysed, not a marker
// take's).
bool spooled(const io::TakeRecord& r) {
  return std::any_of(r.copies.begin(), r.copies.end(),
                     [](const TakeAnalysis& t) { return !t.failed && !t.markerTake; });
}

// Why two shards' fingerprints differ, as far as their manifests tell.
std::string mismatch(const io::ShardManifest& a, const io::ShardManifest& b) {
  if (a.softwareVersion != b.softwareVersion)
    return "written by stepgraph " + b.softwareVersion + ", the other by " + a.softwareVersion;
  if (a.plannedTakes != b.plannedTakes || a.root != b.root || a.manifest != b.manifest)
    return "of another dataset (" + b.manifest + ", " + std::to_string(b.plannedTakes) +
           " takes; the other " + a.manifest + ", " + std::to_string(a.plannedTakes) + ")";
  if (a.annotationsPath != b.annotationsPath || a.annotationsSha256 != b.annotationsSha256)
    return "run with other annotations";
  if (a.up != b.up) return "run with --up " + b.up + ", the other with --up " + a.up;
  if (a.configJson != b.configJson) return "run with another analysis config";
  return "run on a dataset that changed in between (a take's size or modification time, or the "
         "manifest's bytes)";
}

}  // namespace

ShardSpec parseShardSpec(std::string_view text) {
  const size_t slash = text.find('/');
  auto whole = [](std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  ShardSpec spec;
  if (slash == std::string_view::npos || !whole(text.substr(0, slash), spec.index) ||
      !whole(text.substr(slash + 1), spec.count))
    throw std::invalid_argument("'" + std::string(text) +
                                "': expected I/N, two whole numbers (shard I of N, 0-based: "
                                "0/3, 1/3 and 2/3 are the three shards of 3)");
  if (spec.count < 1)
    throw std::invalid_argument("'" + std::string(text) + "': expected N >= 1 shards");
  if (spec.index < 0 || spec.index >= spec.count)
    throw std::invalid_argument("'" + std::string(text) + "': expected 0 <= I < N (shards are " +
                                "numbered from 0, as Slurm array tasks: 0.." +
                                std::to_string(spec.count - 1) + " of " +
                                std::to_string(spec.count) + ")");
  return spec;
}

std::string shardFingerprint(const fs::path& manifestOrFolder, const AnalysisOptions& analysis,
                             const ShardRun& run) {
  const DatasetPlan plan = planDataset(manifestOrFolder);
  AnalysisOptions options = analysis;
  options.threads = 0;  // a command flag's worth: it does not change results
  std::string text = std::string(io::kShardSchema) + "\n" + STEPGRAPH_VERSION + "\n";
  text += io::analysisConfigToJson(options);
  text += "\nannotations " +
          (run.annotationsFile.empty() ? std::string("none") : analysis.annotations.sha256);
  text += "\nup " + (run.up ? upDirectionName(*run.up) : std::string("auto"));
  text += "\nroot " + plan.load.root.string();
  text += "\nmanifest " + (plan.load.manifest.empty()
                               ? std::string("none")
                               : io::sha256Hex(io::readFileText(plan.load.manifest)));
  for (const io::LoadFailure& f : plan.load.failures) text += "\nrow " + f.text();
  text += "\nignored " + std::to_string(plan.load.ignoredRows);
  for (const TakeSource& take : plan.takes) {
    // Size and modification time, not the bytes: every shard would otherwise read every take.
    struct stat info {};
    const bool known = ::stat(take.path.c_str(), &info) == 0;
    text += "\ntake " + take.id + "\t" + take.path + "\t" +
            (known ? std::to_string(info.st_size) + "\t" + std::to_string(info.st_mtim.tv_sec) +
                         "." + std::to_string(info.st_mtim.tv_nsec)
                   : std::string("missing"));
  }
  return io::sha256Hex(text);
}

ShardAnalysis analyzeShard(const fs::path& manifestOrFolder, const ShardSpec& shard,
                           const AnalysisOptions& analysis, const ShardRun& run,
                           const DatasetOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ShardAnalysis out;
  io::ShardManifest& m = out.manifest;
  m.fingerprint = shardFingerprint(manifestOrFolder, analysis, run);
  out.takes = analyzeDatasetTakes(manifestOrFolder, analysis, options,
                                  [&](int job) { return shard.holds(job); });
  m.index = shard.index;
  m.count = shard.count;
  m.softwareVersion = STEPGRAPH_VERSION;
  m.input = run.input;
  m.configPath = run.configPath;
  m.configJson = io::analysisConfigToJson(analysis);
  if (!run.annotationsFile.empty()) {
    m.annotationsPath = run.annotationsFile.string();
    m.annotationsSha256 = analysis.annotations.sha256;
  }
  m.up = run.up ? upDirectionName(*run.up) : "auto";
  m.plannedTakes = static_cast<int>(out.takes.ids.size());
  for (int job = 0; job < m.plannedTakes; ++job) {
    if (shard.holds(job)) m.takes.push_back(job);
  }
  m.root = out.takes.load.root.string();
  m.manifest = out.takes.load.manifest.string();
  m.planFailures = out.takes.load.failures;
  m.ignoredRows = out.takes.load.ignoredRows;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void writeShard(const fs::path& dir, const ShardAnalysis& shard, const io::InputList& inputs) {
  if (!shard.takes.clipSpool)
    throw std::logic_error("writeShard: a shard without its clip spool (bakeClips off)");
  std::vector<io::OutputFile> files;
  files.push_back(
      io::OutputFile::bytes(io::kShardManifestFileName, io::shardManifestToJson(shard.manifest)));
  files.push_back(
      io::OutputFile::bytes(io::kTakeRecordsFileName, io::encodeTakeRecords(shard.takes.records)));
  // Every analysed take's block, in the clip database's own format (checked when merged); no
  // table yet, so no clip preferences and no table digest.
  auto spool = shard.takes.clipSpool;
  auto database = std::make_shared<io::ClipDatabaseSpool::Database>(
      spool->database(spool->takeIds(), {}, 0, io::kClipDatabaseFileName));
  files.push_back({io::kClipDatabaseFileName,
                   [spool, database](io::AtomicFile& file) { spool->write(*database, file); }});
  io::writeFileSet(dir, files, inputs);
}

MergedShards mergeShards(const std::vector<fs::path>& dirs) {
  const auto t0 = std::chrono::steady_clock::now();
  if (dirs.empty()) throw ShardError("no shard folder given");
  struct Folder {
    fs::path dir;
    io::ShardManifest m;
  };
  std::vector<Folder> folders;
  for (const fs::path& dir : dirs) {
    const fs::path file = dir / io::kShardManifestFileName;
    std::error_code ec;
    if (!fs::exists(file, ec))
      throw ShardError(dir.string() + ": not a shard folder (no " + io::kShardManifestFileName +
                       "; expected the --out folder of `stepgraph analyze --shard I/N`)");
    folders.push_back({dir, io::shardManifestFromJson(io::readFileText(file), file.string())});
  }
  // One run: the same count and fingerprint everywhere, each shard once, none missing.
  const Folder& first = folders.front();
  const int count = first.m.count;
  std::vector<const Folder*> byIndex(static_cast<size_t>(count), nullptr);
  for (const Folder& f : folders) {
    if (f.m.count != count)
      throw ShardError(f.dir.string() + ": shard " + shardName(f.m.index, f.m.count) + ", but " +
                       first.dir.string() + " is a shard of " + std::to_string(count) +
                       ": shards of different runs do not merge");
    if (f.m.fingerprint != first.m.fingerprint)
      throw ShardError(f.dir.string() + ": not a shard of the run " + first.dir.string() +
                       " belongs to: " + mismatch(first.m, f.m) +
                       "; run every shard with the same dataset, config, annotations and --up");
    const Folder*& slot = byIndex[static_cast<size_t>(f.m.index)];
    if (slot)
      throw ShardError(slot->dir.string() + " and " + f.dir.string() + " are both shard " +
                       shardName(f.m.index, count) + " (the same shard given twice?)");
    slot = &f;
  }
  std::string missing;
  for (int i = 0; i < count; ++i) {
    if (!byIndex[static_cast<size_t>(i)])
      missing += (missing.empty() ? "" : ", ") + shardName(i, count);
  }
  if (!missing.empty()) {
    std::string given;
    for (const Folder& f : folders)
      given +=
          (given.empty() ? "" : ", ") + f.dir.string() + " (" + shardName(f.m.index, count) + ")";
    throw ShardError(
        "shard" + std::string(count - static_cast<int>(folders.size()) > 1 ? "s " : " ") + missing +
        " missing: a merge needs all " + std::to_string(count) + " folders of `analyze --shard I/" +
        std::to_string(count) + "` (given: " + given + ")");
  }
  // Each planned take in exactly one shard, the one its index gives.
  const int planned = first.m.plannedTakes;
  std::vector<const Folder*> owner(static_cast<size_t>(planned), nullptr);
  for (const Folder* f : byIndex) {
    const ShardSpec spec{f->m.index, count};
    for (int job : f->m.takes) {
      const Folder*& o = owner[static_cast<size_t>(job)];
      if (o)
        throw ShardError("take " + std::to_string(job) + " is in both " + o->dir.string() +
                         " and " + f->dir.string() + ": overlapping shards");
      if (!spec.holds(job))
        throw ShardError(f->dir.string() + ": take " + std::to_string(job) + " is not shard " +
                         shardName(spec.index, count) + "'s (" + std::to_string(job) + " mod " +
                         std::to_string(count) + " = " + std::to_string(job % count) + ")");
      o = f;
    }
  }
  for (int job = 0; job < planned; ++job) {
    if (!owner[static_cast<size_t>(job)])
      throw ShardError("take " + std::to_string(job) + " of the dataset is in no shard (" +
                       byIndex[static_cast<size_t>(job % count)]->dir.string() +
                       " should hold it)");
  }

  MergedShards out;
  out.options = io::analysisConfigFromJson(
      first.m.configJson, (first.dir / io::kShardManifestFileName).string() + " (config)");
  out.how.input = first.m.input;
  out.how.configPath = first.m.configPath;
  if (first.m.up != "auto") out.how.up = parseUpDirection(first.m.up);
  if (!first.m.annotationsPath.empty()) {
    // The shards recorded the annotations' SHA-256: the merge applies the very same file.
    out.how.annotationsFile = first.m.annotationsPath;
    io::AnnotationsRead read = io::readAnnotations(out.how.annotationsFile);
    if (read.annotations.sha256 != first.m.annotationsSha256)
      throw ShardError("annotations " + first.m.annotationsPath +
                       " changed since the shards ran (they read SHA-256 " +
                       first.m.annotationsSha256 + "): restore it, or run the shards again");
    if (!read.ok())
      throw ShardError("annotations " + first.m.annotationsPath + ": " + read.errors.front().where +
                       ": " + read.errors.front().message);
    out.options.annotations = std::move(read.annotations);
  }

  DatasetTakes merged;
  merged.load.root = first.m.root;
  merged.load.manifest = first.m.manifest;
  merged.load.failures = first.m.planFailures;
  merged.load.ignoredRows = first.m.ignoredRows;
  merged.ids.resize(static_cast<size_t>(planned));
  merged.clipSpool = std::make_shared<io::ClipDatabaseSpool>(out.options.mirrorLateralAxis);
  double slowestS = 0.0;
  for (const Folder* f : byIndex) {
    slowestS = std::max(slowestS, f->m.seconds);
    const fs::path recordsFile = f->dir / io::kTakeRecordsFileName;
    std::vector<io::TakeRecord> records =
        io::decodeTakeRecords(io::readFileText(recordsFile), recordsFile.string(), planned);
    std::vector<int> jobs;
    for (const io::TakeRecord& r : records) jobs.push_back(r.job);
    if (jobs != f->m.takes)
      throw ShardError(recordsFile.string() + ": holds other takes than " +
                       io::kShardManifestFileName + " lists (a file of another shard?)");
    // The clip blocks, copied as they are: each checked against its checksum (and its take id)
    // and spooled with it, the same bytes as the one-process spool's (the encoding is
    // deterministic). Decoding and encoding each take again was half the merge's work; synth
    // decodes (and so checks) every block it blends, as from a one-process clips.bin.
    const fs::path clipsFile = f->dir / io::kClipDatabaseFileName;
    const io::ClipDatabaseFile clips = io::ClipDatabaseFile::open(clipsFile);
    if (clips.lateralAxis() != out.options.mirrorLateralAxis)
      throw ShardError(clipsFile.string() + ": mirrored across another axis than the config's");
    std::set<std::string> expected;
    for (const io::TakeRecord& r : records) {
      merged.ids[static_cast<size_t>(r.job)] = r.id;
      if (spooled(r)) expected.insert(r.id);
    }
    const std::vector<std::string> held = clips.takeIds();
    if (std::set<std::string>(held.begin(), held.end()) != expected)
      throw ShardError(clipsFile.string() + ": holds other takes than " + recordsFile.string() +
                       " analysed (a file of another shard?)");
    for (const std::string& id : held) {
      const io::ClipDatabaseFile::Block block = clips.block(id);
      merged.clipSpool->addBlock(id, block.bytes, block.checksum, clips.skeleton(id));
    }
    merged.records.insert(merged.records.end(), std::make_move_iterator(records.begin()),
                          std::make_move_iterator(records.end()));
  }
  out.run = assembleDataset(std::move(merged), out.options);
  for (const Folder* f : byIndex) out.shards.push_back(f->m);
  out.context.input = out.how.input;
  out.context.failures = out.run.load.failures;
  out.context.ignoredRows = out.run.load.ignoredRows;
  out.context.configPath = out.how.configPath;
  // The run's time as a scheduler running the shards side by side gives it: the slowest shard,
  // then the merge.
  out.context.analysisSeconds =
      slowestS + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace stepgraph::pipeline
