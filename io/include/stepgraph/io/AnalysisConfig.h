#pragma once
// The analysis config file (JSON, schema "stepgraph.config/1"): contact and classification
// thresholds, foot joint names, Table I overrides, phase segmentation, analysis options and
// per-take overrides. Every section and key is optional; absent values keep their defaults.
// Format and example: docs/config.md, resources/config/default.json.

#include <filesystem>
#include <string>
#include <string_view>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

inline constexpr const char* kConfigSchema = "stepgraph.config/1";

/// Applies the config text on top of `base`. Throws ParseError naming the file, the line
/// (syntax errors) or the key path ("contact.on_speed_mps") and what was expected; unknown
/// keys are errors (a typo must not silently leave a default in place).
AnalysisOptions analysisConfigFromJson(std::string_view text, const std::string& displayName,
                                       const AnalysisOptions& base);
AnalysisOptions readAnalysisConfig(const std::filesystem::path& path, const AnalysisOptions& base);
/// On top of the built-in defaults.
AnalysisOptions analysisConfigFromJson(std::string_view text, const std::string& displayName);
AnalysisOptions readAnalysisConfig(const std::filesystem::path& path);
/// Same, applied to `options` in place.
void readAnalysisConfigInto(const std::filesystem::path& path, AnalysisOptions& options);

/// The config file that reproduces `options` (every key, so it doubles as documentation of the
/// defaults: resources/config/default.json is defaultConfigJson(AnalysisOptions{})).
std::string analysisConfigToJson(const AnalysisOptions& options);

}  // namespace stepgraph::io
