// stepgraph-render: the figures of `stepgraph render`, in an executable of their own so that the
// core `stepgraph` links no VTK.
//
//   stepgraph-render bars|bands|skeleton ARGS...       run directly
//   stepgraph-render render bars|bands|skeleton ARGS... how `stepgraph render` runs it (exec,
//                                                       with stepgraph's own argv[0])
//
// In the second form the command line is parsed as the subcommand of a `stepgraph` app, so
// --help, usage errors and exit codes are exactly those `stepgraph render` always had.
#include <string>
#include <string_view>

#include "RenderCommand.h"
#include "stepgraph/frontend/FrontEnd.h"

int main(int argc, char** argv) {
  const bool asStepgraphRender = argc >= 2 && std::string_view(argv[1]) == "render";
  int exitCode = 0;
  CLI::App app{asStepgraphRender ? stepgraph::cli::kStepgraphDescription
                                 : stepgraph::cli::kRenderDescription};
  app.require_subcommand(1);
  stepgraph::cli::addLimitOptions(app);
  if (asStepgraphRender) {
    app.set_version_flag("--version", std::string("stepgraph ") + STEPGRAPH_VERSION);
    stepgraph::cli::addRenderCommand(app, exitCode);
  } else {
    app.set_version_flag("--version", std::string("stepgraph-render ") + STEPGRAPH_VERSION);
    stepgraph::cli::addRenderForms(app, exitCode);
  }
  return stepgraph::cli::parseAndRun(app, argc, argv, exitCode);
}
