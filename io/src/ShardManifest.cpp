// shard.json (ShardManifest.h), written with nlohmann and read back strictly (JsonRead.h).
#include "stepgraph/io/ShardManifest.h"

#include <cmath>
#include <limits>

#include "JsonRead.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace {

using nlohmann::ordered_json;

class Fields {
 public:
  Fields(const ordered_json& doc, const std::string& file) : doc_(doc), file_(file) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    throw ParseError(file_, 0, "\"" + key + "\": expected " + expected);
  }
  const ordered_json& at(const std::string& key) const {
    const auto it = doc_.find(key);
    if (it == doc_.end()) fail(key, "the key (a shard folder's manifest has it)");
    return *it;
  }
  std::string text(const std::string& key) const {
    const ordered_json& v = at(key);
    if (!v.is_string()) fail(key, "text");
    return v.get<std::string>();
  }
  int integer(const std::string& key, long long min, long long max) const {
    const ordered_json& v = at(key);
    if (!v.is_number_integer() || v.get<long long>() < min || v.get<long long>() > max)
      fail(key, "a whole number " + std::to_string(min) + ".." + std::to_string(max));
    return static_cast<int>(v.get<long long>());
  }
  double number(const std::string& key) const {
    const ordered_json& v = at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "a number");
    return v.get<double>();
  }

 private:
  const ordered_json& doc_;
  const std::string& file_;
};

constexpr long long kMaxInt = std::numeric_limits<int>::max();

}  // namespace

std::string shardManifestToJson(const ShardManifest& m) {
  ordered_json j;
  j["schema"] = kShardSchema;
  j["shard"] = m.index;
  j["of"] = m.count;
  j["fingerprint"] = m.fingerprint;
  j["software_version"] = m.softwareVersion;
  j["input"] = m.input;
  j["config_path"] = m.configPath;
  j["config"] = ordered_json::parse(m.configJson);
  j["annotations"] = m.annotationsPath.empty() ? ordered_json(nullptr)
                                               : ordered_json{{"path", m.annotationsPath},
                                                              {"sha256", m.annotationsSha256}};
  j["up"] = m.up;
  j["planned_takes"] = m.plannedTakes;
  j["takes"] = m.takes;
  j["root"] = m.root;
  j["manifest"] = m.manifest;
  j["plan_failures"] = ordered_json::array();
  for (const LoadFailure& f : m.planFailures)
    j["plan_failures"].push_back({{"file", f.file}, {"line", f.line}, {"message", f.message}});
  j["ignored_rows"] = m.ignoredRows;
  j["seconds"] = m.seconds;
  j["files"] = {{"takes", "takes.bin"}, {"clips", "clips.bin"}};
  return j.dump(1, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

ShardManifest shardManifestFromJson(std::string_view text, const std::string& file) {
  const ordered_json doc = detail::parseJsonStrict<ordered_json>(text, file, false);
  if (!doc.is_object()) throw ParseError(file, 1, "expected a JSON object (a shard manifest)");
  const Fields f(doc, file);
  if (f.text("schema") != kShardSchema)
    f.fail("schema", std::string("\"") + kShardSchema +
                         "\" (a folder `stepgraph analyze --shard` wrote, by this version)");
  ShardManifest m;
  m.count = f.integer("of", 1, kMaxInt);
  m.index = f.integer("shard", 0, m.count - 1);
  m.fingerprint = f.text("fingerprint");
  m.softwareVersion = f.text("software_version");
  m.input = f.text("input");
  m.configPath = f.text("config_path");
  const ordered_json& config = f.at("config");
  if (!config.is_object()) f.fail("config", "the analysis config (an object)");
  m.configJson = config.dump(2);
  const ordered_json& annotations = f.at("annotations");
  if (!annotations.is_null()) {
    if (!annotations.is_object()) f.fail("annotations", "null or {\"path\", \"sha256\"}");
    const Fields a(annotations, file);
    m.annotationsPath = a.text("path");
    m.annotationsSha256 = a.text("sha256");
  }
  m.up = f.text("up");
  m.plannedTakes = f.integer("planned_takes", 0, kMaxInt);
  const ordered_json& takes = f.at("takes");
  if (!takes.is_array()) f.fail("takes", "the plan indices of the shard's takes (an array)");
  for (const ordered_json& t : takes) {
    if (!t.is_number_integer() || t.get<long long>() < 0 || t.get<long long>() >= m.plannedTakes)
      f.fail("takes", "plan indices 0.." + std::to_string(m.plannedTakes - 1));
    m.takes.push_back(static_cast<int>(t.get<long long>()));
  }
  m.root = f.text("root");
  m.manifest = f.text("manifest");
  const ordered_json& failures = f.at("plan_failures");
  if (!failures.is_array()) f.fail("plan_failures", "an array");
  for (const ordered_json& e : failures) {
    if (!e.is_object()) f.fail("plan_failures", "objects {\"file\", \"line\", \"message\"}");
    const Fields g(e, file);
    m.planFailures.push_back({g.text("file"), g.text("message"), g.integer("line", 0, kMaxInt)});
  }
  m.ignoredRows = f.integer("ignored_rows", 0, kMaxInt);
  m.seconds = f.number("seconds");
  return m;
}

}  // namespace stepgraph::io
