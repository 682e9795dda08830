// loadMotion: picks the reader by extension and finds the skeleton of an AMC file.

#include <algorithm>
#include <string>
#include <vector>

#include "MarkerTakeLoad.h"
#include "TextScan.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {

std::filesystem::path findAsfForAmc(const std::filesystem::path& amc) {
  const std::filesystem::path folder = amc.has_parent_path() ? amc.parent_path() : ".";
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const auto& path = it->path();
    if (toLower(path.extension().string()) == ".asf" && it->is_regular_file(ec)) {
      candidates.push_back(path);
    }
  }
  if (ec) {
    throw ParseError(amc.string(), 0,
                     "cannot list " + folder.string() + " to find its .asf skeleton: " +
                         ec.message() + " (give it with --skeleton)");
  }
  if (candidates.empty()) {
    throw ParseError(amc.string(), 0,
                     "no .asf skeleton in " + folder.string() +
                         ": expected one next to the .amc (or give --skeleton)");
  }
  if (candidates.size() == 1) return candidates.front();
  // Several skeletons: the one whose stem prefixes the AMC's name ("127" for "127_04.amc");
  // the longest such stem wins, so "127_a.asf" beats "127.asf" for "127_a_01.amc".
  const std::string amcStem = amc.stem().string();
  std::filesystem::path best;
  size_t bestLength = 0;
  std::sort(candidates.begin(), candidates.end());
  for (const auto& candidate : candidates) {
    const std::string stem = candidate.stem().string();
    if (stem.size() > bestLength && amcStem.compare(0, stem.size(), stem) == 0) {
      best = candidate;
      bestLength = stem.size();
    }
  }
  if (best.empty()) {
    std::string names;
    for (const auto& c : candidates) names += (names.empty() ? "" : ", ") + c.filename().string();
    throw ParseError(amc.string(), 0,
                     "several .asf skeletons in " + folder.string() + " (" + names +
                         ") and none is named like the .amc: give one with --skeleton");
  }
  return best;
}

std::vector<std::filesystem::path> motionFiles(const std::filesystem::path& path,
                                               const LoadOptions& options) {
  std::vector<std::filesystem::path> files{path};
  if (toLower(path.extension().string()) == ".amc") {
    try {
      files.push_back(options.skeletonPath.empty() ? findAsfForAmc(path) : options.skeletonPath);
    } catch (const ParseError&) {
      // No skeleton to find: nothing more to protect.
    }
  }
  return files;
}

const std::vector<std::string>& takeFileExtensions() {
  // C3D too: a lab capture is a marker take (loadMotion), or a load failure that says why.
  static const std::vector<std::string> extensions = {".bvh", ".amc", ".c3d"};
  return extensions;
}

bool isTakeFile(const std::filesystem::path& path) {
  const std::vector<std::string>& known = takeFileExtensions();
  return std::find(known.begin(), known.end(), toLower(path.extension().string())) != known.end();
}

Motion loadMotion(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string extension = toLower(path.extension().string());
  if (extension == ".bvh") return readBvh(path, options);
  if (extension == ".amc") {
    const std::filesystem::path asf =
        options.skeletonPath.empty() ? findAsfForAmc(path) : options.skeletonPath;
    return readAsfAmc(asf, path, options);
  }
  if (extension == ".asf") return readAsf(path, options);
  if (extension == ".c3d") return detail::loadMarkerMotion(path, options);
  throw ParseError(path.string(), 0,
                   "unknown motion file type '" + path.extension().string() +
                       "': expected .bvh, .amc (with its .asf), .asf or .c3d");
}

}  // namespace stepgraph::io
