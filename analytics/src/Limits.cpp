// The table of input limits (Limits.h): values, parsing for --limit, messages and docs.
#include "stepgraph/analytics/Limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <type_traits>
#include <utility>

namespace stepgraph {

namespace {

Limits& current() {
  static Limits value;
  return value;
}

// Doubles as people write them ("0.0001", "1000000000", "1e-05").
std::string numberText(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

struct Entry {
  LimitSpec spec;
  std::function<std::string(const Limits&)> get;
  std::function<void(Limits&, double)> set;
  bool size = false;     ///< accepts K, M, G suffixes
  bool integer = false;  ///< whole numbers only
};

template <typename Field>
Entry countEntry(const char* key, const char* unit, const char* doc, Field field, bool size) {
  Entry e;
  e.spec = {key, unit, doc};
  e.get = [field](const Limits& l) { return std::to_string(field(l)); };
  e.set = [field](Limits& l, double v) {
    using Value = std::remove_reference_t<decltype(field(l))>;
    field(l) = static_cast<Value>(v);
  };
  e.size = size;
  e.integer = true;
  return e;
}

template <typename Field>
Entry realEntry(const char* key, const char* unit, const char* doc, Field field) {
  Entry e;
  e.spec = {key, unit, doc};
  e.get = [field](const Limits& l) { return numberText(field(l)); };
  e.set = [field](Limits& l, double v) { field(l) = v; };
  return e;
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t;
    t.push_back(countEntry(
        "file_bytes", "bytes", "size of one input file, checked before reading it",
        [](auto& l) -> auto& { return l.fileBytes; }, true));
    t.push_back(countEntry(
        "line_bytes", "bytes", "one line of a BVH, ASF, AMC or manifest file",
        [](auto& l) -> auto& { return l.lineBytes; }, true));
    t.push_back(realEntry(
        "min_frame_time_s", "s",
        "shortest frame time of a motion (the file's, --frame-time, frame_time_s)",
        [](auto& l) -> auto& { return l.minFrameTimeS; }));
    t.push_back(realEntry(
        "max_frame_time_s", "s", "longest frame time of a motion",
        [](auto& l) -> auto& { return l.maxFrameTimeS; }));
    t.push_back(countEntry(
        "frames", "frames", "frames of one motion, as read and after resampling",
        [](auto& l) -> auto& { return l.frames; }, false));
    t.push_back(countEntry(
        "joints", "joints", "joints of one skeleton, end sites included",
        [](auto& l) -> auto& { return l.joints; }, false));
    t.push_back(countEntry(
        "depth", "levels", "nesting depth of a skeleton hierarchy or a JSON document",
        [](auto& l) -> auto& { return l.depth; }, false));
    t.push_back(countEntry(
        "motion_bytes", "bytes",
        "memory of one motion's frames (frames x joints x 56 bytes), as read and resampled",
        [](auto& l) -> auto& { return l.motionBytes; }, true));
    t.push_back(realEntry(
        "value_magnitude", "",
        "largest absolute value of a number in a motion file (offsets, positions, angles)",
        [](auto& l) -> auto& { return l.valueMagnitude; }));
    t.push_back(countEntry(
        "memory_bytes", "bytes",
        "memory of the whole run (resident), checked at each take and before one is analysed; "
        "physical memory and ulimit -v bound it too",
        [](auto& l) -> auto& { return l.memoryBytes; }, true));
    return t;
  }();
  return table;
}

const Entry& entry(std::string_view key) {
  for (const Entry& e : entries()) {
    if (e.spec.key == key) return e;
  }
  std::string known;
  for (const Entry& e : entries()) known += (known.empty() ? "" : ", ") + e.spec.key;
  throw std::invalid_argument("unknown limit '" + std::string(key) +
                              "' (expected one of: " + known + ")");
}

// Byte counts in messages and docs: "256 MiB" when exact, else the number.
std::string valueWithUnit(const Entry& e, const Limits& l) {
  const std::string text = e.get(l);
  if (e.size) {
    const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
    for (const auto& [shift, name] : {std::pair{30, "GiB"}, {20, "MiB"}, {10, "KiB"}}) {
      if (v >= (1ull << shift) && v % (1ull << shift) == 0) {
        return std::to_string(v >> shift) + " " + name;
      }
    }
    return text + " bytes";
  }
  return e.spec.unit.empty() ? text : text + " " + e.spec.unit;
}

}  // namespace

const Limits& limits() {
  return current();
}

void setLimits(const Limits& limits) {
  current() = limits;
}

const std::vector<LimitSpec>& limitSpecs() {
  static const std::vector<LimitSpec> specs = [] {
    std::vector<LimitSpec> out;
    for (const Entry& e : entries()) out.push_back(e.spec);
    return out;
  }();
  return specs;
}

std::string limitValue(const Limits& limits, std::string_view key) {
  return entry(key).get(limits);
}

void setLimit(Limits& limits, std::string_view key, std::string_view value) {
  const Entry& e = entry(key);
  std::string text(value);
  double scale = 1.0;
  if (e.size && !text.empty()) {
    const char suffix = text.back();
    const double factor = suffix == 'K' || suffix == 'k'   ? 1024.0
                          : suffix == 'M' || suffix == 'm' ? 1024.0 * 1024.0
                          : suffix == 'G' || suffix == 'g' ? 1024.0 * 1024.0 * 1024.0
                                                           : 0.0;
    if (factor > 0.0) {
      scale = factor;
      text.pop_back();
    }
  }
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end) * scale;
  const std::string expected =
      "limit " + e.spec.key + ": expected a positive " +
      (e.integer ? std::string("whole number") + (e.size ? " (K, M, G suffixes allowed)" : "")
                 : std::string("number")) +
      ", got '" + std::string(value) + "'";
  // 2^53: beyond it a double no longer holds every whole number (and int64 would overflow).
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(number) ||
      !(number > 0.0) || (e.integer && (number != std::floor(number) || number > 9.0e15))) {
    throw std::invalid_argument(expected);
  }
  Limits changed = limits;
  e.set(changed, number);
  if (!(changed.minFrameTimeS <= changed.maxFrameTimeS)) {
    throw std::invalid_argument(
        "limit " + e.spec.key + ": expected min_frame_time_s <= max_frame_time_s, got " +
        numberText(changed.minFrameTimeS) + " > " + numberText(changed.maxFrameTimeS));
  }
  limits = changed;
}

void setLimitAssignment(Limits& limits, std::string_view assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw std::invalid_argument("--limit '" + std::string(assignment) +
                                "': expected KEY=VALUE, e.g. frames=5000000");
  }
  setLimit(limits, assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string limitHint(std::string_view key) {
  const Entry& e = entry(key);
  return "(limit " + e.spec.key + " = " + valueWithUnit(e, limits()) + "; raise it with --limit " +
         e.spec.key + "=N)";
}

std::string_view exceededMotionLimit(double frames, double joints) {
  const Limits& l = limits();
  // Motion counts frames and joints in int: a raised limit still stops there.
  constexpr double kIntMax = 2147483647.0;
  if (!(frames <= std::min(static_cast<double>(l.frames), kIntMax))) return "frames";
  if (!(joints <= std::min(static_cast<double>(l.joints), kIntMax))) return "joints";
  if (frames * joints * static_cast<double>(kMotionBytesPerJointFrame) >
      static_cast<double>(l.motionBytes))
    return "motion_bytes";
  return {};
}

std::string motionSizeText(double frames, double joints) {
  const double mib = frames * joints * static_cast<double>(kMotionBytesPerJointFrame) / 1048576.0;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.0f frames of %.0f joints (%.0f MiB)", frames, joints, mib);
  return buf;
}

LimitError::LimitError(std::string key, const std::string& message, bool hint)
    : std::runtime_error(hint ? message + " " + limitHint(key) : message), key_(std::move(key)) {}

std::string limitsMarkdown() {
  const Limits defaults;
  std::string md = "| limit (`--limit KEY=N`) | default | what it bounds |\n|---|---:|---|\n";
  for (const Entry& e : entries()) {
    md += "| `" + e.spec.key + "` | " + valueWithUnit(e, defaults) + " | " + e.spec.doc + " |\n";
  }
  return md;
}

}  // namespace stepgraph
