// stepgraph render (placeholder until its issue lands)
#include <iostream>

#include "Commands.h"

namespace stepgraph::cli {

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("render", "(render: not built yet)");
  cmd->callback([&exitCode] {
    std::cerr << "stepgraph render: not available in this build\n";
    exitCode = 2;
  });
}

}  // namespace stepgraph::cli
