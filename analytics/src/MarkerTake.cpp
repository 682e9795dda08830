// Marker takes: storage, lookups and the classification of lab events (MarkerTake.h).

#include "stepgraph/analytics/MarkerTake.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

// Lower case without blanks, underscores or dashes: "Foot Strike", "foot_strike" and
// "FootStrike" compare equal, as lab software spells them differently.
std::string squeezed(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == ' ' || c == '_' || c == '-' || c == '\t') continue;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

GaitEventKind kindOfLabel(const std::string& word) {
  static const char* const kStrikes[] = {
      "footstrike", "heelstrike", "initialcontact", "footcontact", "hs", "fs", "ic", "fc"};
  static const char* const kOffs[] = {"footoff", "toeoff", "to", "fo"};
  for (const char* s : kStrikes) {
    if (word == s) return GaitEventKind::FootStrike;
  }
  for (const char* s : kOffs) {
    if (word == s) return GaitEventKind::FootOff;
  }
  return GaitEventKind::Other;
}

}  // namespace

const char* pointKindName(PointKind kind) {
  switch (kind) {
    case PointKind::Marker:
      return "marker";
    case PointKind::Angle:
      return "angle";
    case PointKind::Force:
      return "force";
    case PointKind::Moment:
      return "moment";
    case PointKind::Power:
      return "power";
    case PointKind::Scalar:
      return "scalar";
    case PointKind::Reaction:
      return "reaction";
  }
  return "marker";
}

const char* eventSideName(EventSide side) {
  switch (side) {
    case EventSide::Left:
      return "left";
    case EventSide::Right:
      return "right";
    case EventSide::None:
      break;
  }
  return "";
}

const char* gaitEventKindName(GaitEventKind kind) {
  switch (kind) {
    case GaitEventKind::FootStrike:
      return "foot_strike";
    case GaitEventKind::FootOff:
      return "foot_off";
    case GaitEventKind::Other:
      break;
  }
  return "other";
}

void classifyEvent(TakeEvent& event) {
  const std::string context = squeezed(event.context);
  event.side = context == "left"    ? EventSide::Left
               : context == "right" ? EventSide::Right
                                    : EventSide::None;
  std::string word = squeezed(event.label);
  event.kind = kindOfLabel(word);
  if (event.kind == GaitEventKind::Other && word.size() >= 2 && word.size() <= 4 &&
      (word[0] == 'l' || word[0] == 'r')) {
    // "LHS", "RTO", "RIC", "lfs": a side letter before a short code (Qualisys, old header
    // events). Only short labels: "Right Foot Strike" is caught below, "Lunge" is no event.
    const GaitEventKind rest = kindOfLabel(word.substr(1));
    if (rest != GaitEventKind::Other) {
      event.kind = rest;
      if (event.side == EventSide::None)
        event.side = word[0] == 'l' ? EventSide::Left : EventSide::Right;
    }
  }
  if (event.kind == GaitEventKind::Other) {
    // "Left Foot Strike", "right_toe_off": the side spelt out in the label.
    for (const auto& [prefix, side] :
         {std::pair<const char*, EventSide>{"left", EventSide::Left},
          std::pair<const char*, EventSide>{"right", EventSide::Right}}) {
      if (startsWith(word, prefix)) {
        const GaitEventKind rest = kindOfLabel(word.substr(std::string_view(prefix).size()));
        if (rest != GaitEventKind::Other) {
          event.kind = rest;
          if (event.side == EventSide::None) event.side = side;
        }
      }
    }
  }
}

MarkerTake::MarkerTake(std::vector<PointTrack> points, double frameTimeS, int frames,
                       int firstFileFrame)
    : points_(std::move(points)),
      frameTimeS_(frameTimeS),
      frames_(frames),
      firstFileFrame_(firstFileFrame) {
  if (frames < 0) throw std::invalid_argument("MarkerTake: negative frame count");
  const size_t n = static_cast<size_t>(frames) * points_.size();
  positions_.assign(n, Eigen::Vector3d::Zero());
  valid_.assign(n, 0);
  residuals_.assign(n, std::numeric_limits<float>::quiet_NaN());
}

void MarkerTake::setSample(int frame, int point, const Eigen::Vector3d& position, bool valid,
                           float residual) {
  const size_t i = at(frame, point);
  positions_[i] = position;
  valid_[i] = valid ? 1 : 0;
  residuals_[i] = residual;
}

int MarkerTake::findPoint(std::string_view name) const {
  const std::string wanted = squeezed(name);
  int found = -1;
  for (int i = 0; i < pointCount(); ++i) {
    const PointTrack& p = points_[static_cast<size_t>(i)];
    if (squeezed(p.label) != wanted && squeezed(p.name) != wanted) continue;
    if (p.kind == PointKind::Marker) return i;
    if (found < 0) found = i;
  }
  return found;
}

std::vector<int> MarkerTake::markerIndices() const {
  std::vector<int> out;
  for (int i = 0; i < pointCount(); ++i) {
    if (points_[static_cast<size_t>(i)].kind == PointKind::Marker) out.push_back(i);
  }
  return out;
}

int MarkerTake::validFrameCount(int point) const {
  int n = 0;
  for (int f = 0; f < frames_; ++f) n += valid(f, point) ? 1 : 0;
  return n;
}

std::vector<Eigen::Vector3d> MarkerTake::track(int point) const {
  std::vector<Eigen::Vector3d> out(static_cast<size_t>(frames_));
  for (int f = 0; f < frames_; ++f) out[static_cast<size_t>(f)] = position(f, point);
  return out;
}

std::vector<unsigned char> MarkerTake::validity(int point) const {
  std::vector<unsigned char> out(static_cast<size_t>(frames_));
  for (int f = 0; f < frames_; ++f) out[static_cast<size_t>(f)] = valid(f, point) ? 1 : 0;
  return out;
}

std::vector<Eigen::Vector3d> MarkerTake::meanTrack(const std::vector<int>& points,
                                                   std::vector<unsigned char>& valid,
                                                   int minValid) const {
  std::vector<Eigen::Vector3d> out(static_cast<size_t>(frames_), Eigen::Vector3d::Zero());
  valid.assign(static_cast<size_t>(frames_), 0);
  for (int f = 0; f < frames_; ++f) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const int p : points) {
      if (!this->valid(f, p)) continue;
      sum += position(f, p);
      ++n;
    }
    if (n > 0) out[static_cast<size_t>(f)] = sum / n;
    valid[static_cast<size_t>(f)] = (n > 0 && n >= minValid) ? 1 : 0;
  }
  return out;
}

double markerTakeBytes(double frames, double points) {
  constexpr double kPerSample = sizeof(Eigen::Vector3d) + sizeof(unsigned char) + sizeof(float);
  return frames * points * kPerSample;
}

}  // namespace stepgraph
