// `stepgraph render` runs the separate renderer (stepgraph-render) so that the core CLI links
// no VTK: the renderer gets every argument untouched, its exit code is the command's, and a
// missing renderer is a usage error (2) that says where it was looked for.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "CliRun.h"
#include "TestData.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;
using test::runCli;

/// Sets an environment variable for the scope of a test (the CLI inherits it) and restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) saved_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (saved_) {
      ::setenv(name_, saved_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> saved_;
};

TEST(RenderLauncher, CoreCliLinksNoVtk) {
  const test::CliResult ldd = test::runProgram("ldd", {test::cliPath()});
  ASSERT_EQ(ldd.exitCode, 0) << ldd.err;
  EXPECT_NE(ldd.out.find("libc.so"), std::string::npos) << ldd.out;
  EXPECT_EQ(ldd.out.find("vtk"), std::string::npos) << "the core CLI links VTK:\n" << ldd.out;
}

TEST(RenderLauncher, HelpStillListsRender) {
  const test::CliResult r = runCli({"--help"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("render"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(
                "Render figures (PNG, TIFF, SVG, PDF, EPS), multi-panel grids and skeleton frames"),
            std::string::npos)
      << r.out;
}

TEST(RenderLauncher, HandsEveryArgumentAndTheExitCodeThrough) {
  const fs::path dir = test::tempDir();
  const fs::path renderer = dir / "fake-renderer";
  {
    std::ofstream script(renderer);
    script << "#!/bin/sh\nprintf '[%s]' \"$@\"\necho to-stderr >&2\nexit 3\n";
  }
  fs::permissions(renderer, fs::perms::owner_all);
  ScopedEnv env("STEPGRAPH_RENDER", renderer.string());
  const test::CliResult r = runCli({"render", "bars", "--help", "two words", "--out", ""});
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.out, "[render][bars][--help][two words][--out][]");
  EXPECT_EQ(r.err, "to-stderr\n");
}

TEST(RenderLauncher, MissingRendererIsAUsageErrorThatSaysWhereItLooked) {
  const fs::path missing = test::tempDir() / "no-such-renderer";
  ScopedEnv env("STEPGRAPH_RENDER", missing.string());
  const test::CliResult r = runCli({"render", "bars", "--help"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("STEPGRAPH_RENDER"), std::string::npos) << r.err;
}

TEST(RenderLauncher, FindsTheRendererBesideItself) {
  const test::CliResult r = runCli({"render", "--help"});
#ifdef STEPGRAPH_HAVE_RENDERER
  // The renderer parsed the command line as `stepgraph render`, under stepgraph's own name.
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("Usage: stepgraph render [OPTIONS] SUBCOMMAND"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skeleton"), std::string::npos) << r.out;
#else
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("this build has no VTK views"), std::string::npos) << r.err;
#endif
}

}  // namespace
}  // namespace stepgraph
