#pragma once
// The render command line: `bars`, `bands` and `skeleton` (RenderCommand.cpp).

#include <CLI/CLI.hpp>

namespace stepgraph::cli {

/// Adds `render` with its three forms to a `stepgraph`-like app (how `stepgraph render` runs).
void addRenderCommand(CLI::App& app, int& exitCode);
/// Adds `bars`, `bands` and `skeleton` to `render`; each sets `exitCode` when it runs
/// (0 written, 1 a data error, 2 a usage error or no X display).
void addRenderForms(CLI::App& render, int& exitCode);

}  // namespace stepgraph::cli
