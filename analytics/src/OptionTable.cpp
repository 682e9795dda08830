// The option table (OptionTable.h): the generated rows (OptionRows.h, from
// resources/options/options.json) as OptionSpecs, their parsing, range checks and documentation.
#include "stepgraph/analytics/OptionTable.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "OptionRows.h"
#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

OptionType typeOf(std::string_view name) {
  if (name == "integer") return OptionType::Integer;
  if (name == "boolean") return OptionType::Boolean;
  if (name == "choice") return OptionType::Choice;
  if (name == "text") return OptionType::Text;
  return OptionType::Number;
}

std::vector<std::string> splitChoices(std::string_view text) {
  std::vector<std::string> out;
  while (!text.empty()) {
    const size_t bar = text.find('|');
    out.emplace_back(text.substr(0, bar));
    if (bar == std::string_view::npos) break;
    text.remove_prefix(bar + 1);
  }
  return out;
}

// A step-detector option's step key is its config key, or for the "steps" section the name
// without the section ("steps.min_flight_s" -> "min_flight_s").
std::string stepKeyOf(const std::string& key) {
  const std::string prefix = "steps.";
  return key.rfind(prefix, 0) == 0 ? key.substr(prefix.size()) : key;
}

OptionSpec specOf(const generated::OptionRow& row) {
  OptionSpec s;
  s.key = row.key;
  s.group = row.group;
  if (std::string_view(row.scope) == "step") s.stepKey = stepKeyOf(s.key);
  s.type = typeOf(row.type);
  s.unit = row.unit;
  s.doc = row.help;
  s.hasDefault = row.hasDefault;
  s.defaultText = row.defaultText;
  if (row.hasMin) s.min = row.min;
  if (row.hasMax) s.max = row.max;
  s.minOpen = row.minOpen;
  s.maxOpen = row.maxOpen;
  s.choices = splitChoices(row.choices);
  s.flag = row.flag;
  s.pairKey = row.pair;
  s.negatedFlag = row.negated;
  return s;
}

[[noreturn]] void expected(const OptionSpec& spec, const std::string& what,
                           std::string_view value) {
  throw std::invalid_argument(spec.key + ": expected " + what + ", got '" + std::string(value) +
                              "'");
}

// "one of: a, b, c" (a choice may itself contain "or": "ankle_or_toe").
std::string joinChoices(const std::vector<std::string>& choices, const char* quote = "") {
  std::string out = "one of: ";
  for (size_t i = 0; i < choices.size(); ++i) {
    out += (i == 0 ? "" : ", ") + std::string(quote) + choices[i] + quote;
  }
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
    return (minOpen ? "in (" : "in [") + readableNumber(min) + ", " + readableNumber(max) +
           (maxOpen ? ")" : "]");
  }
  if (lo) return std::string(minOpen ? "> " : ">= ") + readableNumber(min);
  if (hi) return std::string(maxOpen ? "< " : "<= ") + readableNumber(max);
  return {};
}

bool OptionSpec::inRange(double number) const {
  if (!std::isfinite(number)) return false;
  const bool low = minOpen ? number <= min : number < min;
  const bool high = maxOpen ? number >= max : number > max;
  return !low && !high;
}

const std::vector<OptionSpec>& optionTable() {
  static const std::vector<OptionSpec> table = [] {
    std::vector<OptionSpec> out;
    out.reserve(generated::kOptionRowCount);
    for (const generated::OptionRow& row : generated::kOptionRows) out.push_back(specOf(row));
    return out;
  }();
  return table;
}

std::vector<OptionSpec> optionGroup(std::string_view group) {
  std::vector<OptionSpec> out;
  for (const OptionSpec& s : optionTable()) {
    if (s.group == group) out.push_back(s);
  }
  return out;
}

const OptionSpec* findOption(std::string_view key) {
  for (const OptionSpec& s : optionTable()) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

const OptionSpec& option(std::string_view key) {
  if (const OptionSpec* s = findOption(key)) return *s;
  throw std::logic_error("option table: no row '" + std::string(key) +
                         "' (resources/options/options.json)");
}

double parseOptionNumber(const OptionSpec& spec, std::string_view value) {
  // std::from_chars for double is not in every libstdc++ we build with; strtod on a copy.
  const std::string text(value);
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(number)) {
    expected(spec, "a number", value);
  }
  if (!spec.inRange(number)) expected(spec, "a number " + spec.rangeText(), value);
  return number;
}

int parseOptionInteger(const OptionSpec& spec, std::string_view value) {
  const double number = parseOptionNumber(spec, value);
  if (number != std::floor(number) || std::abs(number) > 1e9)
    expected(spec, "a whole number " + spec.rangeText(), value);
  return static_cast<int>(number);
}

bool parseOptionBoolean(const OptionSpec& spec, std::string_view value) {
  if (value == "true") return true;
  if (value == "false") return false;
  expected(spec, "true or false", value);
}

std::string parseOptionChoice(const OptionSpec& spec, std::string_view value) {
  for (const std::string& c : spec.choices) {
    if (c == value) return c;
  }
  expected(spec, joinChoices(spec.choices), value);
}

void checkOptionRange(const OptionSpec& spec, double number) {
  if (!spec.inRange(number)) {
    throw std::invalid_argument(spec.key + " must be " + spec.rangeText() + ", got " +
                                readableNumber(number));
  }
}

std::string readableNumber(double value) {
  return generalText(value, 6);
}

std::string optionsMarkdown(std::string_view group) {
  std::ostringstream md;
  md << "| key | type | default | unit | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const OptionSpec& s : optionTable()) {
    if (s.group != group) continue;
    std::string value = s.hasDefault ? "`" + s.defaultText + "`" : "(none)";
    if (value == "``") value = "`\"\"`";
    std::string range = s.type == OptionType::Choice ? joinChoices(s.choices, "`") : s.rangeText();
    for (char& c : range) c = c == '|' ? '/' : c;
    std::string doc = s.doc;
    if (!s.flag.empty()) {
      doc += std::string(" (`") + s.flag + (s.pairKey.empty() ? "" : " LO:HI") + "`" +
             (s.negatedFlag ? " turns it off" : "") + ")";
    }
    md << "| `" << s.key << "` | " << optionTypeName(s.type) << " | " << value << " | " << s.unit
       << " | " << range << " | " << doc << " |\n";
  }
  return md.str();
}

std::string optionsReferenceMarkdown() {
  return optionsMarkdown("analysis") +
         "\n### Synthesis options\n\n`stepgraph synth` takes those with a flag; the studio's "
         "synthesis uses the defaults.\n\n" +
         optionsMarkdown("synthesis") +
         "\n### Figure and view options\n\n`stepgraph render` (bars, bands, skeleton) and the "
         "studio's `--mirrors`.\n\n" +
         optionsMarkdown("view") +
         "\n### Input limits\n\nEvery command's `--limit KEY=N` (KEY without `limits.`; sizes take "
         "K, M, G suffixes) and the config's `limits` section (the flag wins); docs/reliability.md "
         "says what each bounds.\n\n" +
         optionsMarkdown("limits");
}

}  // namespace stepgraph
