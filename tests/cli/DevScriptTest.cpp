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

using test::runShell;

TEST(DevScript, RunWithoutTheDataExitsWithTwoAndSaysWhatItNeeds) {
  const std::string dev = test::shellQuote((test::sourceDir() / "dev").string());
  const std::string missing = (test::tempDir() / "no-such-corpus").string();
  for (const std::string& form :
       {"STEPGRAPH_DATA=" + test::shellQuote(missing) + " " + dev + " run",
        dev + " run --data " + test::shellQuote(missing)}) {
    SCOPED_TRACE(form);
    const test::CliResult r = runShell(form);
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_NE(r.out.find(missing + "/MANIFEST.tsv not found"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("STEPGRAPH_DATA=DIR"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--data DIR"), std::string::npos) << r.out;
    // It stopped before building: no cmake or ninja output.
    EXPECT_EQ(r.out.find("ninja"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace stepgraph
