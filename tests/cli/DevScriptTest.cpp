// The README's main command, `./dev run`, where the shared real takes are absent: it must stop
// before building anything, with exit code 2 and a message that says what data it needs and
// how to point it at a folder.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "CliRun.h"
#include "TestData.h"

namespace stepgraph {
namespace {

struct ShellRun {
  int exitCode = -1;
  std::string output;
};

ShellRun runShell(const std::string& command) {
  ShellRun r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(DevScript, RunWithoutTheDataExitsWithTwoAndSaysWhatItNeeds) {
  const std::string dev = test::shellQuote((test::sourceDir() / "dev").string());
  const std::string missing = (test::tempDir() / "no-such-corpus").string();
  for (const std::string& form :
       {"STEPGRAPH_DATA=" + test::shellQuote(missing) + " " + dev + " run",
        dev + " run --data " + test::shellQuote(missing)}) {
    SCOPED_TRACE(form);
    const ShellRun r = runShell(form);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(missing + "/MANIFEST.tsv not found"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("STEPGRAPH_DATA=DIR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--data DIR"), std::string::npos) << r.output;
    // It stopped before building: no cmake or ninja output.
    EXPECT_EQ(r.output.find("ninja"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace stepgraph
