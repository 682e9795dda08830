// Command-line flags from the option table (TableOptions.h).
#include "stepgraph/frontend/TableOptions.h"

#include <cctype>
#include <stdexcept>

namespace stepgraph::cli {

namespace {

const OptionSpec& row(std::string_view key, OptionType a, OptionType b) {
  const OptionSpec& spec = option(key);
  if (spec.type != a && spec.type != b)
    throw std::logic_error("option table: " + spec.key + " is a " + optionTypeName(spec.type) +
                           ", bound to a variable of another type");
  return spec;
}

std::string typeName(const OptionSpec& spec) {
  switch (spec.type) {
    case OptionType::Integer:
      return "INT";
    case OptionType::Number:
      return "FLOAT";
    case OptionType::Choice: {
      std::string names;
      for (const std::string& c : spec.choices) names += (names.empty() ? "" : "|") + c;
      return names;
    }
    default:
      return "TEXT";
  }
}

// "LO:HI" into its two halves, or false.
bool splitPair(const std::string& text, std::string& lo, std::string& hi) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos) return false;
  lo = text.substr(0, colon);
  hi = text.substr(colon + 1);
  return true;
}

// The row's flag, and the front end's other spelling of it.
std::string flagNames(const OptionSpec& spec, const std::string& alsoAs) {
  return alsoAs.empty() ? spec.flag : spec.flag + "," + alsoAs;
}

}  // namespace

std::string tableHelp(const OptionSpec& spec, const std::string& help) {
  std::string text = help.empty() ? spec.doc : help;
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  if (help.empty() && !spec.unit.empty()) text += ", " + spec.unit;
  if (spec.hasDefault && spec.type != OptionType::Boolean) {
    std::string value = spec.defaultText;
    if (!spec.pairKey.empty()) value += ":" + option(spec.pairKey).defaultText;
    if (spec.type == OptionType::Number && spec.pairKey.empty()) {
      value = readableNumber(parseOptionNumber(spec, spec.defaultText));
    }
    text += " (default " + value + ")";
  }
  return text;
}

CLI::Validator tableCheck(const OptionSpec& spec) {
  const std::string range = spec.rangeText();
  return CLI::Validator(
      [spec](std::string& text) -> std::string {
        try {
          if (spec.type == OptionType::Number) parseOptionNumber(spec, text);
          if (spec.type == OptionType::Integer) parseOptionInteger(spec, text);
          if (spec.type == OptionType::Choice) parseOptionChoice(spec, text);
          return {};
        } catch (const std::invalid_argument& e) {
          // "<key>: expected ...": the flag is named by CLI11 already.
          const std::string what = e.what();
          const size_t colon = what.find(": ");
          return colon == std::string::npos ? what : what.substr(colon + 2);
        }
      },
      spec.type == OptionType::Choice ? std::string() : range);
}

CLI::Option* addTableOption(CLI::App* cmd, std::string_view key, double& value,
                            const std::string& help, const std::string& alsoAs) {
  const OptionSpec& spec = row(key, OptionType::Number, OptionType::Number);
  if (spec.hasDefault) value = parseOptionNumber(spec, spec.defaultText);
  return cmd->add_option(flagNames(spec, alsoAs), value, tableHelp(spec, help))
      ->type_name(typeName(spec))
      ->check(tableCheck(spec));
}

CLI::Option* addTableOption(CLI::App* cmd, std::string_view key, int& value,
                            const std::string& help, const std::string& alsoAs) {
  const OptionSpec& spec = row(key, OptionType::Integer, OptionType::Integer);
  if (spec.hasDefault) value = parseOptionInteger(spec, spec.defaultText);
  return cmd->add_option(flagNames(spec, alsoAs), value, tableHelp(spec, help))
      ->type_name(typeName(spec))
      ->check(tableCheck(spec));
}

CLI::Option* addTableOption(CLI::App* cmd, std::string_view key, std::string& value,
                            const std::string& help, const std::string& alsoAs) {
  const OptionSpec& spec = row(key, OptionType::Choice, OptionType::Text);
  if (spec.hasDefault) value = spec.defaultText;
  return cmd->add_option(flagNames(spec, alsoAs), value, tableHelp(spec, help))
      ->type_name(typeName(spec))
      ->check(tableCheck(spec));
}

void addSynthesisOptions(CLI::App* cmd, SynthesisSettings& settings) {
  for (const OptionSpec& spec : optionTable()) {
    if (spec.group != "synthesis" || spec.flag.empty()) continue;
    const std::string key = spec.key;
    if (spec.type == OptionType::Boolean) {
      const std::string value = spec.negatedFlag ? "false" : "true";
      cmd->add_flag_callback(
          spec.flag, [&settings, key, value] { setSynthesisOption(settings, key, value); },
          spec.negatedFlag ? "Do not " + spec.doc : tableHelp(spec));
      continue;
    }
    if (!spec.pairKey.empty()) {
      const std::string pairKey = spec.pairKey;
      const OptionSpec& second = option(pairKey);
      cmd->add_option_function<std::string>(
             spec.flag,
             [&settings, key, pairKey](const std::string& text) {
               std::string lo, hi;
               splitPair(text, lo, hi);
               setSynthesisOption(settings, key, lo);
               setSynthesisOption(settings, pairKey, hi);
             },
             "Bounds LO:HI: " + spec.doc + ", " + second.doc + "; LO " + spec.rangeText() +
                 ", HI " + second.rangeText() + " (default " + spec.defaultText + ":" +
                 second.defaultText + ")")
          ->type_name("LO:HI")
          ->check(CLI::Validator(
              [spec, second](std::string& text) -> std::string {
                std::string lo, hi;
                if (!splitPair(text, lo, hi))
                  return "expected LO:HI (e.g. 0.9:1.1), got '" + text + "'";
                try {
                  parseOptionNumber(spec, lo);
                  parseOptionNumber(second, hi);
                  return {};
                } catch (const std::invalid_argument& e) {
                  return e.what();
                }
              },
              ""));
      continue;
    }
    cmd->add_option_function<std::string>(
           spec.flag,
           [&settings, key](const std::string& text) { setSynthesisOption(settings, key, text); },
           tableHelp(spec))
        ->type_name(typeName(spec))
        ->check(tableCheck(spec));
  }
}

}  // namespace stepgraph::cli
