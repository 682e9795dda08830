// stepgraph analyze (placeholder until its issue lands)
#include <iostream>

#include "Commands.h"

namespace stepgraph::cli {

void addAnalyzeCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("analyze", "(analyze: not built yet)");
  cmd->callback([&exitCode] {
    std::cerr << "stepgraph analyze: not available in this build\n";
    exitCode = 2;
  });
}

}  // namespace stepgraph::cli
