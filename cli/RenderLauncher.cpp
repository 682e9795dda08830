// stepgraph render: runs the renderer, stepgraph-render (gui/render/), in place of this process.
// Rendering lives in its own executable so that the core CLI links no VTK: VTK's fifty shared
// libraries cost every inspect, analyze, synth and evaluate about 0.09 s of start-up.
//
// The renderer is looked for beside this executable (/proc/self/exe), or wherever
// STEPGRAPH_RENDER names. It is exec'd, not spawned, so its output, exit code and signals are
// the command's own, byte for byte what `stepgraph render` printed when it rendered itself.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "Commands.h"
#include "stepgraph/frontend/FrontEnd.h"

namespace stepgraph::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kRendererName = "stepgraph-render";
constexpr const char* kRendererVariable = "STEPGRAPH_RENDER";

struct RendererLocation {
  fs::path path;
  std::string origin;  ///< how it was chosen, for the error message
};

/// STEPGRAPH_RENDER if set, else stepgraph-render in the folder of this very executable
/// (not of argv[0], which may be a bare name found on PATH or a symlink elsewhere).
RendererLocation locateRenderer() {
  if (const char* chosen = std::getenv(kRendererVariable); chosen && *chosen) {
    return {chosen, std::string("from ") + kRendererVariable};
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {kRendererName, "beside stepgraph, which cannot find itself: " + ec.message()};
  return {self.parent_path() / kRendererName, "beside " + self.string()};
}

}  // namespace

int runRenderer(const char* argv0, const std::vector<std::string>& renderArgs) {
#ifndef STEPGRAPH_HAVE_RENDERER
  if (const char* chosen = std::getenv(kRendererVariable); !chosen || !*chosen) {
    std::cerr << "stepgraph render: this build has no VTK views (configure with "
                 "-DSTEPGRAPH_BUILD_GUI=ON)\n";
    return 2;
  }
#endif
  const RendererLocation renderer = locateRenderer();
  if (::access(renderer.path.c_str(), X_OK) != 0) {
    std::cerr << "stepgraph render: the renderer is missing: no executable "
              << renderer.path.string() << " (" << renderer.origin << "). " << kRendererName
              << " is built with the VTK views (-DSTEPGRAPH_BUILD_GUI=ON); set "
              << kRendererVariable << "=PATH to run another one\n";
    return 2;
  }
  // The renderer parses `ARGV0 render ARGS...` as stepgraph did, so usage lines and errors
  // still say `stepgraph render`.
  std::vector<std::string> args{argv0, "render"};
  args.insert(args.end(), renderArgs.begin(), renderArgs.end());
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(renderer.path.c_str(), argv.data());
  const int error = errno;  // execv returns only on failure
  std::cerr << "stepgraph render: cannot run " << renderer.path.string() << " (" << renderer.origin
            << "): " << std::strerror(error) << "\n";
  return 2;
}

void addRenderLauncher(CLI::App& app, int& exitCode) {
  // Listed in --help only: main() hands `stepgraph render ...` to runRenderer before parsing.
  // Should CLI11 still get here, pass on whatever followed `render`.
  auto* render = app.add_subcommand("render", kRenderDescription);
  render->prefix_command();
  render->allow_extras();
  render->callback([render, &app, &exitCode] {
    exitCode = runRenderer(app.get_name().c_str(), render->remaining());
  });
}

}  // namespace stepgraph::cli
