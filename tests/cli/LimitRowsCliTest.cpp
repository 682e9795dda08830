// The input limits as rows of the option table, end to end: a file over a limit is refused with
// an error naming the file and the limit; the config file's "limits" section sets them; the
// command line's --limit wins over the config; --print-config shows the limits in force.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRun.h"
#include "TestData.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;
using test::runCli;

fs::path fixtureBvh() {
  return test::sourceDir() / "tests" / "data" / "bvh" / "mixed_orders.bvh";
}

fs::path writeConfig(const fs::path& dir, const std::string& limits) {
  const fs::path path = dir / "limits.json";
  std::ofstream(path) << "{\"schema\": \"stepgraph.config/1\", \"limits\": " << limits << "}\n";
  return path;
}

TEST(LimitRows, AFileOverALimitIsRefusedNamingTheFileAndTheLimit) {
  const std::string file = fixtureBvh().string();
  const auto size = fs::file_size(fixtureBvh());
  auto r = runCli({"inspect", "--limit", "file_bytes=" + std::to_string(size - 1), file});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is " + std::to_string(size) + " bytes, more than an input may be"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(limit file_bytes = " + std::to_string(size - 1) +
                       " bytes; raise it with --limit file_bytes=N)"),
            std::string::npos)
      << r.err;
  // The row's range: a limit of 0 or a fraction is a usage error naming the key.
  r = runCli({"inspect", "--limit", "file_bytes=0", file});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("limit file_bytes"), std::string::npos) << r.err;
}

TEST(LimitRows, TheConfigSetsTheLimitsAndTheFlagWins) {
  const fs::path dir = test::tempDir();
  const std::string file = fixtureBvh().string();  // 3 frames
  const fs::path config = writeConfig(dir, "{\"frames\": 2}");
  auto r = runCli({"inspect", "--config", config.string(), file});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(limit frames = 2 frames; raise it with --limit frames=N)"),
            std::string::npos)
      << r.err;
  // --limit wins over the config, wherever it stands.
  r = runCli({"inspect", "--config", config.string(), "--limit", "frames=3", file});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runCli({"--limit", "frames=3", "inspect", "--config", config.string(), file});
  EXPECT_EQ(r.exitCode, 0) << r.err;

  // --print-config shows the limits in force: the config's, under the flag's.
  r = runCli({"analyze", "--print-config", "--config", config.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  nlohmann::json printed = nlohmann::json::parse(r.out);
  EXPECT_EQ(printed["limits"]["frames"], 2);
  EXPECT_EQ(printed["limits"]["joints"], 10000);
  r = runCli({"analyze", "--print-config", "--config", config.string(), "--limit", "frames=7",
              "--limit", "motion_bytes=1G"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  printed = nlohmann::json::parse(r.out);
  EXPECT_EQ(printed["limits"]["frames"], 7);
  EXPECT_EQ(printed["limits"]["motion_bytes"], 1073741824);

  // Sizes as --limit writes them; a bad key or value names its path in the config.
  ASSERT_LT(fs::file_size(fixtureBvh()), 1024u);
  r = runCli({"inspect", "--config", writeConfig(dir, "{\"file_bytes\": \"1K\"}").string(), file});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runCli(
      {"inspect", "--config", writeConfig(dir, "{\"file_bytes\": \"0.5K\"}").string(), file});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("(limit file_bytes = 512 bytes;"), std::string::npos) << r.err;
  r = runCli({"inspect", "--config", writeConfig(dir, "{\"frames\": -1}").string(), file});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("limits.frames: limit frames: expected a positive whole number"),
            std::string::npos)
      << r.err;
  r = runCli({"inspect", "--config", writeConfig(dir, "{\"nosuch\": 1}").string(), file});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("limits.nosuch: unknown limit 'nosuch'"), std::string::npos) << r.err;
  r = runCli({"inspect", "--config", writeConfig(dir, "[1]").string(), file});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("limits: expected an object"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace stepgraph
