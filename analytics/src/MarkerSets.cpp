// Marker roles: the shipped presets and their resolution in one take (MarkerSets.h).

#include "stepgraph/analytics/MarkerSets.h"

#include <sstream>

namespace stepgraph {

namespace {

// Left and right spellings of one role: `pattern` with {S} replaced by L/R ("{S}HEE"), {s} by
// l/r ("{s} heel") and {W} by left/right.
std::string sided(const std::string& pattern, bool left) {
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern.compare(i, 3, "{S}") == 0) {
      out += left ? "L" : "R";
      i += 2;
    } else if (pattern.compare(i, 3, "{s}") == 0) {
      out += left ? "l" : "r";
      i += 2;
    } else {
      out += pattern[i];
    }
  }
  return out;
}

MarkerRole side(const MarkerRole& role, bool left) {
  MarkerRole out;
  for (const auto& alternative : role) {
    std::vector<std::string> names;
    for (const std::string& n : alternative) names.push_back(sided(n, left));
    out.push_back(std::move(names));
  }
  return out;
}

MarkerPreset preset(std::string name, MarkerRole pelvis, const MarkerRole& heel,
                    const MarkerRole& toe) {
  return {std::move(name), std::move(pelvis), side(heel, true),
          side(toe, true), side(heel, false), side(toe, false)};
}

// Markers (never model outputs) named `name`, -1 when none.
int findMarker(const MarkerTake& take, const std::string& name) {
  const int i = take.findPoint(name);
  return i >= 0 && take.point(i).kind == PointKind::Marker ? i : -1;
}

// The first alternative of `role` whose markers all exist; empty when none.
std::vector<int> resolveRole(const MarkerTake& take, const MarkerRole& role) {
  for (const auto& alternative : role) {
    std::vector<int> points;
    for (const std::string& n : alternative) {
      const int i = findMarker(take, n);
      if (i < 0) break;
      points.push_back(i);
    }
    if (!alternative.empty() && points.size() == alternative.size()) return points;
  }
  return {};
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const size_t a = item.find_first_not_of(" \t");
    const size_t b = item.find_last_not_of(" \t");
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

std::string labelList(const MarkerTake& take) {
  constexpr size_t kMaxListed = 80;
  std::string out;
  size_t listed = 0;
  const std::vector<int> markers = take.markerIndices();
  for (const int i : markers) {
    if (listed++ == kMaxListed) {
      out += ", ... (" + std::to_string(markers.size() - kMaxListed) + " more)";
      break;
    }
    out += (out.empty() ? "" : ", ") + take.point(i).label;
  }
  return out.empty() ? "none" : out;
}

}  // namespace

const std::vector<MarkerPreset>& markerPresets() {
  // The feet's heel and toe markers and the pelvis markers of each set, as the labs' own
  // documentation and the shared files name them (docs/markers.md).
  static const std::vector<MarkerPreset> presets = {
      preset("Plug-in Gait", {{"LASI", "RASI", "LPSI", "RPSI"}, {"LASI", "RASI", "SACR"}},
             {{"{S}HEE"}}, {{"{S}TOE"}}),
      preset("CMU", {{"LFWT", "RFWT", "LBWT", "RBWT"}}, {{"{S}HEE"}}, {{"{S}TOE"}}),
      preset("Qualisys", {{"L_IAS", "R_IAS", "L_IPS", "R_IPS"}, {"L_IAS", "R_IAS", "SACR"}},
             {{"{S}_FCC"}}, {{"{S}_FM1", "{S}_FM5"}, {"{S}_FM2"}, {"{S}_FM1"}}),
      preset("OpenSim", {{"LASI", "RASI", "LPSI", "RPSI"}, {"LASI", "RASI", "SACR"}},
             {{"{S}CAL"}, {"{S}HEEL"}},
             {{"{S}TOE"}, {"{S}MT1", "{S}MT5"}, {"{S}MT1", "{S}MT2"}, {"{S}MT2"}, {"{S}MT5"}}),
      preset("BTS", {{"l asis", "r asis", "sacrum"}, {"l asis", "r asis"}}, {{"{s} heel"}},
             {{"{s} met"}, {"{s} 5met"}, {"{s} toe"}}),
  };
  return presets;
}

std::string ResolvedMarkerSet::describe(const MarkerTake& take) const {
  auto names = [&](const std::vector<int>& points) {
    std::string out;
    for (const int i : points) out += (out.empty() ? "" : "+") + take.point(i).name;
    return out;
  };
  return "pelvis " + names(pelvis) + ", left heel " + names(leftHeel) + ", left toe " +
         names(leftToe) + ", right heel " + names(rightHeel) + ", right toe " + names(rightToe);
}

ResolvedMarkerSet resolveMarkerSet(const MarkerTake& take, const MarkerSetNames& names) {
  struct Slot {
    const char* role;
    const char* key;
    const std::string* given;
    MarkerRole MarkerPreset::*presetRole;
    std::vector<int> ResolvedMarkerSet::*out;
  };
  const Slot slots[] = {
      {"pelvis", "markers.pelvis", &names.pelvis, &MarkerPreset::pelvis,
       &ResolvedMarkerSet::pelvis},
      {"left heel", "markers.left_heel", &names.leftHeel, &MarkerPreset::leftHeel,
       &ResolvedMarkerSet::leftHeel},
      {"left toe", "markers.left_toe", &names.leftToe, &MarkerPreset::leftToe,
       &ResolvedMarkerSet::leftToe},
      {"right heel", "markers.right_heel", &names.rightHeel, &MarkerPreset::rightHeel,
       &ResolvedMarkerSet::rightHeel},
      {"right toe", "markers.right_toe", &names.rightToe, &MarkerPreset::rightToe,
       &ResolvedMarkerSet::rightToe},
  };
  ResolvedMarkerSet out;
  bool allGiven = true;
  for (const Slot& s : slots) {
    if (s.given->empty()) {
      allGiven = false;
      continue;
    }
    for (const std::string& n : splitList(*s.given)) {
      const int i = findMarker(take, n);
      if (i < 0) {
        throw MarkerSetError(std::string(s.key) + " names marker '" + n +
                             "', which the take does not have (markers: " + labelList(take) + ")");
      }
      (out.*s.out).push_back(i);
    }
  }
  if (allGiven) {
    out.preset = "config";
    return out;
  }
  std::string closest;
  size_t closestMissing = 0;
  for (const MarkerPreset& p : markerPresets()) {
    ResolvedMarkerSet candidate = out;
    std::string missing;
    size_t missingCount = 0;
    for (const Slot& s : slots) {
      if (!s.given->empty()) continue;
      candidate.*s.out = resolveRole(take, p.*s.presetRole);
      if ((candidate.*s.out).empty()) {
        missing += (missing.empty() ? "" : ", ") + std::string(s.role);
        ++missingCount;
      }
    }
    if (missing.empty()) {
      candidate.preset = names.any() ? p.name + " and config" : p.name;
      return candidate;
    }
    // The preset that comes closest says what is missing (the first of equals).
    if (closest.empty() || missingCount < closestMissing) {
      closest = "the closest preset, " + p.name + ", finds no " + missing + " marker";
      closestMissing = missingCount;
    }
  }
  std::string presetNames;
  for (const MarkerPreset& p : markerPresets())
    presetNames += (presetNames.empty() ? "" : ", ") + p.name;
  throw MarkerSetError(
      "no marker set fits the take's labels (presets " + presetNames + "; " + closest +
      "): name the markers in the config (markers.pelvis = comma-separated pelvis markers, "
      "markers.left_heel, markers.left_toe, markers.right_heel, markers.right_toe); markers "
      "found: " +
      labelList(take));
}

}  // namespace stepgraph
