#include "stepgraph/io/AnalysisConfig.h"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "JsonRead.h"
#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::io {

using nlohmann::ordered_json;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what) {
  throw ParseError(file, 0, path + ": " + what);
}

std::string valueText(const ordered_json& v, const std::string& file, const std::string& path) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.dump();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  fail(file, path, std::string("expected a number or a string, found ") + v.type_name());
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

// One option from its JSON value: the value's JSON type must be the option's (a number for a
// number, true/false for a boolean, a string for a name or a choice), then the table parses and
// range-checks it.
void setOption(AnalysisOptions& options, const OptionSpec& spec, const ordered_json& v,
               const std::string& file) {
  const std::string& path = spec.key;
  std::string text;
  switch (spec.type) {
    case OptionType::Number:
    case OptionType::Integer:
      if (!v.is_number())
        fail(file, path, std::string("expected a number, found ") + v.type_name());
      if (spec.type == OptionType::Integer && !v.is_number_integer())
        fail(file, path, "expected a whole number " + spec.rangeText());
      text = v.dump();
      break;
    case OptionType::Boolean:
      text = boolOf(v, file, path) ? "true" : "false";
      break;
    case OptionType::Choice:
    case OptionType::Text:
      if (!v.is_string())
        fail(file, path, std::string("expected a string, found ") + v.type_name());
      text = v.get<std::string>();
      break;
  }
  try {
    setAnalysisOption(options, spec.key, text);
  } catch (const std::invalid_argument& e) {
    // The table's message starts with the key, which the path already names.
    std::string what = e.what();
    if (what.rfind(spec.key + ": ", 0) == 0) what = what.substr(spec.key.size() + 2);
    fail(file, path, what);
  }
}

// The option sections of the config: every key prefix of the option table, in its order.
std::vector<std::string> optionSections() {
  std::vector<std::string> out;
  for (const OptionSpec& s : analysisOptionSpecs()) {
    const std::string section = s.key.substr(0, s.key.find('.'));
    if (std::find(out.begin(), out.end(), section) == out.end()) out.push_back(section);
  }
  return out;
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
  const ordered_json doc = detail::parseJsonStrict<ordered_json>(text, file, /*comments=*/true);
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
    if (section == "description" || section == "comment") {  // free text
      if (!value.is_string()) {
        fail(file, section, std::string("expected a string, found ") + value.type_name());
      }
      continue;
    }
    const std::vector<std::string> sections = optionSections();
    if (std::find(sections.begin(), sections.end(), section) != sections.end()) {
      std::string known;
      for (const OptionSpec& spec : analysisOptionSpecs()) {
        if (spec.key.rfind(section + ".", 0) == 0)
          known += (known.empty() ? "" : ", ") + spec.key.substr(section.size() + 1);
      }
      for (const auto& kv : objectOf(value, file, section).items()) {
        const OptionSpec* spec = findAnalysisOption(section + "." + kv.key());
        if (!spec) fail(file, section + "." + kv.key(), "unknown key (expected " + known + ")");
        setOption(options, *spec, kv.value(), file);
      }
      if (section == "analysis" &&
          options.bounds.lowerPercentile > options.bounds.upperPercentile) {
        fail(file, "analysis", "bounds_lower_percentile exceeds bounds_upper_percentile");
      }
      continue;
    }
    if (section == "limits") {
      // The input limits, as --limit takes them: a number, or a size as text ("8G").
      for (const auto& kv : objectOf(value, file, section).items()) {
        const std::string path = "limits." + kv.key();
        if (!kv.value().is_number() && !kv.value().is_string())
          fail(file, path, std::string("expected a number, found ") + kv.value().type_name());
        try {
          setLimit(options.limits, kv.key(), valueText(kv.value(), file, path));
        } catch (const std::invalid_argument& e) {
          fail(file, path, e.what());
        }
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
      std::string known = "schema, description";
      for (const std::string& name : sections) known += ", " + name;
      fail(file, section, "unknown section (expected " + known + ", limits, table_i, takes)");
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
  // Every option of the table, section by section, numbers as numbers.
  for (const OptionSpec& spec : analysisOptionSpecs()) {
    const size_t dot = spec.key.find('.');
    const std::string section = spec.key.substr(0, dot);
    const std::string name = spec.key.substr(dot + 1);
    const std::string text = analysisOptionValue(options, spec);
    ordered_json v;
    switch (spec.type) {
      case OptionType::Number:
        // strtod, not stod: a subnormal (1e-308, 4.9e-324) is a number the config may hold,
        // which stod reports as out of range (an internal error once, under --print-config).
        v = std::strtod(text.c_str(), nullptr);
        break;
      case OptionType::Integer:
        v = std::stoll(text);
        break;
      case OptionType::Boolean:
        v = text == "true";
        break;
      case OptionType::Choice:
      case OptionType::Text:
        v = text;
        break;
    }
    doc[section][name] = v;
  }
  for (const LimitSpec& limit : limitSpecs()) {
    const std::string text = limitValue(options.limits, limit.key);
    if (option("limits." + limit.key).type == OptionType::Integer) {
      doc["limits"][limit.key] = std::stoull(text);
    } else {
      doc["limits"][limit.key] = std::strtod(text.c_str(), nullptr);
    }
  }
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
  return doc.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace stepgraph::io
