#pragma once
// Command-line flags from the option table (analytics/OptionTable.h,
// resources/options/options.json): a row's flag, help line, unit, range and default become one
// CLI11 option, checked with the table's own parser, so `--help`, the error for a bad value and
// docs/config.md say the same thing and no command writes a range of its own. Numbers read as
// people write them (readableNumber: "in [0.001, 1]", never 300 digits).

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>

#include "stepgraph/analytics/OptionTable.h"
#include "stepgraph/analytics/SynthesisOptionTable.h"

namespace stepgraph::cli {

/// The help line of a row: its help, capitalised, with unit and default ("Half-life of the
/// inertialized seam offsets, s (default 0.1)"). `help` replaces the row's own line when a
/// command says more (which figures a flag applies to).
std::string tableHelp(const OptionSpec& spec, const std::string& help = {});

/// The row's check: its parser (finite, in range, a whole number, one of the choices).
CLI::Validator tableCheck(const OptionSpec& spec);

/// Binds row `key` to `value` under the row's flag. A row with a default sets `value` to it;
/// one without leaves `value` as the caller set it (0: "not given"). `alsoAs` adds another
/// spelling of the flag that a front end kept from before the row ("--bars" beside the row's
/// "--panels" in the studio). Throws std::logic_error for a key the table lacks or a row of
/// another type.
CLI::Option* addTableOption(CLI::App* cmd, std::string_view key, double& value,
                            const std::string& help = {}, const std::string& alsoAs = {});
CLI::Option* addTableOption(CLI::App* cmd, std::string_view key, int& value,
                            const std::string& help = {}, const std::string& alsoAs = {});
/// A choice (or text) row.
CLI::Option* addTableOption(CLI::App* cmd, std::string_view key, std::string& value,
                            const std::string& help = {}, const std::string& alsoAs = {});

/// Every synthesis row with a flag, bound into `settings` (its defaults are the table's):
/// --profile, --clamp, --seam-halflife, --time-scale LO:HI, --stride-scale LO:HI,
/// --no-foot-lock; a row given a flag in resources/options/options.json appears here.
void addSynthesisOptions(CLI::App* cmd, SynthesisSettings& settings);

}  // namespace stepgraph::cli
