#pragma once
// The synthesis options: the "synthesis" rows of the option table (OptionTable.h, from
// resources/options/options.json) bound to SynthesisOptions and SynthesisRequest (the profile and
// --clamp are the request's). `stepgraph synth` binds its flags through them
// (frontend/TableOptions.h) and validateSynthesisOptions checks their ranges, so a range is
// written once, in the table.

#include <string>
#include <string_view>

#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisRequest.h"

namespace stepgraph {

/// What the synthesis rows set: the options and the request's profile and clamp.
struct SynthesisSettings {
  SynthesisOptions options;
  SynthesisRequest request;
};

/// Sets one synthesis option from text. Throws std::invalid_argument "<key>: expected <what>,
/// got '<text>'" (out of range, not a number, no such key).
void setSynthesisOption(SynthesisSettings& settings, std::string_view key, std::string_view value);
/// The option's value as text (numbers in their shortest round-trip form).
std::string synthesisOptionValue(const SynthesisSettings& settings, std::string_view key);
/// The table's range checks on options set in code: throws std::invalid_argument "<key> must be
/// <range>, got <value>" for the first out of range.
void checkSynthesisOptionRanges(const SynthesisOptions& options);

}  // namespace stepgraph
