// The project's data rule: no file of ../shared/mocap or ../shared/c3d is committed into the
// repository, and no capture file over 20 KB either (the small constructed files of tests/data
// stay). Checked on what git tracks, so a copy sitting untracked in a build folder does not
// count.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "CliRun.h"
#include "TestData.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;

// Tracked files, relative to the source tree; nullopt-like empty + ok=false when git fails.
bool trackedFiles(const fs::path& root, std::vector<std::string>& out) {
  const test::CliResult git = test::runProgram("git", {"-C", root.string(), "ls-files", "-z"});
  if (git.exitCode != 0) return false;
  const std::string& all = git.out;
  size_t start = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i] == '\0') {
      out.push_back(all.substr(start, i - start));
      start = i + 1;
    }
  }
  return !out.empty();
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RepositoryData, HoldsNoSharedCaptureFileAndNoLargeCapture) {
  std::vector<std::string> files;
  if (!fs::exists(test::sourceDir() / ".git") || !trackedFiles(test::sourceDir(), files)) {
    GTEST_SKIP() << "not a git checkout: nothing to check";
  }
  for (const std::string& f : files) {
    const fs::path path = test::sourceDir() / f;
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".bvh" || ext == ".amc" || ext == ".asf" || ext == ".c3d") {
      std::error_code ec;
      EXPECT_LE(fs::file_size(path, ec), 20u * 1024u) << f << ": a capture file over 20 KB";
    }
  }

  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_C3D();
  // Byte-identical copies of a file of ../shared/mocap or ../shared/c3d: sizes first, then
  // contents.
  std::multimap<std::uintmax_t, fs::path> shared;
  for (const fs::path& dir : {test::mocapDir(), test::c3dDir()}) {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (entry.is_regular_file()) shared.emplace(entry.file_size(), entry.path());
    }
  }
  int checked = 0;
  for (const std::string& f : files) {
    const fs::path path = test::sourceDir() / f;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;
    const auto size = fs::file_size(path, ec);
    const auto range = shared.equal_range(size);
    if (range.first == range.second) continue;
    const std::string mine = readBytes(path);
    for (auto it = range.first; it != range.second; ++it) {
      EXPECT_NE(mine, readBytes(it->second))
          << f << " is a copy of " << it->second << ": no shared capture file is committed";
      ++checked;
    }
  }
  SUCCEED() << checked << " same-size pairs compared";
}

}  // namespace
}  // namespace stepgraph
