// stepgraph synth (placeholder until its issue lands)
#include <iostream>

#include "Commands.h"

namespace stepgraph::cli {

void addSynthCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("synth", "(synth: not built yet)");
  cmd->callback([&exitCode] {
    std::cerr << "stepgraph synth: not available in this build\n";
    exitCode = 2;
  });
}

}  // namespace stepgraph::cli
