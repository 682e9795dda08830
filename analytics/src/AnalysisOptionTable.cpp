// The analysis options (AnalysisOptionTable.h): the "analysis" rows of the generated option
// table (OptionTable.h, resources/options/options.json) bound to their fields. Every row names
// its field in the JSON; the X-macros of OptionRows.h bind each once, by its C++ type (a double
// is a number, an int an integer, a bool a boolean, a string a text), and the choices, which map
// names to enums, have one codec each below. A row without a binding, or a binding of the wrong
// type, is a bug the table's own check (and AnalysisOptionTableTest) reports at start-up.

#include "stepgraph/analytics/AnalysisOptionTable.h"

#include <functional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "OptionRows.h"
#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

using Get = std::function<std::string(const AnalysisOptions&)>;
using Set = std::function<void(AnalysisOptions&, std::string_view)>;
using StepGet = std::function<std::string(const StepConfig&)>;
using StepSet = std::function<void(StepConfig&, std::string_view)>;
using Value = std::function<double(const AnalysisOptions&)>;
using StepValue = std::function<double(const StepConfig&)>;

struct Entry {
  OptionSpec spec;
  Get get;
  Set set;
  StepGet getStep;  ///< step-detector options only
  StepSet setStep;
  Value value;          ///< numbers and integers: the value, for the range check
  StepValue stepValue;  ///< ... of step-detector numbers
};

[[noreturn]] void wrongBinding(const OptionSpec& spec, const char* what) {
  throw std::logic_error("option table: " + spec.key + " is a " + optionTypeName(spec.type) +
                         " but its field is " + what + " (resources/options/options.json)");
}

// How one field reads and writes as text, by its C++ type.
template <typename T>
struct FieldCodec;
template <>
struct FieldCodec<double> {
  static constexpr OptionType type = OptionType::Number;
  static std::string text(double v) { return shortestText(v); }
  static double parse(const OptionSpec& s, std::string_view v) { return parseOptionNumber(s, v); }
};
template <>
struct FieldCodec<int> {
  static constexpr OptionType type = OptionType::Integer;
  static std::string text(int v) { return std::to_string(v); }
  static int parse(const OptionSpec& s, std::string_view v) { return parseOptionInteger(s, v); }
};
template <>
struct FieldCodec<bool> {
  static constexpr OptionType type = OptionType::Boolean;
  static std::string text(bool v) { return v ? "true" : "false"; }
  static bool parse(const OptionSpec& s, std::string_view v) { return parseOptionBoolean(s, v); }
};
template <>
struct FieldCodec<std::string> {
  static constexpr OptionType type = OptionType::Text;
  static std::string text(const std::string& v) { return v; }
  static std::string parse(const OptionSpec&, std::string_view v) { return std::string(v); }
};

// `field` is a generic accessor, [](auto& c) -> auto& { return c.x; }, so one lambda serves the
// const getter and the setter. A step-detector row binds into StepConfig (and through
// AnalysisOptions::steps), an analysis row into AnalysisOptions.
template <typename Field>
void bindStep(Entry& e, Field field) {
  using T = std::decay_t<decltype(field(std::declval<StepConfig&>()))>;
  using Codec = FieldCodec<T>;
  if (e.spec.type != Codec::type) wrongBinding(e.spec, optionTypeName(Codec::type));
  const OptionSpec spec = e.spec;
  e.getStep = [field](const StepConfig& c) { return Codec::text(field(c)); };
  e.setStep = [field, spec](StepConfig& c, std::string_view v) {
    field(c) = Codec::parse(spec, v);
  };
  e.get = [field](const AnalysisOptions& o) { return Codec::text(field(o.steps)); };
  e.set = [field, spec](AnalysisOptions& o, std::string_view v) {
    field(o.steps) = Codec::parse(spec, v);
  };
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    e.stepValue = [field](const StepConfig& c) { return static_cast<double>(field(c)); };
    e.value = [field](const AnalysisOptions& o) { return static_cast<double>(field(o.steps)); };
  }
}

template <typename Field>
void bindAnalysis(Entry& e, Field field) {
  using T = std::decay_t<decltype(field(std::declval<AnalysisOptions&>()))>;
  using Codec = FieldCodec<T>;
  if (e.spec.type != Codec::type) wrongBinding(e.spec, optionTypeName(Codec::type));
  const OptionSpec spec = e.spec;
  e.get = [field](const AnalysisOptions& o) { return Codec::text(field(o)); };
  e.set = [field, spec](AnalysisOptions& o, std::string_view v) {
    field(o) = Codec::parse(spec, v);
  };
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    e.value = [field](const AnalysisOptions& o) { return static_cast<double>(field(o)); };
  }
}

const char* axisName(Axis a) {
  return a == Axis::X ? "x" : a == Axis::Y ? "y" : "z";
}

// The choices: each maps its names to an enum (the names themselves are the table's).
void bindChoice(Entry& e) {
  const OptionSpec spec = e.spec;
  const std::string& key = spec.key;
  if (key == "contact.joints") {
    e.getStep = [](const StepConfig& c) {
      return std::string(contactJointsName(c.contact.joints));
    };
    e.setStep = [spec](StepConfig& c, std::string_view v) {
      c.contact.joints = contactJointsFromName(parseOptionChoice(spec, v));
    };
    const StepGet get = e.getStep;
    const StepSet set = e.setStep;
    e.get = [get](const AnalysisOptions& o) { return get(o.steps); };
    e.set = [set](AnalysisOptions& o, std::string_view v) { set(o.steps, v); };
  } else if (key == "analysis.mirror_lateral_axis") {
    e.get = [](const AnalysisOptions& o) { return std::string(axisName(o.mirrorLateralAxis)); };
    e.set = [spec](AnalysisOptions& o, std::string_view v) {
      o.mirrorLateralAxis = parseOptionChoice(spec, v) == "x" ? Axis::X : Axis::Z;
    };
  } else if (key == "analysis.inverse_mode") {
    e.get = [](const AnalysisOptions& o) { return std::string(inverseModeName(o.inverseMode)); };
    e.set = [spec](AnalysisOptions& o, std::string_view v) {
      inverseModeFromName(parseOptionChoice(spec, v), o.inverseMode);
    };
  } else if (key == "analysis.edge_keys") {
    e.get = [](const AnalysisOptions& o) {
      return std::string(o.edgeKeys == EdgeKeyRule::Check  ? "check"
                         : o.edgeKeys == EdgeKeyRule::Keep ? "keep"
                                                           : "auto");
    };
    e.set = [spec](AnalysisOptions& o, std::string_view v) {
      const std::string name = parseOptionChoice(spec, v);
      o.edgeKeys = name == "check"  ? EdgeKeyRule::Check
                   : name == "keep" ? EdgeKeyRule::Keep
                                    : EdgeKeyRule::ByCommand;
    };
  } else {
    throw std::logic_error("option table: choice " + key +
                           " has no codec (analytics/src/AnalysisOptionTable.cpp, bindChoice)");
  }
}

std::vector<Entry> buildEntries() {
  std::vector<Entry> t;
  for (const OptionSpec& spec : optionTable()) {
    if (spec.group != "analysis") continue;
    Entry e;
    e.spec = spec;
    t.push_back(std::move(e));
  }
  const auto entryOf = [&t](std::string_view key) -> Entry& {
    for (Entry& e : t) {
      if (e.spec.key == key) return e;
    }
    throw std::logic_error("option table: a field is bound to " + std::string(key) +
                           ", which is no analysis row");
  };
#define STEPGRAPH_BIND_STEP(KEY, FIELD) \
  bindStep(                             \
      entryOf(KEY), [](auto& c) -> auto& { return c.FIELD; });
#define STEPGRAPH_BIND_ANALYSIS(KEY, FIELD) \
  bindAnalysis(                             \
      entryOf(KEY), [](auto& o) -> auto& { return o.FIELD; });
  STEPGRAPH_OPTION_FIELDS_STEP(STEPGRAPH_BIND_STEP)
  STEPGRAPH_OPTION_FIELDS_ANALYSIS(STEPGRAPH_BIND_ANALYSIS)
#undef STEPGRAPH_BIND_STEP
#undef STEPGRAPH_BIND_ANALYSIS
  for (Entry& e : t) {
    if (e.spec.type == OptionType::Choice) bindChoice(e);
    if (!e.get || !e.set) {
      throw std::logic_error("option table: " + e.spec.key +
                             " is bound to no field (resources/options/options.json)");
    }
  }
  return t;
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = buildEntries();
  return table;
}

const Entry* findEntry(std::string_view key) {
  for (const Entry& e : entries()) {
    if (e.spec.key == key) return &e;
  }
  return nullptr;
}

std::string knownKeys() {
  std::string out;
  for (const Entry& e : entries()) out += (out.empty() ? "" : ", ") + e.spec.key;
  return out;
}

}  // namespace

const std::vector<OptionSpec>& analysisOptionSpecs() {
  static const std::vector<OptionSpec> specs = [] {
    std::vector<OptionSpec> out;
    for (const Entry& e : entries()) out.push_back(e.spec);
    return out;
  }();
  return specs;
}

const OptionSpec* findAnalysisOption(std::string_view key) {
  const Entry* e = findEntry(key);
  return e ? &e->spec : nullptr;
}

std::string analysisOptionValue(const AnalysisOptions& options, const OptionSpec& spec) {
  const Entry* e = findEntry(spec.key);
  if (!e) throw std::invalid_argument("unknown analysis option '" + spec.key + "'");
  return e->get(options);
}

std::vector<std::pair<std::string, std::string>> analysisOptionValues(
    const AnalysisOptions& options) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Entry& e : entries()) out.emplace_back(e.spec.key, e.get(options));
  return out;
}

void setAnalysisOption(AnalysisOptions& options, std::string_view key, std::string_view value) {
  const Entry* e = findEntry(key);
  if (!e) {
    throw std::invalid_argument("unknown analysis option '" + std::string(key) +
                                "' (known: " + knownKeys() + ")");
  }
  e->set(options, value);
}

std::map<std::string, std::string> optionsToParameters(const AnalysisOptions& options) {
  std::map<std::string, std::string> p;
  for (const auto& [key, value] : analysisOptionValues(options)) p[key] = value;
  for (const TableIEntry& e : options.tableI.entries()) {
    p["table_i." + e.origin + ">" + e.target] =
        std::string(keyExtremeName(e.extreme)) + (e.derived ? "*" : "");
  }
  for (const auto& take : options.takeOverrides) {
    for (const auto& kv : take.second)
      p["take_override." + take.first + "." + kv.first] = kv.second;
  }
  // Only with an annotations file, so that tables made without one do not change. The file
  // name (not its folder: tables move) and its hash identify it; the edits themselves let the
  // synthesis cut its clip contacts as the analysis did.
  const Annotations& a = options.annotations;
  if (a.active()) {
    const size_t slash = a.source.find_last_of("/\\");
    p["annotations.file"] = slash == std::string::npos ? a.source : a.source.substr(slash + 1);
    p["annotations.sha256"] = a.sha256;
    for (const auto& [id, take] : a.takes) {
      if (take.excludeReason) p["annotations.exclude." + id] = *take.excludeReason;
      if (!take.contacts.empty()) p["annotations.contacts." + id] = contactEditsText(take.contacts);
      if (take.labels) {
        std::string labels;
        for (const std::string& l : *take.labels) labels += (labels.empty() ? "" : ">") + l;
        p["annotations.labels." + id] = labels;
      }
    }
  }
  return p;
}

AnalysisOptions optionsFromParameters(const std::map<std::string, std::string>& parameters,
                                      const std::vector<std::string>& takeIds) {
  AnalysisOptions options;
  const std::string tablePrefix = "table_i.";
  const std::string takePrefix = "take_override.";
  const std::string contactsPrefix = "annotations.contacts.";
  bool tableCells = false;
  for (const auto& [key, value] : parameters) {
    if (const Entry* e = findEntry(key)) {
      try {
        e->set(options, value);
      } catch (const std::invalid_argument& ex) {
        throw std::invalid_argument("table parameter " + std::string(ex.what()));
      }
    } else if (key.rfind(tablePrefix, 0) == 0) {
      const std::string pair = key.substr(tablePrefix.size());
      const size_t gt = pair.find('>');
      TableIEntry cell;
      std::string extreme = value;
      cell.derived = !extreme.empty() && extreme.back() == '*';
      if (cell.derived) extreme.pop_back();
      if (gt == std::string::npos || !keyExtremeFromName(extreme, cell.extreme)) {
        throw std::invalid_argument("table parameter " + key + " = '" + value +
                                    "': expected a cell \"max\", \"min\", \"max*\" or \"min*\"");
      }
      if (!tableCells) {
        options.tableI = TableI();  // the recorded table replaces the default whole
        tableCells = true;
      }
      cell.origin = pair.substr(0, gt);
      cell.target = pair.substr(gt + 1);
      options.tableI.set(cell);
    } else if (key == "annotations.file") {
      options.annotations.source = value;
    } else if (key == "annotations.sha256") {
      options.annotations.sha256 = value;
    } else if (key.rfind(contactsPrefix, 0) == 0) {
      // Only the contact edits matter to a table's reader (clip contacts); exclusions and
      // labels are already in its graphs and clips.
      const std::string id = key.substr(contactsPrefix.size());
      try {
        options.annotations.takes[id].contacts = contactEditsFromText(value);
      } catch (const std::invalid_argument& ex) {
        throw std::invalid_argument("table parameter " + key + ": " + ex.what());
      }
      if (options.annotations.source.empty()) options.annotations.source = "(provenance)";
    } else if (key.rfind(takePrefix, 0) == 0) {
      // "take_override.<take id>.<key>": take ids contain dots, so match the known ids.
      const std::string rest = key.substr(takePrefix.size());
      for (const std::string& id : takeIds) {
        if (rest.size() > id.size() + 1 && rest.compare(0, id.size(), id) == 0 &&
            rest[id.size()] == '.') {
          options.takeOverrides[id].emplace_back(rest.substr(id.size() + 1), value);
          break;
        }
      }
    }
  }
  return options;
}

namespace {

bool inSection(const OptionSpec& spec, std::string_view section) {
  return spec.key.compare(0, section.size(), section) == 0;
}

}  // namespace

void checkStepConfigRanges(const StepConfig& config, std::string_view section) {
  for (const Entry& e : entries()) {
    if (!e.stepValue || !inSection(e.spec, section)) continue;
    const double number = e.stepValue(config);
    checkOptionRange(e.spec, number);
  }
}

void checkAnalysisOptionRanges(const AnalysisOptions& options) {
  for (const Entry& e : entries()) {
    if (!e.value) continue;
    const double number = e.value(options);
    checkOptionRange(e.spec, number);
  }
}

std::string analysisOptionsMarkdown() {
  return optionsMarkdown("analysis");
}

// --- the step detector's named parameters (StepDetection.h) ------------------------------

std::vector<std::string> stepConfigKeys() {
  std::vector<std::string> keys;
  for (const Entry& e : entries()) {
    if (e.getStep) keys.push_back(e.spec.stepKey);
  }
  return keys;
}

std::vector<std::pair<std::string, std::string>> stepConfigValues(const StepConfig& config) {
  std::vector<std::pair<std::string, std::string>> values;
  for (const Entry& e : entries()) {
    if (e.getStep) values.emplace_back(e.spec.stepKey, e.getStep(config));
  }
  return values;
}

void setStepConfigValue(StepConfig& config, std::string_view key, std::string_view value) {
  for (const Entry& e : entries()) {
    if (!e.setStep || e.spec.stepKey != key) continue;
    try {
      e.setStep(config, value);
    } catch (const std::invalid_argument& ex) {
      throw std::invalid_argument(std::string("step config: ") + ex.what());
    }
    return;
  }
  std::string known;
  for (const std::string& k : stepConfigKeys()) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("step config: unknown key '" + std::string(key) +
                              "' (known keys: " + known + ")");
}

}  // namespace stepgraph
