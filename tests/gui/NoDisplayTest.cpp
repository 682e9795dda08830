// Without an X display Debian's VTK segfaults in Render(); every entry point must refuse first,
// with a message that says how to run headless, and the CLI must exit with code 2.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "CliRun.h"
#include "GuiScenes.h"
#include "TestData.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/views/Display.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SkeletonView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {
namespace {

namespace fs = std::filesystem;

/// Unsets DISPLAY for the scope of a test and puts it back.
class NoDisplay {
 public:
  NoDisplay() {
    const char* d = std::getenv("DISPLAY");
    if (d) saved_ = d, had_ = true;
    ::unsetenv("DISPLAY");
  }
  ~NoDisplay() {
    if (had_) ::setenv("DISPLAY", saved_.c_str(), 1);
  }

 private:
  std::string saved_;
  bool had_ = false;
};

test::CliResult runWithoutDisplay(const std::string& arguments) {
  return test::runShell("env -u DISPLAY " + test::shellQuote(STEPGRAPH_CLI_PATH) + " " + arguments);
}

TEST(NoDisplay, EntryPointsThrowWithTheRecipe) {
  NoDisplay guard;
  std::string why;
  EXPECT_FALSE(displayAvailable(&why));
  EXPECT_NE(why.find("xvfb-run"), std::string::npos);
  VelocityBandView view;
  view.setGraph(test::sampleWalkRunGraph());
  const fs::path out = test::tempDir() / "never.png";
  try {
    exportPng(view, out, ExportOptions{});
    FAIL() << "expected DisplayUnavailableError";
  } catch (const DisplayUnavailableError& e) {
    EXPECT_NE(std::string(e.what()).find("DISPLAY is not set"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THROW(exportVector(view, test::tempDir() / "never.svg", ExportOptions{}),
               DisplayUnavailableError);
  EXPECT_THROW(view.render(), DisplayUnavailableError);
  EXPECT_THROW(renderImage(view, ExportOptions{}), DisplayUnavailableError);
}

TEST(NoDisplay, CliExitsWithCode2AndSaysWhy) {
  const fs::path dir = test::tempDir();
  // A valid table (render reads its inputs before it needs a display), so nothing but the
  // display can be the reason for the refusal.
  io::writeLookupTable(test::sampleTable({test::sampleWalkRunGraph()}), dir / "lookup.json");
  for (const std::string& form :
       {std::string("render bars --table '") + dir.string() + "' --from walk --to run --out '" +
            (dir / "bars.png").string() + "'",
        std::string("render bands --table '") + (dir / "lookup.json").string() +
            "' --from walk --to run --out '" + (dir / "bands.svg").string() + "'",
        std::string("render skeleton '") +
            (test::sourceDir() / "tests/data/bvh/mixed_orders.bvh").string() +
            "' --frame 10 --out '" + (dir / "skeleton.png").string() + "'"}) {
    const test::CliResult run = runWithoutDisplay(form);
    EXPECT_EQ(run.exitCode, 2) << form << "\n" << run.out;
    EXPECT_NE(run.out.find("DISPLAY is not set"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("xvfb-run"), std::string::npos) << run.out;
  }
  for (const char* f : {"bars.png", "bands.svg", "skeleton.png"}) EXPECT_FALSE(fs::exists(dir / f));
}

}  // namespace
}  // namespace stepgraph::views
