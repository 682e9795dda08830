// stepgraph evaluate (placeholder until its issue lands)
#include <iostream>

#include "Commands.h"

namespace stepgraph::cli {

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("evaluate", "(evaluate: not built yet)");
  cmd->callback([&exitCode] {
    std::cerr << "stepgraph evaluate: not available in this build\n";
    exitCode = 2;
  });
}

}  // namespace stepgraph::cli
