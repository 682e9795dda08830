#include "TestData.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "stepgraph/io/Manifest.h"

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

namespace {
std::filesystem::path c3dCandidate() {
  const char* env = std::getenv("STEPGRAPH_C3D_DATA");
  if (env && *env) return env;
  const char* data = std::getenv("STEPGRAPH_DATA");
  const std::filesystem::path mocap = (data && *data) ? data : STEPGRAPH_DEFAULT_MOCAP_DIR;
  std::filesystem::path folder = std::filesystem::absolute(mocap).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();  // "mocap/"
  return folder.parent_path() / "c3d";
}
}  // namespace

std::filesystem::path c3dDir() {
  std::filesystem::path dir = c3dCandidate();
  if (!std::filesystem::exists(dir / "MANIFEST.tsv")) return {};
  return dir;
}

std::string missingC3dMessage() {
  return "shared C3D files not found: no MANIFEST.tsv in " + c3dCandidate().string() +
         " (set STEPGRAPH_C3D_DATA=DIR to the folder of ../shared/c3d)" +
         (dataRequired() ? "; STEPGRAPH_REQUIRE_DATA is set, so this is a failure"
                         : ": skipping a test on real C3D files");
}

std::filesystem::path sourceDir() {
  const char* env = std::getenv("STEPGRAPH_SOURCE_DIR");
  return (env && *env) ? env : STEPGRAPH_DEFAULT_SOURCE_DIR;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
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

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, '\t')) cells.push_back(cell);
  return cells;
}

/// The lines of `text`, without their line ends: line n of the file is lines[n - 1].
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

/// The column of `name` in the header (the first line that is neither blank nor a comment,
/// as io::parseManifest reads it); -1 when there is none.
int headerColumn(const std::vector<std::string>& lines, const std::string& name) {
  for (const std::string& line : lines) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> header = splitTabs(line);
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
  return -1;
}

}  // namespace

std::vector<ManifestTake> manifestTakes() {
  const auto dir = mocapDir();
  if (dir.empty()) return {};
  const std::filesystem::path path = dir / "MANIFEST.tsv";
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  // The product's parser decides what a take is; only the frame count, which the corpus
  // records for checking and the analysis never reads, comes from the row's own line.
  const io::Manifest manifest = io::parseManifest(text, path.string());
  const std::vector<std::string> lines = splitLines(text);
  const int framesColumn = headerColumn(lines, "frames");
  std::vector<ManifestTake> takes;
  for (const io::ManifestRow& row : manifest.rows) {
    ManifestTake take;
    take.file = row.file;
    take.subject = row.participant;
    for (const std::string& action : row.actions) {
      take.actions += (take.actions.empty() ? "" : ">") + action;
    }
    take.frameTimeS = row.frameTimeS.value_or(0.0);
    if (framesColumn >= 0 && row.line >= 1 && row.line <= static_cast<int>(lines.size())) {
      const std::vector<std::string> cells = splitTabs(lines[static_cast<size_t>(row.line - 1)]);
      if (framesColumn < static_cast<int>(cells.size())) {
        take.frames = std::atoi(cells[static_cast<size_t>(framesColumn)].c_str());
      }
    }
    takes.push_back(std::move(take));
  }
  return takes;
}

}  // namespace stepgraph::test
