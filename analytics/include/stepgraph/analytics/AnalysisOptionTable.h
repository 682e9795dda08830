#pragma once
// The analysis options: the "analysis" rows of the option table (OptionTable.h, from
// resources/options/options.json) bound to AnalysisOptions and StepConfig. The config file
// (io/AnalysisConfig), the lookup table's provenance, `--print-config`, `--list-options`
// (docs/config.md is generated from it), the studio's saved settings and its analysis dialog all
// read and write options through this table, so an option added as a row is known everywhere
// and validated the same way everywhere.
//
// Keys are the config file's paths: "contact.on_speed_mps", "rest.min_s", "steps.min_flight_s",
// "phases.major_cost", "analysis.mirror". Step-detector options also have a step key, the name
// per-take overrides use (StepDetection.h: "contact.on_speed_mps", "min_flight_s"). Table I
// cells and per-take overrides are not scalar options; they have their own sections and
// provenance entries ("table_i.walk>run", "take_override.<take>.<step key>").

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/OptionTable.h"

namespace stepgraph {

/// All analysis options, in documentation order (step detector, phases, analysis).
const std::vector<OptionSpec>& analysisOptionSpecs();
/// By config key, or nullptr.
const OptionSpec* findAnalysisOption(std::string_view key);

/// The option's value as text: numbers in their shortest round-trip form, booleans
/// "true"/"false", choices and names as they are.
std::string analysisOptionValue(const AnalysisOptions& options, const OptionSpec& spec);
/// Every option with its value, in table order.
std::vector<std::pair<std::string, std::string>> analysisOptionValues(
    const AnalysisOptions& options);

/// Sets one option from text. Throws std::invalid_argument "<key>: expected <what>, got '<v>'"
/// (an unknown key lists the known ones). Consistency between options (off >= on thresholds,
/// lower <= upper percentile) is checked by validateAnalysisOptions, not here.
void setAnalysisOption(AnalysisOptions& options, std::string_view key, std::string_view value);

/// The range checks of the table, on values set in code (the config reader and
/// setAnalysisOption check them as they parse): throw std::invalid_argument
/// "<key> must be <range>, got <value>" for the first number outside its range (NaN and
/// infinities included). `section` ("contact.", "classes.", ...) limits the step-detector check
/// to one section (validateContactConfig checks a ContactConfig alone). The consistency
/// between options (off >= on thresholds, ...) is the validate*Config functions' own.
void checkStepConfigRanges(const StepConfig& config, std::string_view section = {});
void checkAnalysisOptionRanges(const AnalysisOptions& options);

/// The provenance parameters of the options: every option by its key, every Table I cell
/// ("table_i.o>t" = "max", "min*") and every per-take override ("take_override.<id>.<key>").
std::map<std::string, std::string> optionsToParameters(const AnalysisOptions& options);
/// The options back from provenance parameters (optionsToParameters' inverse; Table I cells and
/// per-take overrides included). `takeIds` resolves "take_override.<id>.<key>" (take ids may
/// contain dots). Unknown parameters are ignored (a newer table), malformed values throw
/// std::invalid_argument naming the parameter.
AnalysisOptions optionsFromParameters(const std::map<std::string, std::string>& parameters,
                                      const std::vector<std::string>& takeIds = {});

/// The step-detector options as Markdown table rows and the analysis options likewise: the
/// reference section of docs/config.md (`stepgraph analyze --list-options` prints it).
std::string analysisOptionsMarkdown();

}  // namespace stepgraph
