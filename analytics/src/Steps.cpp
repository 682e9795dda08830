#include "stepgraph/analytics/Steps.h"

#include <array>
#include <cctype>

namespace stepgraph {

namespace {

constexpr std::array<const char*, 8> kActionClassNames = {
    "stand", "walk", "jog", "run", "jump", "stairs_up", "stairs_down", "unknown"};

}  // namespace

const char* actionClassName(ActionClass action) {
  const auto index = static_cast<size_t>(action);
  return index < kActionClassNames.size() ? kActionClassNames[index] : "unknown";
}

ActionClass actionClassFromName(const std::string& name) {
  // Files and users spell the stair classes in several ways ("stairs_up", "Stairs-Up",
  // "stairs up"): compare case-insensitively with '-' and ' ' read as '_'.
  std::string key;
  key.reserve(name.size());
  for (const char c : name) {
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    key.push_back(lower == '-' || lower == ' ' ? '_' : lower);
  }
  if (key == "stairsup") key = "stairs_up";
  if (key == "stairsdown") key = "stairs_down";
  for (size_t i = 0; i + 1 < kActionClassNames.size(); ++i) {
    if (key == kActionClassNames[i]) return static_cast<ActionClass>(i);
  }
  return ActionClass::Unknown;
}

}  // namespace stepgraph
