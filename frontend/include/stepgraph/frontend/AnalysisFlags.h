#pragma once
// The analysis flags every command that analyses takes (analyze, evaluate, annotate check,
// inspect --contacts, render skeleton): --config, --no-mirror and --no-resample, bound to the
// command line once and read into AnalysisOptions once, in one order (the defaults, then the
// config file, then the flags), so that no command reads them its own way.

#include <CLI/CLI.hpp>
#include <string>

#include "stepgraph/analytics/Analysis.h"

namespace stepgraph::cli {

struct AnalysisFlags {
  std::string config;  ///< --config: an analysis config file (docs/config.md), or empty
  bool noMirror = false;
  bool noResample = false;
};

/// Which of the flags a command offers (a single file's contacts have no mirrored copy).
enum AnalysisFlag : unsigned {
  kConfigFlag = 1u,
  kNoMirrorFlag = 2u,
  kNoResampleFlag = 4u,
  kAllAnalysisFlags = 7u,
};

/// Adds the flags to `cmd`, bound to `flags`. `context` ends each help text ("; with
/// --contacts"), empty for a command that always analyses.
void addAnalysisFlags(CLI::App* cmd, AnalysisFlags& flags, unsigned which = kAllAnalysisFlags,
                      const std::string& context = {});

/// The options the flags give: `base`, then the config file, then the flags. Throws
/// io::ParseError naming the config file, its line or key, and what was expected.
AnalysisOptions analysisOptionsFrom(const AnalysisFlags& flags,
                                    const AnalysisOptions& base = AnalysisOptions{});

/// The same, reporting a config error as "stepgraph COMMAND: config: ..." on stderr: false
/// then (the command exits 2, a usage error).
bool readAnalysisFlags(const char* command, const AnalysisFlags& flags, AnalysisOptions& options);

}  // namespace stepgraph::cli
