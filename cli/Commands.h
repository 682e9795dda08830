#pragma once
// Each subcommand registers itself on the CLI11 app and sets `exitCode` when it runs.
// Exit codes: 0 success, 1 a data or validation error, 2 a usage error.

#include <CLI/CLI.hpp>

namespace stepgraph::cli {

void addInspectCommand(CLI::App& app, int& exitCode);
void addAnalyzeCommand(CLI::App& app, int& exitCode);
void addSynthCommand(CLI::App& app, int& exitCode);
void addRenderCommand(CLI::App& app, int& exitCode);
void addEvaluateCommand(CLI::App& app, int& exitCode);
void addAnnotateCommand(CLI::App& app, int& exitCode);

}  // namespace stepgraph::cli
