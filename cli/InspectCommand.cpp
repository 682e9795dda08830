// stepgraph inspect (placeholder until its issue lands)
#include <iostream>

#include "Commands.h"

namespace stepgraph::cli {

void addInspectCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("inspect", "(inspect: not built yet)");
  cmd->callback([&exitCode] {
    std::cerr << "stepgraph inspect: not available in this build\n";
    exitCode = 2;
  });
}

}  // namespace stepgraph::cli
