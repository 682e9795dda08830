#include "TestData.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace stepgraph::test {

std::filesystem::path mocapDir() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  std::filesystem::path dir = (env && *env) ? env : STEPGRAPH_DEFAULT_MOCAP_DIR;
  if (!std::filesystem::exists(dir / "MANIFEST.tsv")) return {};
  return dir;
}

bool dataRequired() {
  const char* env = std::getenv("STEPGRAPH_REQUIRE_DATA");
  return env && *env && std::string(env) != "0";
}

std::string missingDataMessage() {
  const char* env = std::getenv("STEPGRAPH_DATA");
  const std::string where = (env && *env) ? env : STEPGRAPH_DEFAULT_MOCAP_DIR;
  return "shared real takes not found: no MANIFEST.tsv in " + where +
         " (set STEPGRAPH_DATA=DIR to the folder of ../shared/mocap)" +
         (dataRequired() ? "; STEPGRAPH_REQUIRE_DATA is set, so this is a failure"
                         : ": skipping a test on real captures");
}

std::filesystem::path sourceDir() {
  const char* env = std::getenv("STEPGRAPH_SOURCE_DIR");
  return (env && *env) ? env : STEPGRAPH_DEFAULT_SOURCE_DIR;
}

std::filesystem::path tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const auto dir = std::filesystem::temp_directory_path() /
                   ("stepgraph-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<ManifestTake> manifestTakes() {
  std::vector<ManifestTake> takes;
  const auto dir = mocapDir();
  if (dir.empty()) return takes;
  std::ifstream in(dir / "MANIFEST.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t')) cols.push_back(col);
    if (cols.size() < 9 || cols[6] == "skeleton" || cols[6] == "doc") continue;
    takes.push_back(
        {cols[0], cols[5], cols[6], std::atof(cols[7].c_str()), std::atoi(cols[8].c_str())});
  }
  return takes;
}

}  // namespace stepgraph::test
