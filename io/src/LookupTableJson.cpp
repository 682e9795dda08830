#include "stepgraph/io/LookupTableJson.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "JsonRead.h"
#include "JsonTree.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json takeSourceToJson(const TakeSource& t) {
  return {{"id", t.id},
          {"path", t.path},
          {"participant", t.participant},
          {"actions", t.actions},
          // The file format keeps its sentinels for "absent": 0 (frame time, unit scale) and
          // -1 (frame range).
          {"frame_time_s", t.frameTimeS.value_or(0.0)},
          {"skip_frames", t.skipFrames.value_or(0)},
          {"unit_scale_m", t.unitScaleM.value_or(0.0)},
          {"first_frame", t.firstFrame.value_or(-1)},
          {"last_frame", t.lastFrame.value_or(-1)},
          {"repetition", t.repetition},
          // "" when not recorded (tables before the up axis was).
          {"up", t.up ? upDirectionName(*t.up) : std::string()},
          {"file_ids", t.fileIds}};
}

// "from" (a step out of rest), "to" (into rest) or "".
const char* restName(bool fromRest, bool toRest) {
  return fromRest ? "from" : toRest ? "to" : "";
}

json graphToJson(const TransitionGraph& g) {
  json points = json::array();
  for (const GraphPoint& p : g.points) {
    points.push_back({{"aligned_step", p.alignedStep},
                      {"mean_mps", p.meanMps},
                      {"min_mps", p.minMps},
                      {"max_mps", p.maxMps},
                      {"std_mps", p.stdMps},
                      {"count", p.count},
                      {"takes", p.takes},
                      {"mean_duration_s", p.meanDurationS}});
  }
  json takes = json::array();
  for (const TakeAlignment& t : g.takes) {
    json steps = json::array();
    for (const AlignedStep& s : t.steps) {
      steps.push_back({{"step_index", s.stepIndex},
                       {"aligned_index", s.alignedIndex},
                       {"kept", s.kept},
                       {"speed_mps", s.speedMps},
                       {"duration_s", s.durationS},
                       {"start_s", s.startS},
                       {"start_frame", s.startFrame},
                       {"end_frame", s.endFrame},
                       {"foot", footName(s.foot)},
                       {"rest", restName(s.fromRest, s.toRest)}});
      // Only when set: tables made without annotations do not change.
      if (s.edited) steps.back()["edited"] = true;
    }
    takes.push_back({{"take", t.take.name()},
                     {"capture", t.take.id},
                     {"participant", t.participant},
                     {"mirrored", t.take.mirrored},
                     {"key_step_index", t.keyStepIndex},
                     {"key_speed_mps", t.keySpeedMps},
                     {"window_first_step", t.windowFirstStep},
                     {"window_last_step", t.windowLastStep},
                     {"steps", std::move(steps)}});
  }
  return {{"origin", g.origin},
          {"target", g.target},
          {"extreme", keyExtremeName(g.extreme)},
          {"derived", g.derived},
          {"derived_from", g.derivedFrom},
          // "start" or "stop" for a rest transition reversed from the opposite one, which
          // is no mirror image of it (docs/method.md): a reader may show it apart.
          {"derived_from_rest", derivedFromRest(g)},
          {"steps_before", g.stepsBefore},
          {"steps_after", g.stepsAfter},
          {"mean_steps_before", g.meanStepsBefore},
          {"mean_steps_after", g.meanStepsAfter},
          {"points", std::move(points)},
          {"takes", std::move(takes)}};
}

using Value = detail::JsonTree::Value;

// Validating reader: every accessor names the JSON path of what it reads, so a corrupted
// table reports e.g. "graphs[2].points[0].mean_mps: expected a number, found string".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw ParseError(file_, 0, path + ": " + what);
  }

  static std::string typeName(Value v) { return std::string(v.type_name()); }

  Value member(Value obj, const std::string& path, const char* key) const {
    const std::optional<Value> v = obj.find(key);
    if (!v) fail(path, std::string("missing member \"") + key + "\"");
    return *v;
  }
  Value object(Value obj, const std::string& path, const char* key) const {
    Value v = member(obj, path, key);
    if (!v.is_object()) fail(join(path, key), "expected an object, found " + typeName(v));
    return v;
  }
  Value array(Value obj, const std::string& path, const char* key) const {
    Value v = member(obj, path, key);
    if (!v.is_array()) fail(join(path, key), "expected an array, found " + typeName(v));
    return v;
  }
  std::string string(Value obj, const std::string& path, const char* key,
                     bool nonEmpty = false) const {
    Value v = member(obj, path, key);
    if (!v.is_string()) fail(join(path, key), "expected a string, found " + typeName(v));
    std::string s = v.string();
    if (nonEmpty && s.empty()) fail(join(path, key), "expected a non-empty string");
    return s;
  }
  bool boolean(Value obj, const std::string& path, const char* key) const {
    Value v = member(obj, path, key);
    if (!v.is_boolean()) fail(join(path, key), "expected true or false, found " + typeName(v));
    return v.boolean();
  }
  double number(Value obj, const std::string& path, const char* key, double min = -HUGE_VAL) const {
    Value v = member(obj, path, key);
    if (!v.is_number()) fail(join(path, key), "expected a number, found " + typeName(v));
    const double d = v.number();
    if (!std::isfinite(d)) fail(join(path, key), "expected a finite number");
    if (d < min) fail(join(path, key), "expected a number >= " + fmt(min) + ", found " + fmt(d));
    return d;
  }
  int integer(Value obj, const std::string& path, const char* key, int min = -2147483647) const {
    Value v = member(obj, path, key);
    if (!v.is_number_integer()) fail(join(path, key), "expected an integer, found " + typeName(v));
    const auto i = v.integer();
    if (i < min || i > 2147483647LL) {
      fail(join(path, key),
           "expected an integer >= " + std::to_string(min) + ", found " + std::to_string(i));
    }
    return static_cast<int>(i);
  }
  /// A frame number or a step index: within limits().frames, so that no code reading the table
  /// (synthesis, the charts) computes with absurd values (end_frame 2147483647 + 2 overflows).
  int frameValue(Value obj, const std::string& path, const char* key, int min = 0) const {
    const int v = integer(obj, path, key, min);
    if (std::abs(static_cast<long long>(v)) > limits().frames) {
      fail(join(path, key), "expected at most " + std::to_string(limits().frames) +
                                " in size, found " + std::to_string(v) + " " + limitHint("frames"));
    }
    return v;
  }
  /// A frame time within limits() (synthesis resamples clips at it).
  void frameTime(const std::string& path, double seconds) const {
    const Limits& l = limits();
    if (seconds < l.minFrameTimeS) {
      fail(path, "expected a frame time of at least " + fmt(l.minFrameTimeS) + " s, found " +
                     fmt(seconds) + " " + limitHint("min_frame_time_s"));
    }
    if (seconds > l.maxFrameTimeS) {
      fail(path, "expected a frame time of at most " + fmt(l.maxFrameTimeS) + " s, found " +
                     fmt(seconds) + " " + limitHint("max_frame_time_s"));
    }
  }
  Foot foot(Value obj, const std::string& path, const char* key) const {
    const std::string s = string(obj, path, key);
    if (s == "left") return Foot::Left;
    if (s == "right") return Foot::Right;
    fail(join(path, key), "expected \"left\" or \"right\", found \"" + s + "\"");
  }

  void rest(Value obj, const std::string& path, bool& fromRest, bool& toRest) const {
    const std::string s = string(obj, path, "rest");
    fromRest = s == "from";
    toRest = s == "to";
    if (!fromRest && !toRest && !s.empty()) {
      fail(join(path, "rest"), "expected \"from\", \"to\" or \"\", found \"" + s + "\"");
    }
  }

  static std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }
  static std::string index(const std::string& path, const char* key, size_t i) {
    return join(path, key) + "[" + std::to_string(i) + "]";
  }
  static std::string fmt(double d) {
    std::string s = json(d).dump();
    return s;
  }

 private:
  std::string file_;
};

TakeSource readTakeSource(const Reader& r, Value j, const std::string& p) {
  if (!j.is_object()) r.fail(p, "expected an object, found " + Reader::typeName(j));
  TakeSource t;
  t.id = r.string(j, p, "id", true);
  t.path = r.string(j, p, "path", true);
  t.participant = r.string(j, p, "participant");
  Value actions = r.array(j, p, "actions");
  for (size_t i = 0; i < actions.size(); ++i) {
    if (!actions[i].is_string() || actions[i].stringView().empty()) {
      r.fail(Reader::index(p, "actions", i), "expected a non-empty string");
    }
    t.actions.push_back(actions[i].string());
  }
  auto positive = [](double v) { return v > 0.0 ? std::optional<double>(v) : std::nullopt; };
  auto frame = [](int v) { return v >= 0 ? std::optional<int>(v) : std::nullopt; };
  t.frameTimeS = positive(r.number(j, p, "frame_time_s", 0.0));
  t.skipFrames = r.frameValue(j, p, "skip_frames", 0);
  t.unitScaleM = positive(r.number(j, p, "unit_scale_m", 0.0));
  t.firstFrame = frame(r.frameValue(j, p, "first_frame", -1));
  t.lastFrame = frame(r.frameValue(j, p, "last_frame", -1));
  t.repetition = r.string(j, p, "repetition");
  if (j.contains("file_ids")) {  // tables before they were recorded have none
    Value ids = r.array(j, p, "file_ids");
    for (size_t i = 0; i < ids.size(); ++i) {
      if (!ids[i].is_string() || !FileIdentity::parse(ids[i].stringView()))
        r.fail(Reader::index(p, "file_ids", i), "expected \"DEVICE:INODE\"");
      t.fileIds.push_back(ids[i].string());
    }
  }
  if (j.contains("up")) {
    const std::string up = r.string(j, p, "up");
    if (!up.empty()) {
      t.up = parseUpDirection(up);
      if (!t.up)
        r.fail(Reader::join(p, "up"),
               "expected \"+X\", \"-Y\", \"+Z\" ... or \"\", found " + quoteToken(up));
    }
  }
  return t;
}

TransitionGraph readGraph(const Reader& r, Value j, const std::string& p) {
  if (!j.is_object()) r.fail(p, "expected an object, found " + Reader::typeName(j));
  TransitionGraph g;
  g.origin = r.string(j, p, "origin", true);
  g.target = r.string(j, p, "target", true);
  if (g.origin == g.target) r.fail(p, "origin and target are both \"" + g.origin + "\"");
  const std::string extreme = r.string(j, p, "extreme");
  if (extreme == "max") {
    g.extreme = KeyExtreme::Max;
  } else if (extreme == "min") {
    g.extreme = KeyExtreme::Min;
  } else {
    r.fail(Reader::join(p, "extreme"), "expected \"max\" or \"min\", found \"" + extreme + "\"");
  }
  g.derived = r.boolean(j, p, "derived");
  g.derivedFrom = r.string(j, p, "derived_from");
  if (g.derived && g.derivedFrom.empty()) {
    r.fail(Reader::join(p, "derived_from"), "a derived graph must name its measured graph");
  }
  // Written since the rest aliases (RestEquivalence.h); older tables lack it.
  if (j.contains("derived_from_rest")) {
    const std::string rest = r.string(j, p, "derived_from_rest");
    if (rest != derivedFromRest(g)) {
      r.fail(Reader::join(p, "derived_from_rest"),
             "expected \"" + derivedFromRest(g) + "\" for a graph derived from \"" + g.derivedFrom +
                 "\", found \"" + rest + "\"");
    }
  }
  g.stepsBefore = r.frameValue(j, p, "steps_before", 0);
  g.stepsAfter = r.frameValue(j, p, "steps_after", 0);
  g.meanStepsBefore = r.number(j, p, "mean_steps_before", 0.0);
  g.meanStepsAfter = r.number(j, p, "mean_steps_after", 0.0);
  Value points = r.array(j, p, "points");
  if (points.empty()) r.fail(Reader::join(p, "points"), "expected at least one point");
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string pp = Reader::index(p, "points", i);
    Value pj = points[i];
    if (!pj.is_object()) r.fail(pp, "expected an object, found " + Reader::typeName(pj));
    GraphPoint pt;
    pt.alignedStep = r.frameValue(pj, pp, "aligned_step", -2147483647);
    if (pt.alignedStep < -g.stepsBefore || pt.alignedStep > g.stepsAfter) {
      r.fail(Reader::join(pp, "aligned_step"), "expected a step in -steps_before..steps_after (" +
                                                   std::to_string(-g.stepsBefore) + ".." +
                                                   std::to_string(g.stepsAfter) + "), found " +
                                                   std::to_string(pt.alignedStep));
    }
    if (!g.points.empty() && pt.alignedStep <= g.points.back().alignedStep) {
      r.fail(Reader::join(pp, "aligned_step"), "points must be in increasing aligned_step order");
    }
    pt.meanMps = r.number(pj, pp, "mean_mps", 0.0);
    pt.minMps = r.number(pj, pp, "min_mps", 0.0);
    pt.maxMps = r.number(pj, pp, "max_mps", 0.0);
    pt.stdMps = r.number(pj, pp, "std_mps", 0.0);
    pt.count = r.integer(pj, pp, "count", 1);
    pt.takes = r.integer(pj, pp, "takes", pt.count);
    pt.meanDurationS = r.number(pj, pp, "mean_duration_s", 0.0);
    const double tol = 1e-9 * std::max(1.0, pt.maxMps);
    if (pt.minMps > pt.meanMps + tol || pt.meanMps > pt.maxMps + tol) {
      r.fail(pp, "expected min_mps <= mean_mps <= max_mps, found " + Reader::fmt(pt.minMps) + ", " +
                     Reader::fmt(pt.meanMps) + ", " + Reader::fmt(pt.maxMps));
    }
    g.points.push_back(pt);
  }
  Value takes = r.array(j, p, "takes");
  if (g.derived && !takes.empty()) {
    r.fail(Reader::join(p, "takes"), "a derived graph has no take alignments");
  }
  if (!g.derived && takes.empty()) {
    r.fail(Reader::join(p, "takes"), "a measured graph needs at least one take alignment");
  }
  for (size_t i = 0; i < takes.size(); ++i) {
    const std::string tp = Reader::index(p, "takes", i);
    Value tj = takes[i];
    if (!tj.is_object()) r.fail(tp, "expected an object, found " + Reader::typeName(tj));
    TakeAlignment t;
    // "take" names the copy ("<id>#mirror"); "capture" (the id) and "mirrored" are written
    // for other readers and must agree with it.
    t.take = TakeRef::fromName(r.string(tj, tp, "take", true));
    if (r.string(tj, tp, "capture", true) != t.take.id) {
      r.fail(tp + ".capture", "expected \"" + t.take.id + "\", the take's id");
    }
    t.participant = r.string(tj, tp, "participant");
    if (r.boolean(tj, tp, "mirrored") != t.take.mirrored) {
      r.fail(tp + ".mirrored", std::string("expected ") + (t.take.mirrored ? "true" : "false") +
                                   " for take \"" + t.take.name() + "\"");
    }
    t.keyStepIndex = r.frameValue(tj, tp, "key_step_index", 0);
    t.keySpeedMps = r.number(tj, tp, "key_speed_mps", 0.0);
    t.windowFirstStep = r.frameValue(tj, tp, "window_first_step", 0);
    t.windowLastStep = r.frameValue(tj, tp, "window_last_step", 0);
    if (t.keyStepIndex < t.windowFirstStep || t.keyStepIndex > t.windowLastStep) {
      r.fail(Reader::join(tp, "key_step_index"), "expected a step inside the window " +
                                                     std::to_string(t.windowFirstStep) + ".." +
                                                     std::to_string(t.windowLastStep));
    }
    Value steps = r.array(tj, tp, "steps");
    if (steps.empty()) r.fail(Reader::join(tp, "steps"), "expected at least the key step");
    for (size_t k = 0; k < steps.size(); ++k) {
      const std::string sp = Reader::index(tp, "steps", k);
      Value sj = steps[k];
      if (!sj.is_object()) r.fail(sp, "expected an object, found " + Reader::typeName(sj));
      AlignedStep s;
      s.stepIndex = r.frameValue(sj, sp, "step_index", 0);
      s.alignedIndex = r.frameValue(sj, sp, "aligned_index", -2147483647);
      if (s.alignedIndex != s.stepIndex - t.keyStepIndex) {
        r.fail(Reader::join(sp, "aligned_index"), "expected step_index - key_step_index = " +
                                                      std::to_string(s.stepIndex - t.keyStepIndex) +
                                                      ", found " + std::to_string(s.alignedIndex));
      }
      s.kept = r.boolean(sj, sp, "kept");
      s.speedMps = r.number(sj, sp, "speed_mps", 0.0);
      s.durationS = r.number(sj, sp, "duration_s", 0.0);
      s.startS = r.number(sj, sp, "start_s", 0.0);
      s.startFrame = r.frameValue(sj, sp, "start_frame", 0);
      s.endFrame = r.frameValue(sj, sp, "end_frame", 0);
      if (s.endFrame <= s.startFrame) {
        r.fail(Reader::join(sp, "end_frame"), "expected end_frame > start_frame");
      }
      s.foot = r.foot(sj, sp, "foot");
      r.rest(sj, sp, s.fromRest, s.toRest);
      if (sj.contains("edited")) s.edited = r.boolean(sj, sp, "edited");
      t.steps.push_back(s);
    }
    g.takes.push_back(std::move(t));
  }
  return g;
}

}  // namespace

std::string lookupTableToJson(const LookupTable& table) {
  json graphs = json::array();
  for (const auto& kv : table.graphs) graphs.push_back(graphToJson(kv.second));
  json aliases = json::array();
  for (const auto& [pair, measured] : table.restAliases) {
    aliases.push_back({{"origin", pair.first},
                       {"target", pair.second},
                       {"same_as", measured.first + ">" + measured.second}});
  }
  json bounds = json::object();
  for (const auto& kv : table.bounds) {
    bounds[kv.first] = {{"min_mps", kv.second.minMps},
                        {"max_mps", kv.second.maxMps},
                        {"step_count", kv.second.stepCount}};
  }
  json clips = json::array();
  for (const StepClip& c : table.clips) {
    clips.push_back({{"take", c.take.id},
                     {"mirrored", c.take.mirrored},
                     {"action", c.action},
                     {"class", c.stepClass},
                     {"origin", c.origin},
                     {"target", c.target},
                     {"aligned_step", c.alignedStep},
                     {"foot", footName(c.foot)},
                     {"start_frame", c.startFrame},
                     {"end_frame", c.endFrame},
                     {"frame_time_s", c.frameTimeS},
                     {"speed_mps", c.speedMps},
                     {"duration_s", c.durationS},
                     {"rest", restName(c.fromRest, c.toRest)}});
  }
  json takes = json::array();
  for (const TakeSource& t : table.provenance.takes) takes.push_back(takeSourceToJson(t));
  json parameters = json::object();
  for (const auto& kv : table.provenance.parameters) parameters[kv.first] = kv.second;
  json doc = {{"schema", kLookupSchema},
              {"analysis_frame_time_s", table.analysisFrameTimeS},
              {"provenance",
               {{"software_version", table.provenance.softwareVersion},
                {"created_utc", table.provenance.createdUtc},
                {"parameters", std::move(parameters)},
                {"takes", std::move(takes)}}},
              {"bounds", std::move(bounds)},
              {"graphs", std::move(graphs)},
              {"rest_aliases", std::move(aliases)},
              {"clips", std::move(clips)}};
  if (table.clipDatabase) {
    doc["clip_database"] = {{"file", table.clipDatabase->file},
                            {"bytes", table.clipDatabase->bytes},
                            {"digest", table.clipDatabase->digest}};
  }
  return doc.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

namespace {

LookupTable tableFromDocument(Value doc, const std::string& displayName) {
  const Reader r(displayName);
  if (!doc.is_object())
    r.fail("(document)", "expected a JSON object, found " + Reader::typeName(doc));
  const std::optional<Value> schema = doc.find("schema");
  if (!schema || !schema->is_string()) {
    r.fail("schema", std::string("missing; not a stepgraph lookup table (expected \"") +
                         kLookupSchema + "\")");
  }
  const std::string s = schema->string();
  if (s != kLookupSchema) {
    const std::string prefix = "stepgraph.lookup/";
    if (s.rfind(prefix, 0) == 0) {
      r.fail("schema",
             "unsupported version \"" + s + "\" (this build reads " + kLookupSchema + ")");
    }
    r.fail("schema",
           "\"" + s + "\" is not a stepgraph lookup table (expected \"" + kLookupSchema + "\")");
  }
  LookupTable t;
  t.analysisFrameTimeS = r.number(doc, "", "analysis_frame_time_s", 0.0);
  if (t.analysisFrameTimeS > 0.0) r.frameTime("analysis_frame_time_s", t.analysisFrameTimeS);

  const Value prov = r.object(doc, "", "provenance");
  t.provenance.softwareVersion = r.string(prov, "provenance", "software_version", true);
  t.provenance.createdUtc = r.string(prov, "provenance", "created_utc");
  const Value params = r.object(prov, "provenance", "parameters");
  for (size_t i = 0; i < params.size(); ++i) {
    const Value v = params[i];
    const std::string key(v.key());
    if (!v.is_string()) {
      r.fail("provenance.parameters." + key,
             std::string("expected a string, found ") + v.type_name());
    }
    t.provenance.parameters[key] = v.string();
  }
  const Value takes = r.array(prov, "provenance", "takes");
  std::set<std::string> takeIds;
  for (size_t i = 0; i < takes.size(); ++i) {
    const std::string p = Reader::index("provenance", "takes", i);
    TakeSource src = readTakeSource(r, takes[i], p);
    if (!takeIds.insert(src.id).second) r.fail(p + ".id", "duplicate take \"" + src.id + "\"");
    t.provenance.takes.push_back(std::move(src));
  }

  if (doc.contains("clip_database")) {
    const Value db = r.object(doc, "", "clip_database");
    ClipDatabaseRef ref;
    ref.file = r.string(db, "clip_database", "file", true);
    // A file beside the table, never a path: a table must not point readers elsewhere.
    if (ref.file.find('/') != std::string::npos || ref.file == "." || ref.file == "..")
      r.fail("clip_database.file",
             "expected a file name in the table's folder, found \"" + ref.file + "\"");
    const Value bytes = r.member(db, "clip_database", "bytes");
    if (!bytes.is_number_unsigned())
      r.fail("clip_database.bytes", "expected a byte count, found " + Reader::typeName(bytes));
    ref.bytes = bytes.unsignedInteger();
    ref.digest = r.string(db, "clip_database", "digest", true);
    if (ref.digest.size() != 16 ||
        ref.digest.find_first_not_of("0123456789abcdef") != std::string::npos)
      r.fail("clip_database.digest", "expected 16 hex digits, found \"" + ref.digest + "\"");
    t.clipDatabase = std::move(ref);
  }

  const Value bounds = r.object(doc, "", "bounds");
  for (size_t i = 0; i < bounds.size(); ++i) {
    const Value v = bounds[i];
    const std::string key(v.key());
    const std::string p = "bounds." + key;
    if (!v.is_object()) r.fail(p, std::string("expected an object, found ") + Reader::typeName(v));
    VelocityBounds b;
    b.minMps = r.number(v, p, "min_mps", 0.0);
    b.maxMps = r.number(v, p, "max_mps", 0.0);
    b.stepCount = r.integer(v, p, "step_count", 0);
    if (b.minMps > b.maxMps) r.fail(p, "expected min_mps <= max_mps");
    t.bounds[key] = b;
  }

  const Value graphs = r.array(doc, "", "graphs");
  for (size_t i = 0; i < graphs.size(); ++i) {
    const std::string p = Reader::index("", "graphs", i);
    TransitionGraph g = readGraph(r, graphs[i], p);
    for (const TakeAlignment& a : g.takes) {
      if (!takeIds.count(a.take.id)) {
        r.fail(p, "take \"" + a.take.name() + "\" is not among provenance.takes");
      }
    }
    auto key = std::make_pair(g.origin, g.target);
    if (t.graphs.count(key)) {
      r.fail(p, "duplicate graph " + g.origin + ">" + g.target);
    }
    t.graphs.emplace(std::move(key), std::move(g));
  }
  for (const auto& kv : t.graphs) {
    const TransitionGraph& g = kv.second;
    if (g.derived) {
      const auto gt = g.derivedFrom.find('>');
      const bool ok = gt != std::string::npos &&
                      t.graphs.count({g.derivedFrom.substr(0, gt), g.derivedFrom.substr(gt + 1)});
      if (!ok) {
        r.fail("graphs", "derived graph " + g.origin + ">" + g.target + " names \"" +
                             g.derivedFrom + "\", which is not a graph of this table");
      }
    }
  }

  // Tables written before the rest aliases have none: their pairs keep their derived graphs.
  if (doc.contains("rest_aliases")) {
    const Value aliases = r.array(doc, "", "rest_aliases");
    for (size_t i = 0; i < aliases.size(); ++i) {
      const std::string p = Reader::index("", "rest_aliases", i);
      const Value a = aliases[i];
      if (!a.is_object()) {
        r.fail(p, std::string("expected an object, found ") + Reader::typeName(a));
      }
      GraphPair pair{r.string(a, p, "origin", true), r.string(a, p, "target", true)};
      const std::string sameAs = r.string(a, p, "same_as", true);
      const auto other = otherRestLabel(pair);
      if (!other || other->first + ">" + other->second != sameAs) {
        r.fail(Reader::join(p, "same_as"), "\"" + sameAs + "\" is not " + pair.first + ">" +
                                               pair.second +
                                               " with the other rest label (stand <-> stop)");
      }
      const auto measured = t.graphs.find(*other);
      if (measured == t.graphs.end() || measured->second.derived) {
        r.fail(Reader::join(p, "same_as"),
               "\"" + sameAs + "\" is not a measured graph of this table");
      }
      if (t.graphs.count(pair)) {
        r.fail(p, pair.first + ">" + pair.second + " has a graph of its own");
      }
      const std::string name = pair.first + ">" + pair.second;
      if (!t.restAliases.emplace(std::move(pair), *other).second) {
        r.fail(p, "duplicate rest alias " + name);
      }
    }
  }

  const Value clips = r.array(doc, "", "clips");
  t.clips.reserve(clips.size());
  for (size_t i = 0; i < clips.size(); ++i) {
    const std::string p = Reader::index("", "clips", i);
    const Value c = clips[i];
    if (!c.is_object()) r.fail(p, std::string("expected an object, found ") + Reader::typeName(c));
    StepClip clip;
    clip.take.id = r.string(c, p, "take", true);
    if (!takeIds.count(clip.take.id)) {
      r.fail(p + ".take", "\"" + clip.take.id + "\" is not among provenance.takes");
    }
    clip.take.mirrored = r.boolean(c, p, "mirrored");
    clip.action = r.string(c, p, "action", true);
    clip.stepClass = r.string(c, p, "class");
    clip.origin = r.string(c, p, "origin");
    clip.target = r.string(c, p, "target");
    if (clip.origin.empty() != clip.target.empty()) {
      r.fail(p, "origin and target must both be set or both be empty");
    }
    clip.alignedStep = r.frameValue(c, p, "aligned_step", -2147483647);
    clip.foot = r.foot(c, p, "foot");
    clip.startFrame = r.frameValue(c, p, "start_frame", 0);
    clip.endFrame = r.frameValue(c, p, "end_frame", 0);
    if (clip.endFrame <= clip.startFrame)
      r.fail(p + ".end_frame", "expected end_frame > start_frame");
    clip.frameTimeS = r.number(c, p, "frame_time_s", 0.0);
    if (!(clip.frameTimeS > 0.0)) r.fail(p + ".frame_time_s", "expected a frame time > 0");
    r.frameTime(p + ".frame_time_s", clip.frameTimeS);
    clip.speedMps = r.number(c, p, "speed_mps", 0.0);
    clip.durationS = r.number(c, p, "duration_s", 0.0);
    r.rest(c, p, clip.fromRest, clip.toRest);
    t.clips.push_back(std::move(clip));
  }
  return t;
}

}  // namespace

LookupTable lookupTableFromJson(std::string_view text, const std::string& displayName) {
  // The fast parse reads a well-formed table (JsonTree.h). What it declines, and a table it
  // reads that is then refused, is read again through nlohmann's strict parser, so that every
  // message is that reader's: the line of a syntax error, the first problem in nlohmann's
  // (sorted) member order.
  {
    detail::JsonTree tree;
    if (tree.parse(text)) {
      try {
        return tableFromDocument(tree.root(), displayName);
      } catch (const ParseError&) {
      }
    }
  }
  const json doc = detail::parseJsonStrict<json>(text, displayName, /*comments=*/false);
  detail::JsonTree tree;
  tree.fromJson(doc);
  return tableFromDocument(tree.root(), displayName);
}

std::string lookupTableToJson(const LookupTable& table, const fs::path& tablePath) {
  // Take paths relative to the table's folder, so a results folder moved together with its
  // data still resolves (resolveTakePath).
  const fs::path dir = fs::absolute(tablePath).parent_path().lexically_normal();
  LookupTable out = table;
  for (TakeSource& t : out.provenance.takes) {
    const fs::path p(t.path);
    if (!p.is_absolute()) continue;
    const fs::path rel = p.lexically_normal().lexically_relative(dir);
    if (!rel.empty()) t.path = rel.generic_string();
  }
  return lookupTableToJson(out);
}

void writeLookupTable(const LookupTable& table, const fs::path& path) {
  writeFileAtomic(path, lookupTableToJson(table, path));
}

fs::path lookupTableFile(const fs::path& path) {
  if (!fs::is_directory(path)) return path;
  fs::path file = path / "lookup.json";
  if (!fs::exists(file)) {
    throw std::runtime_error(path.string() +
                             ": folder has no lookup.json (expected the output folder of "
                             "`stepgraph analyze` or a lookup table file)");
  }
  return file;
}

LookupTable readLookupTable(const fs::path& path, fs::path* setFolder) {
  // In an `analyze` output folder, DIR/lookup.json is a link through the current set: read the
  // set it names now, and check the table against that set's own manifest (a set switched
  // meanwhile cannot mix them).
  const fs::path read = outputSetFolderOf(path) / path.filename();
  const std::string text = readFileText(read);
  checkOutputSetMember(read, text);
  if (setFolder) *setFolder = read.parent_path();
  return lookupTableFromJson(text, path.string());
}

}  // namespace stepgraph::io
