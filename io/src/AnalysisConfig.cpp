#include "stepgraph/io/AnalysisConfig.h"

#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::io {

using nlohmann::ordered_json;

namespace {

// Config sections that map onto StepConfig keys: "contact" -> "contact.<key>", ... and
// "steps" -> "<key>" for the detector's own top-level values.
struct StepSection {
  const char* section;
  const char* prefix;
};
constexpr StepSection kStepSections[] = {{"contact", "contact."},
                                         {"classes", "classes."},
                                         {"rest", "rest."},
                                         {"feet", "feet."},
                                         {"steps", ""}};

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what) {
  throw ParseError(file, 0, path + ": " + what);
}

std::string valueText(const ordered_json& v, const std::string& file, const std::string& path) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.dump();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  fail(file, path, std::string("expected a number or a string, found ") + v.type_name());
}

double numberOf(const ordered_json& v, const std::string& file, const std::string& path) {
  if (!v.is_number()) fail(file, path, std::string("expected a number, found ") + v.type_name());
  return v.get<double>();
}

bool boolOf(const ordered_json& v, const std::string& file, const std::string& path) {
  if (!v.is_boolean())
    fail(file, path, std::string("expected true or false, found ") + v.type_name());
  return v.get<bool>();
}

const ordered_json& objectOf(const ordered_json& v, const std::string& file,
                             const std::string& path) {
  if (!v.is_object()) fail(file, path, std::string("expected an object, found ") + v.type_name());
  return v;
}

void setStepKey(StepConfig& config, const std::string& key, const std::string& value,
                const std::string& file, const std::string& path) {
  try {
    setStepConfigValue(config, key, value);
  } catch (const std::invalid_argument& e) {
    fail(file, path, e.what());
  }
}

TableIEntry tableCell(const std::string& pair, const ordered_json& v, const std::string& file,
                      const std::string& path) {
  const size_t gt = pair.find('>');
  if (gt == std::string::npos || gt == 0 || gt + 1 == pair.size() ||
      pair.find('>', gt + 1) != std::string::npos) {
    fail(file, path, "expected a key \"origin>target\", e.g. \"walk>run\"");
  }
  TableIEntry e;
  e.origin = pair.substr(0, gt);
  e.target = pair.substr(gt + 1);
  if (e.origin == e.target) fail(file, path, "origin and target must differ");
  std::string extreme;
  if (v.is_string()) {
    extreme = v.get<std::string>();
    if (!extreme.empty() && extreme.back() == '*') {
      e.derived = true;
      extreme.pop_back();
    }
  } else if (v.is_object()) {
    for (const auto& kv : v.items()) {
      if (kv.key() == "extreme") {
        if (!kv.value().is_string()) fail(file, path + ".extreme", "expected \"max\" or \"min\"");
        extreme = kv.value().get<std::string>();
      } else if (kv.key() == "derived") {
        e.derived = boolOf(kv.value(), file, path + ".derived");
      } else {
        fail(file, path + "." + kv.key(), "unknown key (expected extreme, derived)");
      }
    }
  } else {
    fail(file, path, "expected \"max\", \"min\", \"max*\", \"min*\" or {\"extreme\", \"derived\"}");
  }
  if (!keyExtremeFromName(extreme, e.extreme)) {
    fail(file, path,
         "expected \"max\" or \"min\" (with * for a derived cell), found \"" + extreme + "\"");
  }
  return e;
}

}  // namespace

AnalysisOptions analysisConfigFromJson(std::string_view text, const std::string& displayName) {
  const AnalysisOptions defaults;
  return analysisConfigFromJson(text, displayName, defaults);
}

AnalysisOptions readAnalysisConfig(const std::filesystem::path& path) {
  const AnalysisOptions defaults;
  return readAnalysisConfig(path, defaults);
}

AnalysisOptions analysisConfigFromJson(std::string_view text, const std::string& displayName,
                                       const AnalysisOptions& base) {
  AnalysisOptions options = base;
  const std::string& file = displayName;
  ordered_json doc;
  try {
    doc = ordered_json::parse(text.begin(), text.end(), nullptr, true, /*ignore_comments=*/true);
  } catch (const ordered_json::parse_error& e) {
    const size_t at = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    int line = 1;
    for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
    throw ParseError(file, line, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!doc.is_object()) throw ParseError(file, 0, "expected a JSON object at the top level");
  for (const auto& top : doc.items()) {
    const std::string& section = top.key();
    const ordered_json& value = top.value();
    if (section == "schema") {
      if (!value.is_string() || value.get<std::string>() != kConfigSchema) {
        fail(file, "schema", std::string("expected \"") + kConfigSchema + "\"");
      }
      continue;
    }
    if (section == "description" || section == "comment") continue;  // free text
    bool stepSection = false;
    for (const StepSection& s : kStepSections) {
      if (section != s.section) continue;
      stepSection = true;
      for (const auto& kv : objectOf(value, file, section).items()) {
        const std::string path = section + "." + kv.key();
        setStepKey(options.steps, s.prefix + kv.key(), valueText(kv.value(), file, path), file,
                   path);
      }
    }
    if (stepSection) continue;
    if (section == "phases") {
      for (const auto& kv : objectOf(value, file, section).items()) {
        const std::string path = "phases." + kv.key();
        if (kv.key() == "speed_tie_break") {
          options.phases.speedTieBreak = numberOf(kv.value(), file, path);
        } else if (kv.key() == "speed_tie_break_scale_mps") {
          options.phases.speedTieBreakScaleMps = numberOf(kv.value(), file, path);
        } else if (kv.key() == "major_cost") {
          options.phases.majorCost = numberOf(kv.value(), file, path);
        } else {
          fail(file, path,
               "unknown key (expected speed_tie_break, speed_tie_break_scale_mps, major_cost)");
        }
      }
    } else if (section == "analysis") {
      for (const auto& kv : objectOf(value, file, section).items()) {
        const std::string path = "analysis." + kv.key();
        const std::string& k = kv.key();
        if (k == "mirror") {
          options.mirror = boolOf(kv.value(), file, path);
        } else if (k == "resample") {
          options.resample = boolOf(kv.value(), file, path);
        } else if (k == "target_frame_time_s") {
          const double ft = numberOf(kv.value(), file, path);
          if (!(ft > 0.0 && ft < 1.0)) fail(file, path, "expected seconds per frame in (0, 1)");
          options.targetFrameTimeS = ft;
        } else if (k == "mirror_lateral_axis") {
          const std::string a = valueText(kv.value(), file, path);
          if (a == "x") {
            options.mirrorLateralAxis = Axis::X;
          } else if (a == "y") {
            options.mirrorLateralAxis = Axis::Y;
          } else if (a == "z") {
            options.mirrorLateralAxis = Axis::Z;
          } else {
            fail(file, path, "expected \"x\", \"y\" or \"z\"");
          }
        } else if (k == "inverse_mode") {
          if (!inverseModeFromName(valueText(kv.value(), file, path), options.inverseMode)) {
            fail(file, path, "expected \"reverse\" or \"reverse_rekey\"");
          }
        } else if (k == "bounds_lower_percentile" || k == "bounds_upper_percentile") {
          const double p = numberOf(kv.value(), file, path);
          if (p < 0.0 || p > 100.0) fail(file, path, "expected a percentile in 0..100");
          (k == "bounds_lower_percentile" ? options.bounds.lowerPercentile
                                          : options.bounds.upperPercentile) = p;
        } else if (k == "threads") {
          if (!kv.value().is_number_integer() || kv.value().get<long long>() < 0) {
            fail(file, path, "expected a whole number >= 0 (0 = all cores)");
          }
          options.threads = kv.value().get<int>();
        } else {
          fail(file, path,
               "unknown key (expected mirror, resample, target_frame_time_s, mirror_lateral_axis, "
               "inverse_mode, bounds_lower_percentile, bounds_upper_percentile, threads)");
        }
      }
      if (options.bounds.lowerPercentile > options.bounds.upperPercentile) {
        fail(file, "analysis", "bounds_lower_percentile exceeds bounds_upper_percentile");
      }
    } else if (section == "table_i") {
      for (const auto& kv : objectOf(value, file, section).items()) {
        options.tableI.set(tableCell(kv.key(), kv.value(), file, "table_i." + kv.key()));
      }
    } else if (section == "takes") {
      for (const auto& take : objectOf(value, file, section).items()) {
        const std::string takePath = "takes." + take.key();
        StepConfig probe = options.steps;
        auto& list = options.takeOverrides[take.key()];
        for (const auto& kv : objectOf(take.value(), file, takePath).items()) {
          const std::string path = takePath + "." + kv.key();
          const std::string v = valueText(kv.value(), file, path);
          setStepKey(probe, kv.key(), v, file, path);  // validates key and value now
          list.emplace_back(kv.key(), v);
        }
      }
    } else {
      fail(file, section,
           "unknown section (expected schema, contact, classes, steps, feet, phases, analysis, "
           "table_i, takes)");
    }
  }
  try {
    validateStepConfig(options.steps);
  } catch (const std::invalid_argument& e) {
    throw ParseError(file, 0, std::string("inconsistent thresholds: ") + e.what());
  }
  return options;
}

AnalysisOptions readAnalysisConfig(const std::filesystem::path& path, const AnalysisOptions& base) {
  return analysisConfigFromJson(readFileText(path), path.string(), base);
}

void readAnalysisConfigInto(const std::filesystem::path& path, AnalysisOptions& options) {
  options = analysisConfigFromJson(readFileText(path), path.string(), options);
}

std::string analysisConfigToJson(const AnalysisOptions& options) {
  ordered_json doc;
  doc["schema"] = kConfigSchema;
  doc["description"] =
      "stepgraph analysis config with every key at its built-in default (`stepgraph analyze "
      "--print-config` prints the current defaults). Keep only what you change. Reference: "
      "docs/config.md.";
  // Sections in kStepSections order; the last ("steps") takes the keys without a prefix.
  constexpr size_t kSections = std::size(kStepSections);
  std::vector<ordered_json> sections(kSections, ordered_json::object());
  for (const auto& kv : stepConfigValues(options.steps)) {
    const std::string& key = kv.first;
    size_t which = kSections - 1;
    std::string name = key;
    for (size_t i = 0; i + 1 < kSections; ++i) {
      const std::string prefix = kStepSections[i].prefix;
      if (key.rfind(prefix, 0) == 0) {
        which = i;
        name = key.substr(prefix.size());
      }
    }
    // Numbers as numbers, names as strings.
    ordered_json v = kv.second;
    try {
      size_t used = 0;
      const double d = std::stod(kv.second, &used);
      if (used == kv.second.size()) v = d;
    } catch (const std::exception&) {
    }
    sections[which][name] = v;
  }
  for (size_t i = 0; i < kSections; ++i) doc[kStepSections[i].section] = sections[i];
  doc["phases"] = {{"speed_tie_break", options.phases.speedTieBreak},
                   {"speed_tie_break_scale_mps", options.phases.speedTieBreakScaleMps},
                   {"major_cost", options.phases.majorCost}};
  const char* axis = options.mirrorLateralAxis == Axis::X   ? "x"
                     : options.mirrorLateralAxis == Axis::Y ? "y"
                                                            : "z";
  doc["analysis"] = {{"mirror", options.mirror},
                     {"resample", options.resample},
                     {"target_frame_time_s", options.targetFrameTimeS},
                     {"mirror_lateral_axis", axis},
                     {"inverse_mode", inverseModeName(options.inverseMode)},
                     {"bounds_lower_percentile", options.bounds.lowerPercentile},
                     {"bounds_upper_percentile", options.bounds.upperPercentile},
                     {"threads", options.threads}};
  ordered_json table = ordered_json::object();
  for (const TableIEntry& e : options.tableI.entries()) {
    table[e.origin + ">" + e.target] =
        std::string(keyExtremeName(e.extreme)) + (e.derived ? "*" : "");
  }
  doc["table_i"] = table;
  ordered_json takes = ordered_json::object();
  for (const auto& t : options.takeOverrides) {
    ordered_json o = ordered_json::object();
    for (const auto& kv : t.second) o[kv.first] = kv.second;
    takes[t.first] = o;
  }
  doc["takes"] = takes;
  return doc.dump(2) + "\n";
}

}  // namespace stepgraph::io
