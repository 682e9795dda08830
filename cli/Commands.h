#pragma once
// Each subcommand registers itself on the CLI11 app and sets `exitCode` when it runs.
// Exit codes: 0 success, 1 a data or validation error, 2 a usage error.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "stepgraph/frontend/AnalysisFlags.h"
#include "stepgraph/frontend/FrontEnd.h"  // setCurrentFile, finiteNumber
#include "stepgraph/frontend/TableOptions.h"

namespace stepgraph::cli {

void addInspectCommand(CLI::App& app, int& exitCode);
void addAnalyzeCommand(CLI::App& app, int& exitCode);
void addMergeCommand(CLI::App& app, int& exitCode);
void addSynthCommand(CLI::App& app, int& exitCode);
void addMeasureCommand(CLI::App& app, int& exitCode);
void addEvaluateCommand(CLI::App& app, int& exitCode);
void addAnnotateCommand(CLI::App& app, int& exitCode);

/// `render` in --help; the command itself is the separate stepgraph-render (gui/render/).
void addRenderLauncher(CLI::App& app, int& exitCode);
/// Replaces this process with `stepgraph-render render ARGS...` (argv[0] kept, so its help and
/// errors name `stepgraph` as before). Returns only when that fails: 2, with a message.
int runRenderer(const char* argv0, const std::vector<std::string>& renderArgs);

}  // namespace stepgraph::cli
