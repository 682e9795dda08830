#include "FontFiles.h"

#include <fontconfig/fontconfig.h>

#include <map>
#include <mutex>
#include <utility>

namespace stepgraph::views::figure {

std::string fontFile(const std::string& family, bool bold) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, bool>, std::string> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(family, bold);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  std::string path;
  FcPattern* pattern = FcPatternCreate();
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  FcPatternAddInteger(pattern, FC_WEIGHT, bold ? FC_WEIGHT_BOLD : FC_WEIGHT_REGULAR);
  FcPatternAddInteger(pattern, FC_SLANT, FC_SLANT_ROMAN);
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  if (FcPattern* match = FcFontMatch(nullptr, pattern, &result)) {
    FcChar8* file = nullptr;
    FcChar8* matched = nullptr;
    // Only the family asked for: fontconfig falls back to any font rather than fail.
    if (FcPatternGetString(match, FC_FAMILY, 0, &matched) == FcResultMatch &&
        family == reinterpret_cast<const char*>(matched) &&
        FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch) {
      path = reinterpret_cast<const char*>(file);
    }
    FcPatternDestroy(match);
  }
  FcPatternDestroy(pattern);
  cache[key] = path;
  return path;
}

}  // namespace stepgraph::views::figure
