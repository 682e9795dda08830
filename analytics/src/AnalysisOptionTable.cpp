// The one table of analysis options (AnalysisOptionTable.h). Each entry names a field once;
// parsing, range checks, formatting, provenance and documentation all come from it.

#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/Text.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace stepgraph {

namespace {

using StepGet = std::function<std::string(const StepConfig&)>;
using StepSet = std::function<void(StepConfig&, std::string_view)>;
using Get = std::function<std::string(const AnalysisOptions&)>;
using Set = std::function<void(AnalysisOptions&, std::string_view)>;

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

[[noreturn]] void expected(const OptionSpec& spec, const std::string& what,
                           std::string_view value) {
  throw std::invalid_argument(spec.key + ": expected " + what + ", got '" + std::string(value) +
                              "'");
}

/// Whether `number` lies in the option's range (NaN and infinities never do).
bool inRange(const OptionSpec& spec, double number) {
  if (!std::isfinite(number)) return false;
  const bool low = spec.minOpen ? number <= spec.min : number < spec.min;
  const bool high = spec.maxOpen ? number >= spec.max : number > spec.max;
  return !low && !high;
}

double parseNumber(const OptionSpec& spec, std::string_view value) {
  // std::from_chars for double is not in every libstdc++ we build with; strtod on a copy.
  const std::string text(value);
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(number)) {
    expected(spec, "a number", value);
  }
  if (!inRange(spec, number)) expected(spec, "a number " + spec.rangeText(), value);
  return number;
}

int parseInteger(const OptionSpec& spec, std::string_view value) {
  const double number = parseNumber(spec, value);
  if (number != std::floor(number) || std::abs(number) > 1e9)
    expected(spec, "a whole number " + spec.rangeText(), value);
  return static_cast<int>(number);
}

bool parseBoolean(const OptionSpec& spec, std::string_view value) {
  if (value == "true") return true;
  if (value == "false") return false;
  expected(spec, "true or false", value);
}

// --- builders -----------------------------------------------------------------------------

OptionSpec makeSpec(std::string key, std::string stepKey, OptionType type, std::string unit,
                    std::string doc) {
  OptionSpec s;
  s.key = std::move(key);
  s.stepKey = std::move(stepKey);
  s.type = type;
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  return s;
}

// A step-detector option: its step key is its config key, or for the "steps" section the name
// without the section ("steps.min_flight_s" -> "min_flight_s").
std::string stepKeyOf(const std::string& key) {
  const std::string prefix = "steps.";
  return key.rfind(prefix, 0) == 0 ? key.substr(prefix.size()) : key;
}

Entry fromStep(OptionSpec spec, StepGet get, StepSet set) {
  Entry e;
  e.spec = std::move(spec);
  e.getStep = get;
  e.setStep = set;
  e.get = [get](const AnalysisOptions& o) { return get(o.steps); };
  e.set = [set](AnalysisOptions& o, std::string_view v) { set(o.steps, v); };
  return e;
}

struct Range {
  double min = -1e300, max = 1e300;
  bool minOpen = false, maxOpen = false;
};
constexpr Range kPositive{0.0, 1e300, true, false};
constexpr Range kNonNegative{0.0, 1e300, false, false};

// `field` is a generic accessor, [](auto& c) -> auto& { return c.x; }, so one lambda serves
// the const getter and the setter.
template <typename Field>
Entry stepNumber(const std::string& key, const char* unit, Range range, const char* doc,
                 Field field) {
  OptionSpec spec = makeSpec(key, stepKeyOf(key), OptionType::Number, unit, doc);
  spec.min = range.min;
  spec.max = range.max;
  spec.minOpen = range.minOpen;
  spec.maxOpen = range.maxOpen;
  const OptionSpec checked = spec;
  Entry e = fromStep(
      std::move(spec), [field](const StepConfig& c) { return shortestText(field(c)); },
      [field, checked](StepConfig& c, std::string_view v) { field(c) = parseNumber(checked, v); });
  e.stepValue = [field](const StepConfig& c) { return field(c); };
  e.value = [field](const AnalysisOptions& o) { return field(o.steps); };
  return e;
}

template <typename Field>
Entry stepText(const std::string& key, const char* doc, Field field) {
  return fromStep(
      makeSpec(key, stepKeyOf(key), OptionType::Text, "", doc),
      [field](const StepConfig& c) { return std::string(field(c)); },
      [field](StepConfig& c, std::string_view v) { field(c) = std::string(v); });
}

template <typename Field>
Entry number(const std::string& key, const char* unit, Range range, const char* doc, Field field) {
  Entry e;
  e.spec = makeSpec(key, "", OptionType::Number, unit, doc);
  e.spec.min = range.min;
  e.spec.max = range.max;
  e.spec.minOpen = range.minOpen;
  e.spec.maxOpen = range.maxOpen;
  const OptionSpec checked = e.spec;
  e.get = [field](const AnalysisOptions& o) { return shortestText(field(o)); };
  e.set = [field, checked](AnalysisOptions& o, std::string_view v) {
    field(o) = parseNumber(checked, v);
  };
  e.value = [field](const AnalysisOptions& o) { return field(o); };
  return e;
}

template <typename Field>
Entry integer(const std::string& key, Range range, const char* doc, Field field) {
  Entry e;
  e.spec = makeSpec(key, "", OptionType::Integer, "", doc);
  e.spec.min = range.min;
  e.spec.max = range.max;
  const OptionSpec checked = e.spec;
  e.get = [field](const AnalysisOptions& o) { return std::to_string(field(o)); };
  e.set = [field, checked](AnalysisOptions& o, std::string_view v) {
    field(o) = parseInteger(checked, v);
  };
  e.value = [field](const AnalysisOptions& o) { return static_cast<double>(field(o)); };
  return e;
}

template <typename Field>
Entry boolean(const std::string& key, const char* doc, Field field) {
  Entry e;
  e.spec = makeSpec(key, "", OptionType::Boolean, "", doc);
  const OptionSpec checked = e.spec;
  e.get = [field](const AnalysisOptions& o) { return std::string(field(o) ? "true" : "false"); };
  e.set = [field, checked](AnalysisOptions& o, std::string_view v) {
    field(o) = parseBoolean(checked, v);
  };
  return e;
}

// "one of: a, b, c" (a choice may itself contain "or": "ankle_or_toe").
std::string joinChoices(const std::vector<std::string>& choices, const char* quote = "") {
  std::string out = "one of: ";
  for (size_t i = 0; i < choices.size(); ++i) {
    out += (i == 0 ? "" : ", ") + std::string(quote) + choices[i] + quote;
  }
  return out;
}

const char* axisName(Axis a) {
  return a == Axis::X ? "x" : a == Axis::Y ? "y" : "z";
}

std::vector<Entry> buildEntries() {
  using C = StepConfig;
  using O = AnalysisOptions;
  std::vector<Entry> t;
  // Foot contacts (Contacts.h documents each threshold with its reasoning).
  t.push_back(stepNumber(
      "contact.on_speed_mps", "m/s", kPositive, "a foot joint becomes still below this 3D speed",
      [](auto& c) -> auto& { return c.contact.onSpeedMps; }));
  t.push_back(stepNumber(
      "contact.off_speed_mps", "m/s", kPositive,
      "... and stays still until it exceeds this (>= on_speed_mps)",
      [](auto& c) -> auto& { return c.contact.offSpeedMps; }));
  t.push_back(stepNumber(
      "contact.on_height_m", "m", kPositive,
      "a contact starts within this height above its support level",
      [](auto& c) -> auto& { return c.contact.onHeightM; }));
  t.push_back(stepNumber(
      "contact.off_height_m", "m", kPositive, "... and holds within this height (>= on_height_m)",
      [](auto& c) -> auto& { return c.contact.offHeightM; }));
  t.push_back(stepNumber(
      "contact.slide_speed_mps", "m/s", kNonNegative,
      "a joint at its planted height counts as still up to this speed",
      [](auto& c) -> auto& { return c.contact.slideSpeedMps; }));
  t.push_back(stepNumber(
      "contact.slide_height_m", "m", kNonNegative, "... within this height of its planted height",
      [](auto& c) -> auto& { return c.contact.slideHeightM; }));
  t.push_back(stepNumber(
      "contact.slide_max_up_speed_mps", "m/s", kNonNegative,
      "... and moving up or down slower than this",
      [](auto& c) -> auto& { return c.contact.slideMaxUpSpeedMps; }));
  t.push_back(stepNumber(
      "contact.speed_span_s", "s", kPositive, "span of the central difference used for speeds",
      [](auto& c) -> auto& { return c.contact.speedSpanS; }));
  t.push_back(stepNumber(
      "contact.median_window_s", "s", kNonNegative, "median filter over the contact flags",
      [](auto& c) -> auto& { return c.contact.medianWindowS; }));
  t.push_back(stepNumber(
      "contact.min_contact_s", "s", kNonNegative, "shortest contact kept",
      [](auto& c) -> auto& { return c.contact.minContactS; }));
  t.push_back(stepNumber(
      "contact.min_gap_s", "s", kNonNegative, "contacts closer than this are one contact",
      [](auto& c) -> auto& { return c.contact.minGapS; }));
  t.push_back(stepNumber(
      "contact.floor_quantile", "", Range{0.0, 0.5},
      "quantile of a joint's heights taken as its planted height",
      [](auto& c) -> auto& { return c.contact.floorQuantile; }));
  t.push_back(stepNumber(
      "contact.new_level_min_contact_s", "s", kNonNegative,
      "a contact at a new support level (a stair) lasts at least this",
      [](auto& c) -> auto& { return c.contact.newLevelMinContactS; }));
  t.push_back(stepNumber(
      "contact.weight_transfer_s", "s", kNonNegative,
      "... while the other foot swings this long (weight transfer)",
      [](auto& c) -> auto& { return c.contact.weightTransferS; }));
  t.push_back(stepNumber(
      "contact.still_speed_mps", "m/s", kPositive,
      "a contact's stillest foot point gets below this, or it is a slide",
      [](auto& c) -> auto& { return c.contact.stillSpeedMps; }));
  t.push_back(stepNumber(
      "contact.min_slide_contact_s", "s", kNonNegative,
      "a slide this long is a braking contact, a shorter one a brush",
      [](auto& c) -> auto& { return c.contact.minSlideContactS; }));
  t.push_back(stepNumber(
      "contact.heel_back_fraction", "", Range{0.0, 2.0},
      "the heel point lies this fraction of the ankle-toe distance behind the ankle",
      [](auto& c) -> auto& { return c.contact.heelBackFraction; }));
  {
    OptionSpec spec = makeSpec("contact.joints", "contact.joints", OptionType::Choice, "",
                               "which joints must be still for the foot to be planted");
    spec.choices = {"heel_ankle_or_toe", "ankle_or_toe", "ankle_and_toe", "ankle", "toe"};
    const OptionSpec checked = spec;
    t.push_back(fromStep(
        std::move(spec),
        [](const C& c) { return std::string(contactJointsName(c.contact.joints)); },
        [checked](C& c, std::string_view v) {
          try {
            c.contact.joints = contactJointsFromName(std::string(v));
          } catch (const std::invalid_argument&) {
            expected(checked, joinChoices(checked.choices), v);
          }
        }));
  }
  // Step classes (Classification.h).
  t.push_back(stepNumber(
      "classes.stand_max_speed_mps", "m/s", kNonNegative,
      "a step without flight slower than this is standing",
      [](auto& c) -> auto& { return c.classes.standMaxSpeedMps; }));
  t.push_back(stepNumber(
      "classes.walk_max_speed_mps", "m/s", kNonNegative,
      "a step this fast runs even without a detected flight",
      [](auto& c) -> auto& { return c.classes.walkMaxSpeedMps; }));
  t.push_back(stepNumber(
      "classes.jog_min_speed_mps", "m/s", kNonNegative,
      "a step without double support runs from this speed on",
      [](auto& c) -> auto& { return c.classes.jogMinSpeedMps; }));
  t.push_back(stepNumber(
      "classes.run_min_speed_mps", "m/s", kPositive, "jog/run boundary",
      [](auto& c) -> auto& { return c.classes.runMinSpeedMps; }));
  t.push_back(stepNumber(
      "classes.jump_min_flight_s", "s", kPositive, "a flight this long is a jump",
      [](auto& c) -> auto& { return c.classes.jumpMinFlightS; }));
  t.push_back(stepNumber(
      "classes.jump_min_apex_rise_m", "m", kPositive,
      "a flight lifting the root this much is a jump",
      [](auto& c) -> auto& { return c.classes.jumpMinApexRiseM; }));
  t.push_back(stepNumber(
      "classes.stair_min_rise_m", "m", kPositive,
      "a strike this far above (below) the support left is a stair step",
      [](auto& c) -> auto& { return c.classes.stairMinRiseM; }));
  t.push_back(stepNumber(
      "classes.stair_min_root_rise_m", "m", kNonNegative, "... when the root follows by this much",
      [](auto& c) -> auto& { return c.classes.stairMinRootRiseM; }));
  // Rest (StepDetection.h).
  t.push_back(stepNumber(
      "rest.foot_speed_mps", "m/s", kPositive,
      "at rest, both feet's stillest point is slower than this",
      [](auto& c) -> auto& { return c.rest.footSpeedMps; }));
  t.push_back(stepNumber(
      "rest.window_s", "s", kPositive, "the root's travel is measured across this centred window",
      [](auto& c) -> auto& { return c.rest.windowS; }));
  t.push_back(stepNumber(
      "rest.max_travel_m", "m", kNonNegative,
      "at rest, the root travels at most this across the window",
      [](auto& c) -> auto& { return c.rest.maxTravelM; }));
  t.push_back(stepNumber(
      "rest.min_s", "s", kPositive, "the shortest rest",
      [](auto& c) -> auto& { return c.rest.minS; }));
  // Foot joints.
  t.push_back(stepText(
      "feet.left_ankle", "left ankle joint name (empty: found by name)",
      [](auto& c) -> auto& { return c.feet.leftAnkle; }));
  t.push_back(stepText(
      "feet.left_toe", "left toe joint name (empty: found by name)",
      [](auto& c) -> auto& { return c.feet.leftToe; }));
  t.push_back(stepText(
      "feet.right_ankle", "right ankle joint name (empty: found by name)",
      [](auto& c) -> auto& { return c.feet.rightAnkle; }));
  t.push_back(stepText(
      "feet.right_toe", "right toe joint name (empty: found by name)",
      [](auto& c) -> auto& { return c.feet.rightToe; }));
  // Marker takes' roles (MarkerSets.h).
  t.push_back(stepText(
      "markers.pelvis", "marker take: comma-separated pelvis markers (empty: from a preset)",
      [](auto& c) -> auto& { return c.markers.pelvis; }));
  t.push_back(stepText(
      "markers.left_heel", "marker take: left heel marker (empty: from a preset)",
      [](auto& c) -> auto& { return c.markers.leftHeel; }));
  t.push_back(stepText(
      "markers.left_toe", "marker take: left toe marker (empty: from a preset)",
      [](auto& c) -> auto& { return c.markers.leftToe; }));
  t.push_back(stepText(
      "markers.right_heel", "marker take: right heel marker (empty: from a preset)",
      [](auto& c) -> auto& { return c.markers.rightHeel; }));
  t.push_back(stepText(
      "markers.right_toe", "marker take: right toe marker (empty: from a preset)",
      [](auto& c) -> auto& { return c.markers.rightToe; }));
  t.push_back(stepNumber(
      "markers.max_gap_s", "s", kNonNegative,
      "marker gaps up to this long are bridged; longer ones are reported",
      [](auto& c) -> auto& { return c.markers.maxGapS; }));
  // Steps.
  t.push_back(stepNumber(
      "steps.min_strike_separation_s", "s", kNonNegative,
      "strikes closer than this are one strike (the shortest step)",
      [](auto& c) -> auto& { return c.minStrikeSeparationS; }));
  t.push_back(stepNumber(
      "steps.min_flight_s", "s", kPositive,
      "a step has a flight when no foot touches the floor this long",
      [](auto& c) -> auto& { return c.minFlightS; }));
  // Phases (Phases.h).
  t.push_back(number(
      "phases.speed_tie_break", "", kNonNegative,
      "largest speed tie-break cost per step (below the smallest class cost)",
      [](auto& o) -> auto& { return o.phases.speedTieBreak; }));
  t.push_back(number(
      "phases.speed_tie_break_scale_mps", "m/s", kPositive,
      "speed difference at which the tie-break saturates",
      [](auto& o) -> auto& { return o.phases.speedTieBreakScaleMps; }));
  t.push_back(number(
      "phases.major_cost", "", kNonNegative, "disagreements costing at least this are major",
      [](auto& o) -> auto& { return o.phases.majorCost; }));
  // The method (docs/method.md).
  t.push_back(boolean(
      "analysis.mirror", "add a mirrored copy of every take (the paper does)",
      [](auto& o) -> auto& { return o.mirror; }));
  t.push_back(boolean(
      "analysis.resample", "resample every take to target_frame_time_s first",
      [](auto& o) -> auto& { return o.resample; }));
  t.push_back(number(
      "analysis.target_frame_time_s", "s", Range{1e-3, 1.0, false, true},
      "analysis frame time (1/60 s: the paper's 60 fps)",
      [](auto& o) -> auto& { return o.targetFrameTimeS; }));
  {
    Entry e;
    e.spec = makeSpec("analysis.mirror_lateral_axis", "", OptionType::Choice, "",
                      "the mirror reflects across the plane normal to this horizontal axis "
                      "(every take is read turned +Y up, so y would turn it upside down)");
    e.spec.choices = {"x", "z"};
    const OptionSpec checked = e.spec;
    e.get = [](const O& o) { return std::string(axisName(o.mirrorLateralAxis)); };
    e.set = [checked](O& o, std::string_view v) {
      if (v == "x") {
        o.mirrorLateralAxis = Axis::X;
      } else if (v == "z") {
        o.mirrorLateralAxis = Axis::Z;
      } else {
        expected(checked, joinChoices(checked.choices), v);
      }
    };
    t.push_back(std::move(e));
  }
  {
    Entry e;
    e.spec = makeSpec("analysis.inverse_mode", "", OptionType::Choice, "",
                      "derived graphs: reversed and re-keyed on their cell, or reversed only");
    e.spec.choices = {"reverse_rekey", "reverse"};
    const OptionSpec checked = e.spec;
    e.get = [](const O& o) { return std::string(inverseModeName(o.inverseMode)); };
    e.set = [checked](O& o, std::string_view v) {
      if (!inverseModeFromName(std::string(v), o.inverseMode))
        expected(checked, joinChoices(checked.choices), v);
    };
    t.push_back(std::move(e));
  }
  {
    Entry e;
    e.spec = makeSpec("analysis.edge_keys", "", OptionType::Choice, "",
                      "a key step at a take's first or last step, speed still changing: left "
                      "out of its graph to check, or kept; auto: kept by analyze, checked by "
                      "evaluate");
    e.spec.choices = {"auto", "keep", "check"};
    const OptionSpec checked = e.spec;
    e.get = [](const O& o) {
      return std::string(o.edgeKeys == EdgeKeyRule::Check  ? "check"
                         : o.edgeKeys == EdgeKeyRule::Keep ? "keep"
                                                           : "auto");
    };
    e.set = [checked](O& o, std::string_view v) {
      if (v == "auto")
        o.edgeKeys = EdgeKeyRule::ByCommand;
      else if (v == "keep")
        o.edgeKeys = EdgeKeyRule::Keep;
      else if (v == "check")
        o.edgeKeys = EdgeKeyRule::Check;
      else
        expected(checked, joinChoices(checked.choices), v);
    };
    t.push_back(std::move(e));
  }
  t.push_back(number(
      "analysis.bounds_lower_percentile", "%", Range{0.0, 100.0},
      "velocity bounds: this percentile of an action's step speeds",
      [](auto& o) -> auto& { return o.bounds.lowerPercentile; }));
  t.push_back(number(
      "analysis.bounds_upper_percentile", "%", Range{0.0, 100.0}, "... and this one",
      [](auto& o) -> auto& { return o.bounds.upperPercentile; }));
  t.push_back(integer(
      "analysis.threads", Range{0.0, 1024.0}, "worker threads (0: all cores)",
      [](auto& o) -> auto& { return o.threads; }));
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

const char* optionTypeName(OptionType type) {
  switch (type) {
    case OptionType::Number:
      return "number";
    case OptionType::Integer:
      return "integer";
    case OptionType::Boolean:
      return "boolean";
    case OptionType::Choice:
      return "choice";
    case OptionType::Text:
      return "text";
  }
  return "number";
}

std::string OptionSpec::rangeText() const {
  if (type == OptionType::Choice) return joinChoices(choices);
  if (type != OptionType::Number && type != OptionType::Integer) return {};
  const bool lo = min > -1e299, hi = max < 1e299;
  if (lo && hi) {
    return (minOpen ? "in (" : "in [") + shortestText(min) + ", " + shortestText(max) +
           (maxOpen ? ")" : "]");
  }
  if (lo) return std::string(minOpen ? "> " : ">= ") + shortestText(min);
  if (hi) return std::string(maxOpen ? "< " : "<= ") + shortestText(max);
  return {};
}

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

[[noreturn]] void outOfRange(const OptionSpec& spec, double number) {
  throw std::invalid_argument(spec.key + " must be " + spec.rangeText() + ", got " +
                              shortestText(number));
}

bool inSection(const OptionSpec& spec, std::string_view section) {
  return spec.key.compare(0, section.size(), section) == 0;
}

}  // namespace

void checkStepConfigRanges(const StepConfig& config, std::string_view section) {
  for (const Entry& e : entries()) {
    if (!e.stepValue || !inSection(e.spec, section)) continue;
    const double number = e.stepValue(config);
    if (!inRange(e.spec, number)) outOfRange(e.spec, number);
  }
}

void checkAnalysisOptionRanges(const AnalysisOptions& options) {
  for (const Entry& e : entries()) {
    if (!e.value) continue;
    const double number = e.value(options);
    if (!inRange(e.spec, number)) outOfRange(e.spec, number);
  }
}

std::string analysisOptionsMarkdown() {
  const AnalysisOptions defaults;
  std::ostringstream md;
  md << "| key | type | default | unit | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const Entry& e : entries()) {
    const OptionSpec& s = e.spec;
    std::string value = e.get(defaults);
    if (value.empty()) value = "\"\"";
    std::string range = s.type == OptionType::Choice ? joinChoices(s.choices, "`") : s.rangeText();
    for (char& c : range) c = c == '|' ? '/' : c;
    md << "| `" << s.key << "` | " << optionTypeName(s.type) << " | `" << value << "` | " << s.unit
       << " | " << range << " | " << s.doc << " |\n";
  }
  return md.str();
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
