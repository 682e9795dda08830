#pragma once
// Where tests find data: the shared real takes (../shared/mocap, never copied into the
// repository) and the repository's own files (tests/data, resources/config); and the few file
// helpers every suite needs (readText, writeText). CliRun.h runs the executables.

#include <filesystem>
#include <string>
#include <vector>

namespace stepgraph::test {

/// Folder of the shared real takes, from STEPGRAPH_DATA or the configure-time default.
/// Empty when absent.
std::filesystem::path mocapDir();
/// Folder of the shared C3D lab captures (../shared/c3d, never copied into the repository):
/// STEPGRAPH_C3D_DATA, else the c3d folder beside the shared takes (STEPGRAPH_DATA or the
/// configure-time default). Empty when absent (no MANIFEST.tsv there).
std::filesystem::path c3dDir();
/// The message a C3D real-data test gives when ../shared/c3d is absent.
std::string missingC3dMessage();

/// The repository root (resources/, tests/data/ below it).
std::filesystem::path sourceDir();
/// A fresh, empty temporary folder unique to the calling test.
std::filesystem::path tempDir();

/// A file's bytes ("" when it cannot be read: the assertion on the content then says so).
std::string readText(const std::filesystem::path& path);
/// Writes `text` to `path` as it is (no atomic writer: a test's own fixture).
void writeText(const std::filesystem::path& path, const std::string& text);

/// One row of ../shared/mocap/MANIFEST.tsv that is a take (not `skeleton` or `doc`), as the
/// product reads it (io::parseManifest), with the corpus' `frames` column beside it.
struct ManifestTake {
  std::string file;
  std::string subject;
  std::string actions;
  double frameTimeS = 0.0;
  int frames = 0;
};
std::vector<ManifestTake> manifestTakes();

/// Whether a missing shared corpus is an error rather than a reason to skip: set by CI
/// (.ci/run exports STEPGRAPH_REQUIRE_DATA=1), where ../shared/mocap is always present, so a
/// real-data test can never pass there by skipping.
bool dataRequired();

/// The message a real-data test gives when the shared takes are absent.
std::string missingDataMessage();

}  // namespace stepgraph::test

/// Skips the current test, with a message, when the shared takes are absent; fails it instead
/// where the data is required (dataRequired()).
#define STEPGRAPH_REQUIRE_MOCAP()                                                               \
  do {                                                                                          \
    if (::stepgraph::test::mocapDir().empty()) {                                                \
      if (::stepgraph::test::dataRequired()) FAIL() << ::stepgraph::test::missingDataMessage(); \
      GTEST_SKIP() << ::stepgraph::test::missingDataMessage();                                  \
    }                                                                                           \
  } while (0)

/// Skips the current test, with a message, when the shared C3D files are absent; fails it
/// instead where the data is required (dataRequired(), as CI sets it).
#define STEPGRAPH_REQUIRE_C3D()                                                                \
  do {                                                                                         \
    if (::stepgraph::test::c3dDir().empty()) {                                                 \
      if (::stepgraph::test::dataRequired()) FAIL() << ::stepgraph::test::missingC3dMessage(); \
      GTEST_SKIP() << ::stepgraph::test::missingC3dMessage();                                  \
    }                                                                                          \
  } while (0)
