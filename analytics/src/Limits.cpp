// The table of input limits (Limits.h): values, parsing for --limit, messages and docs.
#include "stepgraph/analytics/Limits.h"

#include "OptionRows.h"
#include "stepgraph/analytics/OptionTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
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
  const OptionSpec* row = nullptr;  ///< the option table's row ("limits.frames")
  std::function<std::string(const Limits&)> get;
  std::function<void(Limits&, double)> set;
  bool size = false;     ///< accepts K, M, G suffixes
  bool integer = false;  ///< whole numbers only
};

constexpr std::string_view kRowPrefix = "limits.";

// One row of the option table's "limits" group bound to its field of Limits.
template <typename Field>
Entry entryOf(std::string_view rowKey, Field field) {
  const OptionSpec& row = option(rowKey);
  Entry e;
  e.row = &row;
  e.spec = {row.key.substr(kRowPrefix.size()), row.unit, row.doc};
  e.integer = row.type == OptionType::Integer;
  e.size = row.unit == "bytes";
  if (e.integer) {
    e.get = [field](const Limits& l) { return std::to_string(field(l)); };
    e.set = [field](Limits& l, double v) {
      using Value = std::remove_reference_t<decltype(field(l))>;
      field(l) = static_cast<Value>(v);
    };
  } else {
    e.get = [field](const Limits& l) { return numberText(static_cast<double>(field(l))); };
    e.set = [field](Limits& l, double v) {
      using Value = std::remove_reference_t<decltype(field(l))>;
      field(l) = static_cast<Value>(v);
    };
  }
  return e;
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t;
#define STEPGRAPH_BIND_LIMIT(KEY, FIELD) \
  t.push_back(entryOf(                   \
      KEY, [](auto& l) -> auto& { return l.FIELD; }));
    STEPGRAPH_OPTION_FIELDS_LIMITS(STEPGRAPH_BIND_LIMIT)
#undef STEPGRAPH_BIND_LIMIT
    // Every row of the group is bound (a row without a field would be a limit nobody checks).
    size_t rows = 0;
    for (const OptionSpec& spec : optionTable()) rows += spec.group == "limits" ? 1 : 0;
    if (rows != t.size()) {
      throw std::logic_error("option table: a \"limits\" row is bound to no field of Limits");
    }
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
  if (!e.row->inRange(number)) {
    throw std::invalid_argument("limit " + e.spec.key + ": expected a number " +
                                e.row->rangeText() + ", got '" + std::string(value) + "'");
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
  if (motionBytes(frames, joints) > static_cast<double>(l.motionBytes)) return "motion_bytes";
  return {};
}

std::string motionSizeText(double frames, double joints) {
  const double mib = motionBytes(frames, joints) / 1048576.0;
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

void copyLimits(Limits& into, const Limits& from, const std::vector<std::string>& keys) {
  for (const std::string& key : keys) {
    const Entry& e = entry(key);
    e.set(into, std::strtod(e.get(from).c_str(), nullptr));
  }
}

}  // namespace stepgraph
