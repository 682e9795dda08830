// A marker take's markers at the analysed frames, for display (MarkerCloud.h).

#include "stepgraph/analytics/MarkerCloud.h"

#include <algorithm>
#include <array>
#include <set>

#include "stepgraph/analytics/UpAxis.h"

namespace stepgraph {

namespace {

// Chains of marker names; "{S}" is the side letter (L, R). A link joins two consecutive names
// of a chain where the take has both. Names of different sets never meet in one take, so one
// table serves them all.
const std::vector<std::vector<std::string>>& linkChains() {
  static const std::vector<std::vector<std::string>> chains = {
      // Pelvis loops: Plug-in Gait and OpenSim, with SACR, CMU, Qualisys, BTS.
      {"LASI", "RASI", "RPSI", "LPSI", "LASI"},
      {"LASI", "RASI", "SACR", "LASI"},
      {"LFWT", "RFWT", "RBWT", "LBWT", "LFWT"},
      {"L_IAS", "R_IAS", "R_IPS", "L_IPS", "L_IAS"},
      {"l asis", "r asis", "sacrum", "l asis"},
      // Plug-in Gait and CMU legs: thigh, knee, shank (TIB or SHN), ankle, heel, toe.
      {"{S}THI", "{S}KNE", "{S}TIB", "{S}ANK", "{S}HEE", "{S}TOE", "{S}ANK"},
      {"{S}KNE", "{S}SHN", "{S}ANK"},
      {"{S}TOE", "{S}MT5", "{S}HEE"},
      // Qualisys: trochanter, knee epicondyles, malleolus, calcaneus, metatarsal heads.
      {"{S}_FTC", "{S}_FLE", "{S}_FAL", "{S}_FCC", "{S}_FM1", "{S}_FM5", "{S}_FAL"},
      {"{S}_FLE", "{S}_FME"},
      {"{S}_FAL", "{S}_TAM"},
      // OpenSim sets: the joint centres, the condyles, malleoli, calcaneus and toes.
      {"{S}HJC", "{S}KJC", "{S}AJC"},
      {"{S}LFC", "{S}MFC"},
      {"{S}LMAL", "{S}MMAL"},
      {"{S}CAL", "{S}MT1", "{S}MT2", "{S}CAL"},
      {"{S}CAL", "{S}MT5", "{S}MT1"},
      {"{S}LMAL", "{S}CAL"},
      // BTS (Davis): thigh bar, knee, shank bar, heel, metatarsal.
      {"{S} bar 1", "{S} knee 1", "{S} bar 2", "{S} heel", "{S} met"},
  };
  return chains;
}

std::string sided(const std::string& name, char side) {
  std::string out = name;
  const size_t at = out.find("{S}");
  if (at != std::string::npos) out.replace(at, 3, std::string(1, side));
  return out;
}

}  // namespace

int MarkerCloud::validCount(int frame) const {
  int n = 0;
  for (int m = 0; m < markerCount(); ++m) n += isValid(frame, m) ? 1 : 0;
  return n;
}

std::vector<std::pair<int, int>> markerLinks(const MarkerTake& take) {
  std::set<std::pair<int, int>> links;
  for (const std::vector<std::string>& chain : linkChains()) {
    const bool hasSide = std::any_of(chain.begin(), chain.end(), [](const std::string& n) {
      return n.find("{S}") != std::string::npos;
    });
    for (const char side : hasSide ? std::string("LR") : std::string("-")) {
      int previous = -1;
      for (const std::string& name : chain) {
        const int point = take.findPoint(sided(name, side));
        const bool marker = point >= 0 && take.point(point).kind == PointKind::Marker;
        if (marker && previous >= 0 && previous != point) {
          links.insert({std::min(previous, point), std::max(previous, point)});
        }
        // A chain broken by a missing marker resumes at the next one it has.
        if (marker) previous = point;
      }
    }
  }
  return {links.begin(), links.end()};
}

MarkerCloud markerCloud(const MarkerSource& source, const SourceFrames& frames,
                        const UpDirection& fileUp, std::optional<Axis> mirroredAcross) {
  MarkerCloud cloud;
  if (!source.take || frames.analysisFrameCount <= 0) return cloud;
  const MarkerTake& take = *source.take;
  const std::vector<int> markers = take.markerIndices();
  std::vector<int> slot(static_cast<size_t>(take.pointCount()), -1);  // point -> cloud index
  for (size_t i = 0; i < markers.size(); ++i) {
    slot[static_cast<size_t>(markers[i])] = static_cast<int>(i);
    cloud.names.push_back(take.point(markers[i]).name);
  }
  cloud.roles.assign(markers.size(), MarkerRoleKind::Other);
  const bool swap = mirroredAcross.has_value();
  const auto mark = [&](const std::vector<int>& points, MarkerRoleKind kind) {
    for (const int p : points) {
      if (p >= 0 && p < take.pointCount() && slot[static_cast<size_t>(p)] >= 0)
        cloud.roles[static_cast<size_t>(slot[static_cast<size_t>(p)])] = kind;
    }
  };
  const MarkerRoleKind left = swap ? MarkerRoleKind::RightFoot : MarkerRoleKind::LeftFoot;
  const MarkerRoleKind right = swap ? MarkerRoleKind::LeftFoot : MarkerRoleKind::RightFoot;
  mark(source.set.pelvis, MarkerRoleKind::Pelvis);
  mark(source.set.leftHeel, left);
  mark(source.set.leftToe, left);
  mark(source.set.rightHeel, right);
  mark(source.set.rightToe, right);
  for (const auto& [a, b] : markerLinks(take)) {
    cloud.links.emplace_back(slot[static_cast<size_t>(a)], slot[static_cast<size_t>(b)]);
  }

  cloud.frames = frames.analysisFrameCount;
  const size_t n = markers.size() * static_cast<size_t>(cloud.frames);
  cloud.positionsM.assign(n, Eigen::Vector3d::Zero());
  cloud.valid.assign(n, 0);
  size_t k = 0;
  for (int f = 0; f < cloud.frames; ++f) {
    const int stored = frames.toFile(f);
    const bool held = stored >= 0 && stored < take.frameCount();
    for (const int p : markers) {
      if (held && take.valid(stored, p)) {
        Eigen::Vector3d v = toModelAxes(take.position(stored, p), fileUp);
        if (mirroredAcross) v[static_cast<int>(*mirroredAcross)] *= -1.0;
        cloud.positionsM[k] = v;
        cloud.valid[k] = 1;
      }
      ++k;
    }
  }
  return cloud;
}

}  // namespace stepgraph
