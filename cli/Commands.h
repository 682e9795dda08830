#pragma once
// Each subcommand registers itself on the CLI11 app and sets `exitCode` when it runs.
// Exit codes: 0 success, 1 a data or validation error, 2 a usage error.

#include <CLI/CLI.hpp>
#include <string>

namespace stepgraph::cli {

/// The input (or output) a command is working on, named by main's last-resort handler if an
/// exception escapes the command's own error handling. Set it from the main thread.
void setCurrentFile(std::string file);

/// Numeric option checks that, unlike CLI::PositiveNumber and CLI::Range, refuse NaN and
/// infinity (every comparison with NaN is false, so those validators let it through).
/// `minOpen`: the minimum itself is refused (a positive number: finiteNumber(0, max, true)).
CLI::Validator finiteNumber(double min, double max, bool minOpen = false);

void addInspectCommand(CLI::App& app, int& exitCode);
void addAnalyzeCommand(CLI::App& app, int& exitCode);
void addSynthCommand(CLI::App& app, int& exitCode);
void addRenderCommand(CLI::App& app, int& exitCode);
void addEvaluateCommand(CLI::App& app, int& exitCode);

}  // namespace stepgraph::cli
