// stepgraph: command-line front end. Subcommands live in their own files (Commands.h).
#include <iostream>

#include "Commands.h"

int main(int argc, char** argv) {
  CLI::App app{"stepgraph: step-based analysis and synthesis of locomotion transitions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("stepgraph ") + STEPGRAPH_VERSION);
  int exitCode = 0;
  stepgraph::cli::addInspectCommand(app, exitCode);
  stepgraph::cli::addAnalyzeCommand(app, exitCode);
  stepgraph::cli::addSynthCommand(app, exitCode);
  stepgraph::cli::addRenderCommand(app, exitCode);
  stepgraph::cli::addEvaluateCommand(app, exitCode);
  stepgraph::cli::addAnnotateCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 returns 0 for --help/--version and non-zero for usage errors; we map all usage
    // errors to 2 so scripts can tell them from data errors (1).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exitCode;
}
