#pragma once
// What `stepgraph` and the renderer it runs for `stepgraph render` (stepgraph-render,
// gui/render/) share, so that a render command line reads the same whichever executable parses
// it: the descriptions --help prints and the exit code of a command line CLI11 rejects.

#include <CLI/CLI.hpp>

namespace stepgraph::cli {

inline constexpr const char* kStepgraphDescription =
    "stepgraph: step-based analysis and synthesis of locomotion transitions";
inline constexpr const char* kRenderDescription =
    "Render figures (PNG, SVG, PDF) and skeleton frames";

/// Parses the command line, which runs the chosen subcommand's callback, and returns the exit
/// code: the callback's `exitCode`, 0 after --help or --version, 2 for a usage error.
inline int parseAndRun(CLI::App& app, int argc, char** argv, const int& exitCode) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 returns 0 for --help/--version and non-zero for usage errors; we map all usage
    // errors to 2 so scripts can tell them from data errors (1).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exitCode;
}

}  // namespace stepgraph::cli
