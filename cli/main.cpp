// stepgraph: command-line front end. Subcommands live in their own files (Commands.h); what
// the front end shares with stepgraph-render (limits, the last-resort handler) is FrontEnd.h.
#include <string_view>

#include "Commands.h"
#include "stepgraph/frontend/FrontEnd.h"
#include "stepgraph/io/Memory.h"

int main(int argc, char** argv) {
  stepgraph::io::keepFreedMemory();
  // `render` belongs to another executable (RenderLauncher.cpp): hand it every argument before
  // CLI11 sees any, --help included, so the renderer parses exactly what it was given.
  if (argc >= 2 && std::string_view(argv[1]) == "render") {
    return stepgraph::cli::runRenderer(argv[0], {argv + 2, argv + argc});
  }
  CLI::App app{stepgraph::cli::kStepgraphDescription};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("stepgraph ") + STEPGRAPH_VERSION);
  stepgraph::cli::addLimitOptions(app);
  int exitCode = 0;
  stepgraph::cli::addInspectCommand(app, exitCode);
  stepgraph::cli::addAnalyzeCommand(app, exitCode);
  stepgraph::cli::addSynthCommand(app, exitCode);
  stepgraph::cli::addMeasureCommand(app, exitCode);
  stepgraph::cli::addRenderLauncher(app, exitCode);
  stepgraph::cli::addEvaluateCommand(app, exitCode);
  stepgraph::cli::addAnnotateCommand(app, exitCode);
  stepgraph::cli::addMergeCommand(app, exitCode);
  return stepgraph::cli::parseAndRun(app, argc, argv, exitCode);
}
