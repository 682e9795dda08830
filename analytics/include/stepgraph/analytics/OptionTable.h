#pragma once
// Every option of stepgraph, once: resources/options/options.json, turned into C++ at build time
// by tools/gen-options.py (F3D does the same with its options.json). Each row gives an option's
// key, group (analysis, synthesis, view), type, default, range, unit, help line and, where a
// command line takes it, its flag. From the rows come the defaults, the range checks (no
// `validate*` function repeats a range), the CLI11 bindings (frontend/TableOptions.h), the
// studio's analysis dialog, `--print-config` and docs/config.md's reference (optionsMarkdown).
// Adding an option is adding a row (DEVELOPERS.md, "Adding an option").
//
// The analysis rows are bound to AnalysisOptions and StepConfig (AnalysisOptionTable.h), the
// synthesis rows to SynthesisOptions and SynthesisRequest (SynthesisOptionTable.h); the view rows
// describe the figure and view flags, which the front ends bind to their own variables.

#include <string>
#include <string_view>
#include <vector>

namespace stepgraph {

enum class OptionType : unsigned char { Number, Integer, Boolean, Choice, Text };
const char* optionTypeName(OptionType type);  ///< "number", "integer", "boolean", "choice", "text"

struct OptionSpec {
  std::string key;      ///< config path, e.g. "contact.on_speed_mps"
  std::string group;    ///< "analysis", "synthesis", "view"
  std::string stepKey;  ///< StepConfig key for step-detector options, else empty
  OptionType type = OptionType::Number;
  std::string unit;  ///< "m/s", "s", "m", "%", "fps" ... or empty
  std::string doc;   ///< one line
  /// The default as text (numbers in their shortest round-trip form); hasDefault false for an
  /// option whose absence means something of its own (a figure's width: the preset's).
  bool hasDefault = false;
  std::string defaultText;
  /// Numbers and integers: the valid range; open ends exclude their bound.
  double min = -1e300, max = 1e300;
  bool minOpen = false, maxOpen = false;
  std::vector<std::string> choices;  ///< Choice: the accepted values
  std::string flag;                  ///< the command-line flag ("--seam-halflife"), or empty
  std::string pairKey;       ///< the flag sets this option too, as LO:HI ("--time-scale 0.9:1.1")
  bool negatedFlag = false;  ///< a boolean whose flag turns it off ("--no-foot-lock")
  /// The range (or choices) as a reader would write it: "> 0", "in [0, 100]", "one of: x, y, z".
  std::string rangeText() const;
  /// Whether `number` lies in the range (NaN and infinities never do).
  bool inRange(double number) const;
};

/// Every row, in the file's order.
const std::vector<OptionSpec>& optionTable();
/// The rows of one group, in order.
std::vector<OptionSpec> optionGroup(std::string_view group);
/// By key, or nullptr.
const OptionSpec* findOption(std::string_view key);
/// By key; throws std::logic_error for a key the table does not have (a bug, not input).
const OptionSpec& option(std::string_view key);

/// A number parsed from text and checked against the row's range. Throws std::invalid_argument
/// "<key>: expected a number <range>, got '<text>'".
double parseOptionNumber(const OptionSpec& spec, std::string_view text);
/// The same for whole numbers.
int parseOptionInteger(const OptionSpec& spec, std::string_view text);
/// "true" or "false".
bool parseOptionBoolean(const OptionSpec& spec, std::string_view text);
/// One of the choices.
std::string parseOptionChoice(const OptionSpec& spec, std::string_view text);
/// Throws std::invalid_argument "<key> must be <range>, got <value>" when `number` is outside.
void checkOptionRange(const OptionSpec& spec, double number);

/// A number as a person reads it in help, errors and dialogs: at most 6 significant digits
/// ("0.0333333", "0.6", "1e+12"), never 300 digits nor 0.0333333333333333.
std::string readableNumber(double value);

/// The rows of one group as a Markdown table (key, type, default, unit, range, meaning): the
/// reference sections of docs/config.md (`stepgraph analyze --list-options`).
std::string optionsMarkdown(std::string_view group);
/// Every group's table under its heading: the whole of docs/config.md's generated reference.
std::string optionsReferenceMarkdown();

}  // namespace stepgraph
