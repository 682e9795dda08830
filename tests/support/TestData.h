#pragma once
// Where tests find data: the shared real takes (../shared/mocap, never copied into the repo for
// Bandai files) and the repository's own resources.

#include <filesystem>
#include <string>
#include <vector>

namespace stepgraph::test {

/// Folder of the shared real takes, from STEPGRAPH_MOCAP_DIR or the configure-time default.
/// Empty when absent.
std::filesystem::path mocapDir();
/// The repository root (resources/, tests/data/ below it).
std::filesystem::path sourceDir();
/// A fresh, empty temporary folder unique to the calling test.
std::filesystem::path tempDir();

/// One row of ../shared/mocap/MANIFEST.tsv that is a take (not `skeleton` or `doc`).
struct ManifestTake {
  std::string file;
  std::string subject;
  std::string actions;
  double frameTimeS = 0.0;
  int frames = 0;
};
std::vector<ManifestTake> manifestTakes();

}  // namespace stepgraph::test

/// Skips the current test, with a message, when the shared takes are absent.
#define STEPGRAPH_REQUIRE_MOCAP()                                               \
  do {                                                                          \
    if (::stepgraph::test::mocapDir().empty())                                  \
      GTEST_SKIP() << "shared real takes not found (../shared/mocap or "        \
                      "STEPGRAPH_MOCAP_DIR): skipping a test on real captures"; \
  } while (0)
